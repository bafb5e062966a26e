//! Why the flutter speed rises with the preset angle: the linear model with
//! one preset-angle-dependent term switched off at a time, and the flutter
//! speed read against the equilibrium angle at flutter.

use super::model::{LinearOptions, Terms};
use super::stability::{StabilityError, eigen_flutter};
use crate::case::Case;

/// One variant of the linearisation and what it gives.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Variant {
    /// Which term is off (`"none"`: the full model; `"all"`: every one off).
    pub name: &'static str,
    /// The terms kept.
    pub terms: Terms,
    /// `(preset angle in degrees, V_F)` at each angle asked for.
    pub flutter_speeds: Vec<(f64, f64)>,
}

/// The variants: the full model, each term off alone, every term off.
pub fn variants() -> Vec<(&'static str, Terms)> {
    let all = Terms::ALL;
    vec![
        ("none", all),
        (
            "structural_trig",
            Terms {
                structural_trig: false,
                ..all
            },
        ),
        (
            "steady_circulation_loads",
            Terms {
                steady_circulation_loads: false,
                ..all
            },
        ),
        (
            "wake_inclination",
            Terms {
                wake_inclination: false,
                ..all
            },
        ),
        (
            "aero_trig",
            Terms {
                aero_trig: false,
                ..all
            },
        ),
        (
            "static_offsets",
            Terms {
                static_offsets: false,
                ..all
            },
        ),
        (
            "all",
            Terms {
                structural_trig: false,
                steady_circulation_loads: false,
                wake_inclination: false,
                aero_trig: false,
                static_offsets: false,
            },
        ),
    ]
}

/// The eigen flutter speed of `case` at each of `angles_deg` for every
/// variant of [`variants`].
pub fn term_study(
    case: &Case,
    options: &LinearOptions,
    angles_deg: &[f64],
) -> Result<Vec<Variant>, StabilityError> {
    let mut out = Vec::new();
    for (name, terms) in variants() {
        let o = LinearOptions { terms, ..*options };
        let mut speeds = Vec::new();
        for &a in angles_deg {
            let mut c = case.clone();
            c.preset_angle = a.to_radians();
            speeds.push((a, eigen_flutter(&c, &o)?.flutter_speed));
        }
        out.push(Variant {
            name,
            terms,
            flutter_speeds: speeds,
        });
    }
    Ok(out)
}

/// The flutter speed against the equilibrium angle at flutter,
/// `theta_F = alpha0 + alpha_s(V_F)`: `(alpha0 deg, theta_F deg, V_F)` at
/// each preset angle.
pub fn against_equilibrium_angle(
    case: &Case,
    options: &LinearOptions,
    angles_deg: &[f64],
) -> Result<Vec<(f64, f64, f64)>, StabilityError> {
    angles_deg
        .iter()
        .map(|&a| {
            let mut c = case.clone();
            c.preset_angle = a.to_radians();
            let f = eigen_flutter(&c, options)?;
            Ok((a, a + f.static_pitch.to_degrees(), f.flutter_speed))
        })
        .collect()
}

/// Linear interpolation of `y(x)` on increasing `x` (`None` outside).
pub fn interpolate(points: &[(f64, f64)], x: f64) -> Option<f64> {
    points.windows(2).find_map(|w| {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        (x0 <= x && x <= x1).then(|| y0 + (y1 - y0) * (x - x0) / (x1 - x0))
    })
}
