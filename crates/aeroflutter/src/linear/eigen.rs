//! Eigenvalues of the linearised discrete map, with the wake eliminated in
//! the z-domain.
//!
//! An eigen-solution grows by `lambda` per step: `q_n = lambda^n q`, and the
//! vortex shed `k - 1` steps before the newest carries `lambda^{1-k}` times
//! its circulation. The wake's functionals are then
//! `Phi(lambda) = sum_k lambda^{1-k} phi_k` (a polynomial in `1/lambda`),
//! plus, with the far-wake correction, the straight far wake beyond the
//! explicit one in closed form (below). With `q' = A q + B phi` and the shed
//! circulation `c . q + d . phi`, the eigenvalues are the roots of
//! `det T(lambda) = 0`,
//!
//! ```text
//!   T(lambda) = | A - lambda I    B Phi(lambda)            |
//!               | c^T             d . Phi(lambda) - lambda |
//! ```
//!
//! a 34 x 34 matrix whatever the element count. Roots are found by the
//! secant method in the continuous-time variable `sigma = s / w_alpha`,
//! `lambda = exp(sigma w_alpha dtau)`, from a nearby guess.
//!
//! **Far wake.** Beyond the last tracer `Z_M` the wake is taken straight,
//! `Z_{M+j} = Z_M + j dtau`. A unit vortex there induces at a target `z`
//! the velocity component `Re[D / (z - Z)]`, `D = i (e_x + i e_y) / (2 pi)`,
//! and `sum_{j >= 1} lambda^{-j} / (j + a)` with `a = (Z_M - z) / dtau` has
//! the asymptotic expansion `sum_p (-1)^p Li_{-p}(1/lambda) / a^{p+1}`,
//! whose polylogarithms of negative order are rational in `lambda`
//! (`Li_0(x) = x / (1 - x)`, `Li_{-p-1} = x d/dx Li_{-p}`). Its terms fall
//! like `p! / (|a| |1 - 1/lambda|)^p`, so a far wake that starts many
//! wavelengths downstream is summed to round-off; the sum is also the
//! analytic continuation of the wake to decaying modes (`|lambda| < 1`),
//! where the series itself diverges.

use super::model::{FUNCTIONALS, LinearModel, STATE, StepMatrices};
use num_complex::Complex64;

/// Dimension of the characteristic matrix without a harvester (with one,
/// [`Characteristic::dim`] is 7 larger: the voltage's back values).
pub const DIM: usize = STATE + 1;

/// The characteristic matrix of one linear model.
#[derive(Debug, Clone)]
pub struct Characteristic<'a> {
    model: &'a LinearModel,
    matrices: StepMatrices,
    /// Terms of the far-wake expansion kept at most.
    far_terms: usize,
}

impl<'a> Characteristic<'a> {
    /// The characteristic matrix of `model`.
    pub fn new(model: &'a LinearModel) -> Self {
        Self {
            model,
            matrices: model.step_matrices(),
            far_terms: 40,
        }
    }

    /// `lambda` of the continuous-time eigenvalue `sigma = s / w_alpha`.
    pub fn lambda(&self, sigma: Complex64) -> Complex64 {
        (sigma * self.model.pitch_frequency * self.model.time_step).exp()
    }

    /// `sigma = ln(lambda) / (w_alpha dtau)` (principal branch).
    pub fn sigma(&self, lambda: Complex64) -> Complex64 {
        lambda.ln() / (self.model.pitch_frequency * self.model.time_step)
    }

    /// The wake functionals `Phi(lambda)`.
    pub fn wake_functionals(&self, lambda: Complex64) -> [Complex64; FUNCTIONALS] {
        let mu = lambda.inv();
        let mut acc = [Complex64::new(0.0, 0.0); FUNCTIONALS];
        // Horner from the oldest vortex: phi_1 + mu (phi_2 + mu (...)).
        for p in self.model.phi.iter().rev() {
            for k in 0..FUNCTIONALS {
                acc[k] = acc[k] * mu + p[k];
            }
        }
        if !self.model.far.is_empty() {
            let tail = self.far_wake(lambda);
            for k in 0..FUNCTIONALS {
                acc[k] += tail[k];
            }
        }
        acc
    }

