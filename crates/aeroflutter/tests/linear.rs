//! The linearised UVLM against independent results: the nonlinear model it
//! linearises (second-order agreement for small perturbations), the full
//! state-space eigenvalues of a short wake, Theodorsen's flutter speed in
//! the limit of fine discretisation, and mirror symmetry in the preset angle.

use aeroflutter::Case;
use aeroflutter::aero::lattice::LoadScheme;
use aeroflutter::linear::eigen::Characteristic;
use aeroflutter::linear::model::{FUNCTIONALS, STATE};
use aeroflutter::linear::response::linear_response;
use aeroflutter::linear::{LinearModel, LinearOptions, StabilityError, eigen_flutter, error_bar};
use aeroflutter::steady_start::steady_start;
use num_complex::Complex64;

/// Largest difference over the run between the nonlinear response to a
/// pitch perturbation `eps` (less the unperturbed run, which stays at the
/// steady state) and the linear model's, over the largest linear response.
fn linearisation_error(case: &Case, speed: f64, eps: f64, steps: usize) -> (f64, f64) {
    let options = LinearOptions {
        wake_length: steps as f64 / case.aero.elements as f64 + 2.0,
        far_wake: false,
        ..LinearOptions::default()
    };
    let model = LinearModel::new(case, speed, &options).unwrap();
    assert!(
        model.wake_len() >= steps,
        "the explicit wake must hold every shed vortex"
    );
    let x0 = [0.0, eps, 0.0, 0.0];
    let lin = linear_response(&model, x0, steps);
    let mut at_speed = case.clone();
    at_speed.reduced_velocity = speed;
    let mut rest = steady_start(&at_speed, [0.0; 4]).unwrap();
    let mut sim = steady_start(&at_speed, x0).unwrap();
    let (mut worst, mut size) = (0.0f64, 0.0f64);
    for l in &lin {
        let r0 = rest.step().unwrap();
        let r = sim.step().unwrap();
        // The unperturbed run stays at the steady state.
        assert!(
            (r0.alpha - model.steady.alpha).abs() < 1e-13,
            "{}",
            r0.alpha
        );
        let d = [r.h - r0.h, r.alpha - r0.alpha, r.cn - r0.cn, r.cm - r0.cm];
        let e = [
            (d[0] - l.h) / case.semichord(),
            d[1] - l.alpha,
            (d[2] - l.cn) / 20.0,
            (d[3] - l.cm) / 5.0,
        ];
        worst = e.iter().fold(worst, |w, v| w.max(v.abs()));
        size = size.max(l.alpha.abs()).max(l.h.abs() / case.semichord());
    }
    (worst, size)
}

/// The consistency test: a 1e-4 rad perturbation, preset angles 0
/// and 8 deg, a few hundred steps. The difference from the nonlinear model
/// must be second order in the perturbation: quartered when it is halved
/// (at zero preset angle, by symmetry, third order: divided by eight).
#[test]
fn linear_model_matches_the_nonlinear_model_to_second_order() {
    for (deg, speed, scheme) in [
        (0.0, 2.05, LoadScheme::Paper),
        (8.0, 2.2, LoadScheme::Paper),
        (8.0, 2.2, LoadScheme::SecondOrder),
    ] {
        let mut case = Case::table1();
        // The linear model linearises the free wake (a merge of the far
        // wake is not differentiable).
        case.aero.far_wake = aeroflutter::aero::lattice::FarWake::Free;
        case.aero.load_scheme = scheme;
        case.preset_angle = f64::to_radians(deg);
        case.aero.elements = 10;
        case.corrector.tolerance = 1e-14;
        case.corrector.max_iterations = 60;
        let steps = 300;
        let (e1, s1) = linearisation_error(&case, speed, 2e-4, steps);
        let (e2, s2) = linearisation_error(&case, speed, 1e-4, steps);
        let ratio = e1 / e2;
        eprintln!(
            "preset {deg} deg, {scheme:?}: relative error {:.2e} (eps 2e-4), {:.2e} (eps 1e-4), ratio {ratio:.3}",
            e1 / s1,
            e2 / s2
        );
        // Second order at 8 deg; at 0 deg the mirror symmetry removes the
        // even-order terms, so the difference is third order there.
        let expected = if deg == 0.0 { 7.0..9.0 } else { 3.5..4.5 };
        assert!(expected.contains(&ratio), "order: ratio {ratio}");
        assert!(e2 / s2 < 1e-3, "relative error {}", e2 / s2);
    }
}

