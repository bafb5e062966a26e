//! The linearised model of an aerodynamic model whose states are all
//! integrated with the section and whose evaluation is pure
//! ([`crate::aero::Linearisation::ContinuousStates`]: the Wagner model
//! today, `aero.model = "wagner"`): the coupled system (plunge, pitch,
//! their rates and the model's states) linearised about the static
//! equilibrium, and its eigenvalues. Unlike the vortex lattice's, such a
//! model is continuous in time and has no spatial discretisation: its
//! eigenvalues are those of the model itself, and the time step enters
//! only through the discrete eigenvalue `exp(s dtau)` reported beside them.

use super::model::LinearError;
use crate::aero::{AerodynamicModel, Pose};
use crate::case::Case;
use crate::coupling;
use crate::structure::Structure;
use num_complex::Complex64;

/// The linearised continuous model at one speed.
#[derive(Debug, Clone)]
pub struct ContinuousLinear {
    /// Reduced velocity `V`.
    pub reduced_velocity: f64,
    /// Static pitch `alpha_s` at the equilibrium, radians.
    pub steady_alpha: f64,
    /// Pitch natural frequency `w_alpha` in units of `U / l`.
    pub pitch_frequency: f64,
    /// Time step `dtau`.
    pub time_step: f64,
    /// Eigenvalues `s / w_alpha` with their `(h, alpha)` eigenvector parts.
    pub eigen: Vec<(Complex64, Complex64, Complex64)>,
}

impl ContinuousLinear {
    /// The model of `case` at reduced velocity `speed`, linearised about its
    /// static equilibrium there.
    pub fn new(case: &Case, speed: f64) -> Result<Self, LinearError> {
        Self::with_model(case, speed, &*case.build_model(Pose::default()))
    }

    /// [`ContinuousLinear::new`] with the aerodynamic model `model` (pure,
    /// every state integrated) in place of the case's `aero.model`.
    pub fn with_model(
        case: &Case,
        speed: f64,
        model: &dyn AerodynamicModel,
    ) -> Result<Self, LinearError> {
        let mut model = model.clone_box();
        let no_equilibrium = LinearError::NoEquilibrium {
            speed,
            preset_angle_deg: case.preset_angle.to_degrees(),
        };
        let structure = case.structure(speed);
        // The section, the model's states, then the harvester's voltage
        // (discharged at the equilibrium: one more real root).
        let aero_states = model.state_names().len();
        let layout = coupling::StateLayout::of(&structure, &*model);
        let dim = layout.len();
        let section = layout.section();
        let (mut y0, pose, alpha) = if case.section.flap.is_some() {
            let rest = crate::equilibrium::chain_equilibrium(&*model, case, speed)
                .ok_or(no_equilibrium)?;
            let y = coupling::StateLayout::of_section(&structure).section_vector(&rest);
            (y, structure.pose(&rest), rest.alpha)
        } else {
            let (h, alpha) = crate::equilibrium::model_equilibrium(&*model, case, speed)
                .ok_or(no_equilibrium)?;
            let pose = Pose {
                h,
                theta: case.preset_angle + alpha,
                h_dot: 0.0,
                alpha_dot: 0.0,
                ..Pose::default()
            };
            (vec![h, alpha, 0.0, 0.0], pose, alpha)
        };
        y0.resize(dim, 0.0);
        model.settle(&pose, &mut y0[section..section + aero_states]);
        let jacobian = jacobian(&mut *model, &structure, &y0);
        let m = faer::Mat::<f64>::from_fn(dim, dim, |i, j| jacobian[i][j]);
        let w_alpha = case.aero.elements as f64;
        let w_alpha = 2.0 / (w_alpha * speed);
        let eigen = match m.eigen() {
            Ok(e) => {
                let (s, u) = (e.S(), e.U());
                (0..dim)
                    .map(|k| {
                        let v = s.column_vector()[k];
                        let sigma = Complex64::new(v.re, v.im) / w_alpha;
                        let (a, b) = (u[(0, k)], u[(1, k)]);
                        (
                            sigma,
                            Complex64::new(a.re, a.im),
                            Complex64::new(b.re, b.im),
                        )
                    })
                    .collect()
            }
            Err(_) => Vec::new(),
        };
        Ok(Self {
            reduced_velocity: speed,
            steady_alpha: alpha,
            pitch_frequency: w_alpha,
            time_step: case.aero.time_step,
            eigen,
        })
    }

