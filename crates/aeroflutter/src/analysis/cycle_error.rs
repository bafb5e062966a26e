//! The discretisation error of a limit cycle's measures (its pitch
//! amplitude, its frequency) from the same cycle at other resolutions.
//!
//! A measure `v(N)` at `N` elements is modelled as `v + C N^-p`. Three
//! levels give the observed order `p` (from their two increments, at any
//! refinement ratios) and Richardson's extrapolation. Before the levels
//! are in their asymptotic range the observed order of a cycle's measures
//! wanders (measured on eight cycles: the frequency's reads 1.2 to 1.7 from
//! 5, 10 and 20 elements and 1.0 to 1.3 from 20, 40 and 80, the scheme's
//! first order), so the estimate uses the scheme's formal order `q`
//! whenever the observed one confirms it (within a factor of two either
//! way): the error of the finest level is then `|d| / (r^q - 1)`, with `d`
//! its increment and `r` its refinement ratio. An observed order outside
//! that band (the leading error term cancels, or the levels converge more
//! slowly than the scheme can) still gives an estimate at the observed
//! order, flagged unreliable; levels whose increments change sign give
//! none. Increments within the levels' own settling noise give the noise
//! as a bound.

/// One measure of the cycle at one resolution.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LevelValue {
    /// Element count `Nel` (for a continuous model: the count that sets
    /// its time step, the step being `aero.time_step` element lengths).
    pub elements: usize,
    /// The measure (its own units).
    pub value: f64,
    /// Its settling uncertainty, absolute (the same units).
    pub noise: f64,
}

/// How a discretisation error was estimated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum ErrorKind {
    /// Richardson's, at the scheme's formal order (the observed order
    /// confirms it).
    FormalOrder,
    /// Richardson's, at the observed order, which is outside the band of
    /// the formal one: not reliable.
    ObservedOrder,
    /// The levels agree within their settling noise: the noise is the
    /// bound.
    SettlingNoise,
    /// No estimate (the increments change sign, or too few levels).
    None,
}

impl ErrorKind {
    /// The name used in documents (`formal_order`, ...).
    pub fn name(self) -> &'static str {
        match self {
            ErrorKind::FormalOrder => "formal_order",
            ErrorKind::ObservedOrder => "observed_order",
            ErrorKind::SettlingNoise => "settling_noise",
            ErrorKind::None => "none",
        }
    }
}

/// The discretisation error of one measure at the reported level.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MeasureError {
    /// Estimated absolute error of the reported level's value (`None`: no
    /// estimate).
    pub error: Option<f64>,
    /// The extrapolated (converged) value (`None`: no estimate).
    pub extrapolated: Option<f64>,
    /// The order observed from the three levels (`None`: fewer than
    /// three, or increments that change sign).
    pub observed_order: Option<f64>,
    /// The order the estimate used.
    pub order_used: Option<f64>,
    /// Whether the estimate can be trusted (formal order confirmed, or
    /// within the settling noise).
    pub reliable: bool,
    /// How it was had.
    pub kind: ErrorKind,
    /// Why, in words.
    pub reason: String,
}

impl MeasureError {
    /// No estimate, for `reason`.
    pub fn none(reason: String) -> Self {
        Self {
            error: None,
            extrapolated: None,
            observed_order: None,
            order_used: None,
            reliable: false,
            kind: ErrorKind::None,
            reason,
        }
    }
}