/// The determinant's roots are eigenvalues of the full state-space matrix
/// (shift register included) of a short, truncated wake.
#[test]
fn determinant_roots_are_eigenvalues_of_the_full_map() {
    let mut case = Case::table1();
    case.aero.elements = 8;
    case.preset_angle = 6f64.to_radians();
    let options = LinearOptions {
        wake_length: 6.0,
        far_wake: false,
        ..LinearOptions::default()
    };
    let model = LinearModel::new(&case, 2.0, &options).unwrap();
    let m = model.wake_len();
    let dim = STATE + m;
    let sm = model.step_matrices();
    // Full map: q' = A q + B sum_k phi_k g_k; g'_1 = c q + d . sum; g'_{k+1} = g_k.
    let mut full = faer::Mat::<f64>::zeros(dim, dim);
    for i in 0..STATE {
        for j in 0..STATE {
            full[(i, j)] = sm.a[i * STATE + j];
        }
        for k in 0..m {
            let p = model.functionals(k);
            full[(i, STATE + k)] = (0..FUNCTIONALS)
                .map(|f| sm.b[i * FUNCTIONALS + f] * p[f])
                .sum();
        }
    }
    for j in 0..STATE {
        full[(STATE, j)] = sm.c[j];
    }
    for k in 0..m {
        let p = model.functionals(k);
        full[(STATE, STATE + k)] = (0..FUNCTIONALS).map(|f| sm.d[f] * p[f]).sum();
        if k + 1 < m {
            full[(STATE + k + 1, STATE + k)] = 1.0;
        }
    }
    let eig = full.eigenvalues().expect("eigenvalues");
    let ch = Characteristic::new(&model);
    let mut found = Vec::new();
    for guess in [Complex64::new(-0.05, 0.7), Complex64::new(-0.05, 1.2)] {
        let s = ch.root_excluding(guess, &found).expect("root");
        found.push(s);
        let lambda = ch.lambda(s);
        let nearest = eig
            .iter()
            .map(|e| (Complex64::new(e.re, e.im) - lambda).norm())
            .fold(f64::INFINITY, f64::min);
        eprintln!(
            "sigma {s:.6}: lambda {lambda:.10}, nearest eigenvalue of the full map {nearest:.1e}"
        );
        assert!(nearest < 1e-9, "{nearest}");
    }
}

/// The far-wake correction: the flutter speed no longer depends on where
/// the explicit wake ends (5 to 40 chords), while the bare truncation
/// moves it by up to 1 %.
#[test]
fn far_wake_correction_removes_the_truncation_error() {
    let case = Case::table1();
    let vf = |len: f64, far: bool| {
        let o = LinearOptions {
            wake_length: len,
            far_wake: far,
            wake_wavelengths: 0.0,
            ..LinearOptions::default()
        };
        eigen_flutter(&case, &o).unwrap().flutter_speed
    };
    let reference = vf(40.0, true);
    for len in [5.0, 10.0, 20.0] {
        let v = vf(len, true);
        eprintln!(
            "wake {len} chords: V_F {v:.8} (40 chords {reference:.8}), bare truncation {:.6}",
            vf(len, false)
        );
        let tol = if len >= 20.0 { 1e-7 } else { 1e-3 };
        assert!(((v - reference) / reference).abs() < tol, "{len}: {v}");
    }
    let bare = vf(5.0, false);
    assert!(
        ((bare - reference) / reference).abs() > 1e-3,
        "truncation should matter: {bare}"
    );
}

/// The eigen flutter speed converges to Theodorsen's, and the estimated
/// error at 20 elements is within a factor 2 of the true one, for sections
/// of several frequency ratios (reduced frequency at flutter 0.2 to 1.5;
/// at 1.5 the paper's scheme is not yet monotone at 20 to 80 elements and
/// the extrapolation from the second-order scheme carries the estimate).
#[test]
fn error_bars_against_theodorsen_for_several_frequency_ratios() {
    for wbar in [0.2, 0.6, 1.0, 1.2, 1.5] {
        let mut case = Case::table1();
        case.section.frequency_ratio = wbar;
        let theodorsen = aeroflutter::theory::flutter::vg_flutter(&case.section)
            .unwrap()
            .reduced_velocity;
        let e = error_bar(&case, &LinearOptions::default(), 3, 0.01).unwrap();
        let true_error = ((e.flutter.flutter_speed - theodorsen) / theodorsen).abs();
        let extrapolation = (e.extrapolated_flutter_speed - theodorsen) / theodorsen;
        eprintln!(
            "wbar {wbar}: V_F {:.5} {:?} (second order {:?}), extrapolated {:.5} ({:+.3} % of Theodorsen {theodorsen:.5}), \
             estimated error {:.4} vs true {true_error:.4}, order {:.2}",
            e.flutter.flutter_speed,
            e.levels,
            e.reference_levels,
            e.extrapolated_flutter_speed,
            100.0 * extrapolation,
            e.estimated_error,
            e.observed_order
        );
        assert!(extrapolation.abs() < 5e-3, "{wbar}: {extrapolation}");
        let r = e.estimated_error / true_error;
        assert!((0.5..=2.0).contains(&r), "{wbar}: estimate/true = {r}");
    }
}

