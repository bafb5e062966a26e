//! The lattice's state in a checkpoint as the shooting changes it: the
//! section's state with its history kept consistent, the wake's cut, the
//! closure over a period.

use crate::aero::AeroState;
use crate::aero::lattice::amalgamate::Sums;
use crate::coupling::{ALPHA, ALPHA_DOT, H, H_DOT};
use crate::simulation::Checkpoint;

/// `x` with its section at `u`'s `(h, alpha, h')` and `alpha' = 0`.
pub(super) fn with_section(x: &Checkpoint, u: &[f64; 5]) -> Checkpoint {
    let mut y = x.clone();
    set_section(&mut y, |s| {
        s[H] = u[0];
        s[ALPHA] = u[1];
        s[H_DOT] = u[2];
        s[ALPHA_DOT] = 0.0;
    });
    y
}

/// Keeps the newest `keep` vortices of the wake, the others' circulation
/// added to the removed total.
pub(super) fn cut_wake(a: &mut AeroState, keep: usize) {
    let w = &mut a.wake;
    let n = w.len();
    if n <= keep {
        return;
    }
    let drop = n - keep;
    a.removed_circulation += w.gamma[..drop].iter().sum::<f64>();
    w.x.drain(..drop);
    w.y.drain(..drop);
    w.gamma.drain(..drop);
    if !w.origin.is_empty() {
        w.origin.drain(..drop);
    }
}

/// Makes the frozen far wake periodic: every vortex older than one period
/// and its free ages (`steps + free` vortices) becomes the copy of the one
/// a period younger, carried `shift` element lengths downstream (where the
/// orbit closes, the period's map does exactly this to the frozen wake);
/// the change of circulation goes to the removed total, so Kelvin's
/// theorem holds as before.
pub(super) fn repeat_far_wake(a: &mut AeroState, steps: usize, free: usize, shift: f64) {
    let w = &mut a.wake;
    let n = w.len();
    let young = steps + free;
    if n <= young {
        return;
    }
    let before: f64 = w.gamma[..n - young].iter().sum();
    // Newest first, so that each source is already final.
    for k in (0..n - young).rev() {
        w.x[k] = w.x[k + steps] + shift;
        w.y[k] = w.y[k + steps];
        w.gamma[k] = w.gamma[k + steps];
    }
    let after: f64 = w.gamma[..n - young].iter().sum();
    a.removed_circulation += before - after;
}

/// Puts in front of the wake (the oldest end) its periodic continuation
/// beyond the vortices kept: `periods` more copies of the oldest period
/// (its `steps` vortices), each merged into one vortex per sign at its
/// circulation's centroid (the circulation and its first moments kept, as
/// the far-wake amalgamation does) and carried `shift` farther
/// downstream per copy. Without it the cut leaves an error that decays only
/// as one over the kept length; the copies' circulation is taken from the
/// removed total, so Kelvin's theorem holds as before.
pub(super) fn continue_far_wake(a: &mut AeroState, steps: usize, periods: usize, shift: f64) {
    let w = &mut a.wake;
    if periods == 0 || w.len() < steps {
        return;
    }
    let mut merged = Vec::with_capacity(2);
    for positive in [true, false] {
        let mut sums = Sums::ZERO;
        for k in 0..steps {
            if (w.gamma[k] >= 0.0) == positive {
                sums.add(w.x[k], w.y[k], w.gamma[k]);
            }
        }
        merged.extend(sums.merged());
    }
    let count = periods * merged.len();
    let mut x = Vec::with_capacity(count + w.len());
    let mut y = Vec::with_capacity(count + w.len());
    let mut gamma = Vec::with_capacity(count + w.len());
    let mut added = 0.0;
    for copy in (1..=periods).rev() {
        for &(mx, my, g) in &merged {
            x.push(mx + copy as f64 * shift);
            y.push(my);
            gamma.push(g);
            added += g;
        }
    }
    x.extend_from_slice(&w.x);
    y.extend_from_slice(&w.y);
    gamma.extend_from_slice(&w.gamma);
    (w.x, w.y, w.gamma) = (x, y, gamma);
    a.removed_circulation -= added;
}

/// The section's state of a free checkpoint (its integrator's newest value).
pub(super) fn section(x: &Checkpoint) -> [f64; 4] {
    let y = &x.integrator.as_ref().expect("a free response").y[0];
    [y[0], y[1], y[2], y[3]]
}