    /// The far wake's contribution to `Phi(lambda)` (see the module docs).
    fn far_wake(&self, lambda: Complex64) -> [Complex64; FUNCTIONALS] {
        let m = self.model.wake_len() as f64;
        let dt = self.model.time_step;
        let x = lambda.inv();
        // Li_{-p}(x) as polynomials in u = x / (1 - x).
        let u = x / (Complex64::new(1.0, 0.0) - x);
        let li = polylog_negative(u, self.far_terms);
        // lambda^{1 - M}: the far wake starts after the M explicit vortices.
        let scale = -(lambda.ln() * (1.0 - m)).exp() / dt;
        let mut out = [Complex64::new(0.0, 0.0); FUNCTIONALS];
        for t in &self.model.far {
            let a = (self.model.far_start - t.z) / dt;
            let s1 = asymptotic_sum(&li, a);
            let s2 = asymptotic_sum(&li, a.conj());
            let value = 0.5 * (t.direction * s1 + t.direction.conj() * s2) * scale;
            for k in 0..FUNCTIONALS {
                if t.weights[k] != 0.0 {
                    out[k] += value * t.weights[k];
                }
            }
        }
        out
    }

    /// The step map's matrices.
    pub fn matrices(&self) -> &StepMatrices {
        &self.matrices
    }

    /// The dimension of `T(lambda)`: the model's state and the shed
    /// circulation.
    pub fn dim(&self) -> usize {
        self.matrices.n + 1
    }

    /// `T(lambda)`, row-major `dim x dim` ([`Self::dim`]).
    pub fn matrix(&self, lambda: Complex64) -> Vec<Complex64> {
        let phi = self.wake_functionals(lambda);
        let StepMatrices { n, a, b, c, d } = &self.matrices;
        let (state, dim) = (*n, *n + 1);
        let mut t = vec![Complex64::new(0.0, 0.0); dim * dim];
        for i in 0..state {
            for j in 0..state {
                t[i * dim + j] = Complex64::new(a[i * state + j], 0.0);
            }
            t[i * dim + i] -= lambda;
            let mut s = Complex64::new(0.0, 0.0);
            for k in 0..FUNCTIONALS {
                s += phi[k] * b[i * FUNCTIONALS + k];
            }
            t[i * dim + state] = s;
        }
        for j in 0..state {
            t[state * dim + j] = Complex64::new(c[j], 0.0);
        }
        let mut s = -lambda;
        for k in 0..FUNCTIONALS {
            s += phi[k] * d[k];
        }
        t[state * dim + state] = s;
        t
    }

    /// `det T(lambda(sigma))`.
    pub fn determinant(&self, sigma: Complex64) -> Complex64 {
        let mut t = self.matrix(self.lambda(sigma));
        lu_determinant(&mut t, self.dim())
    }

    /// The root `sigma` of the determinant nearest `guess`, by the secant
    /// method, to a relative change of `1e-11` (or the round-off floor); `None` if it does not
    /// converge in 60 iterations.
    pub fn root(&self, guess: Complex64) -> Option<Complex64> {
        self.root_excluding(guess, &[])
    }

    /// [`Self::root`] of the determinant deflated by the known roots
    /// `known` (divided by `sigma - known_i`), so that the secant cannot
    /// settle on one of them.
    pub fn root_excluding(&self, guess: Complex64, known: &[Complex64]) -> Option<Complex64> {
        let f = |x: Complex64| {
            known
                .iter()
                .fold(self.determinant(x), |acc, r| acc / (x - r))
        };
        let scale = guess.norm().max(1e-3);
        let mut x0 = guess;
        let mut x1 = guess + Complex64::new(1e-4, 1e-4) * scale;
        let mut f0 = f(x0);
        let mut f1 = f(x1);
        let mut last = f64::INFINITY;
        for _ in 0..60 {
            let denominator = f1 - f0;
            if denominator.norm() == 0.0 || !denominator.is_finite() {
                return (f1.norm() == 0.0).then_some(x1);
            }
            let x2 = x1 - f1 * (x1 - x0) / denominator;
            if !x2.is_finite() {
                return None;
            }
            let change = (x2 - x1).norm();
            x0 = x1;
            f0 = f1;
            x1 = x2;
            // Converged, or at the round-off floor of the determinant
            // (the steps stop shrinking once they are that small).
            if change <= 1e-11 * scale || (change <= 1e-8 * scale && change >= last) {
                return Some(x1);
            }
            last = change;
            f1 = f(x1);
        }
        None
    }

