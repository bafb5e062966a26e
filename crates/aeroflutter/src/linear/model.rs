//! The linearised discrete model: one time step of `simulate` (Hamming's
//! predictor-corrector with the corrector converged, the vortex-lattice
//! solve at each evaluation, the shedding rule and the loads), linearised
//! about the steady state of [`super::reference`].
//!
//! Because the reference wake carries no circulation, perturbations of the
//! wake's positions enter the velocities only at second order: to first
//! order the perturbation wake is a shift register of shed circulations
//! `gamma_k` (`k` steps old) sitting at the reference tracer positions
//! `Z_k`. Their influence on a step enters only through six weighted sums
//! of the velocities they induce on the plate (the functionals `phi`
//! below), so the state of one step is small whatever the element count:
//!
//! * the integrator's back values `y[n..n-3]` and `f[n..n-2]` of the
//!   section's `(h, alpha, h_dot, alpha_dot)` and, with a harvester, its
//!   voltage (28 numbers, or 35),
//! * three sums of the bound circulations of the last step, which is all
//!   the next step needs of them (Kelvin's theorem and the `dG/dtau` term of
//!   the loads): `sum G_j`, `sum (Nel - j) G_j`, `sum c_j G_j`, with
//!   `c_j = sum_{i >= j} (x_ea - x_i)`; and the last two of the step
//!   before (used only by [`crate::aero::lattice::LoadScheme::SecondOrder`]).
//!
//! One step is then `q' = A q + B phi`, shed circulation `c . q + d . phi`,
//! with `phi = sum_k gamma_k phi_k`.
//!
//! **A free flap** ([`LinearModel::with_flap_coordinate`]) adds the flap's
//! deflection `beta` and its rate to the section's states (`(h, alpha,
//! h_dot, alpha_dot, beta, beta_dot)`), the hinge moment's two circulation
//! sums to the functionals (`phi_6`, `phi_7`) and the newest of them, and
//! the one before, to the state. It is linearised about the unloaded
//! equilibrium only (no preset angle, no flap preset: the plate straight
//! and carrying no circulation), where the flap's deflection enters the
//! normal wash of its own elements, `-cos(theta) beta - (x_i - x_hinge)
//! beta_dot`, and the loads only through the circulation (the steady loads
//! that a deflected element's normal would turn are zero). The structure's
//! rows are Lagrange's ([`crate::structure::lagrange`]) differentiated
//! about that equilibrium.

use super::reference::SteadyState;
use crate::aero::lattice::{CirculationSolver, VortexKernel};
use crate::case::Case;
use flap::{FlapTerms, flap_functionals};
use setup::{
    explicit_wake, far_targets, gust_targets, shed_columns, steady_state, wake_functionals,
};

mod flap;
mod options;
mod setup;
mod structure;

pub use options::{LinearOptions, MAX_MODE_WAKE_LENGTH, Terms};
use structure::structural_jacobian;

/// Size of the small state `q` of one step without a harvester: 28
/// integrator values and 5 circulation sums ([`LinearModel::state_len`]:
/// 40 with one, 49 with a flap).
pub const STATE: usize = 33;
/// Structural states at most: `(h, alpha, h_dot, alpha_dot)` and the
/// harvester's voltage, or with a flap `(h, alpha, h_dot, alpha_dot, beta,
/// beta_dot)`.
pub const X: usize = 6;
/// Number of wake functionals `phi` (the last two, the hinge moment's,
/// are zero without a flap).
pub const FUNCTIONALS: usize = 8;
/// Circulation sums carried in the state at most (5, or 7 with a flap).
pub const SUMS: usize = 7;

