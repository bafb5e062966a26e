//! Property tests: random valid cases (short runs) never panic; every step
//! is finite or the run stops with a clean divergence error.

use aeroflutter::aero::lattice::{CoreModel, VortexKernel};
use aeroflutter::{Case, Motion, Simulation, SimulationError};
use proptest::prelude::*;

fn case() -> impl Strategy<Value = Case> {
    (
        (
            5.0f64..200.0,
            0.0f64..2.0,
            0.2f64..1.0,
            -0.9f64..0.9,
            -0.9f64..0.9,
        ),
        (0.2f64..6.0, -30.0f64..30.0),
        (
            2usize..24,
            0.25f64..3.0,
            0usize..3,
            0.0f64..0.3,
            0.05f64..1.0,
            prop_oneof![Just(0.0), 1.0f64..20.0],
        ),
        (-2.0f64..2.0, -10.0f64..10.0, -0.1f64..0.1, -1.0f64..1.0),
        (0usize..4, 0.0f64..5.0, 0.0f64..3.0, 0.01f64..1.5),
        (any::<bool>(), 0usize..30),
    )
        .prop_map(|(s, f, a, i, m, e)| {
            let mut c = Case::table1();
            c.section.mass_ratio = s.0;
            c.section.frequency_ratio = s.1;
            c.section.radius_of_gyration = s.2;
            c.section.elastic_axis = s.3;
            c.section.cg_offset = s.4 * s.2; // |x_a| < r_a
            c.reduced_velocity = f.0;
            c.preset_angle = f.1.to_radians();
            c.aero.elements = a.0;
            c.aero.time_step = a.1;
            c.aero.core = VortexKernel {
                model: [
                    CoreModel::LambOseen,
                    CoreModel::Algebraic,
                    CoreModel::Singular,
                ][a.2],
                radius: a.3,
            };
            c.aero.shed_fraction = a.4;
            c.aero.wake_length = a.5;
            c.initial.h = i.0;
            c.initial.alpha = i.1.to_radians();
            c.initial.h_dot = i.2;
            c.initial.alpha_dot = i.3.to_radians();
            c.motion = match m.0 {
                0 => Motion::Free,
                1 => Motion::Fixed,
                2 => Motion::HarmonicPitch {
                    amplitude: m.1.to_radians(),
                    reduced_frequency: m.3,
                },
                _ => Motion::HarmonicPlunge {
                    amplitude: m.2,
                    reduced_frequency: m.3,
                },
            };
            c.about_equilibrium = e.0;
            c.hold_steps = e.1;
            c.steps = 60;
            c
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn random_valid_cases_run_or_stop_cleanly(case in case()) {
        prop_assume!(case.validate().is_ok());
        match Simulation::new(case.clone()) {
            // A case with no static equilibrium, or one its time step does
            // not resolve, is refused, naming the key.
            Err(e) => prop_assert!(
                e.0.iter().any(|p| [
                    "initial.about_equilibrium",
                    "aero.time_step",
                    "section.mass_ratio"
                ]
                .contains(&p.key)),
                "{e}"
            ),
            Ok(mut sim) => {
                for _ in 0..case.steps {
                    match sim.step() {
                        Ok(r) => {
                            for v in [r.h, r.alpha, r.h_dot, r.alpha_dot, r.cn, r.cm, r.cl, r.time] {
                                prop_assert!(v.is_finite());
                            }
                        }
                        Err(SimulationError::Diverged { step, quantity, .. }) => {
                            prop_assert!(step >= 1 && !quantity.is_empty());
                            break;
                        }
                        Err(e) => prop_assert!(false, "unexpected error {e}"),
                    }
                }
            }
        }
    }
}
