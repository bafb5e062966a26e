//! The second aerodynamic model (`aero.model = "wagner"`): the classical
//! linear unsteady aerodynamics of the typical section, with the
//! circulatory lift built from Wagner's indicial function in R. T. Jones's
//! two-exponential approximation and the apparent-mass (non-circulatory)
//! terms of Theodorsen's theory.
//!
//! In the method's units (lengths in element lengths `l = c / Nel`, time
//! `tau` in `l / U`, `A = l / b = 2 / Nel`, `e` the elastic axis in
//! semichords aft of mid-chord, `theta = alpha0 + alpha`):
//!
//! ```text
//! w    = theta - h' + (1/2 - e) alpha' / A          (3/4-chord normal flow over U)
//! z_i' = A (w - beta_i z_i),  i = 1, 2              (the two aerodynamic states)
//! Q    = phi(0) w + A1 beta1 z1 + A2 beta2 z2       (phi(s) = 1 - A1 e^-beta1 s - A2 e^-beta2 s)
//! Cn   = 2 pi Q + (pi / A) (alpha' - h'') - (pi e / A^2) alpha''
//! Cm   = pi (e + 1/2) Q - (pi / 2) [e h'' / A + (1/2 - e) alpha' / A + (1/8 + e^2) alpha'' / A^2]
//! ```
//!
//! with `A1 = 0.165`, `beta1 = 0.0455`, `A2 = 0.335`, `beta2 = 0.3` (per
//! semichord travelled), `h` positive up, `Cn = L / (rho U^2 b)` and
//! `Cm = M / (2 rho U^2 b^2)` about the elastic axis, as the vortex lattice
//! reports them. `z_i` is the convolution of `w` with `exp(-beta_i s)`, so
//! a sudden start gives half the steady lift at once and Jones's `phi(s)`
//! after it. The apparent-mass terms make the loads depend on the
//! accelerations: the model reports them as an apparent-mass matrix
//! ([`super::AeroLoads`]), which the coupling with the structure
//! ([`crate::coupling`]) solves with the structural equations (a 2x2
//! system). The loads are fed to the
//! structural equations as the normal force: the classical model does not
//! distinguish lift and normal force at the small angles it holds for.
//!
//! **Gusts** (`[gust]`) enter through Kussner's function in R. T. Jones's
//! three-exponential approximation, `psi(s) = 1 - sum_i B_i exp(-b_i s)`
//! (`B = 0.236, 0.513, 0.171`, `b = 0.058, 0.364, 2.42` per semichord),
//! driven by the gust at the leading edge `w_g`: three more states
//! `g_i' = A (w_g - b_i g_i)` (`w_g` averaged over one element length about
//! the leading edge), and the circulatory flow `Q` gains `Q_g =
//! psi(0) w_g + sum_i B_i b_i g_i`, acting at the quarter chord like `Q`
//! (the flat plate's gust loads have no apparent-mass part). Jones's fit is
//! 4.5 % low at half a semichord and 2.7 % at one (`theory::gust`).

use super::{
    AeroLoads, AerodynamicModel, Inflow, Linearisation, Loads, ModelInfo, Pose, SteadyLoads,
};
use std::f64::consts::PI;

/// What the Wagner model is.
pub const INFO: ModelInfo = ModelInfo {
    label: "Wagner (Jones)",
    has_wake: false,
    discretised: false,
    linearisation: Linearisation::ContinuousStates,
};

/// Names of the model's two integrated states.
const STATE_NAMES: [&str; 2] = ["z1", "z2"];
/// The same with a gust: Kussner's three lag states follow.
const GUST_STATE_NAMES: [&str; 5] = ["z1", "z2", "g1", "g2", "g3"];

/// R. T. Jones's approximation of Kussner's function:
/// `psi(s) = 1 - sum_i B_i exp(-b_i s)`, `s` in semichords.
pub const KUSSNER_AMPLITUDES: [f64; 3] = [0.236, 0.513, 0.171];
/// The exponents `b_i` of [`KUSSNER_AMPLITUDES`], per semichord.
pub const KUSSNER_EXPONENTS: [f64; 3] = [0.058, 0.364, 2.42];

/// R. T. Jones's approximation of Wagner's function:
/// `phi(s) = 1 - A1 exp(-beta1 s) - A2 exp(-beta2 s)`, `s` in semichords.
pub const JONES_AMPLITUDES: [f64; 2] = [0.165, 0.335];
/// The exponents `beta1, beta2` of [`JONES_AMPLITUDES`], per semichord.
pub const JONES_EXPONENTS: [f64; 2] = [0.0455, 0.3];

/// Jones's `phi(s)`, the lift after a sudden start over the steady lift.
pub fn jones_phi(s: f64) -> f64 {
    1.0 - JONES_AMPLITUDES[0] * (-JONES_EXPONENTS[0] * s).exp()
        - JONES_AMPLITUDES[1] * (-JONES_EXPONENTS[1] * s).exp()
}