    /// The eigenvector of `T(lambda)` at a root: the structural
    /// displacements `(h, alpha)` of the mode (element lengths, radians),
    /// normalised to `alpha = 1`.
    pub fn mode(&self, sigma: Complex64) -> (Complex64, Complex64) {
        let t = self.matrix(self.lambda(sigma));
        // Inverse iteration: T is nearly singular at the root.
        let mut x = vec![Complex64::new(1.0, 0.3); self.dim()];
        for _ in 0..3 {
            let mut m = t.clone();
            x = lu_solve(&mut m, self.dim(), &x);
            let norm = x
                .iter()
                .map(num_complex::Complex::norm_sqr)
                .sum::<f64>()
                .sqrt();
            for v in &mut x {
                *v /= norm;
            }
        }
        let alpha = x[1];
        if alpha.norm() == 0.0 {
            return (x[0], alpha);
        }
        (x[0] / alpha, Complex64::new(1.0, 0.0))
    }
}

/// `Li_{-p}(x)` for `p = 0..terms` from `u = x / (1 - x)`: with
/// `Li_{-p} = P_p(u)`, `P_0 = u` and `P_{p+1}(u) = u (1 + u) P_p'(u)`.
fn polylog_negative(u: Complex64, terms: usize) -> Vec<Complex64> {
    let mut coefficients = vec![0.0f64, 1.0]; // P_0 = u
    let mut out = Vec::with_capacity(terms);
    for _ in 0..terms {
        // Evaluate P_p(u) by Horner.
        let mut v = Complex64::new(0.0, 0.0);
        for c in coefficients.iter().rev() {
            v = v * u + c;
        }
        out.push(v);
        // P' then multiply by (u + u^2).
        let mut next = vec![0.0; coefficients.len() + 1];
        for (m, c) in coefficients.iter().enumerate().skip(1) {
            let dc = m as f64 * c;
            next[m] += dc;
            next[m + 1] += dc;
        }
        coefficients = next;
    }
    out
}

/// `sum_{j >= 1} x^j / (j + a)` from `Li_{-p}(x)`: the asymptotic series
/// `sum_p (-1)^p Li_{-p}(x) / a^{p+1}`, summed while its terms decrease.
fn asymptotic_sum(li: &[Complex64], a: Complex64) -> Complex64 {
    let inv = a.inv();
    let mut power = inv;
    let mut sum = Complex64::new(0.0, 0.0);
    let mut last = f64::INFINITY;
    for (p, l) in li.iter().enumerate() {
        let term = *l * power * if p % 2 == 0 { 1.0 } else { -1.0 };
        let size = term.norm();
        if size > last {
            break;
        }
        sum += term;
        if size <= 1e-17 * sum.norm() {
            break;
        }
        last = size;
        power *= inv;
    }
    sum
}

/// LU factorisation in place with partial pivoting of a dense complex
/// `n x n` matrix, row-major; returns the row permutation (`perm[k]` is
/// the original row now at `k`) and its sign. A zero pivot is replaced by
/// a tiny one (the matrix is then singular to round-off).
///
/// Not faer: the secant iterations of the root finding call this on the
/// small characteristic matrix many times per flutter speed, in place and
/// without allocating; faer's LU adds in another order, so every eigen
/// flutter speed (and the tests pinned to their bits) would move in the
/// last digits for no gain that has been measured.
fn lu_factor(m: &mut [Complex64], n: usize) -> (Vec<usize>, f64) {
    let mut perm: Vec<usize> = (0..n).collect();
    let mut sign = 1.0;
    for col in 0..n {
        let p = (col..n)
            .max_by(|&a, &b| m[a * n + col].norm().total_cmp(&m[b * n + col].norm()))
            .unwrap_or(col);
        if p != col {
            for k in 0..n {
                m.swap(col * n + k, p * n + k);
            }
            perm.swap(col, p);
            sign = -sign;
        }
        if m[col * n + col].norm() == 0.0 {
            m[col * n + col] = Complex64::new(1e-300, 0.0);
        }
        let pivot = m[col * n + col];
        for row in col + 1..n {
            let f = m[row * n + col] / pivot;
            m[row * n + col] = f;
            if f.norm() != 0.0 {
                for k in col + 1..n {
                    let v = m[col * n + k];
                    m[row * n + k] -= f * v;
                }
            }
        }
    }
    (perm, sign)
}

