//! The coupling of the structure ([`crate::structure`]) with an
//! aerodynamic model: the right-hand side that Hamming's scheme integrates.
//!
//! The integrated state is one vector ([`StateLayout`]): the section's `n`
//! generalised coordinates then their rates (`(h, alpha, h_dot,
//! alpha_dot)` for the pitch-plunge section, indices [`H`], [`ALPHA`],
//! [`H_DOT`], [`ALPHA_DOT`]; `(h, alpha, beta, h_dot, alpha_dot,
//! beta_dot)` with a flap), then the model's own states in the order of
//! [`AerodynamicModel::state_names`], then the harvester's voltage when the
//! section has one ([`crate::harvester`]). A model whose
//! loads depend on the accelerations explicitly (an apparent-mass matrix)
//! has them solved here with the structural equations: with
//! `acc = base + G (Cn, Cm)` (the structure, affine in the loads) and
//! `(Cn, Cm) = loads + M acc`, `(I - G M) acc = base`.

use crate::aero::{AeroLoads, AerodynamicModel, Loads, Pose};
use crate::error::SimulationError;
use crate::hamming::OdeSystem;
use crate::structure::{Coordinate, State, Structure};

/// Index of the plunge `h` in the integrated state.
pub const H: usize = 0;
/// Index of the pitch `alpha`.
pub const ALPHA: usize = 1;
/// Index of the plunge rate (pitch-plunge section).
pub const H_DOT: usize = 2;
/// Index of the pitch rate (pitch-plunge section).
pub const ALPHA_DOT: usize = 3;
/// Number of the pitch-plunge section's states; the model's follow.
pub const SECTION_STATES: usize = 4;
/// Names of the pitch-plunge section's states.
pub const SECTION_STATE_NAMES: [&str; SECTION_STATES] = ["h", "alpha", "h_dot", "alpha_dot"];

/// Where each part of the integrated state sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateLayout {
    /// The section's coordinates.
    pub coordinates: &'static [Coordinate],
    /// The aerodynamic model's states.
    pub model: usize,
    /// The harvester's (0 or 1).
    pub harvester: usize,
}

impl StateLayout {
    /// The layout of `structure` with `model`.
    pub fn of(structure: &Structure, model: &dyn AerodynamicModel) -> Self {
        Self {
            coordinates: structure.coordinates(),
            model: model.state_names().len(),
            harvester: structure.harvester.states(),
        }
    }

    /// The layout of `structure`'s own states (no model or harvester
    /// states: for reading and writing the section's part).
    pub fn of_section(structure: &Structure) -> Self {
        Self {
            coordinates: structure.coordinates(),
            model: 0,
            harvester: 0,
        }
    }

    /// The section's states (coordinates and rates).
    pub fn section(&self) -> usize {
        2 * self.coordinates.len()
    }

    /// The whole state's length.
    pub fn len(&self) -> usize {
        self.section() + self.model + self.harvester
    }

    /// Whether the state is empty (never: a section has coordinates).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The index of coordinate `k`'s rate.
    pub fn q_dot(&self, k: usize) -> usize {
        self.coordinates.len() + k
    }

    /// The section's state from the start of `y`.
    pub fn state(&self, y: &[f64]) -> State {
        let n = self.coordinates.len();
        let mut s = State::default();
        for (k, &c) in self.coordinates.iter().enumerate() {
            s.set(c, y[k], y[n + k]);
        }
        s
    }

    /// The section's part of the integrated state for `s`.
    pub fn section_vector(&self, s: &State) -> Vec<f64> {
        let mut y: Vec<f64> = self.coordinates.iter().map(|&c| s.q(c)).collect();
        y.extend(self.coordinates.iter().map(|&c| s.q_dot(c)));
        y
    }

