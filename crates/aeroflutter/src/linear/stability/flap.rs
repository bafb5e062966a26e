//! The eigen flutter point of a section with a flap: the Wagner model's
//! growth-rate search, and the lattice's root followed from it.

use super::{
    Crossing, EigenFlutter, LinearModel, LinearOptions, ModeShape, StabilityError, bracket_from,
    secant_from,
};
use crate::case::Case;
use crate::linear::continuous::ContinuousLinear;

/// [`eigen_flutter`] of a section with a flap in the vortex lattice: the
/// Wagner model's flutter point ([`flap_flutter`], the same section with
/// Theodorsen's flap terms) is the guess, and the lattice's root is
/// followed from it to where its damping changes sign (the secant on `Re
/// s(V)`, or a walked-out bracket), as [`flutter_from`] refines a point at
/// another element count. The three branches are not tracked along the
/// speed: the flutter mode is the Wagner model's lowest growing one.
pub(super) fn lattice_flap_flutter(
    case: &Case,
    options: &LinearOptions,
    reference: f64,
) -> Result<EigenFlutter, StabilityError> {
    // Refused before the guess is sought when the lattice cannot take it.
    LinearModel::with_flap_coordinate(case, case.reduced_velocity, options)
        .map_err(StabilityError::Model)?;
    let mut wagner = case.clone();
    wagner.aero_model = crate::AeroModel::Wagner;
    let near = flap_flutter(&wagner, reference)?;
    match secant_from(case, options, &near) {
        Ok(f) => Ok(f),
        Err(StabilityError::Model(e)) => Err(StabilityError::Model(e)),
        Err(_) => bracket_from(case, options, &near),
    }
}

/// [`eigen_flutter`] of a section with a flap in a continuous model: its
/// growth-rate search ([`crate::linear::continuous::growth_flutter`]) from 0.2 to
/// 8 times `reference` (the classical flutter speed). The branch is the
/// in-vacuo mode nearest the flutter frequency (0 lowest).
pub(super) fn flap_flutter(case: &Case, reference: f64) -> Result<EigenFlutter, StabilityError> {
    let (lo, hi) = (0.2 * reference, 8.0 * reference);
    let Some((v, sigma)) =
        crate::linear::continuous::growth_flutter(case, lo, hi, 0.01 * reference)
    else {
        return Err(StabilityError::NoFlutter { lo, hi });
    };
    let model = ContinuousLinear::new(case, v)?;
    let (h, alpha) = model.mode(sigma);
    let b = 0.5 * case.aero.elements as f64;
    let ratio = h / (alpha * b);
    let branch = crate::structure::lagrange::vacuum_frequencies(&case.section)
        .iter()
        .enumerate()
        .min_by(|x, y| (x.1 - sigma.im).abs().total_cmp(&(y.1 - sigma.im).abs()))
        .map_or(0, |(i, _)| i);
    Ok(EigenFlutter {
        flutter_speed: v,
        flutter_frequency: sigma.im,
        branch,
        mode: ModeShape {
            plunge_over_pitch: ratio.norm(),
            phase: ratio.arg(),
            phase_deg: ratio.arg().to_degrees(),
        },
        static_pitch: model.steady_alpha,
        crossing: Crossing::Onset,
    })
}