/// Determinant of a dense complex `n x n` matrix (destroyed).
pub(crate) fn lu_determinant(m: &mut [Complex64], n: usize) -> Complex64 {
    let (_, sign) = lu_factor(m, n);
    (0..n).fold(Complex64::new(sign, 0.0), |d, i| d * m[i * n + i])
}

/// Solves `m x = r` for a dense complex matrix (destroyed).
pub(crate) fn lu_solve(m: &mut [Complex64], n: usize, r: &[Complex64]) -> Vec<Complex64> {
    let (perm, _) = lu_factor(m, n);
    let mut y: Vec<Complex64> = perm.iter().map(|&p| r[p]).collect();
    for i in 0..n {
        for k in 0..i {
            let v = y[k];
            y[i] -= m[i * n + k] * v;
        }
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            let v = y[k];
            y[i] -= m[i * n + k] * v;
        }
        y[i] /= m[i * n + i];
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The asymptotic far-wake sum against a direct sum where the series
    /// converges (|x| < 1) and on the unit circle (summed far out).
    #[test]
    fn far_wake_sum_matches_direct_summation() {
        for (x, a) in [
            (
                Complex64::from_polar(0.999, -0.04),
                Complex64::new(400.0, 3.0),
            ),
            (
                Complex64::from_polar(1.0, -0.2),
                Complex64::new(1200.0, -7.0),
            ),
            (Complex64::from_polar(0.99, 0.5), Complex64::new(150.0, 0.5)),
        ] {
            let u = x / (Complex64::new(1.0, 0.0) - x);
            let li = polylog_negative(u, 40);
            let fast = asymptotic_sum(&li, a);
            // Direct, with a smooth taper on the unit circle.
            let mut direct = Complex64::new(0.0, 0.0);
            let mut xp = x;
            let jmax = 4_000_000;
            for j in 1..=jmax {
                let taper = if x.norm() >= 1.0 {
                    let t = j as f64 / jmax as f64;
                    (-(t * 6.0).powi(2)).exp()
                } else {
                    1.0
                };
                direct += xp * taper / (j as f64 + a);
                xp *= x;
            }
            let err = (fast - direct).norm() / direct.norm();
            assert!(err < 1e-6, "{x} {a}: {fast} vs {direct} ({err:.2e})");
        }
    }

    #[test]
    fn lu_solves_and_gives_the_determinant() {
        let n = 5;
        let a: Vec<Complex64> = (0..n * n)
            .map(|k| {
                Complex64::new(
                    ((k * 7 + 3) % 11) as f64 - 5.0,
                    ((k * 5 + 1) % 7) as f64 - 3.0,
                )
            })
            .collect();
        let x: Vec<Complex64> = (0..n)
            .map(|i| Complex64::new(i as f64, 1.0 - i as f64))
            .collect();
        let r: Vec<Complex64> = (0..n)
            .map(|i| (0..n).map(|j| a[i * n + j] * x[j]).sum())
            .collect();
        let got = lu_solve(&mut a.clone(), n, &r);
        for (g, e) in got.iter().zip(&x) {
            assert!((g - e).norm() < 1e-12, "{g} {e}");
        }
        // det of a 2x2 permutation-needing matrix.
        let mut m = vec![
            Complex64::new(0.0, 0.0),
            Complex64::new(2.0, 0.0),
            Complex64::new(3.0, 1.0),
            Complex64::new(1.0, 0.0),
        ];
        let d = lu_determinant(&mut m, 2);
        assert!((d - Complex64::new(-6.0, -2.0)).norm() < 1e-14, "{d}");
    }

    #[test]
    fn polylogarithms_of_negative_order() {
        let x = Complex64::new(0.3, 0.2);
        let u = x / (Complex64::new(1.0, 0.0) - x);
        let li = polylog_negative(u, 4);
        for (p, l) in li.iter().enumerate() {
            let direct: Complex64 = (1..400)
                .map(|j| x.powu(j) * (j as f64).powi(p as i32))
                .sum();
            assert!(
                (l - direct).norm() < 1e-12 * direct.norm(),
                "{p}: {l} {direct}"
            );
        }
    }
}