/// The model for one plate: its length unit and elastic axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Indicial {
    /// `A = l / b = 2 / Nel`.
    pub unit: f64,
    /// Elastic axis `e`, semichords aft of mid-chord.
    pub elastic_axis: f64,
    /// The flow reaching the plate.
    pub inflow: Inflow,
    /// The leading-edge suction parameter of the last evaluation.
    lesp: f64,
    /// A trailing-edge flap: its hinge `c` (semichords from mid-chord) and
    /// Theodorsen's functions `T_1 .. T_14` there (`None`: no flap).
    flap: Option<(f64, [f64; 15])>,
}

impl Indicial {
    /// The model for a plate of `elements` elements (the length unit) with
    /// its elastic axis at `elastic_axis` semichords.
    pub fn new(elements: usize, elastic_axis: f64) -> Self {
        Self::with_inflow(elements, elastic_axis, Inflow::UNIFORM)
    }

    /// [`Indicial::new`] in the flow `inflow`.
    pub fn with_inflow(elements: usize, elastic_axis: f64, inflow: Inflow) -> Self {
        Self {
            unit: 2.0 / elements as f64,
            elastic_axis,
            inflow,
            lesp: 0.0,
            flap: None,
        }
    }

    /// The model with a trailing-edge flap hinged at `hinge` semichords
    /// from mid-chord: Theodorsen's flap terms (NACA Report 496) with the
    /// same Jones lags on the circulatory part (see [`Indicial::flap_loads`]).
    #[must_use]
    pub fn with_flap(mut self, hinge: f64) -> Self {
        self.flap = Some((
            hinge,
            crate::theory::tfunctions::t_functions(hinge, self.elastic_axis),
        ));
        self
    }

    /// The loads of the flapped section: `[Cn, Cm, Cl, Ch]` without their
    /// acceleration terms, and those terms' matrix over `(h'', alpha'',
    /// beta'')`. With `T_i` at the hinge `c`, the normal flow
    /// `w = theta - h' + (1/2 - e) alpha' / A + T_10 beta / pi + T_11 beta'
    /// / (2 pi A)` drives the lags, and
    ///
    /// ```text
    /// Cn = 2 pi Q + (pi/A)(alpha' - h'') - (pi e/A^2) alpha'' - (T_4/A) beta' - (T_1/A^2) beta''
    /// Cm = pi (e + 1/2) Q - (pi/2)[e h''/A + (1/2 - e) alpha'/A + (1/8 + e^2) alpha''/A^2]
    ///      - [(T_4 + T_10) beta + (T_1 - T_8 - (c - e) T_4 + T_11/2) beta'/A
    ///         - (T_7 + (c - e) T_1) beta''/A^2] / 2
    /// Ch = -T_12 Q / 2 + (2 T_9 + T_1 - (e - 1/2) T_4) alpha'/(2A) - T_13 alpha''/A^2
    ///      - (T_5 - T_4 T_10) beta/(2 pi) + T_4 T_11 beta'/(4 pi A) + T_3 beta''/(2 pi A^2)
    ///      - T_1 h''/(2A)
    /// ```
    ///
    /// (`beta` the pose's whole flap angle, preset included).
    pub fn flap_loads(&self, w: f64, z: [f64; 2], pose: &Pose) -> ([f64; 4], [[f64; 3]; 4]) {
        let (c, t) = self.flap.unwrap_or((1.0, [0.0; 15]));
        let (a, e) = (self.unit, self.elastic_axis);
        let q = Self::circulatory(w, z);
        let (ad, b, bd) = (pose.alpha_dot, pose.beta, pose.beta_dot);
        let cn = 2.0 * PI * q + PI / a * ad - t[4] / a * bd;
        let cm = PI * (e + 0.5) * q
            - 0.5 * PI * (0.5 - e) * ad / a
            - 0.5 * ((t[4] + t[10]) * b + (t[1] - t[8] - (c - e) * t[4] + 0.5 * t[11]) * bd / a);
        let ch = -0.5 * t[12] * q + (2.0 * t[9] + t[1] - (e - 0.5) * t[4]) * ad / (2.0 * a)
            - (t[5] - t[4] * t[10]) * b / (2.0 * PI)
            + t[4] * t[11] * bd / (4.0 * PI * a);
        let a2 = a * a;
        let rn = [-PI / a, -PI * e / a2, -t[1] / a2];
        let m = [
            rn,
            [
                -0.5 * PI * e / a,
                -0.5 * PI * (0.125 + e * e) / a2,
                0.5 * (t[7] + (c - e) * t[1]) / a2,
            ],
            rn,
            [-t[1] / (2.0 * a), -t[13] / a2, t[3] / (2.0 * PI * a2)],
        ];
        ([cn, cm, cn, ch], m)
    }

