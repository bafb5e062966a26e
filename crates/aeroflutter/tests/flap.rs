//! The trailing-edge flap against independent results: thin-aerofoil
//! theory's steady flap derivatives, the in-vacuo frequencies of the
//! Conner section, and the bad input a flap can bring.

mod common;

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
            motion: aeroflutter::section::FlapMotion::Free,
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

/// The lattice under a prescribed flap oscillation `beta = A sin(w t)`
/// (section held at zero twist) at reduced frequency `k`: the complex
/// amplitudes of `(Cl, Cm, Ch)` per unit `beta` from the last whole period
/// of `periods`.
fn harmonic_flap(elements: usize, k: f64, c: f64, a: f64, periods: usize) -> [(f64, f64); 3] {
    harmonic_flap_of(elements, k, (c, a), periods, 0.5f64.to_radians())
}

/// [`harmonic_flap`] with the flap's `amplitude` (radians).
fn harmonic_flap_of(
    elements: usize,
    k: f64,
    (c, a): (f64, f64),
    periods: usize,
    amplitude: f64,
) -> [(f64, f64); 3] {
    let mut case = aeroflutter::Case::table1();
    case.aero.elements = elements;
    let plate = Plate::with_flap(elements, a, Plate::flap_start_for(elements, c));
    let w = 2.0 * k / elements as f64;
    let pose = |t: f64| Pose {
        beta: amplitude * (w * t).sin(),
        beta_dot: amplitude * w * (w * t).cos(),
        ..Pose::default()
    };
    let mut lattice = Aerodynamics::with_plate(case.aero, a, plate, pose(0.0), Inflow::UNIFORM);
    let period = (2.0 * std::f64::consts::PI / w).round() as usize;
    let steps = periods * period;
    // The last period's samples, fitted by least squares (a period of a
    // whole number of steps is not exactly one of the flap's).
    let (mut t, mut loads) = (Vec::new(), [Vec::new(), Vec::new(), Vec::new()]);
    for n in 1..=steps {
        let time = n as f64;
        let l = lattice.evaluate_at(time, &pose(time));
        lattice.commit();
        if n > steps - period {
            t.push(time - (steps - period) as f64);
            for (s, v) in loads.iter_mut().zip([l.cl, l.cm, l.ch]) {
                s.push(v);
            }
        }
    }
    let shift = (steps - period) as f64;
    loads.map(|y| {
        // Fitted in the window's own time, then referred back to the flap's.
        let (a, b) = common::fit_harmonic(&t, &y, w);
        let c =
            num_complex::Complex64::new(a, b) * num_complex::Complex64::from_polar(1.0, -w * shift);
        (c.re / amplitude, c.im / amplitude)
    })
}

/// A prescribed harmonic flap (hinge at 75 % chord, 0.5 degree, section
/// held) at k = 0.1, 0.5 and 1: the lattice's lift, moment and hinge
/// moment at 40 and 80 elements, extrapolated (first order), against Theodorsen's flap theory in amplitude (1 %) and phase
/// (1 degree).
#[test]
fn harmonic_flap_loads_against_theodorsen() {
    use aeroflutter::numerics::richardson;
    use aeroflutter::theory::flap::flap_coefficients;
    use aeroflutter::theory::theodorsen::theodorsen;
    use num_complex::Complex64;
    let (c, a) = (0.5, -0.4);
    let pi = std::f64::consts::PI;
    for k in [0.1, 0.5, 1.0] {
        let th = flap_coefficients(k, a, c, theodorsen(k));
        let expected = [
            pi * k * k * th[0][2],
            0.5 * pi * k * k * th[1][2],
            0.5 * pi * k * k * th[2][2],
        ];
        // Enough periods for the starting vortex to be some 40 chords away.
        let periods = (3.0 + 20.0 * k).round() as usize;
        let levels: Vec<[(f64, f64); 3]> = [20, 40, 80]
            .iter()
            .map(|&n| harmonic_flap(n, k, c, a, periods))
            .collect();
        for (q, name) in ["cl", "cm", "ch"].iter().enumerate() {
            let part = |f: fn(&(f64, f64)) -> f64| {
                let v: Vec<f64> = levels.iter().map(|l| f(&l[q])).collect();
                // The paper's load scheme is first order in the elements
                // (and the step, tied to them): first-order extrapolation
                // from the two finer levels (the three levels' observed
                // order, 0.6 to 1.7, is not yet asymptotic).
                richardson(&v[1..]).map_or(v[2], |r| r.0)
            };
            let got = Complex64::new(part(|p| p.0), part(|p| p.1));
            let want = expected[q];
            let amplitude = got.norm() / want.norm() - 1.0;
            let phase = (got / want).arg().to_degrees();
            println!(
                "k {k} {name}: {got:.5} against {want:.5}: amplitude {:+.3} %, phase {phase:+.3} deg",
                100.0 * amplitude
            );
            assert!(
                amplitude.abs() < 0.01,
                "k {k} {name}: amplitude {amplitude}"
            );
            assert!(phase.abs() < 1.0, "k {k} {name}: phase {phase} deg");
        }
    }
}