/// Why a linear model could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LinearError {
    /// The section has no static equilibrium at this speed.
    #[error(
        "no static equilibrium at V = {speed} and preset angle {preset_angle_deg} deg \
         (static divergence, or no plunge stiffness under a load)"
    )]
    NoEquilibrium {
        /// Reduced velocity.
        speed: f64,
        /// Preset angle, degrees.
        preset_angle_deg: f64,
    },
    /// The section has a flap where the caller takes the pitch-plunge
    /// section's two coordinates only (the frequency responses and the
    /// linear time response).
    #[error(
        "flap.hinge: this linear analysis has the pitch-plunge section's two coordinates only \
         (the flap's eigenvalues are `flutter --method eigen`'s; its responses run in the time \
         domain, `simulate`)"
    )]
    Flap,
    /// The flap is linearised about the unloaded equilibrium only.
    #[error(
        "{key}: the linearised vortex lattice takes a free flap about the unloaded equilibrium \
         only ({reason}); a loaded or driven flap runs in the time domain (`simulate`) and in \
         the Wagner model's linearisation (`aero.model = \"wagner\"`)"
    )]
    FlapEquilibrium {
        /// The case key that leaves the unloaded equilibrium.
        key: &'static str,
        /// What it must be.
        reason: &'static str,
    },
}

/// Whether [`LinearModel::with_flap_coordinate`] takes `case`'s flap (any
/// case without one is taken): the flap free, and the equilibrium unloaded
/// (no preset angle, no flap preset) and without a harvester. The error
/// names the key that leaves that.
pub fn flap_coordinate_allowed(case: &Case) -> Result<(), LinearError> {
    let Some(flap) = case.section.flap else {
        return Ok(());
    };
    let refuse = |key, reason| Err(LinearError::FlapEquilibrium { key, reason });
    if case.preset_angle != 0.0 {
        return refuse("flow.preset_angle_deg", "a preset angle of 0");
    }
    if flap.preset_angle != 0.0 {
        return refuse("flap.preset_deg", "a flap preset of 0");
    }
    if flap.motion != crate::section::FlapMotion::Free {
        return refuse("flap.motion", "a free flap, flap.motion = \"free\"");
    }
    if case.harvester.states() > 0 {
        return refuse("harvester.dof", "no harvester, harvester.dof = \"none\"");
    }
    Ok(())
}

/// A target point of the far-wake sum: position and the direction of the
/// velocity component wanted there, as `i (ex + i ey) / (2 pi)`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FarTarget {
    pub z: num_complex::Complex64,
    pub direction: num_complex::Complex64,
    /// Its weight in each functional.
    pub weights: [f64; FUNCTIONALS],
}

/// A point where a vertical gust enters the linear evaluation
/// ([`crate::linear::frequency`]): its ground abscissa and its weight in
/// each functional per unit gust velocity there.
#[derive(Debug, Clone, Copy)]
pub(crate) struct GustTarget {
    pub x: f64,
    pub weights: [f64; FUNCTIONALS],
    /// Whether the gust is averaged over one element about the point (the
    /// control points, as the time domain has it).
    pub averaged: bool,
}

/// The linearised model at one speed.
#[derive(Debug, Clone)]
pub struct LinearModel {
    /// Number of elements.
    pub elements: usize,
    /// Time step `dtau`.
    pub time_step: f64,
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// Pitch natural frequency in units of `U / l`.
    pub pitch_frequency: f64,
    /// The reference state.
    pub steady: SteadyState,
    /// Tracer positions `Z_k` of the explicit wake, newest first.
    pub wake_x: Vec<f64>,
    /// Ordinates of the tracers.
    pub wake_y: Vec<f64>,
    /// `phi_k`: the functionals of a unit vortex at `Z_k`.
    pub(crate) phi: Vec<[f64; FUNCTIONALS]>,
    /// Far-wake targets (empty without the far-wake correction).
    pub(crate) far: Vec<FarTarget>,
    /// Where the far wake starts (the last tracer) and its spacing.
    pub(crate) far_start: num_complex::Complex64,
    /// Where a vertical gust enters the evaluation.
    pub(crate) gust: Vec<GustTarget>,
    // Scalars of the linear evaluation.
    coef: Coefficients,
    second_order: bool,
    /// Structural Jacobian rows of `h''` and `alpha''` with respect to
    /// `(h, alpha, h_dot, alpha_dot, Cn, Cm, v)`.
    jac: [[f64; 7]; 2],
    /// The harvester's voltage rate `dv/dtau` per `(h_dot, alpha_dot, v)`.
    circuit: [f64; 3],
    /// Structural states: 4, or 5 with a harvester (its voltage).
    ns: usize,
    /// `dF/dx` of [`LinearModel::trial_jacobian`], computed once.
    trial: [[f64; X]; X],
    /// The flap's terms (`None`: the pitch-plunge section).
    flap: Option<FlapTerms>,
}

