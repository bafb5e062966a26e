//! The error bar of an eigen flutter speed: the flutter point at `Nel`,
//! `2 Nel`, `4 Nel` elements, with the case's load scheme and with the
//! second-order one, Richardson-extrapolated.

use super::model::LinearOptions;
use super::stability::{EigenFlutter, StabilityError, eigen_flutter, flutter_from};
use crate::case::Case;
use crate::numerics::{observed_order, richardson};

/// An eigen flutter speed with its discretisation error estimate.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ErrorBar {
    /// The flutter point at the case's element count.
    pub flutter: EigenFlutter,
    /// `(elements, flutter speed)` at each refinement level, with the
    /// case's load scheme.
    pub levels: Vec<(usize, f64)>,
    /// The same levels with the second-order load scheme, from which the
    /// extrapolation is made (equal to `levels` when the case uses it).
    pub reference_levels: Vec<(usize, f64)>,
    /// Richardson-extrapolated flutter speed (from `reference_levels`,
    /// with their observed order).
    pub extrapolated_flutter_speed: f64,
    /// Estimated relative error of `flutter.flutter_speed`:
    /// `|V_F(Nel) - V_extrapolated| / V_extrapolated`.
    pub estimated_error: f64,
    /// Observed order of convergence of `levels` in the element count (the
    /// scheme's nominal order, 1 or 2, when the levels do not converge
    /// monotonically).
    pub observed_order: f64,
    /// Observed order of `reference_levels`.
    pub reference_order: f64,
    /// The order `reference_levels` should converge at: 2 (the
    /// second-order scheme), or 1 on a plate with a flap, whose kink at
    /// the hinge leaves a first-order error (measured: 1.02 to 1.04 on the
    /// Conner section from 20 to 160 elements).
    #[cfg_attr(feature = "serde", serde(default = "second_order"))]
    pub expected_reference_order: f64,
    /// The order of `levels` as measured, unclamped (`None` where their
    /// increments change sign: no order can be read).
    pub measured_order: Option<f64>,
    /// The order of `reference_levels` as measured, unclamped.
    pub measured_reference_order: Option<f64>,
    /// Whether the case's levels converge monotonically (the increments
    /// keep their sign and shrink); when not, the element count is not in
    /// the asymptotic range.
    pub monotone: bool,
    /// Whether `estimated_error <= tolerance`.
    pub converged: bool,
    /// Elements needed for `estimated_error <= tolerance` at the observed
    /// order (the case's count when converged).
    pub elements_needed: usize,
    /// The case's time step `dtau` (in `l / U`).
    pub time_step: f64,
}

/// The eigen flutter speed at `Nel`, `2 Nel` (and `4 Nel` with
/// `levels = 3`), and its error bar. The converged value is estimated by
/// Richardson extrapolation of the same levels with the second-order load
/// scheme ([`crate::aero::lattice::LoadScheme::SecondOrder`]) at one element per
/// step, which converges to the same limit at second order and cleanly
/// where the paper's scheme (or another time step) is not yet in its
/// asymptotic range; the estimated error is the distance of the case's own
/// flutter speed from it. `tolerance` is the relative error
/// above which the result is flagged unconverged. The time step scales
/// with the element length (the same `aero.time_step` in element units),
/// as in the paper's scheme.
pub fn error_bar(
    case: &Case,
    options: &LinearOptions,
    levels: usize,
    tolerance: f64,
) -> Result<ErrorBar, StabilityError> {
    let base = eigen_flutter(case, options)?;
    error_bar_from(case, options, levels, tolerance, base)
}

/// The flutter speeds of `case` at `Nel << level` for `level < levels`,
/// each continued from the previous one.
fn refine_levels(
    case: &Case,
    options: &LinearOptions,
    levels: usize,
    base: EigenFlutter,
) -> Result<Vec<(usize, f64)>, StabilityError> {
    let n = case.aero.elements;
    let mut values = vec![(n, base.flutter_speed)];
    let mut near = base;
    for level in 1..levels.max(2) {
        let mut c = case.clone();
        c.aero.elements = n << level;
        let f = flutter_from(&c, options, &near)?;
        values.push((c.aero.elements, f.flutter_speed));
        near = f;
    }
    Ok(values)
}

/// The order the second-order scheme's levels converge at on `case`'s
/// plate (see [`ErrorBar::expected_reference_order`]).
pub fn expected_reference_order(case: &Case) -> f64 {
    if case.section.flap.is_some() {
        1.0
    } else {
        2.0
    }
}

#[cfg(feature = "serde")]
fn second_order() -> f64 {
    2.0
}

/// Whether successive values converge monotonically.
fn monotone(values: &[f64]) -> bool {
    values.windows(3).all(|w| {
        let (d1, d2) = (w[1] - w[0], w[2] - w[1]);
        d1.signum() == d2.signum() && d2.abs() < d1.abs()
    })
}

