//! Small numerical tools shared by the analyses (no physics).

/// Richardson extrapolation of values computed at element counts
/// `n, 2n (, 4n)`: with three levels the observed order
/// `p = log2((v1 - v0) / (v2 - v1))` is used (clamped to [0.5, 4]); with two,
/// first order is assumed (the conservative choice). Returns the
/// extrapolated value, its error estimate (the size of the correction) and
/// the order used.
pub fn richardson(values: &[f64]) -> Option<(f64, f64, f64)> {
    match values {
        [v0, v1] => {
            let corr = v1 - v0;
            Some((v1 + corr, corr.abs(), 1.0))
        }
        [v0, v1, v2] => {
            let (d1, d2) = (v1 - v0, v2 - v1);
            let p = if d1 != 0.0 && d2 != 0.0 && d1.signum() == d2.signum() {
                (d1 / d2).log2().clamp(0.5, 4.0)
            } else {
                1.0
            };
            let corr = d2 / (2f64.powf(p) - 1.0);
            Some((v2 + corr, corr.abs(), p))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn richardson_recovers_a_power_law() {
        let f = |n: f64| 2.0 + 0.3 / (n * n);
        let (v, err, p) = richardson(&[f(10.0), f(20.0), f(40.0)]).unwrap();
        assert!((v - 2.0).abs() < 1e-12 && (p - 2.0).abs() < 1e-9 && err > 0.0);
        let (v, err, _) = richardson(&[2.1, 2.05]).unwrap();
        assert!((v - 2.0).abs() < 1e-12 && (err - 0.05).abs() < 1e-12);
    }
}