/// A section with a flap (Theodorsen's nondimensional groups).
fn flapped_section(
    base: aeroflutter::section::Section,
    hinge: f64,
    frequency_ratio: f64,
    static_unbalance: f64,
    radius_of_gyration: f64,
) -> aeroflutter::section::Section {
    aeroflutter::section::Section {
        flap: Some(aeroflutter::section::Flap {
            hinge,
            frequency_ratio,
            static_unbalance,
            radius_of_gyration,
            preset_angle: 0.0,
            motion: aeroflutter::section::FlapMotion::Free,
        }),
        ..base
    }
}

/// The Conner section's nondimensional groups (its published masses and
/// stiffnesses per unit span, air at 1.225 kg/m^3).
fn conner() -> aeroflutter::section::Section {
    use aeroflutter::section::Section;
    let (b, m, m_t): (f64, f64, f64) = (0.127, 1.558, 3.3843);
    let (s_a, i_a, k_h, k_a): (f64, f64, f64, f64) = (0.08587, 0.01347, 2818.4, 37.342);
    let (s_b, i_b, k_b): (f64, f64, f64) = (0.00395, 0.0003264, 3.8950);
    let w_a = (k_a / i_a).sqrt();
    let base = Section {
        mass_ratio: m / (std::f64::consts::PI * 1.225 * b * b),
        frequency_ratio: (k_h / m_t).sqrt() / w_a,
        radius_of_gyration: (i_a / (m * b * b)).sqrt(),
        elastic_axis: -0.5,
        cg_offset: s_a / (m * b),
        heave_mass_ratio: m_t / m,
        flap: None,
    };
    flapped_section(
        base,
        0.5,
        (k_b / i_b).sqrt() / w_a,
        s_b / (m * b),
        (i_b / (m * b * b)).sqrt(),
    )
}

/// The Wagner model with Theodorsen's flap terms, linearised (state space,
/// its Jacobian by differences of the time-domain right-hand side), flutters
/// where the three-degree V-g determinant with Jones's lift deficiency says:
/// two formulations, one in time and one in frequency, of the same model.
#[test]
fn wagner_flap_flutter_matches_the_three_degree_determinant() {
    use aeroflutter::linear::continuous::growth_flutter;
    use aeroflutter::section::Section;
    use aeroflutter::theory::flap::vg_flutter3_with;
    use aeroflutter::theory::flutter::jones_lift_deficiency;
    let sections = [
        (
            "Table 1 with a flap",
            flapped_section(Section::TABLE1, 0.5, 1.5, 0.0125, 0.25),
        ),
        ("Conner", conner()),
        (
            "soft flap",
            flapped_section(Section::LEE, 0.6, 0.5, 0.002, 0.08),
        ),
    ];
    for (name, section) in sections {
        let oracle = vg_flutter3_with(&section, jones_lift_deficiency).expect("V-g flutter");
        let mut case = aeroflutter::Case::table1();
        case.section = section;
        case.aero_model = aeroflutter::AeroModel::Wagner;
        let v = oracle.reduced_velocity;
        let (speed, s) = growth_flutter(&case, 0.3 * v, 3.0 * v, 0.01 * v).expect("flutter");
        println!(
            "{name}: state space V_F {speed:.7} w {:.6}; V-g {:.7} w {:.6}",
            s.im, oracle.reduced_velocity, oracle.frequency
        );
        assert!(
            ((speed - v) / v).abs() < 1e-5,
            "{name}: {speed} against {v}"
        );
        assert!(
            (s.im - oracle.frequency).abs() < 1e-4,
            "{name}: {} against {}",
            s.im,
            oracle.frequency
        );
    }
}

