//! The analyses as whole jobs: what each command of the command line and
//! each function of the Python package computes, from a resolved case to
//! the documents (`summary.json`, `flutter.json`, ...) and the data behind
//! their tables and figures.
//!
//! "One library, two shells": the shells parse their inputs, call these
//! functions and write, print or return what they give; they hold no
//! numerics and no orchestration of their own. Nothing here reads or
//! writes files or prints; progress goes through [`Progress`], finished
//! sweep cases through an optional [`Store`], and a stop is requested
//! through [`crate::cancel`].

pub mod accuracy;
pub mod bifurcation;
pub mod continuation;
pub mod cycle_error;
pub mod damping;
pub mod envelope;
pub mod far_wake;
pub mod flap;
pub mod flutter;
pub mod freeplay;
pub mod guard;
pub mod gust;
pub mod harvest;
pub mod lco;
pub mod resolution_check;
pub mod response;
pub mod si;
pub mod simulate;
pub mod stability;
pub mod theodorsen;

use crate::config::InputError;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// Where a long job reports its progress. Every method has an empty
/// default, so a shell implements only what it shows.
pub trait Progress: Sync {
    /// The amount of work expected (steps, runs), when known.
    fn set_total(&self, _total: u64) {}
    /// `n` more units done.
    fn advance(&self, _n: u64) {}
    /// What is being done now (a short sentence).
    fn message(&self, _text: &str) {}
}

/// A [`Progress`] that shows nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct Silent;

impl Progress for Silent {}

/// Finished cases of a sweep, kept so that a rerun skips them (the
/// command line keeps them in `OUT/cases/`). A case's key is a hash of
/// everything it depends on; a store may forget anything.
pub trait Store: Sync {
    /// The text stored under `kind` and `key`, if any.
    fn load(&self, kind: &str, key: &str) -> Option<String>;
    /// Stores `text` under `kind` and `key` (best effort).
    fn store(&self, kind: &str, key: &str, text: &str);
}

/// What a job is given besides its inputs: where its progress goes and
/// where finished cases are kept.
#[derive(Clone, Copy)]
pub struct Hooks<'a> {
    /// Progress of the job.
    pub progress: &'a dyn Progress,
    /// Finished cases, or `None` to keep nothing.
    pub store: Option<&'a dyn Store>,
}

impl Default for Hooks<'_> {
    fn default() -> Self {
        Hooks {
            progress: &Silent,
            store: None,
        }
    }
}

impl Hooks<'_> {
    /// The stored result for `description` under `kind`, or `compute`'s,
    /// which is then stored. The second value says whether it was reused.
    pub fn cached<T, E>(
        &self,
        kind: &str,
        description: &impl Serialize,
        compute: impl FnOnce() -> Result<T, E>,
    ) -> (Result<T, E>, bool)
    where
        T: Serialize + DeserializeOwned,
    {
        let Some(store) = self.store else {
            return (compute(), false);
        };
        // The build's identity too: another version's results are not
        // this one's.
        let key = key(&(BUILD_ID, description));
        if let Some(v) = store
            .load(kind, &key)
            .and_then(|t| serde_json::from_str(&t).ok())
        {
            return (Ok(v), true);
        }
        let r = compute();
        if let Ok(v) = &r
            && let Ok(text) = serde_json::to_string(v)
        {
            store.store(kind, &key, &text);
        }
        (r, false)
    }
}

/// One analysis of a job that failed: what it was, why, and whether it
/// stopped because a stop was requested (Ctrl-C), read from the typed
/// error (a [`SimulationError::Interrupted`] anywhere in its chain of
/// sources), never from its text. Serialised as its message, so the
/// documents' `failures` stay lists of strings.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// What failed and why, e.g. `preset 4 deg: at V = 2.1: ...`.
    pub message: String,
    /// Whether the analysis stopped because a stop was requested.
    pub interrupted: bool,
}