/// Away from the paper's section: other mass ratios and elastic axes, the
/// extrapolated eigen flutter speed against Theodorsen's.
#[test]
fn other_mass_ratios_and_elastic_axes() {
    for (mu, a, ra) in [(50.0, -0.4, 0.5), (10.0, -0.2, 0.5), (20.0, -0.5, 0.6)] {
        let mut case = Case::table1();
        case.section.mass_ratio = mu;
        case.section.elastic_axis = a;
        case.section.radius_of_gyration = ra;
        let theodorsen = aeroflutter::theory::flutter::vg_flutter(&case.section)
            .unwrap()
            .reduced_velocity;
        let e = error_bar(&case, &LinearOptions::default(), 3, 0.01).unwrap();
        let off = (e.extrapolated_flutter_speed - theodorsen) / theodorsen;
        eprintln!(
            "mu {mu}, a {a}, r_a {ra}: {:?} -> {:.5} vs Theodorsen {theodorsen:.5} ({:+.3} %)",
            e.levels,
            e.extrapolated_flutter_speed,
            100.0 * off
        );
        assert!(off.abs() < 2e-4, "{off}");
    }
}

/// +alpha0 and -alpha0 give the same flutter speed and frequency.
#[test]
fn mirror_symmetry_in_the_preset_angle() {
    let mut case = Case::table1();
    case.preset_angle = 8f64.to_radians();
    let up = eigen_flutter(&case, &LinearOptions::default()).unwrap();
    case.preset_angle = -case.preset_angle;
    let down = eigen_flutter(&case, &LinearOptions::default()).unwrap();
    eprintln!(
        "+8 deg {:.10}, -8 deg {:.10}",
        up.flutter_speed, down.flutter_speed
    );
    assert!((up.flutter_speed - down.flutter_speed).abs() < 1e-9);
    assert!((up.flutter_frequency - down.flutter_frequency).abs() < 1e-9);
    assert!((up.static_pitch + down.static_pitch).abs() < 1e-12);
}

/// The preset-angle terms: with every term on, the study reproduces the
/// full model; with every term off, the flutter speed no longer depends on
/// the preset angle (the model is then the zero-angle one).
#[test]
fn preset_angle_term_study() {
    use aeroflutter::linear::ablation::{against_equilibrium_angle, interpolate, term_study};
    let case = Case::table1();
    let o = LinearOptions::default();
    let study = term_study(&case, &o, &[0.0, 6.0, 12.0]).unwrap();
    let rise = |v: &[(f64, f64)]| v[2].1 - v[0].1;
    let full = &study[0];
    assert_eq!(full.name, "none");
    let base = rise(&full.flutter_speeds);
    for v in &study {
        eprintln!(
            "{:<26} V_F {:.5} {:.5} {:.5}: 0-12 rise {:+.5} ({:+.1} % of the full rise), 6-12 {:+.2} %",
            v.name,
            v.flutter_speeds[0].1,
            v.flutter_speeds[1].1,
            v.flutter_speeds[2].1,
            rise(&v.flutter_speeds),
            100.0 * (base - rise(&v.flutter_speeds)) / base,
            100.0 * (v.flutter_speeds[2].1 / v.flutter_speeds[1].1 - 1.0)
        );
    }
    let none = study.iter().find(|v| v.name == "all").unwrap();
    // Only the far wake (straight along the freestream, not along the
    // chord) still sees the preset angle.
    assert!(
        rise(&none.flutter_speeds).abs() < 1e-5,
        "{:?}",
        none.flutter_speeds
    );
    let angles: Vec<f64> = (0..=14).map(f64::from).collect();
    let curve = against_equilibrium_angle(&case, &o, &angles).unwrap();
    let by_theta: Vec<(f64, f64)> = curve.iter().map(|p| (p.1, p.2)).collect();
    let (v0, v6, v12) = (
        interpolate(&by_theta, 0.0).unwrap(),
        interpolate(&by_theta, 6.0).unwrap(),
        interpolate(&by_theta, 12.0).unwrap(),
    );
    eprintln!(
        "against the equilibrium angle at flutter: V_F {v0:.5} (0 deg), {v6:.5} (6 deg), {v12:.5} (12 deg): \
         {:+.2} % from 0 to 6, {:+.2} % from 6 to 12; theta_F at alpha0 = 6 and 12: {:.2}, {:.2} deg",
        100.0 * (v6 / v0 - 1.0),
        100.0 * (v12 / v6 - 1.0),
        curve[6].1,
        curve[12].1
    );
    assert!(v12 > v6 && v6 > v0);
}