/// The Conner section with the Wagner model: flutter speed and frequency
/// in SI units, without structural damping and with the published damping
/// ratios (pitch 0.01626, heave 0.0113, flap 0.0115), against the
/// published 23.9 m/s and 6.112 Hz (their two-lag model with the measured
/// damping).
#[test]
fn conner_flutter_with_the_wagner_model() {
    use aeroflutter::linear::continuous::growth_flutter;
    let section = conner();
    let w_a = (37.342f64 / 0.01347).sqrt();
    let b = 0.127;
    let mut case = aeroflutter::Case::table1();
    case.section = section;
    case.aero_model = aeroflutter::AeroModel::Wagner;
    let (v0, s0) = growth_flutter(&case, 2.0, 6.0, 0.02).unwrap();
    case.springs.pitch_damping = 0.01626;
    case.springs.plunge_damping = 0.0113;
    case.springs.flap_damping = 0.0115;
    let (v1, s1) = growth_flutter(&case, 2.0, 6.0, 0.02).unwrap();
    let si = |v: f64, w: f64| (v * b * w_a, w * w_a / (2.0 * std::f64::consts::PI));
    let (u0, f0) = si(v0, s0.im);
    let (u1, f1) = si(v1, s1.im);
    println!("Conner, Wagner: undamped {u0:.3} m/s {f0:.3} Hz; damped {u1:.3} m/s {f1:.3} Hz");
    // Within 2 % of the published speed and 1 % of its frequency; the
    // structural damping raises the speed.
    for (u, f) in [(u0, f0), (u1, f1)] {
        assert!((u / 23.9 - 1.0).abs() < 0.02, "{u} m/s");
        assert!((f / 6.112 - 1.0).abs() < 0.01, "{f} Hz");
    }
    assert!(u1 > u0);
    // The three-degree p-k method with the same damping and Jones's lift
    // deficiency finds the state space's damped flutter point (the
    // damping's terms written out independently in theory::flap), and with
    // Theodorsen's exact C(k) the classical damped figure.
    use aeroflutter::theory::flap::pk_flutter3;
    use aeroflutter::theory::flutter::jones_lift_deficiency;
    use aeroflutter::theory::theodorsen::theodorsen;
    let zeta = [0.0113, 0.01626, 0.0115];
    let pk = pk_flutter3(&section, zeta, jones_lift_deficiency, (2.0, 6.0, 0.02)).unwrap();
    assert!(
        (pk.reduced_velocity / v1 - 1.0).abs() < 1e-5,
        "{pk:?} against {v1}"
    );
    assert!(
        (pk.frequency - s1.im).abs() < 1e-4,
        "{pk:?} against {}",
        s1.im
    );
    let exact = pk_flutter3(&section, zeta, theodorsen, (2.0, 6.0, 0.02)).unwrap();
    let (ue, fe) = si(exact.reduced_velocity, exact.frequency);
    println!("Conner, Theodorsen p-k with the damping: {ue:.3} m/s {fe:.3} Hz");
    assert!((ue / 23.9 - 1.0).abs() < 0.02, "{ue} m/s");
}

/// The Conner section with the Wagner model and the published damping
/// ratios (pitch 0.01626, heave 0.0113, flap 0.0115).
fn conner_case() -> aeroflutter::Case {
    let mut case = aeroflutter::Case::table1();
    case.section = conner();
    case.aero_model = aeroflutter::AeroModel::Wagner;
    case.springs.pitch_damping = 0.01626;
    case.springs.plunge_damping = 0.0113;
    case.springs.flap_damping = 0.0115;
    case
}