    /// [`AerodynamicModel::evaluate`] of the flapped section (gusts as
    /// without a flap).
    fn evaluate_flapped(
        &mut self,
        t: f64,
        pose: &Pose,
        states: &[f64],
        rates: &mut [f64],
    ) -> AeroLoads {
        let w = self.downwash(t, pose) + self.flap_downwash(pose);
        let z = [states[0], states[1]];
        let (mut base, m) = self.flap_loads(w, z, pose);
        self.lesp = Self::circulatory(w, z) - 0.5 * pose.alpha_dot / self.unit;
        rates[..2].copy_from_slice(&self.state_rates(w, z));
        if self.inflow.gust.is_active() {
            let w_g = self.inflow.gust.average(t, 0.0, 1.0);
            let (q, g_rates) = self.gust_parts(w_g, [states[2], states[3], states[4]]);
            let (_, tf) = self.flap.unwrap_or((1.0, [0.0; 15]));
            base[0] += 2.0 * PI * q;
            base[1] += PI * (self.elastic_axis + 0.5) * q;
            base[2] += 2.0 * PI * q;
            base[3] -= 0.5 * tf[12] * q;
            self.lesp += q;
            rates[2..5].copy_from_slice(&g_rates);
        }
        let [cn, cm, cl, ch] = base;
        AeroLoads {
            loads: Loads { cn, cm, cl, ch },
            apparent_mass: None,
            flap_apparent_mass: Some(m),
        }
    }

    /// The flap's share of the 3/4-chord normal flow (0 without a flap).
    fn flap_downwash(&self, pose: &Pose) -> f64 {
        match self.flap {
            None => 0.0,
            Some((_, t)) => t[10] * pose.beta / PI + t[11] * pose.beta_dot / (2.0 * PI * self.unit),
        }
    }

    /// The 3/4-chord normal flow over `U` at time `t`:
    /// `theta - h' + (1/2 - e) alpha' / A` in the freestream.
    pub fn downwash(&self, _t: f64, pose: &Pose) -> f64 {
        self.inflow.linear_normal_flow(pose.theta) - pose.h_dot
            + (0.5 - self.elastic_axis) * pose.alpha_dot / self.unit
    }

    /// `(z1', z2')` for the normal flow `w`.
    pub fn state_rates(&self, w: f64, z: [f64; 2]) -> [f64; 2] {
        [0, 1].map(|i| self.unit * (w - JONES_EXPONENTS[i] * z[i]))
    }

    /// The aerodynamic states in the steady flow `w`: `z_i = w / beta_i`.
    pub fn steady_states(w: f64) -> [f64; 2] {
        [0, 1].map(|i| w / JONES_EXPONENTS[i])
    }

    /// The effective normal flow `Q` of the circulatory loads.
    fn circulatory(w: f64, z: [f64; 2]) -> f64 {
        let phi0 = 1.0 - JONES_AMPLITUDES[0] - JONES_AMPLITUDES[1];
        phi0 * w
            + JONES_AMPLITUDES[0] * JONES_EXPONENTS[0] * z[0]
            + JONES_AMPLITUDES[1] * JONES_EXPONENTS[1] * z[1]
    }

    /// The gust's circulatory flow `Q_g` from the gust at the leading edge
    /// `w_g` and Kussner's states `g`, and the states' rates.
    fn gust_parts(&self, w_g: f64, g: [f64; 3]) -> (f64, [f64; 3]) {
        let psi0 = 1.0 - KUSSNER_AMPLITUDES.iter().sum::<f64>();
        let q = psi0 * w_g
            + (0..3)
                .map(|i| KUSSNER_AMPLITUDES[i] * KUSSNER_EXPONENTS[i] * g[i])
                .sum::<f64>();
        (
            q,
            [0, 1, 2].map(|i| self.unit * (w_g - KUSSNER_EXPONENTS[i] * g[i])),
        )
    }

    /// The loads without their acceleration terms, and the matrix of those
    /// terms: `(Cn, Cm) = base + M (h'', alpha'')`.
    fn load_parts(&self, w: f64, z: [f64; 2], alpha_dot: f64) -> ((f64, f64), [[f64; 2]; 2]) {
        let (a, e) = (self.unit, self.elastic_axis);
        let q = Self::circulatory(w, z);
        let cn = 2.0 * PI * q + PI / a * alpha_dot;
        let cm = PI * (e + 0.5) * q - 0.5 * PI * (0.5 - e) * alpha_dot / a;
        let m = [
            [-PI / a, -PI * e / (a * a)],
            [-0.5 * PI * e / a, -0.5 * PI * (0.125 + e * e) / (a * a)],
        ];
        ((cn, cm), m)
    }