/// [`error_bar`] from the flutter point `base` already found at the case's
/// element count.
pub fn error_bar_from(
    case: &Case,
    options: &LinearOptions,
    levels: usize,
    tolerance: f64,
    base: EigenFlutter,
) -> Result<ErrorBar, StabilityError> {
    use crate::aero::lattice::LoadScheme;
    let n = case.aero.elements;
    if !case.aero_info().discretised {
        return Ok(ErrorBar::exact(case, base));
    }
    let values = refine_levels(case, options, levels, base)?;
    // The reference: the second-order scheme at one element per step (a
    // wake spacing equal to the element length; other steps converge
    // poorly with either scheme).
    let nominal = match case.aero.load_scheme {
        LoadScheme::SecondOrder => expected_reference_order(case),
        LoadScheme::Paper => 1.0,
    };
    let reference_levels =
        if case.aero.load_scheme == LoadScheme::SecondOrder && case.aero.time_step == 1.0 {
            values.clone()
        } else {
            let mut c = case.clone();
            c.aero.load_scheme = LoadScheme::SecondOrder;
            c.aero.time_step = 1.0;
            let start = flutter_from(&c, options, &base)?;
            refine_levels(&c, options, levels, start)?
        };
    let speeds: Vec<f64> = values.iter().map(|v| v.1).collect();
    let reference: Vec<f64> = reference_levels.iter().map(|v| v.1).collect();
    let (extrapolated, _, reference_order) =
        richardson(&reference).unwrap_or((base.flutter_speed, 0.0, expected_reference_order(case)));
    let is_monotone = monotone(&speeds);
    let order = match richardson(&speeds) {
        Some((_, _, p)) if is_monotone && speeds.len() >= 3 => p,
        _ => nominal,
    };
    let mut bar = ErrorBar {
        flutter: base,
        levels: values,
        reference_levels,
        extrapolated_flutter_speed: extrapolated,
        estimated_error: 0.0,
        observed_order: order,
        reference_order,
        expected_reference_order: expected_reference_order(case),
        measured_order: observed_order(&speeds),
        measured_reference_order: observed_order(&reference),
        monotone: is_monotone,
        converged: false,
        elements_needed: n,
        time_step: case.aero.time_step,
    };
    bar.estimated_error = bar.relative_error(base.flutter_speed);
    bar.converged = bar.estimated_error <= tolerance;
    bar.elements_needed = bar.elements_for(bar.estimated_error, tolerance);
    Ok(bar)
}

impl ErrorBar {
    /// The error bar of a model without spatial discretisation (the Wagner
    /// model, whose eigenvalues are those of its continuous equations): one
    /// level, no extrapolation, no error; the order given is the time
    /// integration's (Hamming's, 4), the only discretisation left in its
    /// time-domain runs.
    fn exact(case: &Case, base: EigenFlutter) -> Self {
        let level = vec![(case.aero.elements, base.flutter_speed)];
        ErrorBar {
            flutter: base,
            levels: level.clone(),
            reference_levels: level,
            extrapolated_flutter_speed: base.flutter_speed,
            estimated_error: 0.0,
            observed_order: 4.0,
            reference_order: 4.0,
            expected_reference_order: 4.0,
            measured_order: Some(4.0),
            measured_reference_order: Some(4.0),
            monotone: true,
            converged: true,
            elements_needed: case.aero.elements,
            time_step: case.aero.time_step,
        }
    }

    /// The estimated relative error of a flutter speed `reported` at the
    /// case's discretisation: its distance from the extrapolation.
    pub fn relative_error(&self, reported: f64) -> f64 {
        let ext = self.extrapolated_flutter_speed;
        ((reported - ext) / ext).abs()
    }

    /// Elements needed to bring a relative error `error` at the case's
    /// count within `tolerance` (the case's count when it is within
    /// already): from the errors of the refinement levels against the
    /// extrapolation, interpolated in log-log between the levels that
    /// bracket the tolerance or carried beyond the last at the order of
    /// the last two (the observed order where they do not converge), with
    /// a margin of 15 %.
    pub fn elements_for(&self, error: f64, tolerance: f64) -> usize {
        elements_to_reach(
            &self.levels,
            error,
            self.extrapolated_flutter_speed,
            tolerance,
            self.observed_order,
        )
    }

    /// [`Self::elements_for`] with the second-order load scheme at one
    /// element per step (the reference levels), and its relative error at
    /// the case's element count.
    pub fn reference_elements_for(&self, tolerance: f64) -> (usize, f64) {
        let error = self.relative_error(self.reference_levels[0].1);
        let n = elements_to_reach(
            &self.reference_levels,
            error,
            self.extrapolated_flutter_speed,
            tolerance,
            self.reference_order,
        );
        (n, error)
    }
}

/// Safety factor on an element count computed to reach a tolerance.
const ELEMENT_MARGIN: f64 = 1.15;

/// See [`ErrorBar::elements_for`]: `levels` `(elements, V_F)`, `first` the
/// error at the first level.
fn elements_to_reach(
    levels: &[(usize, f64)],
    first: f64,
    extrapolated: f64,
    tolerance: f64,
    fallback_order: f64,
) -> usize {
    let n0 = levels[0].0;
    if first <= tolerance {
        return n0;
    }
    let errors: Vec<(f64, f64)> = levels
        .iter()
        .enumerate()
        .map(|(i, &(n, v))| {
            let e = if i == 0 {
                first
            } else {
                ((v - extrapolated) / extrapolated).abs()
            };
            (n as f64, e)
        })
        .collect();
    let order_between = |a: (f64, f64), b: (f64, f64)| {
        let p = (a.1 / b.1).ln() / (b.0 / a.0).ln();
        if p.is_finite() && p > 0.2 {
            p.min(4.0)
        } else {
            fallback_order
        }
    };
    let needed = |from: (f64, f64), p: f64| from.0 * (from.1 / tolerance).powf(1.0 / p);
    let n = errors
        .windows(2)
        .find(|w| w[0].1 > tolerance && w[1].1 <= tolerance)
        .map(|w| needed(w[0], order_between(w[0], w[1])))
        .unwrap_or_else(|| {
            let last = errors[errors.len() - 1];
            let p = match errors.len() {
                1 => fallback_order,
                k => order_between(errors[k - 2], last),
            };
            needed(last, p)
        });
    ((n * ELEMENT_MARGIN).ceil() as usize).max(n0 + 1)
}
