//! Classical flutter of the typical section with Theodorsen's unsteady
//! aerodynamics: the V-g method and the p-k method.
//!
//! Equations (plunge `xi = h / b` positive **down** here, as in Theodorsen's
//! papers; pitch nose-up; nondimensional time `s = U t / b`):
//!
//! ```text
//! [1   x_a ] q'' + [wbar^2/V^2      0    ] q + (k^2/mu) [ L_xi   L_a ] q = 0,   q = (xi, alpha)
//! [x_a r_a^2]      [   0        r_a^2/V^2]              [-M_xi  -M_a ]
//! ```
//!
//! where `L = pi rho b^3 w^2 (L_xi xi + L_a alpha)` and
//! `M = pi rho b^4 w^2 (M_xi xi + M_a alpha)` are Theodorsen's lift and
//! moment about the elastic axis for harmonic motion at reduced frequency
//! `k = w b / U`. The V-g method adds structural damping `K (1 + i g)` and
//! solves for `Z = (w_alpha / w)^2 (1 + i g)` at each `k`; flutter is the
//! lowest speed at which a branch's `g` crosses zero upwards. The p-k method
//! solves for `p = (b/U) lambda` at each speed, iterating `k = Im p`.

use super::theodorsen::theodorsen;
use crate::section::Section;
use num_complex::Complex64;

pub use super::points::{Deficiency, FlutterPoint, VgRoot};

/// Theodorsen's harmonic lift and moment coefficients
/// `[[L_xi, L_a], [M_xi, M_a]]` at reduced frequency `k` for an elastic axis
/// `a` semichords aft of mid-chord (lift up, plunge down, moment nose-up).
pub fn aerodynamic_coefficients(k: f64, a: f64) -> [[Complex64; 2]; 2] {
    coefficients_with(k, a, theodorsen(k))
}

/// The lift-deficiency function of R. T. Jones's approximation of Wagner's
/// function, `C(k) = 1/2 + sum_i A_i beta_i / (i k + beta_i)` (the
/// frequency response of [`crate::aero::indicial`]'s circulatory lift).
pub fn jones_lift_deficiency(k: f64) -> Complex64 {
    use crate::aero::indicial::{JONES_AMPLITUDES as A, JONES_EXPONENTS as B};
    let ik = Complex64::new(0.0, k);
    Complex64::new(1.0 - A[0] - A[1], 0.0) + A[0] * B[0] / (ik + B[0]) + A[1] * B[1] / (ik + B[1])
}

/// [`aerodynamic_coefficients`] with the lift-deficiency value `c` in place
/// of Theodorsen's `C(k)`.
fn coefficients_with(k: f64, a: f64, c: Complex64) -> [[Complex64; 2]; 2] {
    let i = Complex64::i();
    let l_xi = -1.0 + 2.0 * i * c / k;
    let l_a = a + i / k + 2.0 * c / (k * k) + 2.0 * i * c * (0.5 - a) / k;
    let m_xi = -a + (a + 0.5) * 2.0 * i * c / k;
    let m_a = (0.125 + a * a) - i * (0.5 - a) / k
        + (a + 0.5) * (2.0 * c / (k * k) + 2.0 * i * c * (0.5 - a) / k);
    [[l_xi, l_a], [m_xi, m_a]]
}

/// `(mu, wbar, r_a, x_a)` of the section and its Theodorsen coefficients at `k`.
type GroupsAndAero = (f64, f64, f64, f64, [[Complex64; 2]; 2]);

fn groups_and_aero(section: &Section, k: f64, deficiency: Deficiency) -> GroupsAndAero {
    (
        section.mass_ratio,
        section.frequency_ratio,
        section.radius_of_gyration,
        section.cg_offset,
        coefficients_with(k, section.elastic_axis, deficiency(k)),
    )
}

/// The two roots of the V-g determinant at reduced frequency `k`
/// (`None` for a root with non-positive `Re Z`).
pub fn vg_roots(section: &Section, k: f64) -> [Option<VgRoot>; 2] {
    vg_roots_with(section, k, theodorsen)
}