/// The scalars that one linear evaluation needs (see [`LinearModel::evaluate`]).
#[derive(Debug, Clone, Copy, Default)]
struct Coefficients {
    n: f64,
    ct: f64,
    st: f64,
    // w = 1^T A^{-1}: sums over 1, the arms d, and the shed column b.
    w: [f64; 3],
    // v2 = (Nel - j)^T A^{-1}, v3 = c^T A^{-1}, vm = arm^T A^{-1}: [sum, .d, .b].
    v2: [f64; 3],
    v3: [f64; 3],
    vm: [f64; 3],
    // Steady-circulation sums: sum G0, G0 . S, sum arm G0, (arm G0) . S.
    g0: [f64; 4],
}

/// Output of one linear evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Derivative of the state `(h, alpha, h_dot, alpha_dot, v)` (`v`
    /// the harvester's voltage; its rate 0 without one), or with a flap of
    /// `(h, alpha, h_dot, alpha_dot, beta, beta_dot)`.
    pub derivative: [f64; X],
    /// The three circulation sums of this evaluation.
    pub sums: [f64; 3],
    /// Shed circulation.
    pub shed: f64,
    /// Load perturbations `(Cn, Cm)`.
    pub loads: [f64; 2],
    /// Hinge moment perturbation `Ch` (0 without a flap).
    pub hinge_moment: f64,
    /// The hinge moment's potential sum of this evaluation (0 without a
    /// flap).
    pub hinge_sum: f64,
}

impl LinearModel {
    /// The linear model of `case` (section, preset angle, discretisation;
    /// its `reduced_velocity` is replaced by `speed`).
    pub fn new(case: &Case, speed: f64, options: &LinearOptions) -> Result<Self, LinearError> {
        if case.section.flap.is_some() {
            return Err(LinearError::Flap);
        }
        Self::build(case, speed, options)
    }

    /// [`Self::new`], with a free flap as the third coordinate (see the
    /// module docs): refused, naming the key, where the equilibrium is
    /// loaded (a preset angle or flap preset), the flap is not free, or a
    /// harvester adds its voltage.
    pub fn with_flap_coordinate(
        case: &Case,
        speed: f64,
        options: &LinearOptions,
    ) -> Result<Self, LinearError> {
        flap_coordinate_allowed(case)?;
        Self::build(case, speed, options)
    }