/// The second-order load scheme (element-averaged potential, second-order
/// rate) converges at second order in the elements to Theodorsen's flutter
/// speed, where the paper's scheme converges at first order with a large
/// constant at high reduced frequency.
#[test]
fn second_order_load_scheme_converges_at_second_order() {
    for wbar in [0.6, 1.0, 1.2] {
        let mut case = Case::table1();
        case.section.frequency_ratio = wbar;
        case.aero.load_scheme = LoadScheme::SecondOrder;
        let theodorsen = aeroflutter::theory::flutter::vg_flutter(&case.section)
            .unwrap()
            .reduced_velocity;
        let e = error_bar(&case, &LinearOptions::default(), 3, 0.01).unwrap();
        let errors: Vec<f64> = e
            .levels
            .iter()
            .map(|l| (l.1 - theodorsen) / theodorsen)
            .collect();
        let order = (errors[1] / errors[2]).abs().log2();
        let extrapolated = (e.extrapolated_flutter_speed - theodorsen) / theodorsen;
        eprintln!(
            "wbar {wbar}, second order: errors {:?} %, order {order:.2} (observed {:.2}), extrapolated {:+.4} %",
            errors
                .iter()
                .map(|x| (x * 1e5).round() / 1e3)
                .collect::<Vec<_>>(),
            e.observed_order,
            100.0 * extrapolated
        );
        assert!(order > 1.7, "{wbar}: order {order}");
        assert!(extrapolated.abs() < 5e-4, "{wbar}: {extrapolated}");
    }
}

/// The damping that the time-domain method identifies (matrix pencil on a
/// nonlinear run released by 0.5 deg from the steady state) equals the
/// eigen damping, at 12 deg on both sides of flutter.
#[test]
fn identified_damping_equals_the_eigen_damping() {
    use aeroflutter::analysis::identify::{IdentifyOptions, identify};
    let mut case = Case::table1();
    case.preset_angle = 12f64.to_radians();
    let o = LinearOptions::default();
    for v in [2.455, 2.465] {
        case.reduced_velocity = v;
        let model = LinearModel::new(&case, v, &o).unwrap();
        let s = Characteristic::new(&model)
            .root(Complex64::new(0.0, 0.786))
            .unwrap();
        let eigen = -s.re / s.norm();
        let mut sim = steady_start(&case, [0.0, 0.5f64.to_radians(), 0.0, 0.0]).unwrap();
        let period = 2.0 * std::f64::consts::PI / (s.im * model.pitch_frequency);
        let (skip, total) = ((2.0 * period) as usize, (12.0 * period) as usize);
        let alpha: Vec<f64> = (0..total)
            .map(|_| sim.step().unwrap().alpha)
            .skip(skip)
            .collect();
        let id = identify(&alpha, 1.0, &IdentifyOptions::default()).unwrap();
        eprintln!(
            "V = {v}: eigen zeta {eigen:+.4e}, identified {:+.4e}",
            id.dominant.damping
        );
        assert!((id.dominant.damping - eigen).abs() < 2e-5);
    }
}