/// [`vg_roots`] with the lift-deficiency function `deficiency`.
pub fn vg_roots_with(section: &Section, k: f64, deficiency: Deficiency) -> [Option<VgRoot>; 2] {
    let (mu, wbar, ra, xa, [[l_xi, l_a], [m_xi, m_a]]) = groups_and_aero(section, k, deficiency);
    // The plunge row's inertia and stiffness are the whole heave mass's.
    let r = section.heave_mass_ratio;
    let (b1, b2) = (r * mu * wbar * wbar, mu * ra * ra);
    let a11 = -r * mu + l_xi;
    let a12 = -mu * xa + l_a;
    let a21 = -mu * xa - m_xi;
    let a22 = -mu * ra * ra - m_a;
    // det(A + Z B) = b1 b2 Z^2 + (a11 b2 + a22 b1) Z + (a11 a22 - a12 a21)
    let qa = Complex64::new(b1 * b2, 0.0);
    let qb = a11 * b2 + a22 * b1;
    let qc = a11 * a22 - a12 * a21;
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    let roots = [(-qb + disc) / (2.0 * qa), (-qb - disc) / (2.0 * qa)];
    roots.map(|z| {
        (z.re > 0.0).then(|| VgRoot {
            reduced_velocity: 1.0 / (k * z.re.sqrt()),
            damping: z.im / z.re,
            frequency: 1.0 / z.re.sqrt(),
        })
    })
}

/// Flutter by the V-g method: scans `k` downwards from 3 (speed upwards),
/// follows both branches, and refines the first upward zero crossing of `g`
/// by bisection in `k` to `1e-12`. `None` if no branch crosses for
/// `k >= 0.01`.
pub fn vg_flutter(section: &Section) -> Option<FlutterPoint> {
    vg_flutter_with(section, theodorsen)
}

/// [`vg_flutter`] with the lift-deficiency function `deficiency` (e.g.
/// [`jones_lift_deficiency`]: the flutter point of the Wagner model). A
/// section with a flap has the three-degree determinant's
/// ([`super::flap::vg_flutter3_with`]).
pub fn vg_flutter_with(section: &Section, deficiency: Deficiency) -> Option<FlutterPoint> {
    if section.flap.is_some() {
        return super::flap::vg_flutter3_with(section, deficiency);
    }
    let ks: Vec<f64> = (0..=3000)
        .map(|i| 3.0 * (0.01f64 / 3.0).powf(i as f64 / 3000.0))
        .collect();
    let mut prev: Option<[VgRoot; 2]> = None;
    let mut best: Option<FlutterPoint> = None;
    let mut prev_k = ks[0];
    for &k in &ks {
        let r = vg_roots_with(section, k, deficiency);
        let (Some(r0), Some(r1)) = (r[0], r[1]) else {
            prev = None;
            continue;
        };
        let mut cur = [r0, r1];
        if let Some(p) = prev {
            // Keep branch identity by continuity in frequency.
            let same = (cur[0].frequency - p[0].frequency).abs()
                + (cur[1].frequency - p[1].frequency).abs();
            let swapped = (cur[1].frequency - p[0].frequency).abs()
                + (cur[0].frequency - p[1].frequency).abs();
            if swapped < same {
                cur.swap(0, 1);
            }
            for b in 0..2 {
                if p[b].damping < 0.0 && cur[b].damping >= 0.0 {
                    let point = refine_vg(section, prev_k, k, p[b].frequency, deficiency);
                    if best.is_none_or(|f| point.reduced_velocity < f.reduced_velocity) {
                        best = Some(point);
                    }
                }
            }
            if best.is_some() {
                return best;
            }
        }
        prev = Some(cur);
        prev_k = k;
    }
    best
}