    /// The steady loads at twist `theta`: `Cn = 2 pi theta`,
    /// `Cm = pi (e + 1/2) theta`.
    pub fn steady_coefficients(&self, theta: f64) -> (f64, f64) {
        (2.0 * PI * theta, PI * (self.elastic_axis + 0.5) * theta)
    }
}

impl AerodynamicModel for Indicial {
    fn info(&self) -> ModelInfo {
        INFO
    }

    fn state_names(&self) -> &'static [&'static str] {
        if self.inflow.gust.is_active() {
            &GUST_STATE_NAMES
        } else {
            &STATE_NAMES
        }
    }

    fn is_pure(&self) -> bool {
        true
    }

    fn evaluate(&mut self, t: f64, pose: &Pose, states: &[f64], rates: &mut [f64]) -> AeroLoads {
        if self.flap.is_some() {
            return self.evaluate_flapped(t, pose, states, rates);
        }
        let w = self.downwash(t, pose);
        let z = [states[0], states[1]];
        let ((mut cn, mut cm), m) = self.load_parts(w, z, pose.alpha_dot);
        // Thin-aerofoil theory with Theodorsen's wake: A0 = Q_eff / U - b
        // alpha' / (2 U), the effective three-quarter-chord flow less the
        // pitch rate's share (U = 1, b = 1 / unit).
        self.lesp = Self::circulatory(w, z) - 0.5 * pose.alpha_dot / self.unit;
        rates[..2].copy_from_slice(&self.state_rates(w, z));
        if self.inflow.gust.is_active() {
            // Averaged over one element's travel about the leading edge,
            // as the lattice's elements see it: a sharp front then ramps
            // over one step instead of jumping inside the multistep
            // scheme's history.
            let w_g = self.inflow.gust.average(t, 0.0, 1.0);
            let (q, g_rates) = self.gust_parts(w_g, [states[2], states[3], states[4]]);
            cn += 2.0 * PI * q;
            cm += PI * (self.elastic_axis + 0.5) * q;
            self.lesp += q;
            rates[2..5].copy_from_slice(&g_rates);
        }
        // The classical model does not tell lift and normal force apart.
        AeroLoads {
            loads: Loads {
                cn,
                cm,
                cl: cn,
                ch: 0.0,
            },
            apparent_mass: Some([m[0], m[1], m[0]]),
            flap_apparent_mass: None,
        }
    }

    fn commit(&mut self) {}

    fn leading_edge_suction(&self) -> Option<f64> {
        Some(self.lesp)
    }

    fn settle(&mut self, pose: &Pose, states: &mut [f64]) -> Loads {
        if self.flap.is_some() {
            let at_rest = Pose {
                h_dot: 0.0,
                alpha_dot: 0.0,
                beta_dot: 0.0,
                ..*pose
            };
            let w = pose.theta + self.flap_downwash(&at_rest);
            let z = Self::steady_states(w);
            states[..2].copy_from_slice(&z);
            for g in states.iter_mut().skip(2) {
                *g = 0.0;
            }
            let ([cn, cm, cl, ch], _) = self.flap_loads(w, z, &at_rest);
            return Loads { cn, cm, cl, ch };
        }
        states[..2].copy_from_slice(&Self::steady_states(pose.theta));
        // No gust before it arrives.
        for g in states.iter_mut().skip(2) {
            *g = 0.0;
        }
        let (cn, cm) = self.steady_coefficients(pose.theta);
        Loads {
            cn,
            cm,
            cl: cn,
            ch: 0.0,
        }
    }

    fn max_hinges(&self) -> usize {
        1
    }

    fn steady_loads(&self) -> SteadyLoads {
        SteadyLoads::Linear(self.steady_coefficients(1.0))
    }

    fn clone_box(&self) -> Box<dyn AerodynamicModel> {
        Box::new(self.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// In a steady flow the states hold still and the loads are the
    /// thin-airfoil ones (lift 2 pi theta at the quarter chord).
    #[test]
    fn steady_flow_gives_thin_airfoil_loads() {
        let mut m = Indicial::new(20, -0.4);
        let theta = 0.03;
        let z = Indicial::steady_states(theta);
        let pose = Pose {
            theta,
            ..Pose::default()
        };
        let mut rates = [1.0; 2];
        let e = m.evaluate(5.0, &pose, &z, &mut rates);
        assert!(rates.iter().all(|r| r.abs() < 1e-16));
        let (cn, cm) = m.steady_coefficients(theta);
        assert!((e.loads.cn - cn).abs() < 1e-14 && (e.loads.cm - cm).abs() < 1e-14);
        assert!((cm / cn - 0.25 * (1.0 + 2.0 * -0.4)).abs() < 1e-14);
    }
}
