//! Whether a free-response case can be marched, checked before it runs:
//! the structural periods must span enough steps, and the
//! predictor-corrector's fixed-point iteration must contract (it cannot
//! when the air's added mass is large against the section's inertia: a
//! very light section; the time step does not change that).

use crate::case::Case;
use crate::error::InvalidParameter;
use crate::linear::{LinearModel, LinearOptions};
use crate::motion::Motion;

/// Fewest time steps per structural period below which a run is refused.
pub const MIN_STEPS_PER_PERIOD: f64 = 6.0;
/// Steps per period below which a run is warned about.
pub const WARN_STEPS_PER_PERIOD: f64 = 30.0;
/// Element count at most at which the corrector's contraction is evaluated.
pub const CHECK_ELEMENTS: usize = 200;

/// What the check found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Resolution {
    /// Steps per period of the faster natural mode in vacuo.
    pub steps_per_period: f64,
    /// Spectral radius of the corrector's fixed-point map in the start-up
    /// steps (weight `dtau / 2`), when the linear model could be built:
    /// the iteration converges for values below 1.
    pub corrector_contraction: Option<f64>,
    /// Problems that make the run meaningless (refuse it).
    pub errors: Vec<InvalidParameter>,
    /// Problems worth a warning.
    pub warnings: Vec<String>,
}

/// The coupled natural frequencies of `case`'s section in vacuo
/// ([`crate::Section::vacuum_frequencies`]).
pub fn vacuum_frequencies(case: &Case) -> (f64, f64) {
    case.section.vacuum_frequencies()
}

/// Checks the resolution of a valid free-response case (prescribed motions
/// pass unchecked).
pub fn check(case: &Case) -> Resolution {
    let mut r = Resolution::default();
    if case.motion != Motion::Free {
        return r;
    }
    let fast = if case.section.flap.is_some() {
        // The flap's mode is usually the fastest.
        crate::structure::lagrange::vacuum_frequencies(&case.section)
            .last()
            .copied()
            .unwrap_or(f64::NAN)
    } else {
        vacuum_frequencies(case).1
    };
    let omega = fast * case.pitch_frequency();
    r.steps_per_period = 2.0 * std::f64::consts::PI / (omega * case.aero.time_step);
    let keys = "flow.reduced_velocity, aero.time_step or aero.elements";
    if r.steps_per_period.is_nan() || r.steps_per_period < MIN_STEPS_PER_PERIOD {
        r.errors.push(InvalidParameter {
            key: "aero.time_step",
            value: format!("{}", case.aero.time_step),
            requirement: format!(
                "the faster structural period spans {:.3} steps (at least {MIN_STEPS_PER_PERIOD} are \
                 needed, 30 or more for accuracy): raise flow.reduced_velocity (now {}) or \
                 aero.elements, or lower aero.time_step",
                r.steps_per_period, case.reduced_velocity
            ),
        });
        return r;
    }
    if r.steps_per_period < WARN_STEPS_PER_PERIOD {
        r.warnings.push(format!(
            "the faster structural period spans only {:.1} time steps (30 or more are advisable): \
             change {keys}",
            r.steps_per_period
        ));
    }
    // The corrector: c = fixed + w F(c) contracts if the spectral radius of
    // w dF/dc is below 1; F includes the aerodynamic response to the trial
    // state's rates.
    // The contraction is a property of the physical time step and the
    // mass ratio; above `CHECK_ELEMENTS` elements it is evaluated at that
    // count with the same physical step (the check then costs little
    // beside the run's own set-up).
    // A continuous model (the Wagner model) solves its apparent mass with
    // the accelerations, so its corrector iterates on an explicit
    // right-hand side and contracts.
    if case.aero_info().linearisation != crate::aero::Linearisation::DiscreteLattice {
        return r;
    }
    let mut c = case.clone();
    if c.aero.elements > CHECK_ELEMENTS {
        c.aero.time_step *= CHECK_ELEMENTS as f64 / c.aero.elements as f64;
        c.aero.elements = CHECK_ELEMENTS;
    }
    let options = LinearOptions {
        wake_length: 1.0,
        far_wake: false,
        wake_wavelengths: 0.0,
        terms: crate::linear::Terms {
            static_offsets: false,
            ..crate::linear::Terms::ALL
        },
    };
    if let Ok(model) = LinearModel::new(&c, case.reduced_velocity, &options) {
        let j = model.trial_jacobian();
        let w = 0.5 * c.aero.time_step;
        let mut m = [[0.0; 4]; 4];
        for i in 0..4 {
            for k in 0..4 {
                m[i][k] = w * j[i][k];
            }
        }
        let rho = spectral_radius(m);
        r.corrector_contraction = Some(rho);
        if rho >= 1.0 {
            r.errors.push(InvalidParameter {
                key: "section.mass_ratio",
                value: format!("{}", case.section.mass_ratio),
                requirement: format!(
                    "the predictor-corrector cannot converge: the air's added mass is too large \
                     for the section's inertia (the corrector's fixed-point iteration grows by \
                     {rho:.3} per iteration, which a smaller time step does not change); raise \
                     section.mass_ratio"
                ),
            });
        } else if rho > 0.5 {
            r.warnings.push(format!(
                "the corrector converges slowly (contraction {rho:.2} per iteration): a light \
                 section (section.mass_ratio = {}); expect many corrector iterations",
                case.section.mass_ratio
            ));
        }
    }
    r
}

