//! Rigs in SI units and a heave mass apart from the wing's, against
//! independent results: the Bristol flutter rig's published identified
//! model (the M, D, K matrices of `src/model.jl` in the public repository
//! `dawbarton/AeroelasticCBC.jl`, written out here from its equations),
//! the closed-form in-vacuo frequencies, an independent state-space solve
//! with Jones's Wagner coefficients and an independent solve of
//! Theodorsen's determinant with a heave mass.

use aeroflutter::config::load_text;
use aeroflutter::linear::{LinearOptions, eigen_flutter};
use num_complex::Complex64;
use std::f64::consts::PI;

/// The Bristol rig's parameters (cases 1 and 2 of the identified model).
struct Bristol {
    m_t: f64,
    i_a: f64,
    c_a: f64,
    c_h: f64,
    k_a: f64,
    k_h: f64,
    x_a: f64,
}

const B: f64 = 0.15;
const A: f64 = -0.5;
const RHO: f64 = 1.204;
const M_W: f64 = 5.3;
const M_T: f64 = 16.9;

const CASE1: Bristol = Bristol {
    m_t: M_T,
    i_a: 0.1724,
    c_a: 0.5628,
    c_h: 14.5756,
    k_a: 54.1162,
    k_h: 3529.4,
    x_a: 0.24,
};
const CASE2: Bristol = Bristol {
    m_t: M_T,
    i_a: 0.1726,
    c_a: 1.0338,
    c_h: 15.4430,
    k_a: 60.291,
    k_h: 3317.8,
    x_a: 0.234,
};

/// The largest real part of the eigenvalues of the identified model's
/// linearisation at `u` m/s: states `(h, alpha, w)` and their rates,
/// `v'' = -M^-1 (D v' + K v)`, with its Sears (Jones) coefficients.
fn bristol_growth(p: &Bristol, u: f64) -> f64 {
    let (c0, c1, c2, c3, c4) = (1.0, 0.1650, 0.0455, 0.335, 0.3);
    let s = c0 - c1 - c3;
    let (b, a, r) = (B, A, RHO);
    let m = [
        [
            p.m_t + PI * r * b * b,
            M_W * p.x_a * b - a * PI * r * b.powi(3),
            0.0,
        ],
        [
            M_W * p.x_a * b - a * PI * r * b.powi(3),
            p.i_a + PI * (0.125 + a * a) * r * b.powi(4),
            0.0,
        ],
        [0.0, 0.0, 1.0],
    ];
    let d = [
        [
            p.c_h + 2.0 * PI * r * b * u * s,
            (1.0 + s * (1.0 - 2.0 * a)) * PI * r * b * b * u,
            2.0 * PI * r * u * u * b * (c1 * c2 + c3 * c4),
        ],
        [
            -2.0 * PI * (a + 0.5) * r * b * b * s * u,
            p.c_a + (0.5 - a) * (1.0 - s * (1.0 + 2.0 * a)) * PI * r * b.powi(3) * u,
            -2.0 * PI * r * b * b * u * u * (a + 0.5) * (c1 * c2 + c3 * c4),
        ],
        [-1.0 / b, a - 0.5, (c2 + c4) * u / b],
    ];
    let k = [
        [
            p.k_h,
            2.0 * PI * r * b * u * u * s,
            2.0 * PI * r * u.powi(3) * c2 * c4 * (c1 + c3),
        ],
        [
            0.0,
            p.k_a - 2.0 * PI * (0.5 + a) * r * s * b * b * u * u,
            -2.0 * PI * r * b * u.powi(3) * (a + 0.5) * c2 * c4 * (c1 + c3),
        ],
        [0.0, -u / b, c2 * c4 * u * u / (b * b)],
    ];
    // M is block diagonal: its 2 x 2 block inverted by hand, and 1.
    let det2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let inv = faer::Mat::<f64>::from_fn(3, 3, |i, j| match (i, j) {
        (0, 0) => m[1][1] / det2,
        (0, 1) => -m[0][1] / det2,
        (1, 0) => -m[1][0] / det2,
        (1, 1) => m[0][0] / det2,
        (2, 2) => 1.0,
        _ => 0.0,
    });
    let dm = faer::Mat::<f64>::from_fn(3, 3, |i, j| d[i][j]);
    let km = faer::Mat::<f64>::from_fn(3, 3, |i, j| k[i][j]);
    let (mid, mik) = (&inv * &dm, &inv * &km);
    let big = faer::Mat::<f64>::from_fn(6, 6, |i, j| match (i < 3, j < 3) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - 3 == i)),
        (false, true) => -mik[(i - 3, j)],
        (false, false) => -mid[(i - 3, j - 3)],
    });
    let e = big.eigenvalues().unwrap();
    e.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
}

