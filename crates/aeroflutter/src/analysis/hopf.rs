//! The character of the Hopf bifurcation, from continuation sweeps.

/// Equation (20) of the paper: with limit-cycle amplitudes `a1`, `a2` at
/// speeds `v1`, `v2` just above a supercritical Hopf bifurcation (where
/// `a^2` grows linearly with `V`), the bifurcation speed is
/// `V_F = (a2^2 V1 - a1^2 V2) / (a2^2 - a1^2)`.
pub fn onset_from_two_amplitudes(v1: f64, a1: f64, v2: f64, a2: f64) -> f64 {
    let (s1, s2) = (a1 * a1, a2 * a2);
    (s2 * v1 - s1 * v2) / (s2 - s1)
}

/// Supercritical or subcritical.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HopfCharacter {
    /// Amplitudes grow continuously from zero; no hysteresis.
    Supercritical,
    /// The cycle appears with a finite amplitude, or survives below the
    /// onset on the way down (hysteresis).
    Subcritical,
    /// Not enough points on either side of the onset to tell.
    Undetermined,
}

/// Classification from the up and down sweeps, each `(V, amplitude)` of
/// settled points only, with amplitudes below `rest` meaning "at rest".
///
/// - Hysteresis (at some V the down sweep oscillates with at least a tenth
///   of its largest amplitude while the up sweep is at rest) means
///   subcritical.
/// - Otherwise the first three oscillating points of the up sweep (or of
///   the down sweep alone) are fitted with `a^2 = c (V - V0)`: a
///   supercritical cycle grows from zero, so `c > 0` and the extrapolated
///   onset `V0` is not below the last speed found at rest (to half a grid
///   step); a cycle that would already have existed where the system rested
///   appeared by a jump: subcritical.
pub fn classify(up: &[(f64, f64)], down: &[(f64, f64)], rest: f64) -> HopfCharacter {
    let down_max = down.iter().fold(0.0f64, |m, p| m.max(p.1));
    for &(v, a_up) in up {
        if a_up <= rest
            && let Some(&(_, a_down)) = down.iter().find(|(vd, _)| (vd - v).abs() < 1e-9)
            && a_down > (10.0 * rest).max(0.1 * down_max)
        {
            return HopfCharacter::Subcritical;
        }
    }
    let mut branch: Vec<(f64, f64)> = if up.is_empty() {
        down.to_vec()
    } else {
        up.to_vec()
    };
    branch.sort_by(|p, q| p.0.total_cmp(&q.0));
    let Some(first) = branch.iter().position(|&(_, a)| a > rest) else {
        return HopfCharacter::Undetermined;
    };
    let resting: Vec<f64> = branch[..first]
        .iter()
        .filter(|p| p.1 <= rest)
        .map(|p| p.0)
        .collect();
    let Some(&last_rest) = resting.last() else {
        return HopfCharacter::Undetermined;
    };
    let osc: Vec<(f64, f64)> = branch[first..]
        .iter()
        .copied()
        .filter(|p| p.1 > rest)
        .take(3)
        .collect();
    if osc.len() < 3 {
        return HopfCharacter::Undetermined;
    }
    // Least squares of a^2 against V.
    let n = osc.len() as f64;
    let (mv, ma) = osc
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p.0 / n, y + p.1 * p.1 / n));
    let (sxy, sxx) = osc.iter().fold((0.0, 0.0), |(a, b), p| {
        (
            a + (p.0 - mv) * (p.1 * p.1 - ma),
            b + (p.0 - mv) * (p.0 - mv),
        )
    });
    let c = sxy / sxx;
    let onset = mv - ma / c;
    let step = osc[0].0 - last_rest;
    if c > 0.0 && onset >= last_rest - 0.5 * step {
        HopfCharacter::Supercritical
    } else {
        HopfCharacter::Subcritical
    }
}

/// The onset estimate of equation (20) from the two smallest oscillating
/// amplitudes of a branch (`None` with fewer than two).
pub fn onset_from_branch(branch: &[(f64, f64)], rest: f64) -> Option<f64> {
    let mut osc: Vec<(f64, f64)> = branch.iter().copied().filter(|&(_, a)| a > rest).collect();
    osc.sort_by(|p, q| p.1.total_cmp(&q.1));
    match osc.as_slice() {
        [(v1, a1), (v2, a2), ..] => Some(onset_from_two_amplitudes(*v1, *a1, *v2, *a2)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::lco::tests::NormalForm;
    use crate::analysis::lco::{SettleOptions, continuation};

    fn sweep(mut nf: NormalForm, speeds: &[f64]) -> Vec<(f64, f64)> {
        let opts = SettleOptions {
            tolerance: 1e-5,
            max_cycles: 400,
            ..SettleOptions::default()
        };
        continuation(&mut nf, speeds, &opts, true, &mut |_| {})
            .unwrap()
            .into_iter()
            .filter(|p| p.cycle.settled)
            .map(|p| {
                (
                    p.parameter,
                    if p.cycle.at_rest {
                        0.0
                    } else {
                        p.cycle.measures[1].amplitude
                    },
                )
            })
            .collect()
    }

    #[test]
    fn equation_20_is_exact_for_a_square_root_law() {
        let a = |v: f64| (v - 2.0f64).sqrt();
        assert!((onset_from_two_amplitudes(2.05, a(2.05), 2.1, a(2.1)) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn supercritical_normal_form_is_classified_and_its_onset_recovered() {
        let speeds: Vec<f64> = (0..=12).map(|i| 1.94 + 0.02 * i as f64).collect();
        let up = sweep(NormalForm::supercritical(), &speeds);
        let mut rev = speeds.clone();
        rev.reverse();
        let down = sweep(NormalForm::supercritical(), &rev);
        for &(v, a) in &up {
            let exact = if v > 2.0 { (v - 2.0).sqrt() } else { 0.0 };
            // Close to the onset the approach to the cycle is slow (rate mu).
            if (v - 2.0).abs() > 0.015 {
                assert!(
                    (a - exact).abs() < 2e-3 * exact.max(1.0),
                    "V = {v}: {a} vs {exact}"
                );
            }
        }
        assert_eq!(classify(&up, &down, 1e-4), HopfCharacter::Supercritical);
        let onset = onset_from_branch(&up, 1e-4).unwrap();
        assert!((onset - 2.0).abs() < 5e-3, "onset {onset}");
    }

    #[test]
    fn subcritical_normal_form_shows_hysteresis() {
        // r' = r (mu + r^2 - r^4): rest loses stability at mu = 0; the large
        // cycle exists down to mu = -1/4.
        let speeds: Vec<f64> = (0..=10).map(|i| 1.8 + 0.04 * i as f64).collect();
        let up = sweep(NormalForm::subcritical(), &speeds);
        let mut rev = speeds.clone();
        rev.reverse();
        let down = sweep(NormalForm::subcritical(), &rev);
        let at = |b: &[(f64, f64)], v: f64| b.iter().find(|p| (p.0 - v).abs() < 1e-9).unwrap().1;
        assert!(
            at(&up, 1.88) < 1e-4 && at(&down, 1.88) > 0.9,
            "{up:?} {down:?}"
        );
        assert_eq!(classify(&up, &down, 1e-4), HopfCharacter::Subcritical);
    }
}