/// The spectral radius of a 4 x 4 matrix, from the growth of its powers:
/// `|M^64|^(1/64)` by repeated squaring (normalised at each squaring), to
/// a few per cent, which is all the thresholds need.
fn spectral_radius(mut m: [[f64; 4]; 4]) -> f64 {
    let mut log_scale = 0.0;
    let squarings = 6;
    for _ in 0..squarings {
        let mut p = [[0.0; 4]; 4];
        for i in 0..4 {
            for k in 0..4 {
                p[i][k] = (0..4).map(|l| m[i][l] * m[l][k]).sum();
            }
        }
        let norm = p
            .iter()
            .flat_map(|r| r.iter())
            .fold(0.0f64, |a, v| a.max(v.abs()));
        if norm == 0.0 || !norm.is_finite() {
            return if norm == 0.0 { 0.0 } else { f64::INFINITY };
        }
        log_scale = 2.0 * log_scale + norm.ln();
        for row in &mut p {
            for v in row.iter_mut() {
                *v /= norm;
            }
        }
        m = p;
    }
    (log_scale / f64::from(1 << squarings)).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spectral_radius_of_known_matrices() {
        let d = [
            [0.5, 0.0, 0.0, 0.0],
            [0.0, -2.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 0.1],
        ];
        assert!((spectral_radius(d) - 2.0).abs() < 0.05);
        // A rotation scaled by 0.8 (complex pair).
        let r = [
            [0.0, -0.8, 0.0, 0.0],
            [0.8, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.3, 1.0],
            [0.0, 0.0, 0.0, 0.3],
        ];
        assert!(
            (spectral_radius(r) - 0.8).abs() < 0.05,
            "{}",
            spectral_radius(r)
        );
    }

    #[test]
    fn table1_is_resolved_and_extremes_are_not() {
        let c = Case::table1();
        let r = check(&c);
        assert!(r.errors.is_empty() && r.warnings.is_empty(), "{r:?}");
        assert!(r.steps_per_period > 30.0 && r.corrector_contraction.unwrap() < 0.5);
        let mut slow = Case::table1();
        slow.reduced_velocity = 1e-9;
        assert_eq!(check(&slow).errors[0].key, "aero.time_step");
        let mut coarse = Case::table1();
        coarse.aero.time_step = 1e6;
        assert_eq!(check(&coarse).errors[0].key, "aero.time_step");
        let mut light = Case::table1();
        light.section.mass_ratio = 1e-12;
        let r = check(&light);
        assert_eq!(r.errors[0].key, "section.mass_ratio", "{r:?}");
        // The contraction is (nearly) the same at a finer plate with the
        // same physical step: the air's added mass against the section's.
        let mut fine = Case::table1();
        fine.section.mass_ratio = 2.0;
        let coarse_rho = check(&fine).corrector_contraction.unwrap();
        fine.aero.elements = 80;
        let fine_rho = check(&fine).corrector_contraction.unwrap();
        assert!(
            (fine_rho / coarse_rho - 1.0).abs() < 0.2,
            "{coarse_rho} {fine_rho}"
        );
        let mut marginal = Case::table1();
        marginal.reduced_velocity = 0.4;
        let r = check(&marginal);
        assert!(r.errors.is_empty() && r.warnings.len() == 1, "{r:?}");
    }
}
