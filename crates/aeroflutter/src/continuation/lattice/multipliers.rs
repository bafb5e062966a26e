//! The Floquet multipliers of the lattice's orbit from the section's
//! return maps over a few periods (see [`ratio_estimate`]).

use super::ContinuationError;
use crate::continuation::floquet::Multipliers;
use crate::continuation::hopf::eigen;
use crate::linear::eigen::lu_solve;
use num_complex::Complex64;

/// The multipliers from the section's perturbations after 0..K periods
/// (`images[k]` is `D_k = S M^k V`, 4 by 4 row-major: the section's part
/// of `M^k` applied to four perturbations `V` of the whole state, one a
/// column, `M` the period's linearised map): the eigenvalues of `D_K
/// D_{K-1}^{-1}`, the map from the section's perturbation after `K - 1`
/// periods to the one after `K` (whatever the basis `V`). Where `V`
/// perturbs the section alone (`D_0` the identity) the wake's response to
/// it is missing; from one period to the next that lack decays by the
/// wake's own multipliers (about 0.4 at V = 2.21), so the estimate
/// converges geometrically in `K`: the trivial multiplier came out 1.044,
/// 1.0093, 1.0024, 1.0009 for K = 1 to 4 at 20 elements, V = 2.21, 4 deg
/// (the eigenvalues of `D_K` to the power `1 / K`, Richardson-extrapolated,
/// as before: 1.044, 1.027, 1.019, 1.014, converging as `1 / K`). The
/// uncertainty is the largest change from `K - 1` to `K` of the trivial
/// multiplier and of the largest modulus of the others (those that decide
/// the stability); NaN for `K = 1`.
pub(super) fn ratio_estimate(
    images: &[[f64; 16]],
) -> Result<(Multipliers, f64), ContinuationError> {
    let estimate = |k: usize| -> Result<Multipliers, ContinuationError> {
        let (before, now) = (&images[k - 1], &images[k]);
        // B = G_K G_{K-1}^{-1}: B^T solves G_{K-1}^T B^T = G_K^T.
        let mut b = [0.0; 16];
        for i in 0..4 {
            let mut a: Vec<Complex64> = (0..16)
                .map(|n| before[(n % 4) * 4 + n / 4].into())
                .collect();
            let rhs: Vec<Complex64> = (0..4).map(|j| now[i * 4 + j].into()).collect();
            let row = lu_solve(&mut a, 4, &rhs);
            for j in 0..4 {
                b[i * 4 + j] = row[j].re;
            }
        }
        if !b.iter().all(|v| v.is_finite()) {
            return Err(ContinuationError::Numerical(
                "the section's return map is singular".into(),
            ));
        }
        let values = eigen(&b, 4).ok_or(ContinuationError::Numerical(
            "the section's multipliers did not converge".into(),
        ))?;
        Multipliers::from_values(values.into_iter().map(|(v, _)| v).collect()).ok_or(
            ContinuationError::Numerical("the section's return map has no multipliers".into()),
        )
    };
    let k = images.len() - 1;
    let last = estimate(k)?;
    if k < 2 {
        return Ok((last, f64::NAN));
    }
    let prev = estimate(k - 1)?;
    let largest = |m: &Multipliers| m.others.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let uncertainty = (last.trivial - prev.trivial)
        .norm()
        .max((largest(&last) - largest(&prev)).abs());
    Ok((last, uncertainty))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `a b` for square row-major matrices of order `n`.
    fn product(a: &[f64], b: &[f64], n: usize) -> Vec<f64> {
        let mut c = vec![0.0; n * n];
        for i in 0..n {
            for k in 0..n {
                for j in 0..n {
                    c[i * n + j] += a[i * n + k] * b[k * n + j];
                }
            }
        }
        c
    }

    /// A map of order `n` with eigenvalues `values` (real) in a basis that
    /// mixes the coordinates strongly: `P diag(values) P^{-1}`, `P = I + E`
    /// with a fixed `E` of entries up to 0.4.
    fn map(values: &[f64]) -> Vec<f64> {
        let n = values.len();
        let p: Vec<f64> = (0..n * n)
            .map(|k| f64::from(k % (n + 1) == 0) + 0.8 * (((k * 7 + 3) % 11) as f64 / 11.0 - 0.5))
            .collect();
        let mut inverse = vec![0.0; n * n];
        for j in 0..n {
            let mut a: Vec<Complex64> = p.iter().map(|&v| v.into()).collect();
            let e: Vec<Complex64> = (0..n).map(|i| f64::from(i == j).into()).collect();
            for (i, v) in lu_solve(&mut a, n, &e).iter().enumerate() {
                inverse[i * n + j] = v.re;
            }
        }
        let d: Vec<f64> = (0..n * n)
            .map(|k| {
                if k % (n + 1) == 0 {
                    values[k / (n + 1)]
                } else {
                    0.0
                }
            })
            .collect();
        product(&product(&p, &d, n), &inverse, n)
    }

    /// The section's return maps `G_0..G_K` of `m` (order `n`), the section
    /// the first four coordinates, perturbed alone.
    fn return_maps(m: &[f64], n: usize, k_max: usize) -> Vec<[f64; 16]> {
        let mut power = m.to_vec();
        let mut maps = vec![std::array::from_fn(|q| f64::from(q % 5 == 0))];
        for _ in 0..k_max {
            maps.push(std::array::from_fn(|q| power[(q / 4) * n + q % 4]));
            power = product(&power, m, n);
        }
        maps
    }

    /// The errors of the trivial multiplier and of the largest other
    /// modulus against `values` (the trivial one 1, the largest other the
    /// second).
    fn errors(mu: &Multipliers, values: &[f64]) -> f64 {
        let largest = mu.others.iter().map(|v| v.norm()).fold(0.0, f64::max);
        (mu.trivial - 1.0).norm().max((largest - values[1]).abs())
    }

    /// Where the section's four coordinates span an invariant subspace
    /// (the map is of order 4), one period gives the multipliers exactly,
    /// and the change from one period to two is nil.
    #[test]
    fn an_invariant_section_gives_the_multipliers_at_once() {
        let values = [1.0, 0.44, 0.33, 0.19];
        let m = map(&values);
        let (mu, uncertainty) = ratio_estimate(&return_maps(&m, 4, 2)).unwrap();
        assert!((mu.trivial - 1.0).norm() < 1e-12, "{}", mu.trivial);
        let mut others: Vec<f64> = mu.others.iter().map(|v| v.re).collect();
        others.sort_by(|a, b| b.total_cmp(a));
        for (o, v) in others.iter().zip(&values[1..]) {
            assert!((o - v).abs() < 1e-12, "{others:?}");
        }
        assert!(uncertainty < 1e-12);
    }

    /// With two more (wake) modes that the section's perturbation excites
    /// (0.12 and 0.05 per period), the estimate converges geometrically in
    /// the periods, and from three periods on the uncertainty (the change
    /// from `K - 1` to `K`) bounds the error of the trivial multiplier and
    /// of the largest other.
    #[test]
    fn the_estimate_converges_with_the_periods_and_its_uncertainty_bounds_it() {
        let values = [1.0, 0.44, 0.33, 0.19, 0.12, 0.05];
        let m = map(&values);
        let maps = return_maps(&m, 6, 5);
        let mut last = f64::INFINITY;
        for k in 2..=5 {
            let (mu, uncertainty) = ratio_estimate(&maps[..=k]).unwrap();
            let error = errors(&mu, &values);
            println!("K = {k}: error {error:.2e}, uncertainty {uncertainty:.2e}");
            assert!(error < 0.6 * last, "K = {k}: {error} after {last}");
            if k >= 3 {
                assert!(error <= uncertainty, "K = {k}: {error} > {uncertainty}");
            }
            last = error;
        }
        assert!(last < 1e-3);
    }
}
