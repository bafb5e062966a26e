//! The lattice's state in a checkpoint as the shooting changes it: the
//! section's state with its history kept consistent, the wake's cut, the
//! closure over a period.

use crate::aero::AeroState;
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
