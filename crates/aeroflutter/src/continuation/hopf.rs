//! The Hopf point of the equilibrium (where a pair of eigenvalues of the
//! linearised field crosses the imaginary axis), its eigenvectors, and its
//! first Lyapunov coefficient, which says on which side of the point the
//! cycles are born (Kuznetsov, *Elements of Applied Bifurcation Theory*,
//! section 3.5):
//!
//! ```text
//! c1 = 1/2 [<p, C(q,q,q*)> - 2 <p, B(q, A^-1 B(q,q*))> + <p, B(q*, (2iw - A)^-1 B(q,q))>]
//! l1 = Re(c1) / w
//! ```
//!
//! with `A q = i w q`, `A^T p = -i w p`, `<p, q> = 1`, and `B`, `C` the
//! second and third derivatives of the field at the equilibrium, here by
//! central differences along real directions (polarised, then extended to
//! complex arguments), with Richardson's extrapolation over two steps.
//! `l1 < 0` is a supercritical Hopf point (stable cycles of amplitude
//! growing as `sqrt(V - V_F)` on the unstable side), `l1 > 0` a subcritical
//! one. `q` is scaled to a unit pitch component, so that near the point
//! the pitch amplitude is `2 sqrt(-sigma' (V - V_F) / Re c1)`, `sigma'` the
//! rate at which the eigenvalues' real part crosses.

use super::ContinuationError;
use super::field::VectorField;
use crate::linear::eigen::lu_solve;
use num_complex::Complex64;

/// The Hopf point.
#[derive(Debug, Clone, PartialEq)]
pub struct HopfPoint {
    /// Reduced velocity `V_F`.
    pub speed: f64,
    /// Angular frequency `w` of the crossing pair, units of `U / l`.
    pub omega: f64,
    /// The frequency over `w_alpha`.
    pub frequency: f64,
    /// The equilibrium there.
    pub equilibrium: Vec<f64>,
    /// The right eigenvector `q` (pitch component 1).
    pub eigenvector: Vec<Complex64>,
    /// `d Re(s) / dV` of the crossing pair, units of `U / l`.
    pub crossing_rate: f64,
    /// `c1` of the normal form `z' = (sigma + i w) z + c1 z |z|^2`.
    pub c1: Complex64,
    /// The first Lyapunov coefficient `Re(c1) / w` (per radian of pitch
    /// squared): negative supercritical, positive subcritical.
    pub lyapunov: f64,
}

impl HopfPoint {
    /// The normal form's pitch amplitude of the cycle at `speed` (`None`
    /// on the side where no small cycle exists).
    pub fn predicted_pitch_amplitude(&self, speed: f64) -> Option<f64> {
        let z2 = -self.crossing_rate * (speed - self.speed) / self.c1.re;
        (z2 > 0.0).then(|| 2.0 * z2.sqrt())
    }

    /// Supercritical (`l1 < 0`).
    pub fn is_supercritical(&self) -> bool {
        self.lyapunov < 0.0
    }
}

/// The eigenvalues and right eigenvectors of a real `n x n` matrix
/// (row-major).
pub fn eigen(matrix: &[f64], n: usize) -> Option<Vec<(Complex64, Vec<Complex64>)>> {
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| matrix[i * n + j]);
    let e = m.eigen().ok()?;
    let (s, u) = (e.S(), e.U());
    Some(
        (0..n)
            .map(|k| {
                let v = s.column_vector()[k];
                let vec = (0..n)
                    .map(|i| Complex64::new(u[(i, k)].re, u[(i, k)].im))
                    .collect();
                (Complex64::new(v.re, v.im), vec)
            })
            .collect(),
    )
}

fn transpose(a: &[f64], n: usize) -> Vec<f64> {
    (0..n * n).map(|k| a[(k % n) * n + k / n]).collect()
}

/// The crossing pair's eigenvalue, its eigenvector, the equilibrium and
/// the Jacobian there.
type Crossing = (Complex64, Vec<Complex64>, Vec<f64>, Vec<f64>);

/// The eigenvalue of the field's Jacobian at its equilibrium nearest
/// `guess` (units of `U / l`), with its eigenvector.
fn crossing_pair(
    field: &mut VectorField,
    speed: f64,
    guess: Complex64,
) -> Result<Crossing, ContinuationError> {
    field.set_speed(speed);
    let x0 = field
        .equilibrium()
        .ok_or(ContinuationError::NoEquilibrium { speed })?;
    let a = field.jacobian(&x0);
    let n = field.dim();
    let pairs = eigen(&a, n).ok_or(ContinuationError::Numerical(
        "the eigenvalues of the Jacobian at the equilibrium did not converge".into(),
    ))?;
    let (l, v) = pairs
        .into_iter()
        .filter(|p| p.0.im > 0.0)
        .min_by(|p, q| (p.0 - guess).norm().total_cmp(&(q.0 - guess).norm()))
        .ok_or(ContinuationError::Numerical(
            "the linearised field has no oscillating mode".into(),
        ))?;
    Ok((l, v, x0, a))
}