    fn build(case: &Case, speed: f64, options: &LinearOptions) -> Result<Self, LinearError> {
        let n = case.aero.elements;
        let dt = case.aero.time_step;
        let terms = options.terms;
        let plate = case.plate();
        let solver = CirculationSolver::new(n);
        let steady = steady_state(case, speed, terms, &solver, &plate)?;
        let theta = steady.pose.theta;
        let kernel: VortexKernel = case.aero.core;
        let nf = n as f64;
        let (wake_x, wake_y) = explicit_wake(case, options, &steady, &plate, &kernel);
        let pose = steady.pose;
        let (nx, ny) = crate::aero::lattice::Plate::normal(&pose);
        let (tx, ty) = crate::aero::lattice::Plate::tangent(&pose);
        let cps: Vec<(f64, f64)> = plate
            .control_x
            .iter()
            .map(|&x| plate.position(&pose, x))
            .collect();
        let bvs: Vec<(f64, f64)> = plate
            .vortex_x
            .iter()
            .map(|&x| plate.position(&pose, x))
            .collect();
        let ((sx, sy), b, s_col) = shed_columns(case, terms, &plate, &pose, (&cps, &bvs), &kernel);
        let arm: Vec<f64> = plate
            .vortex_x
            .iter()
            .map(|x| plate.elastic_axis_x - x)
            .collect();
        let d: Vec<f64> = plate
            .control_x
            .iter()
            .map(|x| x - plate.elastic_axis_x)
            .collect();
        // The loads' potential jump: at the element's end (the paper) or
        // averaged over the element (the second-order scheme).
        let second_order = case.aero.load_scheme == crate::aero::lattice::LoadScheme::SecondOrder;
        let off = if second_order { 0.5 } else { 0.0 };
        let weights2: Vec<f64> = (0..n).map(|j| (n - j) as f64 - off).collect();
        let mut cum = vec![0.0; n];
        let mut acc = 0.0;
        for j in (0..n).rev() {
            acc += arm[j];
            cum[j] = acc - off * arm[j];
        }
        let w = solver.functional(&vec![1.0; n]);
        let v2 = solver.functional(&weights2);
        let v3 = solver.functional(&cum);
        let vm = solver.functional(&arm);
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let triple = |v: &[f64]| [v.iter().sum::<f64>(), dot(v, &d), dot(v, &b)];
        let g0 = if terms.steady_circulation_loads {
            steady.bound_circulation.clone()
        } else {
            vec![0.0; n]
        };
        let arm_g0: Vec<f64> = arm.iter().zip(&g0).map(|(a, g)| a * g).collect();
        let (ct, st) = if terms.aero_trig {
            (theta.cos(), theta.sin())
        } else {
            (1.0, 0.0)
        };
        let coef = Coefficients {
            n: nf,
            ct,
            st,
            w: triple(&w),
            v2: triple(&v2),
            v3: triple(&v3),
            vm: triple(&vm),
            g0: [
                g0.iter().sum(),
                dot(&g0, &s_col),
                arm_g0.iter().sum(),
                dot(&arm_g0, &s_col),
            ],
        };
        let flap_setup = plate
            .has_flap()
            .then(|| flap_functionals(&plate, off, &solver));
        // Each wake vortex's functionals: the normal wash's at 0-3 (and the
        // hinge's at 6, 7), the tangential flow's at 4, 5.
        let mut wn_weights = vec![(0, &w), (1, &v2), (2, &v3), (3, &vm)];
        if let Some((vh1, vh2)) = &flap_setup {
            wn_weights.extend([(6, vh1), (7, vh2)]);
        }
        let wt_weights = [(4, &g0), (5, &arm_g0)];
        let phi = wake_functionals(
            (&wake_x, &wake_y),
            (&cps, &bvs),
            &kernel,
            ((nx, ny), (tx, ty)),
            (&wn_weights, &wt_weights),
        );
        let far_start = match (wake_x.last(), wake_y.last()) {
            (Some(&x), Some(&y)) => num_complex::Complex64::new(x, y),
            _ => num_complex::Complex64::new(sx, sy),
        };
        let far = if options.far_wake {
            far_targets(&cps, &bvs, (nx, ny), (tx, ty), &wn_weights, &wt_weights)
        } else {
            Vec::new()
        };
        let gust = gust_targets(&cps, &bvs, (nx, ny), (tx, ty), &wn_weights, &wt_weights);
        let structure = case.structure(speed);
        let jac = structural_jacobian(&structure, &steady, terms.structural_trig);
        let flap = flap_setup.map(|(vh1, vh2)| {
            let hinge = [triple(&vh1), triple(&vh2)];
            FlapTerms::new(&plate, [&w, &v2, &v3, &vm, &vh1, &vh2], hinge, &structure)
        });
        let w_alpha = 2.0 / (nf * speed);
        let hv = case.harvester;
        let rate = |h_dot: f64, alpha_dot: f64, v: f64| {
            hv.voltage_rate(v, h_dot, alpha_dot, 2.0 / nf, speed)
        };
        let circuit = [
            rate(1.0, 0.0, 0.0),
            rate(0.0, 1.0, 0.0),
            rate(0.0, 0.0, 1.0),
        ];
        Ok(Self {
            elements: n,
            time_step: dt,
            reduced_velocity: speed,
            pitch_frequency: w_alpha,
            steady,
            wake_x,
            wake_y,
            phi,
            far,
            far_start,
            gust,
            coef,
            second_order,
            jac,
            circuit,
            ns: 4 + hv.states() + if flap.is_some() { 2 } else { 0 },
            trial: [[0.0; X]; X],
            flap,
        }
        .with_trial_jacobian())
    }

    /// Fills the trial Jacobian from the finished evaluation coefficients.
    fn with_trial_jacobian(mut self) -> Self {
        for k in 0..self.ns {
            let mut e = [0.0; X];
            e[k] = 1.0;
            let col = self.evaluate(&e, &[0.0; 5], &[0.0; FUNCTIONALS]).derivative;
            for i in 0..self.ns {
                self.trial[i][k] = col[i];
            }
        }
        self
    }

