//! Theodorsen's aerodynamics of the typical section with a trailing-edge
//! flap (NACA Report 496, 1935) and its three-degree flutter determinant
//! by the V-g method: the oracle of the flapped section.
//!
//! Coordinates as in [`super::flutter`]: plunge `xi = h / b` positive
//! **down**, pitch `alpha` nose-up about the elastic axis `a`, flap `beta`
//! about the hinge `c` (semichords from mid-chord) positive trailing edge
//! down. For harmonic motion at reduced frequency `k = w b / U` the lift
//! (up), the moment about the elastic axis (nose-up) and the hinge moment
//! (in the sense of `beta`) are
//!
//! ```text
//! L = pi rho b^3 w^2 (L_xi xi + L_a alpha + L_b beta)
//! M = pi rho b^4 w^2 (M_xi xi + M_a alpha + M_b beta)
//! H = pi rho b^4 w^2 (H_xi xi + H_a alpha + H_b beta)
//! ```
//!
//! with the coefficients of [`flap_coefficients`], Theodorsen's forces with
//! `d/dt = i w` and `U = w b / k`. The structure per `m b^2` has the mass
//! matrix `[[R, x_a, x_b], [x_a, r_a^2, r_b^2 + (c - a) x_b], [x_b, r_b^2 +
//! (c - a) x_b, r_b^2]]` (plunge down: the couplings positive) and the
//! stiffness `w_a^2 diag(R wbar^2, r_a^2, r_b^2 (w_b / w_a)^2)`; the V-g
//! method adds structural damping `K (1 + i g)` and solves for `Z = (w_a /
//! w)^2 (1 + i g)` at each `k`.

use super::points::{Deficiency, FlutterPoint, VgRoot, vg_crossing};
use super::theodorsen::theodorsen;
use crate::section::{Flap, Section};
use num_complex::Complex64;
use std::f64::consts::PI;

pub use super::tfunctions::t_functions;

/// The harmonic coefficients `[[L_xi, L_a, L_b], [M_xi, M_a, M_b], [H_xi,
/// H_a, H_b]]` (see the module) at reduced frequency `k`, elastic axis `a`,
/// hinge `c`, with the lift-deficiency value `cf` (Theodorsen's `C(k)`).
pub fn flap_coefficients(k: f64, a: f64, c: f64, cf: Complex64) -> [[Complex64; 3]; 3] {
    let i = Complex64::i();
    let t = t_functions(c, a);
    // Theodorsen's circulatory term Q / (b w), per unit coordinate.
    let q = [
        i,
        1.0 / k + i * (0.5 - a),
        Complex64::new(t[10] / (PI * k), 0.0) + i * t[11] / (2.0 * PI),
    ];
    let lift_circ = q.map(|qj| 2.0 * cf * qj / k);
    let l = [
        -1.0 + lift_circ[0],
        a + i / k + lift_circ[1],
        -i * t[4] / (PI * k) + t[1] / PI + lift_circ[2],
    ];
    let moment_circ = lift_circ.map(|v| (a + 0.5) * v);
    let m = [
        -a + moment_circ[0],
        (0.125 + a * a) - i * (0.5 - a) / k + moment_circ[1],
        -(t[4] + t[10]) / (PI * k * k)
            - i * (t[1] - t[8] - (c - a) * t[4] + 0.5 * t[11]) / (PI * k)
            - (t[7] + (c - a) * t[1]) / PI
            + moment_circ[2],
    ];
    let hinge_circ = q.map(|qj| -t[12] * cf * qj / (PI * k));
    let h = [
        -t[1] / PI + hinge_circ[0],
        i * (2.0 * t[9] + t[1] - (a - 0.5) * t[4]) / (PI * k) + 2.0 * t[13] / PI + hinge_circ[1],
        -(t[5] - t[4] * t[10]) / (PI * PI * k * k) + i * t[4] * t[11] / (2.0 * PI * PI * k)
            - t[3] / (PI * PI)
            + hinge_circ[2],
    ];
    [l, m, h]
}

/// The flapped section's structure and aerodynamics at `k` (Theodorsen's
/// coordinates, per `m b^2`): the mass matrix, the aerodynamic matrix
/// (rows: lift, minus the moment, minus the hinge moment; per `pi rho b^4
/// w^2`), and the diagonal stiffness over `w_alpha^2`.
type Parts = ([[f64; 3]; 3], [[Complex64; 3]; 3], [f64; 3]);