/// The Hopf point near reduced velocity `speed` with frequency near
/// `frequency` (over `w_alpha`): the root of the crossing pair's real part
/// in `V` by the secant method, to `1e-12` relative.
pub fn locate(
    field: &mut VectorField,
    speed: f64,
    frequency: f64,
) -> Result<HopfPoint, ContinuationError> {
    field.set_speed(speed);
    let mut guess = Complex64::new(0.0, frequency * field.pitch_frequency());
    let mut v0 = speed * (1.0 - 1e-4);
    let mut v1 = speed;
    let (l, ..) = crossing_pair(field, v0, guess)?;
    let mut f0 = l.re;
    let mut found = None;
    for _ in 0..60 {
        let (l1, ..) = crossing_pair(field, v1, guess)?;
        guess = Complex64::new(0.0, l1.im);
        let f1 = l1.re;
        if f1 == f0 || (v1 - v0).abs() < 1e-12 * v1 {
            found = Some(v1);
            break;
        }
        let v2 = v1 - f1 * (v1 - v0) / (f1 - f0);
        if !v2.is_finite() || v2 <= 0.0 {
            break;
        }
        (v0, f0, v1) = (v1, f1, v2);
    }
    let speed = found.ok_or(ContinuationError::Numerical(format!(
        "the Hopf point near V = {speed} did not converge"
    )))?;
    let (lambda, q, x0, a) = crossing_pair(field, speed, guess)?;
    let dv = 1e-5 * speed;
    let rate = (crossing_pair(field, speed + dv, lambda)?.0.re
        - crossing_pair(field, speed - dv, lambda)?.0.re)
        / (2.0 * dv);
    field.set_speed(speed);
    let n = field.dim();
    let omega = lambda.im;
    let q: Vec<Complex64> = q.iter().map(|z| z / q[1]).collect();
    let left = eigen(&transpose(&a, n), n).ok_or(ContinuationError::Numerical(
        "the left eigenvectors did not converge".into(),
    ))?;
    let (_, p) = left
        .into_iter()
        .min_by(|x, y| {
            (x.0 - lambda.conj())
                .norm()
                .total_cmp(&(y.0 - lambda.conj()).norm())
        })
        .ok_or(ContinuationError::Numerical("no left eigenvector".into()))?;
    let s: Complex64 = p.iter().zip(&q).map(|(p, q)| p.conj() * q).sum();
    let p: Vec<Complex64> = p.iter().map(|z| z / s.conj()).collect();
    let c1 = normal_form_c1(field, &x0, &a, &p, &q, omega);
    Ok(HopfPoint {
        speed,
        omega,
        frequency: omega / field.pitch_frequency(),
        equilibrium: x0,
        eigenvector: q,
        crossing_rate: rate,
        c1,
        lyapunov: c1.re / omega,
    })
}

/// `c1` of the normal form at the equilibrium `x0` with Jacobian `a`.
fn normal_form_c1(
    field: &mut VectorField,
    x0: &[f64],
    a: &[f64],
    p: &[Complex64],
    q: &[Complex64],
    omega: f64,
) -> Complex64 {
    let n = x0.len();
    let forms = Forms { x0: x0.to_vec() };
    let qc: Vec<Complex64> = q.iter().map(Complex64::conj).collect();
    let solve = |shift: Complex64, r: &[Complex64]| {
        // (shift I - A) x = r
        let mut m: Vec<Complex64> = (0..n * n)
            .map(|k| {
                let d = if k / n == k % n {
                    shift
                } else {
                    Complex64::new(0.0, 0.0)
                };
                d - a[k]
            })
            .collect();
        lu_solve(&mut m, n, r)
    };
    let dot = |x: &[Complex64]| -> Complex64 { p.iter().zip(x).map(|(p, x)| p.conj() * x).sum() };
    let c3 = forms.trilinear(field, q, q, &qc);
    let bqq = forms.bilinear(field, q, q);
    let bqqc = forms.bilinear(field, q, &qc);
    // A^-1 B(q, q*) = -(0 I - A)^-1 B(q, q*)
    let s0: Vec<Complex64> = solve(Complex64::new(0.0, 0.0), &bqqc)
        .iter()
        .map(|z| -z)
        .collect();
    let s2 = solve(Complex64::new(0.0, 2.0 * omega), &bqq);
    let t1 = dot(&c3);
    let t2 = dot(&forms.bilinear(field, q, &s0));
    let t3 = dot(&forms.bilinear(field, &qc, &s2));
    0.5 * (t1 - 2.0 * t2 + t3)
}

/// The field's second and third derivatives at a point, by differences.
struct Forms {
    x0: Vec<f64>,
}

/// The difference step along a direction of unit pitch component.
const FORM_STEP: f64 = 1e-3;

impl Forms {
    fn at(&self, field: &mut VectorField, u: &[f64], t: f64) -> Vec<f64> {
        let x: Vec<f64> = self.x0.iter().zip(u).map(|(x, u)| x + t * u).collect();
        let mut f = vec![0.0; x.len()];
        field.rates(&x, &mut f);
        f
    }