/// Bisection in `k` on the branch nearest in frequency to `frequency`.
fn refine_vg(
    section: &Section,
    k_hi: f64,
    k_lo: f64,
    frequency: f64,
    deficiency: Deficiency,
) -> FlutterPoint {
    let branch = |k: f64, f: f64| -> Option<VgRoot> {
        vg_roots_with(section, k, deficiency)
            .into_iter()
            .flatten()
            .min_by(|a, b| (a.frequency - f).abs().total_cmp(&(b.frequency - f).abs()))
    };
    // g < 0 at hi (lower speed), g >= 0 at lo.
    super::points::vg_crossing((k_hi, k_lo), frequency, (1e-13, 200), branch)
        .expect("root at the crossing")
}

/// One aeroelastic mode from the p-k method at a speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PkMode {
    /// Damping ratio `zeta = -Re p / |p|` (< 0: unstable).
    pub damping: f64,
    /// `w / w_alpha = V Im p`.
    pub frequency: f64,
    /// Converged reduced frequency `k = Im p`.
    pub reduced_frequency: f64,
}

/// The p-k method at reduced velocity `v`: for each of the two modes,
/// starting from the uncoupled natural frequencies, iterate
/// `k <- Im p(k)` to `1e-12`. Modes are returned in increasing frequency.
pub fn pk_modes(section: &Section, v: f64) -> [PkMode; 2] {
    let starts = [section.frequency_ratio.max(1e-3) / v, 1.0 / v].map(|k| Complex64::new(0.0, k));
    let mut modes = starts.map(|p0| pk_iterate(section, v, p0).0);
    modes.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    modes
}

/// The p-k modes along increasing speeds, each mode continued from its
/// root at the previous speed (so that branches are followed through
/// close approaches). `speeds` must increase.
pub fn pk_track(section: &Section, speeds: &[f64]) -> Vec<[PkMode; 2]> {
    let mut out = Vec::with_capacity(speeds.len());
    let mut previous: Option<([Complex64; 2], f64)> = None;
    for &v in speeds {
        // A root p = (b/U) lambda scales like 1/V at fixed lambda, so the
        // previous roots are rescaled to the new speed.
        let guesses = match previous {
            Some((r, v_prev)) => r.map(|p| p * (v_prev / v)),
            None => {
                [section.frequency_ratio.max(1e-3) / v, 1.0 / v].map(|k| Complex64::new(0.0, k))
            }
        };
        let solved = guesses.map(|g| pk_iterate(section, v, g));
        out.push(solved.map(|(m, _)| m));
        previous = Some((solved.map(|(_, p)| p), v));
    }
    out
}

/// Iterates one p-k mode from the root estimate `p0`: the aerodynamics are
/// frozen at `k = Im p`, the determinant's root nearest to the current
/// estimate is taken, until `k` changes by less than `1e-12`.
fn pk_iterate(section: &Section, v: f64, p0: Complex64) -> (PkMode, Complex64) {
    let mut p = p0;
    let mut k = p0.im.abs().max(1e-6);
    for _ in 0..500 {
        p = pk_root(section, v, k, p);
        let next = p.im.abs().max(1e-6);
        let done = (next - k).abs() < 1e-12;
        k = next;
        if done {
            break;
        }
    }
    let mode = PkMode {
        damping: -p.re / p.norm(),
        frequency: v * p.im,
        reduced_frequency: k,
    };
    (mode, p)
}

/// The root `p` (upper half plane) of the p-k determinant with the
/// aerodynamics frozen at `k`, nearest to `target`.
fn pk_root(section: &Section, v: f64, k: f64, target: Complex64) -> Complex64 {
    let (mu, wbar, ra, xa, [[l_xi, l_a], [m_xi, m_a]]) = groups_and_aero(section, k, theodorsen);
    let s = k * k / mu;
    let (q11, q12, q21, q22) = (s * l_xi, s * l_a, -s * m_xi, -s * m_a);
    // The plunge row's inertia and stiffness scale with the heave-mass
    // ratio R (1: the paper's section).
    let r = section.heave_mass_ratio;
    let k11 = r * wbar * wbar / (v * v) + q11;
    let k22 = ra * ra / (v * v) + q22;
    // det = P^2 (R r^2 - x^2) + P (k11 r^2 + R k22 - x (q12 + q21)) + (k11 k22 - q12 q21), P = p^2
    let qa = Complex64::new(r * ra * ra - xa * xa, 0.0);
    let qb = k11 * ra * ra + r * k22 - xa * (q12 + q21);
    let qc = k11 * k22 - q12 * q21;
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    [(-qb + disc) / (2.0 * qa), (-qb - disc) / (2.0 * qa)]
        .into_iter()
        .flat_map(|pp| {
            let r = pp.sqrt();
            [r, -r]
        })
        .filter(|p| p.im > 0.0)
        .min_by(|x, y| (x - target).norm().total_cmp(&(y - target).norm()))
        .unwrap_or(target)
}