    /// The name of component `k` (past the model's states, the
    /// harvester's `voltage`).
    pub fn name(&self, k: usize, model: &dyn AerodynamicModel) -> &'static str {
        let n = self.coordinates.len();
        if k < n {
            self.coordinates[k].name()
        } else if k < 2 * n {
            self.coordinates[k - n].rate_name()
        } else {
            model
                .state_names()
                .get(k - 2 * n)
                .copied()
                .unwrap_or("voltage")
        }
    }
}

/// The pitch-plunge section's state from the first four components of `y`.
pub fn section_state(y: &[f64]) -> State {
    State {
        h: y[H],
        alpha: y[ALPHA],
        h_dot: y[H_DOT],
        alpha_dot: y[ALPHA_DOT],
        ..State::default()
    }
}

/// The accelerations `(h'', alpha'')` of `structure` at `s` under the loads
/// `r`, and the loads at those accelerations (the pitch-plunge section).
/// `voltage` is the harvester's (0 without one).
pub fn accelerations(
    structure: &Structure,
    s: &State,
    voltage: f64,
    r: &AeroLoads,
) -> ((f64, f64), Loads) {
    let (b0, b1) = structure.accelerations_charged(s, voltage, r.loads.cn, r.loads.cm);
    let Some(m) = r.apparent_mass else {
        return ((b0, b1), r.loads);
    };
    let g = structure.load_gains(s);
    let gm = [0, 1].map(|i| [0, 1].map(|j| g[i][0] * m[0][j] + g[i][1] * m[1][j]));
    let (k00, k01, k10, k11) = (1.0 - gm[0][0], -gm[0][1], -gm[1][0], 1.0 - gm[1][1]);
    let det = k00 * k11 - k01 * k10;
    let hdd = (b0 * k11 - k01 * b1) / det;
    let add = (k00 * b1 - k10 * b0) / det;
    ((hdd, add), r.with_accelerations((hdd, add)))
}

/// The coupled right-hand side at time `t` and state `y` (section then
/// model states) into `f`, without checking `y`; returns the loads.
pub fn rates(
    model: &mut dyn AerodynamicModel,
    structure: &Structure,
    t: f64,
    y: &[f64],
    f: &mut [f64],
) -> Loads {
    if structure.section.flap.is_some() {
        return chain_rates(model, structure, t, y, f);
    }
    let s = section_state(y);
    let pose = structure.pose(&s);
    let end = y.len() - structure.harvester.states();
    let r = model.evaluate(
        t,
        &pose,
        &y[SECTION_STATES..end],
        &mut f[SECTION_STATES..end],
    );
    let voltage = y.get(end).copied().unwrap_or(0.0);
    let ((hdd, add), loads) = accelerations(structure, &s, voltage, &r);
    f[H] = y[H_DOT];
    f[ALPHA] = y[ALPHA_DOT];
    f[H_DOT] = hdd;
    f[ALPHA_DOT] = add;
    if end < y.len() {
        f[end] = voltage_rate(structure, &s, voltage);
    }
    loads
}

/// [`rates`] for a section with a flap (Lagrange's equations for all its
/// coordinates; a model with an explicit apparent mass is refused when the
/// case is checked).
fn chain_rates(
    model: &mut dyn AerodynamicModel,
    structure: &Structure,
    t: f64,
    y: &[f64],
    f: &mut [f64],
) -> Loads {
    let n = structure.dof();
    let s = StateLayout::of_section(structure).state(y);
    let pose = structure.pose(&s);
    let end = y.len() - structure.harvester.states();
    let r = model.evaluate(t, &pose, &y[2 * n..end], &mut f[2 * n..end]);
    let voltage = y.get(end).copied().unwrap_or(0.0);
    let (acc, loads) = chain_accelerations(structure, &s, voltage, &r);
    f[..n].copy_from_slice(&y[n..2 * n]);
    f[n..2 * n].copy_from_slice(&acc[..n]);
    if end < y.len() {
        f[end] = voltage_rate(structure, &s, voltage);
    }
    loads
}