fn parts(section: &Section, flap: &Flap, k: f64, deficiency: Deficiency) -> Parts {
    let (a, c) = (section.elastic_axis, flap.hinge);
    let [l, m, h] = flap_coefficients(k, a, c, deficiency(k));
    let (xa, ra2, r) = (
        section.cg_offset,
        section.radius_of_gyration.powi(2),
        section.heave_mass_ratio,
    );
    let (xb, rb2) = (flap.static_unbalance, flap.radius_of_gyration.powi(2));
    let ab = rb2 + (c - a) * xb;
    let mass = [[r, xa, xb], [xa, ra2, ab], [xb, ab, rb2]];
    let aero = [l, m.map(|v| -v), h.map(|v| -v)];
    let wbar = section.frequency_ratio;
    let stiffness = [r * wbar * wbar, ra2, rb2 * flap.frequency_ratio.powi(2)];
    (mass, aero, stiffness)
}

/// The matrices `A` and `B` of the V-g problem `det(A + Z B) = 0` of the
/// flapped `section` at `k`.
fn vg_matrices(
    section: &Section,
    flap: &Flap,
    k: f64,
    deficiency: Deficiency,
) -> ([[Complex64; 3]; 3], [f64; 3]) {
    let mu = section.mass_ratio;
    let (mass, aero, stiffness) = parts(section, flap, k, deficiency);
    let mut am = [[Complex64::new(0.0, 0.0); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            am[i][j] = -mu * mass[i][j] + aero[i][j];
        }
    }
    (am, stiffness.map(|s| mu * s))
}

/// One mode of the three-degree p-k method at a speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PkMode3 {
    /// Damping ratio `-Re p / |p|` (< 0: unstable).
    pub damping: f64,
    /// `w / w_alpha = V Im p`.
    pub frequency: f64,
}

/// The three p-k modes of the flapped `section` at reduced velocity `v`
/// with viscous damping ratios `zeta` (plunge, pitch, flap; the forces
/// `2 zeta_i w_i` times each coordinate's own inertia), started from the
/// coupled frequencies in vacuo: for each, the aerodynamics frozen at `k =
/// Im p`, the root of `det(p^2 M + p C / V + K / V^2 + (k^2 / mu) A(k))` by
/// Newton's method, `k` iterated to 1e-12.
pub fn pk_modes3(
    section: &Section,
    v: f64,
    zeta: [f64; 3],
    deficiency: Deficiency,
) -> [PkMode3; 3] {
    let flap = section.flap.expect("a section with a flap");
    let vacuum = crate::structure::lagrange::vacuum_frequencies(section);
    let (mass, _, stiffness) = parts(section, &flap, 1.0, deficiency);
    let wbar = section.frequency_ratio;
    let natural = [wbar, 1.0, flap.frequency_ratio];
    let damping: [f64; 3] = std::array::from_fn(|i| 2.0 * zeta[i] * natural[i] * mass[i][i]);
    let mu = section.mass_ratio;
    let det = |p: Complex64, k: f64| {
        let (_, aero, _) = parts(section, &flap, k, deficiency);
        let mut m = [[Complex64::new(0.0, 0.0); 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] = p * p * mass[i][j] + k * k / mu * aero[i][j];
            }
            m[i][i] += p * damping[i] / v + stiffness[i] / (v * v);
        }
        determinant(&m)
    };
    std::array::from_fn(|j| {
        let w = vacuum.get(j).copied().unwrap_or(1.0).max(1e-3);
        let mut p = Complex64::new(0.0, w / v);
        let mut k = p.im.abs().max(1e-6);
        for _ in 0..200 {
            for _ in 0..50 {
                let h = 1e-7 * p.norm().max(1e-6);
                let f = det(p, k);
                let df = (det(p + h, k) - det(p - h, k)) / (2.0 * h);
                let step = f / df;
                p -= step;
                if step.norm() < 1e-14 * p.norm().max(1e-12) {
                    break;
                }
            }
            let next = p.im.abs().max(1e-6);
            let done = (next - k).abs() < 1e-12;
            k = next;
            if done {
                break;
            }
        }
        PkMode3 {
            damping: -p.re / p.norm(),
            frequency: v * p.im,
        }
    })
}

/// Flutter of the flapped `section` by the three-degree p-k method with
/// damping ratios `zeta`: the lowest speed in `(lo, hi)` at which a mode's
/// damping ratio is negative, on steps of `step`, refined by bisection to
/// 1e-10.
pub fn pk_flutter3(
    section: &Section,
    zeta: [f64; 3],
    deficiency: Deficiency,
    (lo, hi, step): (f64, f64, f64),
) -> Option<FlutterPoint> {
    let unstable = |v: f64| {
        pk_modes3(section, v, zeta, deficiency)
            .into_iter()
            .find(|m| m.damping < 0.0 && m.frequency > 1e-3)
    };
    let v = crate::numerics::first_onset((lo, hi, step), 1e-10, |v| unstable(v).is_some())?;
    let m = unstable(v)?;
    Some(FlutterPoint {
        reduced_velocity: v,
        reduced_frequency: m.frequency / v,
        frequency: m.frequency,
    })
}

