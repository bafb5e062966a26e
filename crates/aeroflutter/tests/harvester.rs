//! The piezoelectric harvester (`[harvester]`): against the section
//! without one (zero coupling, short circuit), the open circuit's stiffer
//! spring, the closed-form power of a prescribed harmonic plunge, and the
//! energy balance of a settled limit cycle (the aerodynamic work per cycle
//! against the circuit's dissipation).

mod common;

use aeroflutter::harvester::{Harvester, HarvesterDof};
use aeroflutter::linear::{LinearOptions, eigen_flutter};
use aeroflutter::structure::Springs;
use aeroflutter::{AeroModel, Case, Motion, Section, Simulation};

fn with_harvester(mut case: Case, dof: HarvesterDof, coupling: f64, load: f64) -> Case {
    case.harvester = Harvester {
        dof,
        coupling,
        load,
    };
    case
}

/// Lee's section (mu 100, a -0.5, x_a 0.25, r_a 0.5, w_h / w_a 0.2).
fn lee() -> Section {
    Section::LEE
}

fn flutter_speed(case: &Case) -> f64 {
    eigen_flutter(case, &LinearOptions::default())
        .expect("a flutter speed")
        .flutter_speed
}

/// With zero coupling the voltage stays 0 and every mechanical column is
/// bit for bit that of the section without a harvester, in both models.
#[test]
fn zero_coupling_is_bit_identical() {
    for model in [AeroModel::Uvlm, AeroModel::Wagner] {
        let mut case = Case::table1();
        case.aero_model = model;
        case.reduced_velocity = 2.1;
        case.steps = if model == AeroModel::Uvlm { 400 } else { 3000 };
        let plain = common::run(case.clone());
        let coupled = common::run(with_harvester(case, HarvesterDof::Plunge, 0.0, 0.3));
        assert_eq!(plain.h, coupled.h);
        assert_eq!(plain.alpha, coupled.alpha);
        assert_eq!(plain.cn, coupled.cn);
        assert_eq!(plain.cm, coupled.cm);
        assert!(coupled.voltage.iter().all(|&v| v == 0.0));
    }
}

/// Short circuit (beta = 1e6): the flutter speed of the section without a
/// harvester, to 1e-5, in both models and on two sections.
#[test]
fn short_circuit_is_the_uncoupled_section() {
    for (section, model) in [
        (Section::TABLE1, AeroModel::Uvlm),
        (Section::TABLE1, AeroModel::Wagner),
        (lee(), AeroModel::Wagner),
    ] {
        let mut case = Case::table1();
        case.section = section;
        case.aero_model = model;
        let plain = flutter_speed(&case);
        for dof in [HarvesterDof::Plunge, HarvesterDof::Pitch] {
            let short = flutter_speed(&with_harvester(case.clone(), dof, 0.05, 1e6));
            eprintln!("{model:?} {dof:?}: V_F {plain:.8}, short circuit {short:.8}");
            assert!((short - plain).abs() < 1e-5, "{short} {plain}");
        }
    }
}

/// Open circuit (beta = 0) with plunge coupling: the section with the
/// frequency ratio multiplied by sqrt(1 + kappa^2), to 1e-6, in both
/// models and on two sections (the voltage follows the plunge, `v = kappa
/// q`, and stiffens its spring).
#[test]
fn open_circuit_stiffens_the_plunge_spring() {
    for (section, model) in [
        (Section::TABLE1, AeroModel::Uvlm),
        (Section::TABLE1, AeroModel::Wagner),
        (lee(), AeroModel::Wagner),
    ] {
        let mut case = Case::table1();
        case.section = section;
        case.aero_model = model;
        let coupling = 0.05;
        let open = flutter_speed(&with_harvester(
            case.clone(),
            HarvesterDof::Plunge,
            coupling,
            0.0,
        ));
        let mut stiff = case.clone();
        stiff.section.frequency_ratio *= (1.0 + coupling).sqrt();
        let expected = flutter_speed(&stiff);
        eprintln!("{model:?}: open circuit {open:.10}, stiffer section {expected:.10}");
        assert!((open - expected).abs() < 1e-6, "{open} {expected}");
        assert!((open - flutter_speed(&case)).abs() > 1e-3);
    }
}