/// The identified model's Hopf speed, m/s, by bisection of its growth.
fn bristol_hopf(p: &Bristol) -> f64 {
    let (mut lo, mut hi) = (5.0, 40.0);
    assert!(bristol_growth(p, lo) < 0.0 && bristol_growth(p, hi) > 0.0);
    while hi - lo > 1e-10 * hi {
        let mid = 0.5 * (lo + hi);
        if bristol_growth(p, mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn rig_case(p: &Bristol, extra: &str) -> aeroflutter::config::Resolved {
    let text = format!(
        "[rig]\nsemichord_m = {B}\nelastic_axis = {A}\nwing_mass_kg = {M_W}\nheave_mass_kg = {}\n\
         pitch_inertia_kg_m2 = {}\nstatic_unbalance_kg_m = {}\nheave_stiffness_n_m = {}\n\
         pitch_stiffness_nm_rad = {}\npitch_stiffness_quadratic_nm_rad2 = 751.6\n\
         pitch_stiffness_cubic_nm_rad3 = 5006.7\nheave_damping_ns_m = {}\n\
         pitch_damping_nms_rad = {}\nair_density_kg_m3 = {RHO}\n{extra}",
        p.m_t,
        p.i_a,
        M_W * p.x_a * B,
        p.k_h,
        p.k_a,
        p.c_h,
        p.c_a
    );
    load_text(Some((&text, "rig")), &[]).unwrap()
}

/// The Bristol rig with the Wagner model is the published identified
/// model: its Hopf speed, m/s, equals that of the model's own equations
/// to 1e-6, for both identified cases.
#[test]
fn the_bristol_rig_with_the_wagner_model_is_the_identified_model() {
    for p in [CASE1, CASE2] {
        let resolved = rig_case(&p, "[aero]\nmodel = \"wagner\"\n");
        let rig = aeroflutter::config::rig_of(&resolved.file).unwrap();
        let f = eigen_flutter(&resolved.case, &LinearOptions::default()).unwrap();
        let ours = rig.speed_m_s(f.flutter_speed);
        let theirs = bristol_hopf(&p);
        eprintln!("Bristol rig: Hopf {ours:.7} m/s (the identified model's {theirs:.7})");
        assert!(
            ((ours - theirs) / theirs).abs() < 1e-6,
            "Hopf speed {ours} m/s against the identified model's {theirs}"
        );
        assert!((10.0..30.0).contains(&ours), "{ours}");
    }
}

/// A section with a heave mass 2.5 times its wing's (the Bristol rig's
/// wing on a lighter carriage, undamped): the Wagner model's eigen flutter
/// speed against the independent state-space solve with Jones's
/// coefficients, to 1e-6.
#[test]
fn a_heave_mass_ratio_of_2_5_against_the_state_space() {
    let p = Bristol {
        m_t: 2.5 * M_W,
        c_a: 0.0,
        c_h: 0.0,
        ..CASE1
    };
    let resolved = rig_case(&p, "[aero]\nmodel = \"wagner\"\n");
    assert!((resolved.case.section.heave_mass_ratio - 2.5).abs() < 1e-12);
    let rig = aeroflutter::config::rig_of(&resolved.file).unwrap();
    let f = eigen_flutter(&resolved.case, &LinearOptions::default()).unwrap();
    let (ours, theirs) = (rig.speed_m_s(f.flutter_speed), bristol_hopf(&p));
    eprintln!("heave-mass ratio 2.5: Hopf {ours:.7} m/s (state space {theirs:.7})");
    assert!(((ours - theirs) / theirs).abs() < 1e-6, "{ours} {theirs}");
}

/// A rig made from Table 1's nondimensional section (any semichord and
/// density) gives Table 1's flutter speed to 1e-12 relative.
#[test]
fn a_rig_made_from_table1_round_trips() {
    let table1 = aeroflutter::Case::table1();
    let opts = LinearOptions::default();
    let vf = eigen_flutter(&table1, &opts).unwrap().flutter_speed;
    for (b, rho, w_a) in [(0.15, 1.225, 20.0), (0.4, 0.9, 3.0)] {
        let s = table1.section;
        let m_w = s.mass_ratio * PI * rho * b * b;
        let i_a = m_w * (s.radius_of_gyration * b).powi(2);
        let text = format!(
            "[rig]\nsemichord_m = {b}\nelastic_axis = {}\nwing_mass_kg = {m_w}\nheave_mass_kg = {m_w}\n\
             pitch_inertia_kg_m2 = {i_a}\nstatic_unbalance_kg_m = {}\nheave_stiffness_n_m = {}\n\
             pitch_stiffness_nm_rad = {}\nair_density_kg_m3 = {rho}\n",
            s.elastic_axis,
            m_w * s.cg_offset * b,
            m_w * (s.frequency_ratio * w_a).powi(2),
            i_a * w_a * w_a,
        );
        let resolved = load_text(Some((&text, "rig")), &[]).unwrap();
        let f = eigen_flutter(&resolved.case, &opts).unwrap();
        assert!(
            ((f.flutter_speed - vf) / vf).abs() < 1e-12,
            "{} {vf}",
            f.flutter_speed
        );
        let rig = aeroflutter::config::rig_of(&resolved.file).unwrap();
        assert!((rig.pitch_frequency_rad_s / w_a - 1.0).abs() < 1e-12);
    }
}

/// The structural equations with a heave mass: their in-vacuo
/// frequencies (from the accelerations' Jacobian at zero loads) against
/// the closed-form 2 x 2 eigenproblem `det(K - w^2 M) = 0`, `M = [[R,
/// x_a], [x_a, r_a^2]]`, `K = diag(R wbar^2, r_a^2)`, to 1e-10.
#[test]
fn in_vacuo_frequencies_with_a_heave_mass() {
    use aeroflutter::structure::{State, Structure};
    let mut section = aeroflutter::Case::table1().section;
    for r in [1.0, 2.5, 3.19] {
        section.heave_mass_ratio = r;
        let st = Structure {
            section,
            springs: Default::default(),
            reduced_velocity: 2.0,
            preset_angle: 0.0,
            elements: 20,
            harvester: aeroflutter::harvester::Harvester::NONE,
        };
        // The accelerations are linear in (h, alpha) at zero rates: their
        // columns give -M^-1 K in the lattice's units (w_alpha = 2 / (Nel V)).
        let acc = |h: f64, al: f64| {
            st.accelerations(
                &State {
                    h,
                    alpha: al,
                    h_dot: 0.0,
                    alpha_dot: 0.0,
                    ..State::default()
                },
                0.0,
                0.0,
            )
        };
        let e = 1e-7;
        let (h1, a1) = acc(e, 0.0);
        let (h2, a2) = acc(0.0, e);
        let j = [[h1 / e, h2 / e], [a1 / e, a2 / e]];
        // Eigenvalues of the 2 x 2 matrix -J: w^2 in (U / l)^2.
        let (tr, det) = (-(j[0][0] + j[1][1]), j[0][0] * j[1][1] - j[0][1] * j[1][0]);
        let disc = (tr * tr - 4.0 * det).sqrt();
        let w_a = 2.0 / (20.0 * 2.0);
        let ours = (
            ((tr - disc) / 2.0).sqrt() / w_a,
            ((tr + disc) / 2.0).sqrt() / w_a,
        );
        let (x, r2, w2) = (section.cg_offset, 0.25, section.frequency_ratio.powi(2));
        // (R r2 - x^2) W^2 - (R w2 r2 + R r2) W + R w2 r2 = 0, W = w^2.
        let (qa, qb, qc) = (r * r2 - x * x, -(r * w2 * r2 + r * r2), r * w2 * r2);
        let dd = (qb * qb - 4.0 * qa * qc).sqrt();
        let exact = (
            ((-qb - dd) / (2.0 * qa)).sqrt(),
            ((-qb + dd) / (2.0 * qa)).sqrt(),
        );
        assert!(
            (ours.0 - exact.0).abs() < 1e-6 && (ours.1 - exact.1).abs() < 1e-6,
            "{ours:?} {exact:?}"
        );
        let closed = section.vacuum_frequencies();
        assert!((closed.0 - exact.0).abs() < 1e-10 && (closed.1 - exact.1).abs() < 1e-10);
    }
}

/// The flutter determinant of the Bristol rig's structure (its heave mass
/// 3.2 times the wing's, its damping removed) with Theodorsen's exact
/// aerodynamics, written out here: `[-w^2 M + i w D + K + 2 pi rho U b
/// C(k) f q^T] v = 0` with the non-circulatory terms in `M` and `D`, `q`
/// the three-quarter-chord downwash and `f` where its lift acts; its root
/// `(U, w)` by Newton, against `theodorsen`'s V-g flutter speed of the
/// same rig, to 1e-6. The Wagner model (Jones's fit of `C(k)`) differs
/// from it by the fit alone: measured here.
#[test]
fn theodorsen_with_a_heave_mass_against_an_independent_determinant() {
    // The rig's carriage (heave-mass ratio 3.19) and a lighter one (2.5).
    for m_t in [M_T, 2.5 * M_W] {
        theodorsen_against_the_determinant(Bristol {
            m_t,
            c_a: 0.0,
            c_h: 0.0,
            ..CASE1
        });
    }
}

fn theodorsen_against_the_determinant(p: Bristol) {
    let (b, a, r) = (B, A, RHO);
    let det = |u: f64, w: f64| -> Complex64 {
        let k = w * b / u;
        let c = aeroflutter::theory::theodorsen::theodorsen(k);
        let i = Complex64::i();
        let m = [
            [
                p.m_t + PI * r * b * b,
                M_W * p.x_a * b - a * PI * r * b.powi(3),
            ],
            [
                M_W * p.x_a * b - a * PI * r * b.powi(3),
                p.i_a + PI * (0.125 + a * a) * r * b.powi(4),
            ],
        ];
        let d = [
            [0.0, PI * r * b * b * u],
            [0.0, (0.5 - a) * PI * r * b.powi(3) * u],
        ];
        let kk = [[p.k_h, 0.0], [0.0, p.k_a]];
        let f = [1.0, -(a + 0.5) * b];
        let q = [i * w, u + i * w * b * (0.5 - a)];
        let e = |j: usize, l: usize| {
            -w * w * m[j][l] + i * w * d[j][l] + kk[j][l] + 2.0 * PI * r * u * b * c * f[j] * q[l]
        };
        e(0, 0) * e(1, 1) - e(0, 1) * e(1, 0)
    };
    // Newton in (U, w) from the Jones model's Hopf point.
    let text = format!(
        "[rig]\nsemichord_m = {B}\nelastic_axis = {A}\nwing_mass_kg = {M_W}\nheave_mass_kg = {}\n\
         pitch_inertia_kg_m2 = {}\nstatic_unbalance_kg_m = {}\nheave_stiffness_n_m = {}\n\
         pitch_stiffness_nm_rad = {}\nair_density_kg_m3 = {RHO}\n[aero]\nmodel = \"wagner\"\n",
        p.m_t,
        p.i_a,
        M_W * p.x_a * B,
        p.k_h,
        p.k_a
    );
    let undamped = load_text(Some((&text, "rig")), &[]).unwrap();
    let rig = aeroflutter::config::rig_of(&undamped.file).unwrap();
    let jones = eigen_flutter(&undamped.case, &LinearOptions::default()).unwrap();
    let (mut u, mut w) = (
        rig.speed_m_s(jones.flutter_speed),
        jones.flutter_frequency * rig.pitch_frequency_rad_s,
    );
    for _ in 0..50 {
        let f0 = det(u, w);
        let (du, dw) = (1e-6 * u, 1e-6 * w);
        let fu = (det(u + du, w) - det(u - du, w)) / (2.0 * du);
        let fw = (det(u, w + dw) - det(u, w - dw)) / (2.0 * dw);
        // [Re fu, Re fw; Im fu, Im fw] [su; sw] = -[Re f0; Im f0]
        let jdet = fu.re * fw.im - fw.re * fu.im;
        let su = -(f0.re * fw.im - fw.re * f0.im) / jdet;
        let sw = -(fu.re * f0.im - f0.re * fu.im) / jdet;
        u += su;
        w += sw;
        if su.abs() < 1e-13 * u && sw.abs() < 1e-13 * w {
            break;
        }
    }
    assert!(
        det(u, w).norm() < 1e-9 * det(1.1 * u, w).norm(),
        "not a root"
    );
    let vg = aeroflutter::theory::flutter::vg_flutter(&undamped.case.section).unwrap();
    let ours = rig.speed_m_s(vg.reduced_velocity);
    assert!(
        ((ours - u) / u).abs() < 1e-6,
        "V-g {ours} m/s against the determinant's {u}"
    );
    let wf = rig.frequency_hz(vg.frequency) * 2.0 * PI;
    assert!(((wf - w) / w).abs() < 1e-6, "{wf} {w}");
    // Jones's fit of C(k) moves the flutter speed by under 1 % here.
    let fit = (rig.speed_m_s(jones.flutter_speed) - u) / u;
    eprintln!(
        "undamped Bristol rig 1, heave mass {} kg: Theodorsen {u:.6} m/s, Wagner-Jones {:.6} m/s ({:+.3} %)",
        p.m_t,
        rig.speed_m_s(jones.flutter_speed),
        100.0 * fit
    );
    assert!(fit.abs() < 0.01, "{fit}");
}
