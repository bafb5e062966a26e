//! The aerodynamic-model seam: a third model, written here and nowhere
//! else, runs in the driver and the linear analysis through the trait
//! alone. It is quasi-steady thin-airfoil aerodynamics (Theodorsen's loads
//! with `C(k) = 1`: the circulatory lift follows the three-quarter-chord
//! normal flow at once, plus the apparent mass), and its flutter speed has
//! a closed form: the V-g determinant with `C(k) = 1`.

use aeroflutter::aero::{
    AeroLoads, AerodynamicModel, Inflow, Linearisation, Loads, ModelInfo, Pose, SteadyLoads,
};
use aeroflutter::linear::continuous::ContinuousLinear;
use aeroflutter::theory::flutter::vg_flutter_with;
use aeroflutter::{Case, Section, Simulation};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Quasi-steady aerodynamics of a plate of `Nel` elements (length unit
/// `A = 2 / Nel` semichords), elastic axis `e` semichords aft of mid-chord.
#[derive(Debug, Clone)]
struct QuasiSteady {
    unit: f64,
    elastic_axis: f64,
    inflow: Inflow,
}

impl QuasiSteady {
    fn of(case: &Case, _pose: Pose) -> Box<dyn AerodynamicModel> {
        Box::new(QuasiSteady {
            unit: 2.0 / case.aero.elements as f64,
            elastic_axis: case.section.elastic_axis,
            inflow: Inflow::UNIFORM,
        })
    }
}

impl AerodynamicModel for QuasiSteady {
    fn info(&self) -> ModelInfo {
        ModelInfo {
            label: "quasi-steady",
            has_wake: false,
            discretised: false,
            linearisation: Linearisation::ContinuousStates,
        }
    }

    fn is_pure(&self) -> bool {
        true
    }

    fn evaluate(&mut self, _t: f64, pose: &Pose, _states: &[f64], _rates: &mut [f64]) -> AeroLoads {
        let (a, e) = (self.unit, self.elastic_axis);
        let w = self.inflow.linear_normal_flow(pose.theta) - pose.h_dot
            + (0.5 - e) * pose.alpha_dot / a;
        let cn = 2.0 * PI * w + PI / a * pose.alpha_dot;
        let cm = PI * (e + 0.5) * w - 0.5 * PI * (0.5 - e) * pose.alpha_dot / a;
        let mass_n = [-PI / a, -PI * e / (a * a)];
        let mass_m = [-0.5 * PI * e / a, -0.5 * PI * (0.125 + e * e) / (a * a)];
        AeroLoads {
            loads: Loads {
                cn,
                cm,
                cl: cn,
                ..Loads::default()
            },
            apparent_mass: Some([mass_n, mass_m, mass_n]),
            ..AeroLoads::default()
        }
    }

    fn commit(&mut self) {}

    fn settle(&mut self, pose: &Pose, _states: &mut [f64]) -> Loads {
        let cn = 2.0 * PI * pose.theta;
        Loads {
            cn,
            cm: PI * (self.elastic_axis + 0.5) * pose.theta,
            cl: cn,
            ..Loads::default()
        }
    }

    fn steady_loads(&self) -> SteadyLoads {
        SteadyLoads::Linear((2.0 * PI, PI * (self.elastic_axis + 0.5)))
    }

    fn clone_box(&self) -> Box<dyn AerodynamicModel> {
        Box::new(self.clone())
    }
}

/// The largest growth rate `Re s / w_alpha` of the oscillatory roots of
/// the linearised quasi-steady section at speed `v`.
fn growth(case: &Case, v: f64) -> f64 {
    let model = QuasiSteady::of(case, Pose::default());
    let lin = ContinuousLinear::with_model(case, v, &*model).unwrap();
    lin.eigen
        .iter()
        .filter(|e| e.0.im > 1e-6)
        .map(|e| e.0.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The flutter speed of the linearised model: the first speed where a
/// root's growth rate turns positive, scanned in 2 % steps from half the
/// closed-form guess and bisected to 1e-9.
fn linear_flutter_speed(case: &Case, guess: f64) -> f64 {
    let mut lo = 0.5 * guess;
    assert!(growth(case, lo) < 0.0);
    let mut hi = lo;
    while growth(case, hi) < 0.0 {
        lo = hi;
        hi *= 1.02;
        assert!(hi < 3.0 * guess, "no flutter below {hi}");
    }
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if growth(case, mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn quasi_steady(_k: f64) -> Complex64 {
    Complex64::new(1.0, 0.0)
}

/// The seam's third model, linearised by the generic continuous
/// linearisation, flutters at the closed-form quasi-steady speed, on the
/// paper's section and on two others (another frequency ratio, mass ratio
/// and elastic axis).
#[test]
fn quasi_steady_model_flutters_at_its_closed_form_speed() {
    let sections = [
        Section::TABLE1,
        Section {
            mass_ratio: 20.0,
            frequency_ratio: 0.5,
            radius_of_gyration: 0.5,
            elastic_axis: -0.2,
            cg_offset: 0.1,
            heave_mass_ratio: 1.0,
            ..Section::default()
        },
        Section {
            mass_ratio: 100.0,
            frequency_ratio: 0.2,
            radius_of_gyration: 0.5,
            elastic_axis: -0.5,
            cg_offset: 0.25,
            heave_mass_ratio: 1.0,
            ..Section::default()
        },
    ];
    for section in sections {
        let mut case = Case::table1();
        case.section = section;
        let exact = vg_flutter_with(&section, quasi_steady)
            .expect("quasi-steady flutter")
            .reduced_velocity;
        let linear = linear_flutter_speed(&case, exact);
        let rel = (linear - exact).abs() / exact;
        eprintln!("quasi-steady V_F: V-g {exact:.8}, linearised model {linear:.8} ({rel:.1e})");
        // The Jacobian is by central differences of a linear system: the
        // two agree to the bisection's and the V-g refinement's precision.
        assert!(rel < 1e-6, "{section:?}: {linear} against {exact}");
    }
}

/// The same model in the time-domain driver: a release decays 2 % below
/// its flutter speed and grows 2 % above it.
#[test]
fn quasi_steady_model_runs_in_the_driver() {
    let section = Section::TABLE1;
    let exact = vg_flutter_with(&section, quasi_steady)
        .unwrap()
        .reduced_velocity;
    let ratio = |v: f64| {
        let mut case = Case::table1();
        case.reduced_velocity = v;
        case.steps = 6000;
        let mut sim = Simulation::with_model(case.clone(), QuasiSteady::of).unwrap();
        assert_eq!(sim.model().info().label, "quasi-steady");
        let mut alpha = Vec::new();
        for _ in 0..case.steps {
            alpha.push(sim.step().unwrap().alpha);
        }
        let peak = |s: &[f64]| s.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let q = alpha.len() / 4;
        peak(&alpha[3 * q..]) / peak(&alpha[q..2 * q])
    };
    let (below, above) = (ratio(0.98 * exact), ratio(1.02 * exact));
    eprintln!("quasi-steady release at V_F -/+ 2 %: amplitude ratios {below:.3}, {above:.3}");
    assert!(below < 0.97, "{below}");
    assert!(above > 1.03, "{above}");
}