/// The determinant of a complex 3 x 3 matrix.
pub fn determinant(m: &[[Complex64; 3]; 3]) -> Complex64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// `det(A + Z B)` of the flapped section at `k` (for checks).
pub fn vg_determinant(section: &Section, k: f64, z: Complex64) -> Complex64 {
    let flap = section.flap.expect("a section with a flap");
    let (a, b) = vg_matrices(section, &flap, k, theodorsen);
    let mut m = a;
    for (i, row) in m.iter_mut().enumerate() {
        row[i] += z * b[i];
    }
    determinant(&m)
}

/// The three roots of the V-g determinant of the flapped `section` at `k`
/// (`None` for a root with non-positive `Re Z`), in no particular order.
pub fn vg_roots3(section: &Section, k: f64, deficiency: Deficiency) -> [Option<VgRoot>; 3] {
    let flap = section.flap.expect("a section with a flap");
    let (a, b) = vg_matrices(section, &flap, k, deficiency);
    // Z are the eigenvalues of -B^-1 A: the roots of its characteristic
    // polynomial l^3 - t l^2 + s l - d.
    let mut n = [[Complex64::new(0.0, 0.0); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            n[i][j] = -a[i][j] / b[i];
        }
    }
    let trace = n[0][0] + n[1][1] + n[2][2];
    let minors = n[0][0] * n[1][1] - n[0][1] * n[1][0] + n[0][0] * n[2][2] - n[0][2] * n[2][0]
        + n[1][1] * n[2][2]
        - n[1][2] * n[2][1];
    let det = determinant(&n);
    cubic_roots([-trace, minors, -det]).map(|z| {
        (z.re > 0.0).then(|| VgRoot {
            reduced_velocity: 1.0 / (k * z.re.sqrt()),
            damping: z.im / z.re,
            frequency: 1.0 / z.re.sqrt(),
        })
    })
}

/// The roots of `z^3 + p[0] z^2 + p[1] z + p[2]` by the Durand-Kerner
/// iteration, polished by Newton's method.
fn cubic_roots(p: [Complex64; 3]) -> [Complex64; 3] {
    let f = |z: Complex64| ((z + p[0]) * z + p[1]) * z + p[2];
    let df = |z: Complex64| (3.0 * z + 2.0 * p[0]) * z + p[1];
    let scale = 1.0 + p.iter().map(|c| c.norm()).fold(0.0, f64::max);
    let seed = Complex64::new(0.4, 0.9);
    let mut z = [seed, seed * seed, seed * seed * seed].map(|s| s * scale);
    for _ in 0..500 {
        let mut moved = 0.0f64;
        for i in 0..3 {
            let mut den = Complex64::new(1.0, 0.0);
            for j in 0..3 {
                if j != i {
                    den *= z[i] - z[j];
                }
            }
            let step = f(z[i]) / den;
            z[i] -= step;
            moved = moved.max(step.norm() / scale);
        }
        if moved < 1e-15 {
            break;
        }
    }
    z.map(|mut r| {
        for _ in 0..3 {
            let d = df(r);
            if d.norm() > 0.0 {
                r -= f(r) / d;
            }
        }
        r
    })
}

/// Flutter of the flapped `section` by the V-g method with Theodorsen's
/// `C(k)`: `k` scanned downwards from 3 (speed upwards), the three
/// branches followed by continuity in frequency, the first upward zero
/// crossing of `g` refined by bisection in `k` to 1e-12. `None` if no
/// branch crosses for `k >= 0.005`.
pub fn vg_flutter3(section: &Section) -> Option<FlutterPoint> {
    vg_flutter3_with(section, theodorsen)
}