/// Changes the section's state of `x` by `change`, shifting Hamming's back
/// values, the derivatives' kinematic rows, the last predictor and
/// corrector, the record and the model's pose alike (a consistent history).
pub(super) fn set_section(x: &mut Checkpoint, change: impl Fn(&mut [f64; 4])) {
    let old = section(x);
    let mut new = old;
    change(&mut new);
    let d: Vec<f64> = (0..4).map(|k| new[k] - old[k]).collect();
    let h = x.integrator.as_mut().expect("a free response");
    for y in &mut h.y {
        for k in 0..4 {
            y[k] += d[k];
        }
    }
    for f in &mut h.f {
        f[H] += d[H_DOT];
        f[ALPHA] += d[ALPHA_DOT];
    }
    if let Some((p, c)) = h.last_pc.as_mut() {
        for k in 0..4 {
            p[k] += d[k];
            c[k] += d[k];
        }
    }
    let r = &mut x.current;
    r.h += d[H];
    r.alpha += d[ALPHA];
    r.h_dot += d[H_DOT];
    r.alpha_dot += d[ALPHA_DOT];
    if let Some(a) = x.aero.as_mut() {
        a.pose.h += d[H];
        a.pose.theta += d[ALPHA];
        a.pose.h_dot += d[H_DOT];
        a.pose.alpha_dot += d[ALPHA_DOT];
    }
}

/// The closure of the section's state over one period: `(h, alpha, h',
/// alpha')` at the end less the start's (`alpha' = 0` there).
pub(super) fn residual(start: &Checkpoint, end: &Checkpoint) -> [f64; 4] {
    let (a, b) = (section(start), section(end));
    [b[0] - a[0], b[1] - a[1], b[2] - a[2], b[3]]
}

/// Scales of the section's components: the orbit's state magnitudes,
/// floored.
pub(super) fn section_scale(x: &Checkpoint) -> [f64; 4] {
    let s = section(x);
    let a = s[ALPHA].abs().max(1e-3);
    let h = s[H].abs().max(a);
    [h, a, (s[H_DOT].abs()).max(1e-2 * h), 1.0]
}