/// The order `p` at which `v(n) = v + C n^-p` passes through the three
/// levels `(n, v)` (element counts increasing), found by bisection on
/// 0.05..12; `None` where the increments change sign, one is zero, or no
/// order in that range fits.
pub fn observed_order(levels: &[(f64, f64); 3]) -> Option<f64> {
    let [(n0, v0), (n1, v1), (n2, v2)] = *levels;
    let (d1, d2) = (v1 - v0, v2 - v1);
    if d1 == 0.0 || d2 == 0.0 || d1.signum() != d2.signum() {
        return None;
    }
    let ratio = d1 / d2;
    let f = |p: f64| (n1.powf(-p) - n0.powf(-p)) / (n2.powf(-p) - n1.powf(-p)) - ratio;
    let (mut lo, mut hi) = (0.05, 12.0);
    let (flo, fhi) = (f(lo), f(hi));
    if !(flo.is_finite() && fhi.is_finite()) || flo * fhi > 0.0 {
        return None;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if f(lo) * f(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The discretisation error of `levels[reported]` (levels by increasing
/// element count; the last three are used, or the last two without an
/// order) for a scheme of formal order `formal_order`.
pub fn estimate(levels: &[LevelValue], reported: usize, formal_order: f64) -> MeasureError {
    let none = MeasureError::none;
    if levels.len() < 2 || reported >= levels.len() {
        return none("fewer than two resolution levels".into());
    }
    let k = levels.len();
    let (b, c) = (levels[k - 2], levels[k - 1]);
    let at = levels[reported];
    let d2 = c.value - b.value;
    let noise = levels
        .iter()
        .map(|l| l.noise * l.noise)
        .sum::<f64>()
        .sqrt()
        .max(1e-9 * at.value.abs());
    if d2.abs() <= 2.0 * noise {
        let bound = d2.abs().max(noise);
        return MeasureError {
            error: Some(bound),
            extrapolated: Some(at.value),
            observed_order: None,
            order_used: None,
            reliable: true,
            kind: ErrorKind::SettlingNoise,
            reason: format!(
                "the levels agree within their settling noise ({bound:.2e}): that is the bound"
            ),
        };
    }
    let observed = (k >= 3).then(|| {
        let a = levels[k - 3];
        observed_order(&[
            (a.elements as f64, a.value),
            (b.elements as f64, b.value),
            (c.elements as f64, c.value),
        ])
    });
    let (order, reliable, kind, reason) = match observed {
        None => (
            formal_order,
            false,
            ErrorKind::ObservedOrder,
            format!("two levels only: the scheme's order {formal_order} is assumed, not confirmed"),
        ),
        Some(None) => {
            return none(format!(
                "the increments over {} elements change sign: the levels are not in their \
                 asymptotic range",
                level_names(&levels[k - 3..])
            ));
        }
        Some(Some(p)) if p >= 0.5 * formal_order && p <= 2.0 * formal_order => (
            formal_order,
            true,
            ErrorKind::FormalOrder,
            format!("the observed order {p:.2} confirms the scheme's order {formal_order}"),
        ),
        Some(Some(p)) => (
            p,
            false,
            ErrorKind::ObservedOrder,
            format!(
                "the observed order {p:.2} is outside the band of the scheme's order \
                 {formal_order} (half to twice): the levels are not in their asymptotic range, \
                 and the estimate at the observed order is uncertain by about a factor of two"
            ),
        ),
    };
    let r = c.elements as f64 / b.elements as f64;
    let correction = d2 / (r.powf(order) - 1.0);
    let extrapolated = c.value + correction;
    MeasureError {
        error: Some((at.value - extrapolated).abs()),
        extrapolated: Some(extrapolated),
        observed_order: observed.flatten(),
        order_used: Some(order),
        reliable,
        kind,
        reason,
    }
}

/// `"5, 10 and 20"`: the element counts of `levels`.
fn level_names(levels: &[LevelValue]) -> String {
    let n: Vec<String> = levels.iter().map(|l| l.elements.to_string()).collect();
    match n.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        _ => n.join(""),
    }
}

/// The most elements [`elements_needed`] names; beyond it no count is
/// within reach (the error falls too slowly, or the tolerance asked of a
/// cycle of nearly no amplitude is too fine).
pub const MAX_ELEMENTS_NEEDED: usize = 100_000;

/// The element count that would bring an error `error` at `elements`
/// within `tolerance` (both absolute), at the order `order`; `None` beyond
/// [`MAX_ELEMENTS_NEEDED`].
pub fn elements_needed(elements: usize, error: f64, tolerance: f64, order: f64) -> Option<usize> {
    if error <= tolerance || order.is_nan() || order <= 0.0 || tolerance <= 0.0 {
        return Some(elements);
    }
    let n = (elements as f64 * (error / tolerance).powf(1.0 / order)).ceil();
    (n <= MAX_ELEMENTS_NEEDED as f64).then_some(n as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn levels(ns: &[usize], f: impl Fn(f64) -> f64, noise: f64) -> Vec<LevelValue> {
        ns.iter()
            .map(|&n| LevelValue {
                elements: n,
                value: f(n as f64),
                noise,
            })
            .collect()
    }

    #[test]
    fn the_order_of_a_power_law_is_recovered_at_any_ratios() {
        for p in [0.7, 1.0, 2.0, 3.5] {
            let v = |n: f64| 0.4 + 0.3 * n.powf(-p);
            let o = observed_order(&[(5.0, v(5.0)), (10.0, v(10.0)), (14.0, v(14.0))]).unwrap();
            assert!((o - p).abs() < 1e-9, "{o} against {p}");
        }
        // Increments of opposite signs have no order.
        assert_eq!(
            observed_order(&[(5.0, 1.0), (10.0, 1.1), (20.0, 1.05)]),
            None
        );
    }

    #[test]
    fn a_first_order_measure_gets_its_true_error() {
        // v(N) = 0.8 + 0.2 / N + 0.3 / N^2: the observed order from 5, 10,
        // 20 is above 1 (1.24), the formal one is used, and the error at 20
        // is within 15 % of the true 0.01075 (at the observed order it
        // would be 0.0075, 30 % short).
        let v = |n: f64| 0.8 + 0.2 / n + 0.3 / (n * n);
        let e = estimate(&levels(&[5, 10, 20], v, 1e-7), 2, 1.0);
        assert_eq!(e.kind, ErrorKind::FormalOrder);
        assert!(e.reliable);
        let truth = v(20.0) - 0.8;
        let got = e.error.unwrap();
        assert!((got / truth - 1.0).abs() < 0.15, "{got} against {truth}");
        assert!(e.observed_order.unwrap() > 1.0);
    }

    #[test]
    fn an_order_beyond_the_band_is_flagged_and_sign_changes_give_none() {
        let v = |n: f64| 0.4 + 5.0 * n.powf(-3.0);
        let e = estimate(&levels(&[5, 10, 20], v, 1e-9), 2, 1.0);
        assert_eq!(e.kind, ErrorKind::ObservedOrder);
        assert!(!e.reliable);
        // At the observed order the extrapolation is exact.
        assert!((e.extrapolated.unwrap() - 0.4).abs() < 1e-12);
        let wobbly = [(5, 0.69), (10, 0.686), (20, 0.693)];
        let l: Vec<LevelValue> = wobbly
            .iter()
            .map(|&(elements, value)| LevelValue {
                elements,
                value,
                noise: 1e-5,
            })
            .collect();
        let e = estimate(&l, 2, 1.0);
        assert_eq!(e.kind, ErrorKind::None);
        assert_eq!(e.error, None);
        assert!(e.reason.contains("5, 10 and 20"), "{}", e.reason);
    }

    #[test]
    fn levels_within_their_noise_give_the_noise_and_finer_levels_bar_the_middle() {
        let v = |n: f64| 0.27 + 1e-9 * (n * 7.0).sin();
        let e = estimate(&levels(&[5, 10, 20], v, 5e-8), 2, 4.0);
        assert_eq!(e.kind, ErrorKind::SettlingNoise);
        assert!(e.reliable);
        assert!(e.error.unwrap() < 1e-7);
        // Levels 10, 20, 40 bar the value at 20.
        let w = |n: f64| 1.0 + 0.5 / n;
        let e = estimate(&levels(&[10, 20, 40], w, 1e-8), 1, 1.0);
        assert!((e.error.unwrap() - 0.5 / 20.0).abs() < 1e-9);
        assert_eq!(elements_needed(20, 0.01, 0.001, 1.0), Some(200));
        assert_eq!(elements_needed(20, 0.0001, 0.001, 1.0), Some(20));
        // Out of reach: a slow order and a tolerance 1e5 times finer.
        assert_eq!(elements_needed(20, 0.9, 9e-6, 0.2), None);
    }
}