    /// Structural states: 4 `(h, alpha, h_dot, alpha_dot)`, or 5 with the
    /// harvester's voltage.
    pub fn structural_states(&self) -> usize {
        self.ns
    }

    /// Size of the small state `q` of one step: seven back values of the
    /// structural states and five circulation sums ([`STATE`] without a
    /// harvester).
    pub fn state_len(&self) -> usize {
        7 * self.ns + self.sums_len()
    }

    /// The circulation sums carried in the state: 5, or 7 with a flap.
    pub(crate) fn sums_len(&self) -> usize {
        if self.flap.is_some() { SUMS } else { 5 }
    }

    /// The circulation sums a step passes on, from its evaluation `e` and
    /// the sums `g` it started from: the three new ones, the last two of
    /// the step before and, with a flap, the hinge's new one and last one.
    pub(crate) fn next_sums(&self, e: &Evaluation, g: &[f64; SUMS]) -> [f64; SUMS] {
        let [a, b, c] = e.sums;
        if self.flap.is_some() {
            [a, b, c, g[1], g[2], e.hinge_sum, g[5]]
        } else {
            [a, b, c, g[1], g[2], 0.0, 0.0]
        }
    }

    /// Whether the model has a flap coordinate.
    pub fn has_flap(&self) -> bool {
        self.flap.is_some()
    }

    /// The number of explicit wake vortices.
    pub fn wake_len(&self) -> usize {
        self.phi.len()
    }

    /// The wake functionals of a unit vortex `k + 1` steps old.
    pub fn functionals(&self, k: usize) -> [f64; FUNCTIONALS] {
        self.phi[k]
    }

    /// One linear evaluation at the trial perturbation `x = (h, alpha,
    /// h_dot, alpha_dot, v)` (`v` the harvester's voltage, unused
    /// without one), with the circulation sums `g` of the last step
    /// (and the last two of the step before) and the wake functionals `phi`.
    ///
    /// With `d_i` the arm of control point `i` from the elastic axis:
    ///
    /// ```text
    /// normal wash to cancel   r_i  = -cos(theta) alpha + cos(theta) h_dot - d_i alpha_dot - wn_i
    /// Kelvin                  sum G + G_w = g_1
    /// tangential flow         dq_j = -sin(theta) alpha + sin(theta) h_dot + wt_j + G_w S_j
    /// pressure jump           cos(theta) G_j + G0_j dq_j + d/dtau sum_{k <= j} G_k
    /// ```
    pub fn evaluate(&self, x: &[f64; X], g: &[f64; 5], phi: &[f64; FUNCTIONALS]) -> Evaluation {
        let mut all = [0.0; SUMS];
        all[..5].copy_from_slice(g);
        self.evaluate_all(x, &all, phi)
    }

    /// [`Self::evaluate`] with every circulation sum of the state (with a
    /// flap, the hinge's potential sum of the last step and of the step
    /// before at 5 and 6).
    pub(crate) fn evaluate_all(
        &self,
        x: &[f64; X],
        g: &[f64; SUMS],
        phi: &[f64; FUNCTIONALS],
    ) -> Evaluation {
        if let Some(flap) = &self.flap {
            return self.evaluate_flap(flap, x, g, phi);
        }
        let c = &self.coef;
        let [_, alpha, h_dot, alpha_dot, ..] = *x;
        let base = -c.ct * alpha + c.ct * h_dot;
        // v . r for a functional v with [sum v, v . d, v . b].
        let vr = |v: &[f64; 3], wake: f64| base * v[0] - alpha_dot * v[1] - wake;
        let wr = vr(&c.w, phi[0]);
        let shed = (g[0] - wr) / (1.0 - c.w[2]);
        let sum_g = g[0] - shed;
        let s2 = vr(&c.v2, phi[1]) - shed * c.v2[2];
        let s3 = vr(&c.v3, phi[2]) - shed * c.v3[2];
        let sm = vr(&c.vm, phi[3]) - shed * c.vm[2];
        let dq = -c.st * alpha + c.st * h_dot;
        let g0_dq = c.g0[0] * dq + phi[4] + shed * c.g0[1];
        let arm_g0_dq = c.g0[2] * dq + phi[5] + shed * c.g0[3];
        let (rate2, rate3) = (self.rate(s2, g[1], g[3]), self.rate(s3, g[2], g[4]));
        let force = c.ct * sum_g + g0_dq + rate2;
        let moment = c.ct * sm + arm_g0_dq + rate3;
        let cn = force / (0.5 * c.n);
        let cm = moment / (0.5 * c.n * c.n);
        let charged = self.ns > 4;
        let acc = |row: &[f64; 7]| {
            let a = row[0] * x[0]
                + row[1] * x[1]
                + row[2] * x[2]
                + row[3] * x[3]
                + row[4] * cn
                + row[5] * cm;
            if charged { a + row[6] * x[4] } else { a }
        };
        Evaluation {
            derivative: [
                h_dot,
                alpha_dot,
                acc(&self.jac[0]),
                acc(&self.jac[1]),
                self.voltage_rate(x),
                0.0,
            ],
            sums: [sum_g, s2, s3],
            shed,
            loads: [cn, cm],
            hinge_moment: 0.0,
            hinge_sum: 0.0,
        }
    }