/// Hamming's scheme in the structural branches: in vacuo (a section a
/// billion times denser than the air) the branch frequencies of the
/// discrete map equal the exact natural frequencies to the scheme's order,
/// so the integrator's part of the flutter speed's error is negligible.
#[test]
fn hamming_error_in_the_structural_frequencies() {
    let mut case = Case::table1();
    case.section.mass_ratio = 1e9;
    let (x, r2, w2) = (0.2f64, 0.25f64, 0.36f64);
    let (qa, qb, qc) = (r2 - x * x, -(w2 * r2 + r2), w2 * r2);
    let d = (qb * qb - 4.0 * qa * qc).sqrt();
    let exact = [
        ((-qb - d) / (2.0 * qa)).sqrt(),
        ((-qb + d) / (2.0 * qa)).sqrt(),
    ];
    let model = LinearModel::new(&case, 2.0, &LinearOptions::default()).unwrap();
    let ch = Characteristic::new(&model);
    let mut found = Vec::new();
    for w in exact {
        let s = ch.root_excluding(Complex64::new(0.0, w), &found).unwrap();
        found.push(s);
        let omega_dt = w * model.pitch_frequency * model.time_step;
        eprintln!(
            "in vacuo: frequency {:.12} against {w:.12} (relative {:.1e}, omega dtau = {omega_dt:.4}), damping {:.1e}",
            s.im,
            s.im / w - 1.0,
            -s.re / s.norm()
        );
        assert!((s.im / w - 1.0).abs() < 1e-7 && (s.re / w).abs() < 1e-7);
    }
}

/// The error bar holds for other time steps too (the reference levels are
/// taken at one element per step, where the schemes converge cleanly).
#[test]
fn error_bars_for_other_time_steps() {
    let mut case = Case::table1();
    case.section.frequency_ratio = 1.2;
    let theodorsen = aeroflutter::theory::flutter::vg_flutter(&case.section)
        .unwrap()
        .reduced_velocity;
    for dt in [0.5, 2.0] {
        case.aero.time_step = dt;
        let e = error_bar(&case, &LinearOptions::default(), 3, 0.01).unwrap();
        let true_error = ((e.flutter.flutter_speed - theodorsen) / theodorsen).abs();
        eprintln!(
            "dtau {dt}: V_F {:.5}, estimated error {:.4}, true {true_error:.4}",
            e.flutter.flutter_speed, e.estimated_error
        );
        assert!((e.estimated_error / true_error - 1.0).abs() < 0.05);
    }
}

/// A low plunge frequency (w_h / w_alpha = 0.1): the plunge branch is so
/// damped at the usual starting speed that the in-vacuo frequencies do not
/// lead to it; the branches are followed up from a lower speed, and the
/// flutter speed agrees with Theodorsen's (a pitch-dominated flutter that
/// converges fast in the elements).
#[test]
fn low_frequency_ratio_flutter_against_theodorsen() {
    let mut case = Case::table1();
    case.section.frequency_ratio = 0.1;
    let theodorsen = aeroflutter::theory::flutter::vg_flutter(&case.section)
        .unwrap()
        .reduced_velocity;
    let e = error_bar(&case, &LinearOptions::default(), 3, 0.01).unwrap();
    let off = (e.flutter.flutter_speed - theodorsen) / theodorsen;
    let extrapolated = (e.extrapolated_flutter_speed - theodorsen) / theodorsen;
    eprintln!(
        "wbar 0.1: V_F {:.5} ({:+.4} % of Theodorsen {theodorsen:.5}), extrapolated {:+.4} %",
        e.flutter.flutter_speed,
        100.0 * off,
        100.0 * extrapolated
    );
    assert!(off.abs() < 1e-3, "{off}");
    assert!(extrapolated.abs() < 5e-4, "{extrapolated}");
}

/// A section drawn from the ranges of the acceptance study (mu 5-200, r_a
/// 0.35-0.7, a -0.6..0.2, x_a 0-0.3, w_h/w_a 0.1-1.5) by a small LCG.
fn random_section(state: &mut u64) -> aeroflutter::section::Section {
    let mut next = |lo: f64, hi: f64| {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        lo + (hi - lo) * ((*state >> 11) as f64 / (1u64 << 53) as f64)
    };
    let mut s = Case::table1().section;
    s.mass_ratio = next(5.0, 200.0);
    s.radius_of_gyration = next(0.35, 0.7);
    s.elastic_axis = next(-0.6, 0.2);
    s.cg_offset = next(0.0, 0.3);
    s.frequency_ratio = next(0.1, 1.5);
    s
}