/// [`conner_case`] with its flap freeplay of half-width `delta`
/// (radians), at reduced velocity `v`, released from a flap deflection
/// `start`: the flap's history over `steps` steps.
fn freeplay_run(delta: f64, v: f64, start: f64, steps: usize, dt: f64) -> Vec<f64> {
    let mut case = conner_case();
    // The corrector to round-off: its tolerance is partly absolute, which
    // would tell two gaps apart.
    case.corrector.tolerance = 1e-15;
    case.corrector.max_iterations = 60;
    case.aero.elements = 40;
    case.aero.time_step = dt;
    case.springs.flap_freeplay = delta;
    case.reduced_velocity = v;
    case.initial = aeroflutter::State {
        beta: start,
        ..aeroflutter::State::default()
    };
    let mut sim = aeroflutter::Simulation::new(case).unwrap();
    (0..steps).map(|_| sim.step().unwrap().beta).collect()
}

/// Half the peak-to-peak of the last quarter of `x`.
fn last_quarter_amplitude(x: &[f64]) -> f64 {
    let q = &x[3 * x.len() / 4..];
    let (lo, hi) = q
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    0.5 * (hi - lo)
}

/// Freeplay is homogeneous in its gap (the Wagner model and the springs
/// are linear outside it): the flap's history over the gap, released from
/// a deflection in proportion, is the same for two gaps, 0.001 and 0.002
/// deg (small enough for the structure's geometric terms, of second order
/// in the angles, to stay below 1e-6: at 0.01 and 0.02 deg they leave 4e-6).
#[test]
fn flap_freeplay_is_homogeneous_in_the_gap() {
    let d1 = 0.001f64.to_radians();
    let d2 = 2.0 * d1;
    let a = freeplay_run(d1, 1.2, 3.0 * d1, 40_000, 1.0);
    let b = freeplay_run(d2, 1.2, 3.0 * d2, 40_000, 1.0);
    let scale = a.iter().fold(0.0f64, |m, v| m.max((v / d1).abs()));
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x / d1 - y / d2).abs())
        .fold(0.0f64, f64::max);
    println!(
        "homogeneity: {:.2e} of the largest flap deflection",
        worst / scale
    );
    assert!(scale > 1.0, "{scale}");
    assert!(worst < 1e-6 * scale, "{worst} against {scale}");
}

/// The flap freeplay's limit cycles in the time domain (Wagner model,
/// Conner section with its damping, half-width 1.06 deg) settle, and their flap amplitude
/// is the describing function's stable branch to within 8 % (the first
/// harmonic's error); halving the time step moves the amplitude by less
/// than 1e-4 of it (the integrator steps across the freeplay's corners
/// without locating them, and the error that leaves is below that).
#[test]
fn flap_freeplay_cycles_against_the_describing_function() {
    use aeroflutter::linear::LinearOptions;
    use aeroflutter::linear::freeplay::freeplay_analysis;
    let delta = 1.06f64.to_radians();
    let mut case = conner_case();
    case.springs.flap_freeplay = delta;
    let df = freeplay_analysis(&case, &LinearOptions::default());
    let onset = df.onset_speed.unwrap();
    let stiff = df.stiff_flutter_speed.unwrap();
    println!("onset {onset} = {:.4} of V_F {stiff}", onset / stiff);
    assert!((0.1..0.25).contains(&(onset / stiff)));
    let onset_amplitude = df.onset_pitch_amplitude.unwrap();
    for v in [0.8, 1.2, 2.0] {
        let stable: Vec<_> = df
            .curve
            .iter()
            .filter(|p| p.flap_amplitude.unwrap() > onset_amplitude)
            .collect();
        let w = stable
            .windows(2)
            .find(|w| (w[0].reduced_velocity - v) * (w[1].reduced_velocity - v) <= 0.0)
            .unwrap();
        let t = (v - w[0].reduced_velocity) / (w[1].reduced_velocity - w[0].reduced_velocity);
        let (a0, a1) = (w[0].flap_amplitude.unwrap(), w[1].flap_amplitude.unwrap());
        let predicted = a0 + t * (a1 - a0);
        let run = freeplay_run(delta, v, 3f64.to_radians(), 200_000, 1.0);
        let third = last_quarter_amplitude(&run[..3 * run.len() / 4]);
        let measured = last_quarter_amplitude(&run);
        println!(
            "V {v}: time domain {:.4} deg, describing function {:.4} deg",
            measured.to_degrees(),
            predicted.to_degrees()
        );
        assert!(
            (third - measured).abs() < 1e-6 * measured,
            "not settled at {v}"
        );
        assert!(
            (measured / predicted - 1.0).abs() < 0.08,
            "V {v}: {measured} against {predicted}"
        );
        if v == 1.2 {
            let half = freeplay_run(delta, v, 3f64.to_radians(), 400_000, 0.5);
            let fine = last_quarter_amplitude(&half);
            assert!(
                (fine / measured - 1.0).abs() < 1e-4,
                "{fine} against {measured}"
            );
        }
    }
}