/// A prescribed harmonic plunge of amplitude X (semichords) at frequency w
/// (over w_alpha), in the time domain: the mean power over whole periods
/// once the circuit's transient has gone equals `kappa^2 beta w^2 X^2 /
/// (2 (w^2 + beta^2))` to 1e-3, at three loads, in both models.
#[test]
fn prescribed_plunge_gives_the_closed_form_power() {
    for model in [AeroModel::Uvlm, AeroModel::Wagner] {
        for load in [0.1, 0.5, 2.0] {
            let (n, k) = (20, 0.5);
            let amplitude_elements = 2.0;
            let mut case = common::prescribed(
                Motion::HarmonicPlunge {
                    amplitude: amplitude_elements,
                    reduced_frequency: k,
                },
                n,
                0.0,
                0,
            );
            case.aero_model = model;
            let omega = 2.0 * k / n as f64;
            let period = 2.0 * std::f64::consts::PI / omega;
            case.steps = (14.0 * period).ceil() as usize;
            let hv = Harvester {
                dof: HarvesterDof::Plunge,
                coupling: 0.08,
                load,
            };
            let case = with_harvester(case, hv.dof, hv.coupling, hv.load);
            let h = common::run(case.clone());
            // The last ten periods, by the trapezoid rule over whole periods.
            let t_end = h.time[h.len() - 1];
            let t0 = t_end - 10.0 * period;
            let mut energy = 0.0;
            for i in 1..h.len() {
                if h.time[i - 1] >= t0 {
                    energy += 0.5 * (h.power[i] + h.power[i - 1]) * (h.time[i] - h.time[i - 1]);
                }
            }
            let first = h.time.iter().position(|&t| t >= t0).unwrap();
            let mean = energy / (t_end - h.time[first]);
            let w = k * case.reduced_velocity;
            let x = amplitude_elements * 2.0 / n as f64;
            let exact = hv.harmonic_mean_power(x, w);
            eprintln!("{model:?} beta {load}: mean power {mean:.6e}, closed form {exact:.6e}");
            assert!((mean / exact - 1.0).abs() < 1e-3, "{mean} {exact}");
        }
    }
}

/// The energy balance of a run of `case` over its last `cycles` whole
/// cycles (from one upward crossing of the mean pitch to another): the
/// aerodynamic work on the section, the energy the load dissipated, the
/// change of the stored energy (kinetic, springs, capacitor), in units of
/// `m b^2 w_alpha^2`; and the mean power with its estimate from the
/// voltage's amplitude, `beta v_a^2 / 2`.
fn energy_balance(case: &Case, cycles: usize) -> ([f64; 3], (f64, f64)) {
    let h = common::run(case.clone());
    let (v, a) = (case.reduced_velocity, 2.0 / case.aero.elements as f64);
    let (xa, ra2, w2) = (
        case.section.cg_offset,
        case.section.radius_of_gyration.powi(2),
        case.section.frequency_ratio.powi(2),
    );
    let (c3, pimu) = (
        case.springs.pitch_cubic,
        std::f64::consts::PI * case.section.mass_ratio,
    );
    // The coupled spring's stiffness over m b^2 w_alpha^2 (its energy and
    // power scale). Plunge q = a h semichords, time T = a tau / V.
    let k = match case.harvester.dof {
        HarvesterDof::Pitch => ra2,
        _ => w2,
    };
    let rates = |i: usize| (v * h.h_dot[i], h.alpha_dot[i] * v / a);
    let energy = |i: usize| {
        let (qd, ad) = rates(i);
        let (q, al) = (a * h.h[i], h.alpha[i]);
        let theta = case.preset_angle + al;
        let kinetic = 0.5 * (qd * qd - 2.0 * xa * theta.cos() * qd * ad + ra2 * ad * ad);
        let springs = 0.5 * w2 * q * q + ra2 * (0.5 * al * al + 0.25 * c3 * al.powi(4));
        kinetic + springs + 0.5 * k * h.voltage[i].powi(2)
    };
    let aero = |i: usize| {
        let (qd, ad) = rates(i);
        let theta = case.preset_angle + h.alpha[i];
        h.cn[i] * theta.cos() * v * v / pimu * qd + 2.0 * h.cm[i] * v * v / pimu * ad
    };
    let tail = h.len() - h.len() / 4;
    let mean = h.alpha[tail..].iter().sum::<f64>() / (h.len() - tail) as f64;
    let ups: Vec<usize> = (tail..h.len() - 1)
        .filter(|&i| h.alpha[i] < mean && h.alpha[i + 1] >= mean)
        .collect();
    let cycles = cycles.min(ups.len() - 1);
    let (i0, i1) = (ups[ups.len() - 1 - cycles], ups[ups.len() - 1]);
    let dt = a / v;
    let integral =
        |f: &dyn Fn(usize) -> f64| -> f64 { (i0..i1).map(|i| 0.5 * (f(i) + f(i + 1)) * dt).sum() };
    let work = integral(&aero);
    let dissipated = integral(&|i| k * h.power[i]);
    let stored = energy(i1) - energy(i0);
    eprintln!(
        "{:?}, {cycles} cycles: aerodynamic work {work:.8e}, dissipated {dissipated:.8e}, \
         stored {stored:.3e}",
        case.aero_model
    );
    let va = aeroflutter::history::mean_amplitude(&h.voltage[i0..=i1]).amplitude;
    let mean_power = dissipated / k / ((i1 - i0) as f64 * dt);
    let harmonic = 0.5 * case.harvester.load * va * va;
    ([work, dissipated, stored], (mean_power, harmonic))
}