    /// The potential's rate from its sum now, one step ago and two steps
    /// ago, by the load scheme.
    fn rate(&self, now: f64, previous: f64, before: f64) -> f64 {
        let dt = self.time_step;
        if self.second_order {
            (3.0 * now - 4.0 * previous + before) / (2.0 * dt)
        } else {
            (now - previous) / dt
        }
    }

    /// The harvester's voltage rate at `x` (0 without one).
    fn voltage_rate(&self, x: &[f64; X]) -> f64 {
        if self.ns > 4 {
            let c = &self.circuit;
            c[0] * x[2] + c[1] * x[3] + c[2] * x[4]
        } else {
            0.0
        }
    }

    /// `dF/dx`: the derivative of the section's time derivative with
    /// respect to the trial state, aerodynamics included (the corrector's
    /// fixed-point map is `weight` times it); without the harvester's
    /// voltage, whose rate is small and linear.
    pub fn trial_jacobian(&self) -> [[f64; 4]; 4] {
        std::array::from_fn(|i| std::array::from_fn(|k| self.trial[i][k]))
    }

    /// The structural part of the derivative with zero load perturbation
    /// (the first derivative of a release from the steady state).
    pub fn free_derivative(&self, x: &[f64; X]) -> [f64; X] {
        if let Some(flap) = &self.flap {
            let acc = |row: &[f64; 9]| row[..6].iter().zip(x).map(|(a, b)| a * b).sum::<f64>();
            return [
                x[2],
                x[3],
                acc(&flap.jac[0]),
                acc(&flap.jac[1]),
                x[5],
                acc(&flap.jac[2]),
            ];
        }
        let charged = self.ns > 4;
        let acc = |row: &[f64; 7]| {
            let a = row[0] * x[0] + row[1] * x[1] + row[2] * x[2] + row[3] * x[3];
            if charged { a + row[6] * x[4] } else { a }
        };
        [
            x[2],
            x[3],
            acc(&self.jac[0]),
            acc(&self.jac[1]),
            self.voltage_rate(x),
            0.0,
        ]
    }