    /// The eigenvalue `s / w_alpha` nearest `guess` among those that
    /// oscillate (`Im s > 0`).
    pub fn root(&self, guess: Complex64) -> Option<Complex64> {
        self.nearest(guess).map(|e| e.0)
    }

    fn nearest(&self, guess: Complex64) -> Option<&(Complex64, Complex64, Complex64)> {
        self.eigen
            .iter()
            .filter(|e| e.0.im > 0.0)
            .min_by(|a, b| (a.0 - guess).norm().total_cmp(&(b.0 - guess).norm()))
    }

    /// The eigenvalue of one time step, `exp(s dtau)`.
    pub fn lambda(&self, sigma: Complex64) -> Complex64 {
        (sigma * self.pitch_frequency * self.time_step).exp()
    }

    /// The `(h, alpha)` parts of the mode of the eigenvalue nearest `sigma`.
    pub fn mode(&self, sigma: Complex64) -> (Complex64, Complex64) {
        self.nearest(sigma)
            .map(|e| (e.1, e.2))
            .unwrap_or((Complex64::new(f64::NAN, 0.0), Complex64::new(1.0, 0.0)))
    }
}

/// The Jacobian of the coupled right-hand side at `y0`, by central
/// differences (the system is linear but for the structural trigonometry
/// and the springs, so the truncation error is far below the rounding).
fn jacobian(model: &mut dyn AerodynamicModel, structure: &Structure, y0: &[f64]) -> Vec<Vec<f64>> {
    let dim = y0.len();
    let mut j = vec![vec![0.0; dim]; dim];
    let (mut fp, mut fm) = (vec![0.0; dim], vec![0.0; dim]);
    for k in 0..dim {
        let step = 1e-6 * y0[k].abs().max(1e-2);
        let (mut plus, mut minus) = (y0.to_vec(), y0.to_vec());
        plus[k] += step;
        minus[k] -= step;
        coupling::rates(model, structure, 0.0, &plus, &mut fp);
        coupling::rates(model, structure, 0.0, &minus, &mut fm);
        for i in 0..dim {
            j[i][k] = (fp[i] - fm[i]) / (plus[k] - minus[k]);
        }
    }
    j
}

/// The growth rate over the frequency (minus the damping ratio) above
/// which a root counts as growing in [`growth_flutter`]: the linearisation's
/// finite differences leave the undamped modes of a very slow flow a
/// growth of that order either way.
pub const GROWTH_THRESHOLD: f64 = 1e-7;

/// The flutter point of a continuous model (every state integrated: the
/// Wagner model) found by the growth rate of its oscillatory roots, for
/// any number of coordinates (a flap's third branch too): the speed is
/// raised from `lo` in steps of `step` until an eigenvalue with `Im s /
/// w_alpha > 0.01` has `Re s > 0`, then bisected to 1e-10. Returns the
/// flutter speed and the eigenvalue `s / w_alpha` there; `None` if no root
/// grows below `hi` or the equilibrium is lost first.
pub fn growth_flutter(case: &Case, lo: f64, hi: f64, step: f64) -> Option<(f64, Complex64)> {
    let growing = |v: f64| -> Option<Option<Complex64>> {
        let m = ContinuousLinear::new(case, v).ok()?;
        Some(
            m.eigen
                .iter()
                .map(|e| e.0)
                .filter(|s| s.im > 1e-2)
                .max_by(|a, b| (a.re / a.norm()).total_cmp(&(b.re / b.norm())))
                .filter(|s| s.re > GROWTH_THRESHOLD * s.norm()),
        )
    };
    // Start where every root is damped: below `lo` if it already grows.
    let mut lo = lo;
    for _ in 0..8 {
        if growing(lo)?.is_none() {
            break;
        }
        lo *= 0.5;
    }
    if growing(lo)?.is_some() {
        return None;
    }
    // A model that cannot be built at some speed (no equilibrium) ends the
    // search there.
    let mut lost = false;
    let v = crate::numerics::first_onset((lo, hi, step), 1e-10, |v| match growing(v) {
        Some(g) => g.is_some(),
        None => {
            lost = true;
            true
        }
    })?;
    if lost {
        return None;
    }
    Some((v, growing(v)??))
}