/// Flutter by the p-k method: the lowest speed in `(0.05, 20)` (or up to
/// 1.5 times the V-g flutter speed, if that is higher) at which a
/// mode's damping crosses zero, found on a grid of 0.01 and refined by
/// bisection to `1e-10`.
pub fn pk_flutter(section: &Section) -> Option<FlutterPoint> {
    let unstable =
        |v: f64| -> Option<PkMode> { pk_modes(section, v).into_iter().find(|m| m.damping < 0.0) };
    // Up to V = 20, or beyond the V-g flutter speed of a heavy section.
    let limit = vg_flutter(section).map_or(20.0, |f| (1.5 * f.reduced_velocity).max(20.0));
    let mut lo = 0.05;
    let mut v = lo;
    while v < limit {
        v += 0.01;
        if unstable(v).is_some() {
            let mut hi = v;
            while hi - lo > 1e-10 {
                let mid = 0.5 * (lo + hi);
                if unstable(mid).is_some() {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let m = unstable(hi)?;
            return Some(FlutterPoint {
                reduced_velocity: hi,
                reduced_frequency: m.reduced_frequency,
                frequency: m.frequency,
            });
        }
        lo = v;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper: the classical V-g analysis of Table 1 gives
    /// V_F = 2.0907 at k = 0.388, flutter frequency 0.812 w_alpha.
    #[test]
    fn table1_flutter_by_vg_and_pk() {
        let s = Section::TABLE1;
        let vg = vg_flutter(&s).expect("flutter");
        eprintln!("V-g: {vg:?}");
        assert!((vg.reduced_velocity - 2.0907).abs() < 5e-4, "{vg:?}");
        assert!((vg.reduced_frequency - 0.388).abs() < 5e-4, "{vg:?}");
        assert!((vg.frequency - 0.812).abs() < 5e-4, "{vg:?}");
        let pk = pk_flutter(&s).expect("flutter");
        eprintln!("p-k: {pk:?}");
        // At neutral stability the p-k method solves the same equation.
        assert!(
            (pk.reduced_velocity - vg.reduced_velocity).abs() < 1e-6,
            "{pk:?}"
        );
        assert!((pk.frequency - vg.frequency).abs() < 1e-5, "{pk:?}");
    }

    #[test]
    fn without_air_the_modes_are_the_structural_ones() {
        // A very heavy section: the p-k frequencies tend to the coupled
        // in-vacuo frequencies of the 2x2 structural problem.
        let mut s = Section::TABLE1;
        s.mass_ratio = 1e9;
        let m = pk_modes(&s, 1.0);
        let (x, r2, w2) = (0.2f64, 0.25f64, 0.36f64);
        // det(K - w^2 M) = 0 with M = [[1, x], [x, r2]], K = diag(w2, r2)
        let (qa, qb, qc) = (r2 - x * x, -(w2 * r2 + r2), w2 * r2);
        let d = (qb * qb - 4.0 * qa * qc).sqrt();
        let lo = ((-qb - d) / (2.0 * qa)).sqrt();
        let hi = ((-qb + d) / (2.0 * qa)).sqrt();
        assert!(
            (m[0].frequency - lo).abs() < 1e-6 && (m[1].frequency - hi).abs() < 1e-6,
            "{m:?}"
        );
        assert!(m[0].damping.abs() < 1e-6 && m[1].damping.abs() < 1e-6);
    }
}