    /// One step of the linearised scheme in start-up phase `phase` (0:
    /// Euler / trapezoid, 1: AB2 / AM2, 2: AB3 / AM3, 3 and more: Hamming),
    /// from the small state `q` with the wake functionals `phi`. Returns the
    /// new state and the evaluation at the accepted state (its shed
    /// circulation and loads).
    /// `q` has [`Self::state_len`] values, and so has the new state.
    pub fn step(
        &self,
        phase: usize,
        q: &[f64],
        phi: &[f64; FUNCTIONALS],
    ) -> (Vec<f64>, Evaluation) {
        let dt = self.time_step;
        let ns = self.ns;
        let part = |k: usize| -> [f64; X] {
            let mut out = [0.0; X];
            out[..ns].copy_from_slice(&q[ns * k..ns * k + ns]);
            out
        };
        let (y0, y1, y2, y3) = (part(0), part(1), part(2), part(3));
        let (f0, f1, f2) = (part(4), part(5), part(6));
        let sums = self.sums_len();
        let g: [f64; SUMS] = std::array::from_fn(|k| if k < sums { q[7 * ns + k] } else { 0.0 });
        let comb = |terms: &[(f64, &[f64; X])]| {
            let mut out = [0.0; X];
            for (c, v) in terms {
                for k in 0..ns {
                    out[k] += c * v[k];
                }
            }
            out
        };
        let (fixed, weight) = match phase {
            0 | 1 => (comb(&[(1.0, &y0), (0.5 * dt, &f0)]), 0.5 * dt),
            2 => {
                let h = dt / 12.0;
                (comb(&[(1.0, &y0), (8.0 * h, &f0), (-h, &f1)]), 5.0 * h)
            }
            _ => (
                comb(&[
                    (9.0 / 8.0, &y0),
                    (-1.0 / 8.0, &y2),
                    (6.0 * dt / 8.0, &f0),
                    (-3.0 * dt / 8.0, &f1),
                ]),
                3.0 * dt / 8.0,
            ),
        };
        // The converged corrector: c = fixed + weight F(c), F affine in c.
        let f_zero = self.evaluate_all(&[0.0; X], &g, phi).derivative;
        let jx = self.trial;
        let mut m = [[0.0; X]; X];
        let mut rhs = [0.0; X];
        for i in 0..ns {
            for k in 0..ns {
                m[i][k] = if i == k { 1.0 } else { 0.0 } - weight * jx[i][k];
            }
            rhs[i] = fixed[i] + weight * f_zero[i];
        }
        let c = crate::numerics::solve_small(ns, m, rhs);
        let accepted = if phase >= 3 {
            let q4 = 4.0 * dt / 3.0;
            let p = comb(&[(1.0, &y3), (2.0 * q4, &f0), (-q4, &f1), (2.0 * q4, &f2)]);
            comb(&[(112.0 / 121.0, &c), (9.0 / 121.0, &p)])
        } else {
            c
        };
        let e = self.evaluate_all(&accepted, &g, phi);
        let mut out = vec![0.0; self.state_len()];
        for (k, v) in [accepted, y0, y1, y2, e.derivative, f0, f1]
            .iter()
            .enumerate()
        {
            out[ns * k..ns * k + ns].copy_from_slice(&v[..ns]);
        }
        out[7 * ns..7 * ns + sums].copy_from_slice(&self.next_sums(&e, &g)[..sums]);
        (out, e)
    }

    /// The Hamming step as matrices: `q' = A q + B phi` and shed
    /// circulation `c . q + d . phi` (`A` row-major `n x n` with `n =`
    /// [`Self::state_len`], `B` row-major `n x FUNCTIONALS`).
    pub fn step_matrices(&self) -> StepMatrices {
        let n = self.state_len();
        let mut a = vec![0.0; n * n];
        let mut b = vec![0.0; n * FUNCTIONALS];
        let mut c = vec![0.0; n];
        let mut d = [0.0; FUNCTIONALS];
        for j in 0..n {
            let mut q = vec![0.0; n];
            q[j] = 1.0;
            let (out, e) = self.step(3, &q, &[0.0; FUNCTIONALS]);
            for i in 0..n {
                a[i * n + j] = out[i];
            }
            c[j] = e.shed;
        }
        for j in 0..FUNCTIONALS {
            let mut phi = [0.0; FUNCTIONALS];
            phi[j] = 1.0;
            let (out, e) = self.step(3, &vec![0.0; n], &phi);
            for i in 0..n {
                b[i * FUNCTIONALS + j] = out[i];
            }
            d[j] = e.shed;
        }
        StepMatrices { n, a, b, c, d }
    }
}

/// One Hamming step of the linear model as matrices (see
/// [`LinearModel::step_matrices`]).
#[derive(Debug, Clone, PartialEq)]
pub struct StepMatrices {
    /// The state's size `n` ([`LinearModel::state_len`]).
    pub n: usize,
    /// `n x n`, row-major.
    pub a: Vec<f64>,
    /// `n x FUNCTIONALS`, row-major.
    pub b: Vec<f64>,
    /// Shed circulation from the state (`n` values).
    pub c: Vec<f64>,
    /// Shed circulation from the wake functionals.
    pub d: [f64; FUNCTIONALS],
}

#[cfg(test)]
mod tests;