    /// `B(u, u)` along a real direction.
    fn second(&self, field: &mut VectorField, u: &[f64]) -> Vec<f64> {
        let d = |field: &mut VectorField, h: f64| -> Vec<f64> {
            let (p, m, z) = (
                self.at(field, u, h),
                self.at(field, u, -h),
                self.at(field, u, 0.0),
            );
            (0..u.len())
                .map(|i| (p[i] - 2.0 * z[i] + m[i]) / (h * h))
                .collect()
        };
        richardson(&d(field, FORM_STEP), &d(field, 0.5 * FORM_STEP))
    }

    /// `C(u, u, u)` along a real direction.
    fn third(&self, field: &mut VectorField, u: &[f64]) -> Vec<f64> {
        let d = |field: &mut VectorField, h: f64| -> Vec<f64> {
            let (p2, p1) = (self.at(field, u, 2.0 * h), self.at(field, u, h));
            let (m1, m2) = (self.at(field, u, -h), self.at(field, u, -2.0 * h));
            (0..u.len())
                .map(|i| (p2[i] - 2.0 * p1[i] + 2.0 * m1[i] - m2[i]) / (2.0 * h * h * h))
                .collect()
        };
        richardson(&d(field, FORM_STEP), &d(field, 0.5 * FORM_STEP))
    }

    fn real_bilinear(&self, field: &mut VectorField, x: &[f64], y: &[f64]) -> Vec<f64> {
        let (s, d) = combine2(x, y);
        let (a, b) = (self.second(field, &s), self.second(field, &d));
        a.iter().zip(&b).map(|(a, b)| 0.25 * (a - b)).collect()
    }

    fn real_trilinear(&self, field: &mut VectorField, x: &[f64], y: &[f64], z: &[f64]) -> Vec<f64> {
        let comb = |sy: f64, sz: f64| -> Vec<f64> {
            (0..x.len()).map(|i| x[i] + sy * y[i] + sz * z[i]).collect()
        };
        let t = [
            (1.0, 1.0, 1.0),
            (1.0, -1.0, -1.0),
            (-1.0, 1.0, -1.0),
            (-1.0, -1.0, 1.0),
        ];
        let mut out = vec![0.0; x.len()];
        for (sy, sz, sign) in t {
            let c = self.third(field, &comb(sy, sz));
            for i in 0..x.len() {
                out[i] += sign * c[i] / 24.0;
            }
        }
        out
    }

    /// `B(u, v)` for complex `u`, `v`.
    fn bilinear(
        &self,
        field: &mut VectorField,
        u: &[Complex64],
        v: &[Complex64],
    ) -> Vec<Complex64> {
        let parts = |w: &[Complex64]| -> [Vec<f64>; 2] {
            [
                w.iter().map(|z| z.re).collect(),
                w.iter().map(|z| z.im).collect(),
            ]
        };
        let (pu, pv) = (parts(u), parts(v));
        let mut out = vec![Complex64::new(0.0, 0.0); u.len()];
        for (i, a) in pu.iter().enumerate() {
            for (j, b) in pv.iter().enumerate() {
                let factor = Complex64::new(0.0, 1.0).powu((i + j) as u32);
                for (o, r) in out.iter_mut().zip(self.real_bilinear(field, a, b)) {
                    *o += factor * r;
                }
            }
        }
        out
    }

    /// `C(u, v, w)` for complex arguments.
    fn trilinear(
        &self,
        field: &mut VectorField,
        u: &[Complex64],
        v: &[Complex64],
        w: &[Complex64],
    ) -> Vec<Complex64> {
        let parts = |w: &[Complex64]| -> [Vec<f64>; 2] {
            [
                w.iter().map(|z| z.re).collect(),
                w.iter().map(|z| z.im).collect(),
            ]
        };
        let (pu, pv, pw) = (parts(u), parts(v), parts(w));
        let mut out = vec![Complex64::new(0.0, 0.0); u.len()];
        for (i, a) in pu.iter().enumerate() {
            for (j, b) in pv.iter().enumerate() {
                for (k, c) in pw.iter().enumerate() {
                    let factor = Complex64::new(0.0, 1.0).powu((i + j + k) as u32);
                    for (o, r) in out.iter_mut().zip(self.real_trilinear(field, a, b, c)) {
                        *o += factor * r;
                    }
                }
            }
        }
        out
    }
}

fn combine2(x: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>) {
    (
        x.iter().zip(y).map(|(a, b)| a + b).collect(),
        x.iter().zip(y).map(|(a, b)| a - b).collect(),
    )
}

/// Richardson's extrapolation of a second-order difference at steps `h`
/// and `h / 2`.
fn richardson(coarse: &[f64], fine: &[f64]) -> Vec<f64> {
    coarse
        .iter()
        .zip(fine)
        .map(|(c, f)| (4.0 * f - c) / 3.0)
        .collect()
}
