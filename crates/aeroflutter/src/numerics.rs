//! Small numerical tools shared by the analyses (no physics).

/// Solves the leading `n x n` block of `m x = r` (`N` the arrays'
/// capacity) by Gaussian elimination with partial pivoting.
///
/// Not faer: a small fixed array on the stack, where a `Mat` would
/// allocate; and faer's LU adds in another order, so every linear flutter
/// speed would move in its last bits.
pub fn solve_small<const N: usize>(n: usize, mut m: [[f64; N]; N], mut r: [f64; N]) -> [f64; N] {
    for col in 0..n {
        let p = (col..n)
            .max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))
            .unwrap_or(col);
        m.swap(col, p);
        r.swap(col, p);
        for row in col + 1..n {
            let f = m[row][col] / m[col][col];
            let pivot = m[col];
            for (x, p) in m[row][col..n].iter_mut().zip(&pivot[col..n]) {
                *x -= f * p;
            }
            r[row] -= f * r[col];
        }
    }
    let mut x = [0.0; N];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|k| m[i][k] * x[k]).sum();
        x[i] = (r[i] - s) / m[i][i];
    }
    x
}

/// The lowest `v` in `[lo, hi]` at which `holds(v)` (a speed at which a
/// root grows): `holds` tried from `lo` in steps of `step`, the first step
/// where it holds refined by bisection to `tolerance`. `None` if it holds
/// nowhere on the steps.
pub fn first_onset(
    (lo, hi, step): (f64, f64, f64),
    tolerance: f64,
    mut holds: impl FnMut(f64) -> bool,
) -> Option<f64> {
    let (mut below, mut v) = (lo, lo);
    while v <= hi {
        if holds(v) {
            let mut above = v;
            while above - below > tolerance {
                let mid = 0.5 * (below + above);
                if holds(mid) {
                    above = mid;
                } else {
                    below = mid;
                }
            }
            return Some(above);
        }
        below = v;
        v += step;
    }
    None
}

/// Whether `v` is zero (fields left out of documents when zero).
#[cfg(feature = "serde")]
pub(crate) fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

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
        [_, v1, v2] => {
            let p = observed_order(values).map_or(1.0, |p| p.clamp(0.5, 4.0));
            let corr = (v2 - v1) / (2f64.powf(p) - 1.0);
            Some((v2 + corr, corr.abs(), p))
        }
        _ => None,
    }
}

/// The observed order of convergence of three successive levels at a
/// refinement ratio of 2, `log2(d1 / d2)` of their increments, as measured
/// (no clamp); `None` with fewer than three levels, or where the
/// increments change sign or one is zero (no order can be read).
/// [`richardson`] clamps this to 0.5..4 for its correction.
pub fn observed_order(values: &[f64]) -> Option<f64> {
    match values {
        [.., v0, v1, v2] => {
            let (d1, d2) = (v1 - v0, v2 - v1);
            (d1 != 0.0 && d2 != 0.0 && d1.signum() == d2.signum()).then(|| (d1 / d2).log2())
        }
        _ => None,
    }
}

/// An angle in degrees, rounded to nine decimals: how results show angles
/// (a preset angle given as 6 degrees reads 6, not 6.000000000000001).
pub fn degrees_shown(rad: f64) -> f64 {
    (rad.to_degrees() * 1e9).round() / 1e9
}

/// An angle in degrees, rounded to twelve decimals: how a resolved case
/// echoes the angles it was given (they read back to the same radians).
pub fn degrees_echoed(rad: f64) -> f64 {
    (rad.to_degrees() * 1e12).round() / 1e12
}

/// Number of steps of the grid `start, start + step, ...` up to `stop`
/// (included when it falls on the grid, to 1e-9 of a step); the grid has
/// one value more. The caller checks that `step` goes from `start` towards
/// `stop`.
pub fn grid_steps(start: f64, stop: f64, step: f64) -> usize {
    ((stop - start) / step + 1e-9).floor() as usize
}

/// The `steps + 1` values of the grid from `start` in steps of `step`,
/// each rounded to 1e-12 (so that 0.1:0.3:0.1 gives 0.3, not
/// 0.30000000000000004).
pub fn grid_values(start: f64, step: f64, steps: usize) -> Vec<f64> {
    (0..=steps)
        .map(|i| ((start + i as f64 * step) * 1e12).round() / 1e12)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The order the levels show, unclamped: the flutter speeds that
    /// `--convergence` once printed as "order 0.50" show 0.15.
    #[test]
    fn the_observed_order_is_not_clamped() {
        let p = observed_order(&[2.63150, 2.63090, 2.63036]).unwrap();
        assert!((p - (0.6f64 / 0.54).log2()).abs() < 1e-9, "{p}");
        assert!(p < 0.2);
        assert_eq!(richardson(&[2.63150, 2.63090, 2.63036]).unwrap().2, 0.5);
        let f = |n: f64| 1.0 + 1.0 / (n * n);
        let q = observed_order(&[f(10.0), f(20.0), f(40.0)]).unwrap();
        assert!((q - 2.0).abs() < 1e-9);
        assert_eq!(observed_order(&[1.0, 2.0, 1.5]), None);
        assert_eq!(observed_order(&[1.0, 2.0]), None);
    }

    #[test]
    fn grids_include_their_stop_and_round() {
        let n = grid_steps(0.1, 0.3, 0.1);
        assert_eq!(grid_values(0.1, 0.1, n), vec![0.1, 0.2, 0.3]);
        assert_eq!(grid_steps(2.0, 1.0, -0.5), 2);
        assert_eq!(degrees_shown(6f64.to_radians()), 6.0);
        assert_eq!(degrees_echoed(4.58f64.to_radians()), 4.58);
    }

    #[test]
    fn richardson_recovers_a_power_law() {
        let f = |n: f64| 2.0 + 0.3 / (n * n);
        let (v, err, p) = richardson(&[f(10.0), f(20.0), f(40.0)]).unwrap();
        assert!((v - 2.0).abs() < 1e-12 && (p - 2.0).abs() < 1e-9 && err > 0.0);
        let (v, err, _) = richardson(&[2.1, 2.05]).unwrap();
        assert!((v - 2.0).abs() < 1e-12 && (err - 0.05).abs() < 1e-12);
    }
}