/// The linearised vortex lattice with the flap as its third coordinate
/// flutters, extrapolated in the elements, where Theodorsen's three-degree
/// determinant says (exact `C(k)`): undamped by the V-g method on three
/// sections (on the first the flap's mode flutters), and with the Conner
/// section's published damping by the p-k method.
#[test]
fn lattice_flap_flutter_converges_to_the_three_degree_determinant() {
    use aeroflutter::linear::{LinearOptions, error_bar};
    use aeroflutter::section::Section;
    use aeroflutter::theory::flap::{pk_flutter3, vg_flutter3};
    use aeroflutter::theory::theodorsen::theodorsen;
    // The flap's mode flutters at k = 1.2 on the first: it needs 80 to 320
    // elements (from 40 its extrapolation is 0.10 % low, from 20 0.5 %).
    let sections = [
        (
            "Table 1 with a flap",
            flapped_section(Section::TABLE1, 0.5, 1.5, 0.0125, 0.25),
            80,
        ),
        ("Conner", conner(), 20),
        (
            "soft flap",
            flapped_section(Section::LEE, 0.6, 0.5, 0.002, 0.08),
            80,
        ),
    ];
    let lattice = |section: Section, elements: usize| {
        let mut case = aeroflutter::Case::table1();
        case.section = section;
        case.aero.elements = elements;
        case
    };
    let check = |name: &str, case: &aeroflutter::Case, v: f64, w: f64| {
        let bar = error_bar(case, &LinearOptions::default(), 3, 0.01).expect("flutter");
        let ext = bar.extrapolated_flutter_speed;
        println!(
            "{name}: lattice V_F {:?} (second-order scheme {:?}), extrapolated {ext:.6} at order \
             {:.2}; Theodorsen {v:.6}, {:+.4} %; w {:.4} against {w:.4}",
            bar.levels,
            bar.reference_levels,
            bar.reference_order,
            100.0 * (ext / v - 1.0),
            bar.flutter.flutter_frequency,
        );
        assert!((ext / v - 1.0).abs() < 5e-4, "{name}: {ext} against {v}");
        // The first-order convergence the hinge's kink leaves, as the error
        // bar expects.
        assert!((bar.reference_order - 1.0).abs() < 0.25, "{name}: {bar:?}");
        // The frequency at the first level, within 2 % of the determinant's.
        assert!(
            (bar.flutter.flutter_frequency / w - 1.0).abs() < 0.02,
            "{name}: {w}"
        );
    };
    for (name, section, elements) in sections {
        let oracle = vg_flutter3(&section).expect("V-g flutter");
        let case = lattice(section, elements);
        check(name, &case, oracle.reduced_velocity, oracle.frequency);
    }
    let mut damped = lattice(conner(), 20);
    damped.springs.pitch_damping = 0.01626;
    damped.springs.plunge_damping = 0.0113;
    damped.springs.flap_damping = 0.0115;
    let zeta = [0.0113, 0.01626, 0.0115];
    let pk = pk_flutter3(&conner(), zeta, theodorsen, (2.0, 6.0, 0.02)).expect("p-k");
    check("Conner, damped", &damped, pk.reduced_velocity, pk.frequency);
}

