//! Frequency responses of the linear model: the steady harmonic response
//! of the same discrete step map that [`super::eigen`] takes the
//! eigenvalues of, to a harmonic vertical gust (the section free, or held
//! as a fixed plate) or to a prescribed harmonic pitch or plunge (the
//! structure held).
//!
//! A harmonic input `exp(i w t)` makes every quantity of step `n` a
//! multiple of `lambda^n`, `lambda = exp(i w dtau)`. A gust `w = W exp(i w
//! (t - x))` (the field of [`crate::aero::gust`], `x` from the leading
//! edge's position at rest) enters each evaluation of step `n + 1` through
//! the same six functionals as the wake, `Phi_g lambda^(n+1)` with `Phi_g =
//! sum_targets weights exp(-i w x)` (the control points' values averaged
//! over an element, as in the time domain). With the section free, the
//! step map `q' = A q + B phi` and the shed circulation give
//!
//! ```text
//!   T(lambda) [Q; G] = -lambda [B Phi_g; d . Phi_g]
//! ```
//!
//! with `T` the characteristic matrix. Held, the state is the five
//! circulation sums alone and the prescribed motion `x = X lambda^(n+1)`
//! enters each evaluation directly: a 6 x 6 system. Responses are per unit
//! input (gust `W / U`, pitch in radians, plunge in semichords), the loads'
//! phase referred to the input at the same step (for the gust: at the
//! leading edge).

use super::eigen::{Characteristic, lu_solve};
use super::model::{FUNCTIONALS, LinearModel, SUMS, X};
use num_complex::Complex64;

/// What drives the response.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Input {
    /// A harmonic vertical gust, per unit `W / U` at the leading edge.
    Gust,
    /// A prescribed harmonic pitch about the elastic axis, per radian (the
    /// structure held).
    Pitch,
    /// A prescribed harmonic plunge, per semichord (the structure held).
    Plunge,
    /// A prescribed harmonic flap deflection, per radian (the section
    /// held; a model with a flap coordinate,
    /// [`super::LinearModel::with_flap_coordinate`]; without one, no
    /// response).
    Flap,
}

/// The complex amplitudes of one harmonic response, per unit input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// Reduced frequency `k = w b / U`.
    pub reduced_frequency: f64,
    /// Lift coefficient `Cl = L / (rho U^2 b)`.
    pub cl: Complex64,
    /// Moment coefficient about the elastic axis `Cm = M / (2 rho U^2 b^2)`.
    pub cm: Complex64,
    /// Plunge `h / b` (0 when held or prescribed).
    pub h_over_b: Complex64,
    /// Pitch, radians (0 when held or prescribed).
    pub alpha: Complex64,
    /// Hinge-moment coefficient `Ch = H / (2 rho U^2 b^2)` (0 without a
    /// flap).
    pub ch: Complex64,
}

/// The gust's functionals `Phi_g` at wavenumber `omega` (radians per
/// element length).
fn gust_functionals(model: &LinearModel, omega: f64) -> [Complex64; FUNCTIONALS] {
    let half = 0.5 * omega;
    let average = if half > 0.0 { half.sin() / half } else { 1.0 };
    let mut out = [Complex64::new(0.0, 0.0); FUNCTIONALS];
    for t in &model.gust {
        let phase = Complex64::from_polar(if t.averaged { average } else { 1.0 }, -omega * t.x);
        for k in 0..FUNCTIONALS {
            out[k] += phase * t.weights[k];
        }
    }
    out
}

fn dot(a: &[Complex64], b: &[f64]) -> Complex64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The harmonic response of `model` at reduced frequency `k` to `input`,
/// the section free (`held = false`, a gust only) or held.
pub fn response(model: &LinearModel, input: Input, held: bool, k: f64) -> Response {
    if held || input != Input::Gust {
        held_response(model, input, k)
    } else {
        free_gust_response(model, k)
    }
}

/// `omega` (radians per `tau`) and `lambda` of reduced frequency `k`.
fn frequency(model: &LinearModel, k: f64) -> (f64, Complex64) {
    let omega = 2.0 * k / model.elements as f64;
    (omega, Complex64::from_polar(1.0, omega * model.time_step))
}

/// The lift's perturbation from the normal force's and the pitch's:
/// `Cl = Cn cos(theta)`.
fn lift(model: &LinearModel, cn: Complex64, alpha: Complex64) -> Complex64 {
    let (s, c) = model.steady.pose.theta.sin_cos();
    cn * c - model.steady.cn * s * alpha
}

fn free_gust_response(model: &LinearModel, k: f64) -> Response {
    let (omega, lambda) = frequency(model, k);
    let ch = Characteristic::new(model);
    let m = ch.matrices();
    let n = m.n;
    let dim = ch.dim();
    let phi_g = gust_functionals(model, omega);
    let mut t = ch.matrix(lambda);
    let mut rhs = vec![Complex64::new(0.0, 0.0); dim];
    for i in 0..n {
        rhs[i] = -lambda * dot(&phi_g, &m.b[i * FUNCTIONALS..(i + 1) * FUNCTIONALS]);
    }
    rhs[n] = -lambda * dot(&phi_g, &m.d);
    let sol = lu_solve(&mut t, dim, &rhs);
    let (q, shed) = (&sol[..n], sol[n]);
    // Loads of step n + 1: linear in the state of step n and the
    // functionals of step n + 1.
    let phi_w = ch.wake_functionals(lambda);
    let phi: Vec<Complex64> = (0..FUNCTIONALS)
        .map(|j| phi_w[j] * shed + lambda * phi_g[j])
        .collect();
    let mut loads = [Complex64::new(0.0, 0.0); 2];
    for (j, qj) in q.iter().enumerate() {
        let mut unit = vec![0.0; n];
        unit[j] = 1.0;
        let e = model.step(3, &unit, &[0.0; FUNCTIONALS]).1;
        loads[0] += e.loads[0] * qj;
        loads[1] += e.loads[1] * qj;
    }
    for (j, pj) in phi.iter().enumerate() {
        let mut unit = [0.0; FUNCTIONALS];
        unit[j] = 1.0;
        let e = model.step(3, &vec![0.0; n], &unit).1;
        loads[0] += e.loads[0] * pj;
        loads[1] += e.loads[1] * pj;
    }
    // Referred to the gust at the leading edge at step n + 1; the motion
    // of step n to the gust of step n.
    let alpha = q[1];
    Response {
        reduced_frequency: k,
        cl: lift(model, loads[0], lambda * alpha) / lambda,
        cm: loads[1] / lambda,
        h_over_b: q[0] * 2.0 / model.elements as f64,
        alpha,
        ch: Complex64::new(0.0, 0.0),
    }
}