/// The accelerations of a section with a flap under the loads `r`, and the
/// loads at those accelerations: with an apparent mass `M` (loads =
/// base + M acc) and the structure affine in the loads (acc = acc0 + G
/// loads, `G` from unit loads), `(I - G M) acc = acc0 + G base`.
fn chain_accelerations(
    structure: &Structure,
    s: &State,
    voltage: f64,
    r: &AeroLoads,
) -> ([f64; 3], Loads) {
    let at = |l: &Loads| structure.generalised_accelerations(s, voltage, l);
    let base = at(&r.loads);
    let Some(m) = r.flap_apparent_mass else {
        return (base, r.loads);
    };
    // The structure's gains over (Cn, Cm, Cl, Ch): Lagrange's equations
    // take Cl, Cm and Ch (Cn does not enter).
    let zero = at(&Loads::default());
    let unit = |k: usize| {
        let mut l = Loads::default();
        match k {
            0 => l.cl = 1.0,
            1 => l.cm = 1.0,
            _ => l.ch = 1.0,
        }
        let a = at(&l);
        [0, 1, 2].map(|i| a[i] - zero[i])
    };
    let g = [unit(0), unit(1), unit(2)];
    // Rows of M in the order of g's loads: Cl (row 2), Cm (1), Ch (3).
    let rows = [m[2], m[1], m[3]];
    let n = structure.dof();
    let mut k = [[0.0; 3]; 3];
    for i in 0..n {
        for j in 0..n {
            let gm: f64 = (0..3).map(|l| g[l][i] * rows[l][j]).sum();
            k[i][j] = if i == j { 1.0 } else { 0.0 } - gm;
        }
    }
    let acc = crate::numerics::solve_small(n, k, base);
    let with = |b: f64, row: [f64; 3]| b + row[0] * acc[0] + row[1] * acc[1] + row[2] * acc[2];
    let loads = Loads {
        cn: with(r.loads.cn, m[0]),
        cm: with(r.loads.cm, m[1]),
        cl: with(r.loads.cl, m[2]),
        ch: with(r.loads.ch, m[3]),
    };
    (acc, loads)
}

/// The harvester's voltage rate `dv/dtau` at section state `s`
/// ([`crate::harvester::Harvester::voltage_rate`]).
pub fn voltage_rate(structure: &Structure, s: &State, voltage: f64) -> f64 {
    let a = 2.0 / structure.elements as f64;
    structure
        .harvester
        .voltage_rate(voltage, s.h_dot, s.alpha_dot, a, structure.reduced_velocity)
}

/// The derivative of a free response about to start at `(t0, s)` with
/// model states `z` after loads `loads` (`Cn, Cm, Cl, Ch`): evaluated for
/// a pure model, from `loads` (the last accepted step's) otherwise.
pub fn start_derivative(
    model: &mut dyn AerodynamicModel,
    structure: &Structure,
    t0: f64,
    s: &State,
    z: &[f64],
    loads: (f64, f64, f64, f64),
) -> (Vec<f64>, Vec<f64>) {
    let mut y = if structure.section.flap.is_some() {
        StateLayout::of_section(structure).section_vector(s)
    } else {
        s.to_array().to_vec()
    };
    let section = y.len();
    y.extend_from_slice(z);
    let mut f = vec![0.0; y.len()];
    if model.is_pure() {
        rates(model, structure, t0, &y, &mut f);
    } else {
        let voltage = if structure.harvester.is_active() {
            z.last().copied().unwrap_or(0.0)
        } else {
            0.0
        };
        if structure.section.flap.is_none() {
            let (hdd, add) = structure.accelerations_charged(s, voltage, loads.0, loads.1);
            f[..SECTION_STATES].copy_from_slice(&[s.h_dot, s.alpha_dot, hdd, add]);
        } else {
            let n = section / 2;
            let last = Loads {
                cn: loads.0,
                cm: loads.1,
                cl: loads.2,
                ch: loads.3,
            };
            let acc = structure.generalised_accelerations(s, voltage, &last);
            for (k, &c) in structure.coordinates().iter().enumerate() {
                f[k] = s.q_dot(c);
                f[n + k] = acc[k];
            }
        }
        if structure.harvester.is_active() {
            let k = f.len() - 1;
            f[k] = voltage_rate(structure, s, voltage);
        }
    }
    (y, f)
}

