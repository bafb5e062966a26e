//! The trailing-edge flap against independent results: thin-aerofoil
//! theory's steady flap derivatives, the in-vacuo frequencies of the
//! Conner section, and the bad input a flap can bring.

use aeroflutter::aero::lattice::{Aerodynamics, Plate};
use aeroflutter::aero::{Inflow, Pose};

/// Steady `(Cl, Cm)` of the lattice plate at zero twist with its flap
/// deflected by `beta` (radians), hinge `c`, elastic axis `a`.
fn steady(elements: usize, c: f64, a: f64, beta: f64) -> (f64, f64) {
    let mut case = aeroflutter::Case::table1();
    case.aero.elements = elements;
    let plate = Plate::with_flap(elements, a, Plate::flap_start_for(elements, c));
    let pose = Pose {
        beta,
        ..Pose::default()
    };
    let mut lattice = Aerodynamics::with_plate(case.aero, a, plate, pose, Inflow::UNIFORM);
    let l = lattice.settle_at(&pose);
    (l.cl, l.cm)
}

/// `d(Cl, Cm)/dbeta` by central differences at +-1 degree.
fn derivatives(elements: usize, c: f64, a: f64) -> (f64, f64) {
    let b = 1f64.to_radians();
    let (lp, mp) = steady(elements, c, a, b);
    let (lm, mm) = steady(elements, c, a, -b);
    ((lp - lm) / (2.0 * b), (mp - mm) / (2.0 * b))
}

/// Thin-aerofoil theory: `dCl/dbeta = 2 (acos c + sqrt(1 - c^2))` and
/// about the elastic axis `a`, `dCm/dbeta = -sqrt(1 - c^2) (1 + c) / 2 +
/// (a + 1/2) (acos c + sqrt(1 - c^2))` (Theodorsen's T_10 and T_4 terms;
/// Cm per (1/2) rho U^2 c^2, nose-up).
fn thin_aerofoil(c: f64, a: f64) -> (f64, f64) {
    let s = (1.0 - c * c).sqrt();
    let t10 = c.acos() + s;
    (2.0 * t10, -0.5 * s * (1.0 + c) + (a + 0.5) * t10)
}

#[test]
fn steady_flap_derivatives_converge_to_thin_aerofoil_theory() {
    for (c, a) in [(0.5, -0.4), (0.2, -0.5)] {
        let (cl_exact, cm_exact) = thin_aerofoil(c, a);
        // Element counts that put the hinge on a boundary.
        let levels: Vec<usize> = vec![40, 80, 160, 320];
        let d: Vec<(f64, f64)> = levels.iter().map(|&n| derivatives(n, c, a)).collect();
        // Richardson's extrapolation from the last two levels, with the
        // order the last three show.
        let extrapolate = |v: [f64; 3]| {
            let p = ((v[0] - v[1]) / (v[1] - v[2])).abs().log2();
            let p = if p.is_finite() {
                p.clamp(0.5, 3.0)
            } else {
                1.0
            };
            v[2] + (v[2] - v[1]) / (2f64.powf(p) - 1.0)
        };
        let k = d.len();
        let cl = extrapolate([d[k - 3].0, d[k - 2].0, d[k - 1].0]);
        let cm = extrapolate([d[k - 3].1, d[k - 2].1, d[k - 1].1]);
        println!("c {c}: levels {d:?}; extrapolated {cl} {cm}; theory {cl_exact} {cm_exact}");
        assert!(
            ((cl - cl_exact) / cl_exact).abs() < 1e-3,
            "dCl/dbeta {cl} against {cl_exact}"
        );
        assert!(
            ((cm - cm_exact) / cm_exact).abs() < 1e-3,
            "dCm/dbeta {cm} against {cm_exact}"
        );
    }
}

/// The Conner, Tang, Dowell & Virgin section (J. Fluids Struct. 11, 1997)
/// from its published masses and stiffnesses per unit span: the coupled
/// frequencies in vacuo, published as 4.455, 9.218 and 19.442 Hz.
#[test]
fn conner_section_in_vacuo_frequencies_match_the_published_ones() {
    use aeroflutter::section::{Flap, Section};
    let (b, m, m_t): (f64, f64, f64) = (0.127, 1.558, 3.3843);
    let (s_a, i_a, k_h, k_a): (f64, f64, f64, f64) = (0.08587, 0.01347, 2818.4, 37.342);
    let (s_b, i_b, k_b): (f64, f64, f64) = (0.00395, 0.0003264, 3.8950);
    let w_a = (k_a / i_a).sqrt();
    let section = Section {
        mass_ratio: 1.0, // does not enter the frequencies in vacuo
        frequency_ratio: (k_h / m_t).sqrt() / w_a,
        radius_of_gyration: (i_a / (m * b * b)).sqrt(),
        elastic_axis: -0.5,
        cg_offset: s_a / (m * b),
        heave_mass_ratio: m_t / m,
        flap: Some(Flap {
            hinge: 0.5,
            frequency_ratio: (k_b / i_b).sqrt() / w_a,
            static_unbalance: s_b / (m * b),
            radius_of_gyration: (i_b / (m * b * b)).sqrt(),
            preset_angle: 0.0,
        }),
    };
    section.validate().unwrap();
    let f: Vec<f64> = aeroflutter::structure::lagrange::vacuum_frequencies(&section)
        .iter()
        .map(|w| w * w_a / (2.0 * std::f64::consts::PI))
        .collect();
    println!("in vacuo: {f:?} Hz");
    assert_eq!(f.len(), 3);
    for (got, published) in f.iter().zip([4.455, 9.218, 19.442]) {
        assert!(
            ((got - published) / published).abs() < 3e-3,
            "{got} Hz against the published {published} Hz"
        );
    }
}