fn held_response(model: &LinearModel, input: Input, k: f64) -> Response {
    let (omega, lambda) = frequency(model, k);
    let b = 0.5 * model.elements as f64;
    let i = Complex64::i();
    let zero = Complex64::new(0.0, 0.0);
    let one = Complex64::new(1.0, 0.0);
    // The prescribed motion x = X lambda^(n+1): (h, alpha, h_dot,
    // alpha_dot), and with a flap (beta, beta_dot).
    let nx = model.structural_states().min(X);
    let mut xs = [zero; X];
    match input {
        Input::Gust => {}
        Input::Pitch => (xs[1], xs[3]) = (one, i * omega),
        Input::Plunge => (xs[0], xs[2]) = (Complex64::new(b, 0.0), i * omega * b),
        // A model without a flap coordinate has no flap to drive: no
        // response (its slot 4 is a harvester's voltage, if anything).
        Input::Flap if model.has_flap() => (xs[4], xs[5]) = (one, i * omega),
        Input::Flap => {}
    }
    let phi_g = if input == Input::Gust {
        gust_functionals(model, omega)
    } else {
        [zero; FUNCTIONALS]
    };
    // One held evaluation, linear in (g, x, phi): its new sums, shed
    // circulation and loads, by unit inputs; `ns` sums (5, or 7 with a
    // flap).
    let ns = model.sums_len();
    let eval = |g: [f64; SUMS], x: [f64; X], phi: [f64; FUNCTIONALS]| {
        let e = model.evaluate_all(&x, &g, &phi);
        (
            model.next_sums(&e, &g),
            e.shed,
            [e.loads[0], e.loads[1], e.hinge_moment],
        )
    };
    type Row = ([f64; SUMS], f64, [f64; 3]);
    let by_g: Vec<Row> = (0..ns)
        .map(|j| {
            let mut g = [0.0; SUMS];
            g[j] = 1.0;
            eval(g, [0.0; X], [0.0; FUNCTIONALS])
        })
        .collect();
    let by_x: Vec<Row> = (0..nx)
        .map(|j| {
            let mut x = [0.0; X];
            x[j] = 1.0;
            eval([0.0; SUMS], x, [0.0; FUNCTIONALS])
        })
        .collect();
    let by_phi: Vec<Row> = (0..FUNCTIONALS)
        .map(|j| {
            let mut p = [0.0; FUNCTIONALS];
            p[j] = 1.0;
            eval([0.0; SUMS], [0.0; X], p)
        })
        .collect();
    let phi_w = Characteristic::new(model).wake_functionals(lambda);
    // Unknowns (G_0..G_{ns-1}, Gamma): lambda G = Mg G + Mphi (Phi_w Gamma
    // + lambda Phi_g) + lambda Mx X, and the same row for the shed.
    let dim = ns + 1;
    let mut t = vec![zero; dim * dim];
    let mut rhs = vec![zero; dim];
    for r in 0..dim {
        let pick = |row: &Row| if r < ns { row.0[r] } else { row.1 };
        for (j, row) in by_g.iter().enumerate() {
            t[r * dim + j] = Complex64::new(pick(row), 0.0);
        }
        t[r * dim + ns] = (0..FUNCTIONALS).map(|j| phi_w[j] * pick(&by_phi[j])).sum();
        t[r * dim + r] -= lambda;
        let forced: Complex64 = (0..nx).map(|j| xs[j] * pick(&by_x[j])).sum::<Complex64>()
            + (0..FUNCTIONALS)
                .map(|j| phi_g[j] * pick(&by_phi[j]))
                .sum::<Complex64>();
        rhs[r] = -lambda * forced;
    }
    let sol = lu_solve(&mut t, dim, &rhs);
    let mut loads = [zero; 3];
    for c in 0..3 {
        let from_g: Complex64 = (0..ns).map(|j| sol[j] * by_g[j].2[c]).sum();
        let from_wake: Complex64 = (0..FUNCTIONALS)
            .map(|j| phi_w[j] * sol[ns] * by_phi[j].2[c])
            .sum();
        let from_x: Complex64 = (0..nx).map(|j| xs[j] * by_x[j].2[c]).sum();
        let from_gust: Complex64 = (0..FUNCTIONALS).map(|j| phi_g[j] * by_phi[j].2[c]).sum();
        // Step n + 1's loads over lambda^(n + 1).
        loads[c] = (from_g + from_wake) / lambda + from_x + from_gust;
    }
    Response {
        reduced_frequency: k,
        cl: lift(model, loads[0], xs[1]),
        cm: loads[1],
        h_over_b: zero,
        alpha: zero,
        ch: loads[2],
    }
}