impl Failure {
    /// The failure of `error`.
    pub fn of(error: &(dyn std::error::Error + 'static)) -> Self {
        let mut interrupted = false;
        let mut cause = Some(error);
        while let Some(e) = cause {
            if let Some(crate::SimulationError::Interrupted { .. }) = e.downcast_ref() {
                interrupted = true;
            }
            cause = e.source();
        }
        Self {
            message: error.to_string(),
            interrupted,
        }
    }

    /// The same failure with `context` (which analysis) before its message.
    pub fn within(&self, context: impl std::fmt::Display) -> Self {
        Self {
            message: format!("{context}: {}", self.message),
            interrupted: self.interrupted,
        }
    }

    /// The messages of `failures`, joined by `"; "`.
    pub fn join(failures: &[Failure]) -> String {
        failures
            .iter()
            .map(|f| f.message.as_str())
            .collect::<Vec<_>>()
            .join("; ")
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl Serialize for Failure {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.message)
    }
}

/// This build of the numerics: a hash of the library's sources, made at
/// build time. Part of the keys of the result store (`--out DIR` reruns),
/// not of a study's point names.
pub const BUILD_ID: &str = env!("AEROFLUTTER_BUILD_ID");

/// The key of a case: a 64-bit FNV-1a hash of the JSON of its description
/// (everything the result depends on), as 16 hexadecimal digits.
pub fn key(description: &impl Serialize) -> String {
    let text = serde_json::to_string(description).unwrap_or_default();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// Radians to degrees, rounded to 1e-9 degrees so that angles given in
/// degrees come back exactly (`6.0`, not `6.000000000000001`).
pub fn degrees(rad: f64) -> f64 {
    crate::numerics::degrees_shown(rad)
}

/// Checks `case` at each preset angle (degrees), naming `what` (the option
/// or argument that gave the angles) in errors.
pub fn check_angles(case: &crate::Case, angles: &[f64], what: &str) -> Result<(), InputError> {
    if angles.is_empty() {
        return Err(format!("{what}: give at least one preset angle").into());
    }
    for a in angles {
        if !a.is_finite() {
            return Err(
                format!("{what}: preset angle {a} is not a finite number of degrees").into(),
            );
        }
        let mut c = case.clone();
        c.preset_angle = a.to_radians();
        c.validate()
            .map_err(|e| InputError(e.0.iter().map(|p| format!("{what}: {p}")).collect()))?;
    }
    Ok(())
}

/// Checks that the linearised lattice takes `case`'s flap at each preset
/// angle (degrees): about the unloaded equilibrium only
/// ([`crate::linear::flap_coordinate_allowed`]); any case passes with
/// another model or without a flap.
pub fn check_flap_linearisation(case: &crate::Case, angles: &[f64]) -> Result<(), InputError> {
    if case.aero_info().linearisation != crate::aero::Linearisation::DiscreteLattice {
        return Ok(());
    }
    for &a in angles {
        let mut c = case.clone();
        c.preset_angle = a.to_radians();
        crate::linear::flap_coordinate_allowed(&c).map_err(|e| InputError::from(e.to_string()))?;
    }
    Ok(())
}

/// Checks a list of reduced velocities (each finite and > 0, at least
/// `at_least` of them), naming `what` in errors.
pub fn check_speeds(speeds: &[f64], at_least: usize, what: &str) -> Result<(), InputError> {
    if speeds.len() < at_least {
        return Err(format!(
            "{what}: give at least {at_least} reduced velocit{}",
            if at_least == 1 { "y" } else { "ies" }
        )
        .into());
    }
    match speeds.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        Some(v) => Err(format!("{what}: reduced velocity {v} must be > 0").into()),
        None => Ok(()),
    }
}

/// The preset angles of a job: the ones given, or the case's.
pub fn angles_or_case(given: Option<&[f64]>, file: &crate::config::CaseFile) -> Vec<f64> {
    match given {
        Some(a) => a.to_vec(),
        None => vec![file.flow.preset_angle_deg],
    }
}

/// An owned snapshot of the wake and the plate, in chords.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct WakeSnapshot {
    /// Abscissae, chords.
    pub x: Vec<f64>,
    /// Ordinates, chords.
    pub y: Vec<f64>,
    /// Circulations.
    pub gamma: Vec<f64>,
    /// Whether each vortex was shed at the leading edge (empty: none was).
    #[serde(default)]
    pub leading_edge: Vec<bool>,
    /// Leading and trailing edge, chords.
    pub plate: [(f64, f64); 2],
    /// A flap's hinge, chords (`None` without a flap): the plate is drawn
    /// through it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge: Option<(f64, f64)>,
    /// Caption.
    pub title: String,
}