/// [`vg_flutter3`] with the lift-deficiency function `deficiency`.
pub fn vg_flutter3_with(section: &Section, deficiency: Deficiency) -> Option<FlutterPoint> {
    let steps = 4000;
    let ks: Vec<f64> = (0..=steps)
        .map(|i| 3.0 * (0.005f64 / 3.0).powf(i as f64 / steps as f64))
        .collect();
    let branch = |k: f64, f: f64| -> Option<VgRoot> {
        vg_roots3(section, k, deficiency)
            .into_iter()
            .flatten()
            .min_by(|x, y| (x.frequency - f).abs().total_cmp(&(y.frequency - f).abs()))
    };
    // Each branch followed by continuity in frequency; a root with Re Z <=
    // 0 (no oscillation at that k) ends its branch, and the others go on.
    let mut prev: Vec<(f64, VgRoot)> = Vec::new();
    for &k in &ks {
        let roots: Vec<VgRoot> = vg_roots3(section, k, deficiency)
            .into_iter()
            .flatten()
            .collect();
        let mut taken = [false; 3];
        let mut next = Vec::new();
        for &(pk, p) in &prev {
            let Some((j, cur)) =
                roots
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| !taken[*j])
                    .min_by(|x, y| {
                        (x.1.frequency - p.frequency)
                            .abs()
                            .total_cmp(&(y.1.frequency - p.frequency).abs())
                    })
            else {
                continue;
            };
            taken[j] = true;
            if p.damping < 0.0 && cur.damping >= 0.0 {
                return vg_crossing((pk, k), p.frequency, (1e-12, 200), branch);
            }
            next.push((k, *cur));
        }
        if prev.is_empty() {
            next = roots.iter().map(|r| (k, *r)).collect();
        }
        prev = next;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flapped(frequency_ratio: f64) -> Section {
        Section {
            flap: Some(Flap {
                hinge: 0.5,
                frequency_ratio,
                static_unbalance: 0.0125,
                radius_of_gyration: 0.0625f64.sqrt(),
                preset_angle: 0.0,
                motion: crate::section::FlapMotion::Free,
            }),
            ..Section::TABLE1
        }
    }

    /// At low frequency the flap's lift and moment are thin-aerofoil
    /// theory's steady derivatives: `L_b k^2 pi / 2 -> T_10` and `M_b`
    /// likewise to `(a + 1/2) T_10 - (T_4 + T_10) / 2`.
    #[test]
    fn the_quasi_steady_limit_is_thin_aerofoil_theory() {
        let (a, c) = (-0.4, 0.5);
        let k = 1e-5;
        let [l, m, _] = flap_coefficients(k, a, c, Complex64::new(1.0, 0.0));
        let t = t_functions(c, a);
        // Lift per (1/2 rho U^2 2b) = 2 pi k^2 L / 2 ... = pi k^2 L.
        let dcl = PI * k * k * l[2].re;
        let dcm = 0.5 * PI * k * k * m[2].re;
        assert!((dcl - 2.0 * t[10]).abs() < 1e-6, "{dcl}");
        let s = (1.0 - c * c).sqrt();
        let cm = -0.5 * s * (1.0 + c) + (a + 0.5) * (c.acos() + s);
        assert!((dcm - cm).abs() < 1e-6, "{dcm} {cm}");
    }

    /// A flap held by a very stiff spring leaves the two-degree section:
    /// its flutter point is the pitch-plunge section's.
    #[test]
    fn a_stiff_flap_gives_the_pitch_plunge_flutter_point() {
        let two = super::super::flutter::vg_flutter(&Section::TABLE1).unwrap();
        let three = vg_flutter3(&flapped(300.0)).unwrap();
        assert!(
            (three.reduced_velocity - two.reduced_velocity).abs() < 2e-3 * two.reduced_velocity,
            "{three:?} {two:?}"
        );
        assert!(
            (three.frequency - two.frequency).abs() < 2e-3,
            "{three:?} {two:?}"
        );
    }

    /// Undamped, the three-degree p-k method flutters where the V-g method
    /// does (the same equation at neutral stability, solved two ways).
    #[test]
    fn pk_and_vg_agree_without_damping() {
        for ratio in [1.5, 3.0] {
            let s = flapped(ratio);
            let vg = vg_flutter3(&s).unwrap();
            let v = vg.reduced_velocity;
            let pk = pk_flutter3(&s, [0.0; 3], theodorsen, (0.5 * v, 2.0 * v, 0.01 * v)).unwrap();
            assert!(
                (pk.reduced_velocity / v - 1.0).abs() < 1e-6,
                "{pk:?} {vg:?}"
            );
            assert!((pk.frequency - vg.frequency).abs() < 1e-5, "{pk:?} {vg:?}");
        }
    }

    /// The flutter point is a root of the determinant, evaluated directly
    /// (neutral: `Z` real).
    #[test]
    fn the_flutter_point_is_a_root_of_the_determinant() {
        for ratio in [1.5, 3.0] {
            let s = flapped(ratio);
            let f = vg_flutter3(&s).unwrap();
            let z = Complex64::new(1.0 / (f.frequency * f.frequency), 0.0);
            let d = vg_determinant(&s, f.reduced_frequency, z);
            let scale = vg_determinant(&s, f.reduced_frequency, 1.1 * z).norm();
            assert!(d.norm() < 1e-7 * scale, "{ratio}: {d} against {scale}");
        }
    }
}