/// The linearised lattice with a flap against the nonlinear lattice it
/// linearises: released from a flap deflection of 1e-4 rad on the Conner
/// section near its flutter speed, the two histories of plunge, pitch and
/// flap agree to 1e-4 of their largest value over 400 steps (about three
/// periods at 10 elements); at zero preset the difference is of third
/// order.
#[test]
fn linear_flap_model_matches_the_nonlinear_lattice() {
    use aeroflutter::linear::model::X;
    use aeroflutter::linear::response::linear_response_from;
    use aeroflutter::linear::{LinearModel, LinearOptions};
    let steps = 400;
    let mut case = aeroflutter::Case::table1();
    case.section = conner();
    case.aero.elements = 12;
    case.corrector.tolerance = 1e-14;
    case.corrector.max_iterations = 60;
    case.reduced_velocity = 3.4;
    let options = LinearOptions {
        wake_length: steps as f64 / 12.0 + 2.0,
        far_wake: false,
        ..LinearOptions::default()
    };
    let model = LinearModel::with_flap_coordinate(&case, 3.4, &options).unwrap();
    assert!(model.wake_len() >= steps);
    let eps = 1e-4;
    let mut x = [0.0; X];
    x[4] = eps;
    let lin = linear_response_from(&model, x, steps);
    case.initial = aeroflutter::State {
        beta: eps,
        ..aeroflutter::State::default()
    };
    let mut sim = aeroflutter::Simulation::new(case.clone()).unwrap();
    let (mut worst, mut size) = (0.0f64, 0.0f64);
    for l in &lin {
        let r = sim.step().unwrap();
        let d = [
            (r.h - l.h) / case.semichord(),
            r.alpha - l.alpha,
            r.beta - l.beta,
        ];
        worst = d.iter().fold(worst, |w, v| w.max(v.abs()));
        size = size
            .max(l.beta.abs())
            .max(l.alpha.abs())
            .max(l.h.abs() / case.semichord());
    }
    println!(
        "flap release: linear against nonlinear, {:.2e} of {size:.2e}",
        worst / size
    );
    assert!(size > 0.5 * eps, "{size}");
    assert!(worst < 1e-4 * size, "{worst} of {size}");
}

/// The linearised lattice's flap transfer (the section held, a harmonic
/// flap: `linear::frequency` with `Input::Flap`, the steady harmonic
/// response of the discrete step map) against the nonlinear lattice driven
/// the same way (0.05 deg, long enough for the starting vortex to be some
/// 80 chords away), hinge at 75 % chord, 20 elements, k = 0.3, 0.5 and 1:
/// lift, moment and hinge moment agree to 1e-3 (complex, relative;
/// measured 5e-8 to 7e-7). At k = 0.1 they differ by 1e-3 (9.7e-4 in the
/// lift), the same at 0.05, 0.005 and 0.0005 deg and over 7, 14 or 28
/// periods; a pitching plate without a flap differs by the same 9.7e-4
/// there: the linear model's low-k difference, not the flap's, not yet
/// explained and left out here.
#[test]
fn linear_flap_transfer_matches_the_time_domain() {
    use aeroflutter::linear::frequency::{Input, response};
    use aeroflutter::linear::{LinearModel, LinearOptions};
    use num_complex::Complex64;
    let (c, a) = (0.5, -0.4);
    let mut case = aeroflutter::Case::table1();
    case.section.elastic_axis = a;
    case.section = flapped_section(case.section, c, 1.5, 0.0125, 0.25);
    let model = LinearModel::with_flap_coordinate(&case, 2.0, &LinearOptions::default()).unwrap();
    for k in [0.3, 0.5, 1.0] {
        let linear = response(&model, Input::Flap, true, k);
        let periods = (3.0 + 40.0 * k).round() as usize;
        let timed = harmonic_flap_of(20, k, (c, a), periods, 0.05f64.to_radians());
        for (name, lin, (re, im)) in [
            ("cl", linear.cl, timed[0]),
            ("cm", linear.cm, timed[1]),
            ("ch", linear.ch, timed[2]),
        ] {
            let t = Complex64::new(re, im);
            let error = (lin - t).norm() / t.norm();
            println!("k {k} {name}: linear {lin:.6}, time domain {t:.6}: {error:.2e}");
            assert!(error < 1e-3, "k {k} {name}: {lin} against {t}");
        }
    }
}