impl WakeSnapshot {
    /// The current wake of `sim`.
    pub fn of(sim: &crate::Simulation, title: String) -> Self {
        let chord = sim.case().aero.elements as f64;
        let w = sim.wake();
        let case = sim.case();
        let (plate, pose) = match sim.lattice() {
            Some(aero) => (aero.plate().clone(), *aero.pose()),
            None => (
                case.plate(),
                case.structure(case.reduced_velocity)
                    .pose(&sim.current().state()),
            ),
        };
        let (le, te) = (plate.position(&pose, 0.0), plate.trailing_edge(&pose));
        let hinge = plate
            .has_flap()
            .then(|| plate.position(&pose, plate.hinge_x()))
            .map(|(x, y)| (x / chord, y / chord));
        Self {
            x: w.x.iter().map(|v| v / chord).collect(),
            y: w.y.iter().map(|v| v / chord).collect(),
            gamma: w.gamma.clone(),
            leading_edge: w.leading_edge_flags(),
            plate: [(le.0 / chord, le.1 / chord), (te.0 / chord, te.1 / chord)],
            hinge,
            title,
        }
    }
}

/// The far-wake truncation used by long runs: the value asked for, else
/// the case's `aero.wake_length`, else, with a free far wake, `default`
/// chords (an amalgamated far wake keeps every vortex: 0); with a model
/// without a wake (the Wagner model), 0 (and asking for one is bad input).
pub fn long_run_wake_length(
    asked: Option<f64>,
    case: &crate::Case,
    default: f64,
    what: &str,
) -> Result<f64, InputError> {
    let has_wake = case.aero_info().has_wake;
    match asked {
        Some(v) if !has_wake => Err(format!(
            "{what} {v}: aero.model = \"wagner\" has no wake to truncate; leave it out"
        )
        .into()),
        None if !has_wake => Ok(0.0),
        Some(v) if v.is_finite() && v >= 0.0 => Ok(v),
        Some(v) => Err(format!(
            "{what} {v}: must be a finite number >= 0 (chords; 0 keeps every vortex)"
        )
        .into()),
        None if case.aero.wake_length > 0.0 => Ok(case.aero.wake_length),
        None if case.aero.far_wake != crate::aero::lattice::FarWake::Free => Ok(0.0),
        None => Ok(default),
    }
}

/// A classical flutter point as the documents give it (`null` in JSON
/// for a section that does not flutter: `Option<ClassicalPoint>`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClassicalPoint {
    /// Flutter speed `V_F = U / (b w_alpha)`.
    pub flutter_speed: f64,
    /// Reduced frequency `k = w b / U` at flutter.
    pub reduced_frequency: f64,
    /// Flutter frequency `w / w_alpha`.
    pub flutter_frequency: f64,
}

impl ClassicalPoint {
    /// The point of `p` (`None` stays `None`).
    pub fn of(p: Option<crate::theory::flutter::FlutterPoint>) -> Option<Self> {
        p.map(|p| Self {
            flutter_speed: p.reduced_velocity,
            reduced_frequency: p.reduced_frequency,
            flutter_frequency: p.frequency,
        })
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn keys_are_stable_and_distinguish_inputs() {
        assert_eq!(super::key(&(1.0, "a")), super::key(&(1.0, "a")));
        assert_ne!(super::key(&(1.0, "a")), super::key(&(1.0000001, "a")));
    }

    /// A failure knows it was an interrupt from the error's sources, not
    /// its text; its context goes before the message, and it serialises as
    /// that message.
    #[test]
    fn failures_tell_an_interrupt_from_its_type() {
        use crate::SimulationError;
        use crate::analysis::flutter::FlutterError;
        let stopped = FlutterError::Simulation {
            speed: 2.1,
            source: SimulationError::Interrupted { step: 7 },
        };
        let f = super::Failure::of(&stopped).within("preset 4 deg");
        assert!(f.interrupted);
        assert_eq!(f.message, format!("preset 4 deg: {stopped}"));
        assert_eq!(
            serde_json::to_value(&f).unwrap(),
            serde_json::json!(f.message)
        );
        let diverged = FlutterError::Simulation {
            speed: 2.1,
            source: SimulationError::CorrectorFailed {
                step: 7,
                time: 7.0,
                iterations: 20,
            },
        };
        let g = super::Failure::of(&diverged);
        assert!(!g.interrupted);
        assert_eq!(
            super::Failure::join(&[f.clone(), g.clone()]),
            format!("{f}; {g}")
        );
    }
}