/// In a settled limit cycle (Lee's section, hardening cubic pitch spring,
/// 1.2 V_F, plunge coupling 0.05, the Wagner model) the aerodynamic work
/// over 40 whole cycles equals the energy the load dissipates plus the
/// change of the stored energy to 1e-5; the stored energy's change is
/// below 1 % of the work, so power in equals power out to 1 %; and the
/// mean power `beta <v^2>` is what the voltage's amplitude gives for a
/// near-harmonic voltage, to 2 %. The vortex lattice (Table 1, V = 2.3,
/// cubic pitch spring 5, pitch coupling) balances its energy to 1e-4 over
/// five cycles of its growing response.
#[test]
fn limit_cycle_energy_balance() {
    let mut case = Case::table1();
    case.section = lee();
    case.aero_model = AeroModel::Wagner;
    case.springs = Springs {
        pitch_cubic: 3.0,
        ..Springs::default()
    };
    let mut case = with_harvester(case, HarvesterDof::Plunge, 0.05, 0.3);
    case.reduced_velocity = 1.2 * flutter_speed(&case);
    case.initial.alpha = 5f64.to_radians();
    case.steps = 160_000;
    let ([work, dissipated, stored], (mean_power, harmonic)) = energy_balance(&case, 40);
    assert!(((work - stored) / dissipated - 1.0).abs() < 1e-5);
    assert!((work / dissipated - 1.0).abs() < 0.01);
    eprintln!("mean power {mean_power:.6e}, from the voltage amplitude {harmonic:.6e}");
    assert!((mean_power / harmonic - 1.0).abs() < 0.02);
    let mut lattice = Case::table1();
    lattice.reduced_velocity = 2.3;
    lattice.springs.pitch_cubic = 5.0;
    lattice.steps = 5000;
    let lattice = with_harvester(lattice, HarvesterDof::Pitch, 0.05, 1.0);
    let ([work, dissipated, stored], _) = energy_balance(&lattice, 5);
    assert!(((work - stored) / dissipated - 1.0).abs() < 1e-4);
}

/// A run with a harvester continues bit for bit from a checkpoint (the
/// voltage is in the integrator's state), held and free.
#[test]
fn checkpoint_carries_the_voltage() {
    let mut case = Case::table1();
    case.reduced_velocity = 2.1;
    case.hold_steps = 20;
    case.steps = 120;
    let case = with_harvester(case, HarvesterDof::Pitch, 0.1, 0.5);
    let whole = common::run(case.clone());
    for split in [10, 60] {
        let mut sim = Simulation::new(case.clone()).unwrap();
        for _ in 0..split {
            sim.step().unwrap();
        }
        let mut resumed = Simulation::resume(case.clone(), &sim.checkpoint()).unwrap();
        for n in split + 1..=case.steps {
            let r = resumed.step().unwrap();
            assert_eq!(r.voltage, whole.voltage[n]);
            assert_eq!(r.alpha, whole.alpha[n]);
        }
    }
    assert!(whole.voltage.iter().any(|&v| v != 0.0));
}