/// The error bar on random sections and on two low-frequency ones (k 0.084
/// and 0.032 at flutter, where a wake of fixed length in chords was too
/// short): the extrapolated flutter speed within 0.05 % of Theodorsen's,
/// and the estimated error of the 20-element one within a factor 1.5 of
/// its true error wherever that exceeds 0.01 %.
#[test]
fn error_bars_on_random_and_low_frequency_sections() {
    let mut state = 20_261_218u64;
    let mut sections: Vec<_> = (0..30).map(|_| random_section(&mut state)).collect();
    for (mu, ra, a, xa, wbar) in [
        (100.0, 0.5, -0.5, 0.25, 0.2),
        (157.7, 0.658, -0.522, 0.041, 0.404),
    ] {
        let mut s = Case::table1().section;
        s.mass_ratio = mu;
        s.radius_of_gyration = ra;
        s.elastic_axis = a;
        s.cg_offset = xa;
        s.frequency_ratio = wbar;
        sections.push(s);
    }
    let mut checked = 0;
    for (i, s) in sections.iter().enumerate() {
        let mut case = Case::table1();
        case.section = *s;
        let Some(th) = aeroflutter::theory::flutter::vg_flutter(s) else {
            // No flutter either: every branch damped up to the search's end,
            // or a static divergence.
            let e = error_bar(&case, &LinearOptions::default(), 3, 0.01);
            eprintln!("{i}: no Theodorsen flutter ({s:?}): {e:?}");
            assert!(
                matches!(
                    e,
                    Err(StabilityError::NoFlutter { .. } | StabilityError::Divergence { .. })
                ),
                "{i}: {e:?}"
            );
            continue;
        };
        let th = th.reduced_velocity;
        // Static divergence first: quasi-steady, V_D^2 = mu r_a^2 / (1 + 2 a).
        let divergence =
            (s.mass_ratio * s.radius_of_gyration.powi(2) / (1.0 + 2.0 * s.elastic_axis)).sqrt();
        let e = match error_bar(&case, &LinearOptions::default(), 3, 0.01) {
            Err(StabilityError::Divergence { speed }) if divergence < th => {
                eprintln!(
                    "{i}: divergence at {speed:.4} (V_D {divergence:.4}) before flutter at {th:.4}"
                );
                assert!(
                    ((speed - divergence) / divergence).abs() < 0.01,
                    "{i}: V_D {speed}"
                );
                continue;
            }
            other => other.unwrap_or_else(|err| panic!("{i} {s:?}: {err}")),
        };
        let true_error = ((e.flutter.flutter_speed - th) / th).abs();
        let off = (e.extrapolated_flutter_speed - th) / th;
        let ratio = e.estimated_error / true_error;
        eprintln!(
            "{i}: mu {:.1} r_a {:.3} a {:+.3} x_a {:.3} wbar {:.3}: k {:.3}, V_F {:.5} (Theodorsen {th:.5}), \
             extrapolated {:+.4} %, estimated {:.4} % / true {:.4} % = {ratio:.3}, orders {:.2} {:.2}",
            s.mass_ratio,
            s.radius_of_gyration,
            s.elastic_axis,
            s.cg_offset,
            s.frequency_ratio,
            e.flutter.flutter_frequency / e.flutter.flutter_speed,
            e.flutter.flutter_speed,
            100.0 * off,
            100.0 * e.estimated_error,
            100.0 * true_error,
            e.observed_order,
            e.reference_order
        );
        assert!(off.abs() < 5e-4, "{i}: extrapolated {off:+.2e} off");
        if true_error > 1e-4 {
            assert!(
                (1.0 / 1.5..=1.5).contains(&ratio),
                "{i}: estimate/true = {ratio}"
            );
            checked += 1;
        }
    }
    assert!(
        checked >= 20,
        "only {checked} sections with an error to check"
    );
}

/// The static divergence speed is the classical one of the flat plate,
/// `V_D^2 = mu r_a^2 / (1 + 2 a)` (the lumped-vortex plate's steady loads
/// are exact), and there is none with the elastic axis at the quarter chord.
#[test]
fn static_divergence_speed_is_the_classical_one() {
    use aeroflutter::linear::static_divergence_speed;
    for (mu, ra, a) in [(20.0, 0.5, -0.4), (100.0, 0.4, 0.0), (6.1, 0.52, -0.27)] {
        let mut case = Case::table1();
        case.section.mass_ratio = mu;
        case.section.radius_of_gyration = ra;
        case.section.elastic_axis = a;
        let expected = (mu * ra * ra / (1.0 + 2.0 * a)).sqrt();
        let got = static_divergence_speed(&case).unwrap();
        assert!(
            ((got - expected) / expected).abs() < 1e-8,
            "{got} vs {expected}"
        );
    }
    let mut case = Case::table1();
    case.section.elastic_axis = -0.5;
    assert_eq!(static_divergence_speed(&case), None);
}