/// Adds `s (b - a)` to every number of `x` that the next period depends
/// on (the integrator's values, the wake, the circulations, the pose and
/// the trailing edge), `a` and `b` two states of `x`'s shape; returns
/// whether the shapes matched (nothing is changed otherwise).
pub(super) fn add_difference(x: &mut Checkpoint, a: &Checkpoint, b: &Checkpoint, s: f64) -> bool {
    fn add(x: &mut [f64], a: &[f64], b: &[f64], s: f64) {
        for ((x, a), b) in x.iter_mut().zip(a).zip(b) {
            *x += s * (b - a);
        }
    }
    let (Some(hx), Some(ha), Some(hb)) = (&x.integrator, &a.integrator, &b.integrator) else {
        return false;
    };
    let (Some(fx), Some(fa), Some(fb)) = (&x.aero, &a.aero, &b.aero) else {
        return false;
    };
    let same = |p: &[Vec<f64>], q: &[Vec<f64>], r: &[Vec<f64>]| {
        p.len() == q.len()
            && p.len() == r.len()
            && p.iter()
                .zip(q)
                .zip(r)
                .all(|((p, q), r)| p.len() == q.len() && p.len() == r.len())
    };
    let wakes = [fx.wake.len(), fa.wake.len(), fb.wake.len()];
    if !same(&hx.y, &ha.y, &hb.y)
        || !same(&hx.f, &ha.f, &hb.f)
        || wakes.iter().any(|&n| n != wakes[0])
        || fa.bound_circulation.len() != fx.bound_circulation.len()
        || fa.previous_bound_circulation.len() != fx.previous_bound_circulation.len()
        || fb.previous_bound_circulation.len() != fx.previous_bound_circulation.len()
    {
        return false;
    }
    let h = x.integrator.as_mut().expect("checked");
    for (k, y) in h.y.iter_mut().enumerate() {
        add(y, &ha.y[k], &hb.y[k], s);
    }
    for (k, f) in h.f.iter_mut().enumerate() {
        add(f, &ha.f[k], &hb.f[k], s);
    }
    if let (Some((p, c)), Some((pa, ca)), Some((pb, cb))) =
        (h.last_pc.as_mut(), &ha.last_pc, &hb.last_pc)
    {
        add(p, pa, pb, s);
        add(c, ca, cb, s);
    }
    let f = x.aero.as_mut().expect("checked");
    add(&mut f.wake.x, &fa.wake.x, &fb.wake.x, s);
    add(&mut f.wake.y, &fa.wake.y, &fb.wake.y, s);
    add(&mut f.wake.gamma, &fa.wake.gamma, &fb.wake.gamma, s);
    add(
        &mut f.bound_circulation,
        &fa.bound_circulation,
        &fb.bound_circulation,
        s,
    );
    add(
        &mut f.previous_bound_circulation,
        &fa.previous_bound_circulation,
        &fb.previous_bound_circulation,
        s,
    );
    f.trailing_edge.0 += s * (fb.trailing_edge.0 - fa.trailing_edge.0);
    f.trailing_edge.1 += s * (fb.trailing_edge.1 - fa.trailing_edge.1);
    f.pose.h += s * (fb.pose.h - fa.pose.h);
    f.pose.theta += s * (fb.pose.theta - fa.pose.theta);
    f.pose.h_dot += s * (fb.pose.h_dot - fa.pose.h_dot);
    f.pose.alpha_dot += s * (fb.pose.alpha_dot - fa.pose.alpha_dot);
    f.removed_circulation += s * (fb.removed_circulation - fa.removed_circulation);
    let r = &mut x.current;
    r.h += s * (b.current.h - a.current.h);
    r.alpha += s * (b.current.alpha - a.current.alpha);
    r.h_dot += s * (b.current.h_dot - a.current.h_dot);
    r.alpha_dot += s * (b.current.alpha_dot - a.current.alpha_dot);
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::lattice::{Pose, Wake};

    /// A state whose wake holds `n` vortices a unit apart, circulations
    /// alternating in sign and growing.
    fn state(n: usize) -> AeroState {
        let mut wake = Wake::default();
        for k in 0..n {
            let g = if k % 2 == 0 { 1.0 } else { -0.5 } * (1.0 + k as f64 / n as f64);
            wake.push(100.0 - k as f64, 0.1 * k as f64, g);
        }
        AeroState {
            wake,
            bound_circulation: vec![0.3; 4],
            previous_bound_circulation: vec![0.3; 4],
            trailing_edge: (0.0, 0.0),
            pose: Pose::default(),
            removed_circulation: -0.7,
            leading_edge_shed: [0.0; 2],
        }
    }

    fn total(a: &AeroState) -> f64 {
        a.wake.total_circulation() + a.removed_circulation
    }

    /// The repeated far wake copies the vortex a period younger a
    /// wavelength on, leaves the young ones alone, and keeps Kelvin's total.
    #[test]
    fn repeated_far_wake_copies_a_period_on_and_keeps_the_total() {
        let (steps, free, shift) = (4, 2, 8.0);
        let mut a = state(15);
        let before = a.clone();
        repeat_far_wake(&mut a, steps, free, shift);
        let young = steps + free;
        let n = a.wake.len();
        assert_eq!(a.wake.x[n - young..], before.wake.x[n - young..]);
        for k in 0..n - young {
            assert_eq!(a.wake.x[k], a.wake.x[k + steps] + shift);
            assert_eq!(a.wake.gamma[k], a.wake.gamma[k + steps]);
        }
        assert!((total(&a) - total(&before)).abs() < 1e-12);
    }

    /// The continuation adds one vortex per sign and copy at the oldest
    /// end, with the oldest period's circulation of each sign and its
    /// centroid a wavelength farther per copy, and keeps Kelvin's total.
    #[test]
    fn continuation_merges_each_copy_by_sign_and_keeps_the_total() {
        let (steps, periods, shift) = (4, 3, 8.0);
        let mut a = state(12);
        let before = a.clone();
        continue_far_wake(&mut a, steps, periods, shift);
        assert_eq!(a.wake.len(), before.wake.len() + 2 * periods);
        assert_eq!(a.wake.x[2 * periods..], before.wake.x[..]);
        let oldest = &before.wake;
        let sum = |positive: bool| -> (f64, f64) {
            let (mut g, mut gx) = (0.0, 0.0);
            for k in 0..steps {
                if (oldest.gamma[k] > 0.0) == positive {
                    g += oldest.gamma[k];
                    gx += oldest.gamma[k].abs() * oldest.x[k];
                }
            }
            (g, gx / g.abs())
        };
        let ((gp, xp), (gm, xm)) = (sum(true), sum(false));
        // The nearest copy is the last pair put in front.
        let near = 2 * periods - 2;
        assert!((a.wake.gamma[near] - gp).abs() < 1e-12);
        assert!((a.wake.x[near] - (xp + shift)).abs() < 1e-12);
        assert!((a.wake.gamma[near + 1] - gm).abs() < 1e-12);
        assert!((a.wake.x[near + 1] - (xm + shift)).abs() < 1e-12);
        assert!((a.wake.x[0] - (xp + periods as f64 * shift)).abs() < 1e-12);
        assert!((total(&a) - total(&before)).abs() < 1e-12);
    }
}