/// The free response of the section with its model, as the integrator
/// sees it; keeps the loads of the last evaluation.
pub struct FreeResponse<'a> {
    /// The aerodynamic model.
    pub model: &'a mut dyn AerodynamicModel,
    /// The structure.
    pub structure: &'a Structure,
    /// The step being taken (for messages).
    pub step: usize,
    /// Loads of the last evaluation.
    pub loads: Loads,
}

impl OdeSystem for FreeResponse<'_> {
    type Error = SimulationError;

    fn derivative(&mut self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), SimulationError> {
        if let Some(k) = y.iter().position(|v| !v.is_finite()) {
            return Err(SimulationError::Diverged {
                step: self.step,
                time: t,
                quantity: StateLayout::of(self.structure, &*self.model).name(k, &*self.model),
                value: y[k],
                reason: "non-finite trial state in the corrector".into(),
            });
        }
        self.loads = rates(self.model, self.structure, t, y, f);
        Ok(())
    }
}

/// The model's own states (then the harvester's voltage) under a known
/// motion (prescribed, or held at a pose): `pose(t)` gives the plate's pose
/// at time `t`.
pub struct ModelStates<'a, P: Fn(f64) -> Pose> {
    /// The aerodynamic model.
    pub model: &'a mut dyn AerodynamicModel,
    /// The structure (its harvester and preset angle).
    pub structure: &'a Structure,
    /// The pose at each time.
    pub pose: P,
}

impl<P: Fn(f64) -> Pose> OdeSystem for ModelStates<'_, P> {
    type Error = SimulationError;

    fn derivative(&mut self, t: f64, z: &[f64], f: &mut [f64]) -> Result<(), SimulationError> {
        let pose = (self.pose)(t);
        model_state_rates(self.model, self.structure, t, &pose, z, f);
        Ok(())
    }
}

/// The rates of the model's states and the harvester's voltage `z` at a
/// known pose (see [`ModelStates`]); returns the model's loads.
pub fn model_state_rates(
    model: &mut dyn AerodynamicModel,
    structure: &Structure,
    t: f64,
    pose: &Pose,
    z: &[f64],
    f: &mut [f64],
) -> AeroLoads {
    let end = z.len() - structure.harvester.states();
    let r = model.evaluate(t, pose, &z[..end], &mut f[..end]);
    if end < z.len() {
        let s = structure.state_of(pose);
        f[end] = voltage_rate(structure, &s, z[end]);
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::indicial::Indicial;
    use crate::section::Section;

    /// The accelerations solved with the apparent mass satisfy the
    /// structural equations under the loads they produce.
    #[test]
    fn apparent_mass_solve_is_consistent() {
        let st = Structure {
            section: Section::TABLE1,
            springs: Default::default(),
            reduced_velocity: 2.1,
            preset_angle: 0.05,
            elements: 20,
            harvester: crate::harvester::Harvester::NONE,
        };
        let mut m = Indicial::new(20, -0.4);
        let s = State {
            h: 0.3,
            alpha: 0.02,
            h_dot: -0.01,
            alpha_dot: 0.004,
            ..State::default()
        };
        let mut rate = [0.0; 2];
        let r = m.evaluate(0.0, &st.pose(&s), &[0.2, 0.1], &mut rate);
        let ((hdd, add), loads) = accelerations(&st, &s, 0.0, &r);
        let (h2, a2) = st.accelerations(&s, loads.cn, loads.cm);
        assert!((hdd - h2).abs() < 1e-15 * hdd.abs().max(1e-3));
        assert!((add - a2).abs() < 1e-15 * add.abs().max(1e-3));
        assert_eq!(loads.cl, loads.cn);
    }
}
