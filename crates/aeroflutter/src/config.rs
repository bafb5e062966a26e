//! Case files: TOML with dotted `section.key=value` overrides (the command
//! line's `--set`), checked key by key (unknown keys with the nearest valid
//! one, wrong types) and then range-validated by the numerics, every
//! problem reported at once. One schema and one set of messages for every
//! front end (feature `toml`).
//!
//! Each field of the `*Keys` structs is the case key of the same name,
//! `section.field` (`cases/table1.toml` lists them all with their defaults
//! and units; `reference` gives the meanings and allowed ranges).
//!
//! ```
//! let resolved = aeroflutter::config::load_text(
//!     Some(("[flow]\nreduced_velocity = 2.1", "example.toml")),
//!     &["aero.elements=10".to_string()],
//! )
//! .unwrap();
//! assert_eq!(resolved.case.aero.elements, 10);
//! assert_eq!(resolved.case.reduced_velocity, 2.1);
//! let bad = aeroflutter::config::load_text(None, &["section.mass_ratoi=3".to_string()]);
//! assert!(bad.unwrap_err().to_string().contains("did you mean `section.mass_ratio`?"));
//! ```

// The `*Keys` fields are the case keys themselves, documented once in
// `cases/table1.toml` and `reference` (see above), not twice.
#![allow(missing_docs)]

use crate::aero::lattice::{
    AeroParameters, Amalgamation, CellSigns, CoreModel, VortexKernel, WakeMethod,
};
use crate::aero::lattice::{NearWake, NearWakeScheme};
use crate::analysis::flutter::FlutterOptions;
use crate::analysis::lco::SettleOptions;
use crate::hamming::CorrectorOptions;
use crate::structure::State;
use crate::{Case, Motion, Section};
use serde::Deserialize;
use std::path::Path;

mod flap;
mod gust;
pub mod harvester;
mod models;
pub mod reference;
mod rig;
pub use rig::{rig_comment, rig_of, source_file};
pub mod schema;
pub use schema::*;

/// The steady-state detection settings of `[lco]`, validated.
pub fn settle_options(f: &CaseFile) -> Result<SettleOptions, InputError> {
    let k = &f.lco;
    let mut problems = Vec::new();
    if !(k.tolerance.is_finite() && k.tolerance > 0.0) {
        problems.push(format!(
            "lco.tolerance = {}: must be a finite number > 0",
            k.tolerance
        ));
    }
    if !(k.rest_amplitude_deg.is_finite() && k.rest_amplitude_deg >= 0.0) {
        problems.push(format!(
            "lco.rest_amplitude_deg = {}: must be a finite number >= 0",
            k.rest_amplitude_deg
        ));
    }
    let mut count = |key: &str, v: i64, min: i64| -> usize {
        if v < min {
            problems.push(format!("{key} = {v}: must be an integer >= {min}"));
        }
        v.max(0) as usize
    };
    let settle_cycles = count("lco.settle_cycles", k.settle_cycles, 1);
    let min_cycles = count("lco.min_cycles", k.min_cycles, 1);
    let max_cycles = count("lco.max_cycles", k.max_cycles, 2);
    let measure_cycles = count("lco.measure_cycles", k.measure_cycles, 1);
    if max_cycles < min_cycles {
        problems.push(format!(
            "lco.max_cycles = {max_cycles}: must be >= lco.min_cycles = {min_cycles}"
        ));
    }
    if !problems.is_empty() {
        return Err(InputError(problems));
    }
    Ok(SettleOptions {
        tolerance: k.tolerance,
        settle_cycles,
        rest_amplitude: k.rest_amplitude_deg.to_radians(),
        min_cycles,
        max_cycles,
        measure_cycles,
    })
}

/// The flutter-search settings of `[flutter]`, validated.
pub fn flutter_options(f: &CaseFile) -> Result<FlutterOptions, InputError> {
    let k = &f.flutter;
    let mut problems = Vec::new();
    let mut positive = |key: &str, v: f64| {
        if !(v.is_finite() && v > 0.0) {
            problems.push(format!("{key} = {v}: must be a finite number > 0"));
        }
    };
    positive("flutter.tolerance", k.tolerance);
    positive("flutter.cycles", k.cycles);
    if !(k.skip_cycles.is_finite() && k.skip_cycles >= 0.0) {
        problems.push(format!(
            "flutter.skip_cycles = {}: must be a finite number >= 0",
            k.skip_cycles
        ));
    }
    if !(k.hold_semichords.is_finite() && k.hold_semichords >= 0.0) {
        problems.push(format!(
            "flutter.hold_semichords = {}: must be a finite number >= 0",
            k.hold_semichords
        ));
    }
    if k.cycles.is_finite() && k.cycles < 3.0 {
        problems.push(format!(
            "flutter.cycles = {}: must be at least 3 for the identification",
            k.cycles
        ));
    }
    let bracket = match (k.speed_min, k.speed_max) {
        (lo, hi) if lo == 0.0 && hi == 0.0 => None,
        (lo, hi) if lo.is_finite() && hi.is_finite() && 0.0 < lo && lo < hi => Some((lo, hi)),
        (lo, hi) => {
            problems.push(format!(
                "flutter.speed_min = {lo}, flutter.speed_max = {hi}: need 0 < speed_min < speed_max \
                 (or both 0 for a bracket about the Theodorsen flutter speed)"
            ));
            None
        }
    };
    let start = match k.start.as_str() {
        "steady" => crate::analysis::flutter::Start::Steady,
        "hold" => crate::analysis::flutter::Start::Hold,
        other => {
            problems.push(format!(
                "flutter.start = \"{other}\": must be \"steady\" (start in the discrete steady \
                 state) or \"hold\" (hold for flutter.hold_semichords, then release)"
            ));
            crate::analysis::flutter::Start::Steady
        }
    };
    if !problems.is_empty() {
        return Err(InputError(problems));
    }
    Ok(FlutterOptions {
        start,
        tolerance: k.tolerance,
        cycles: k.cycles,
        skip_cycles: k.skip_cycles,
        hold_semichords: k.hold_semichords,
        bracket,
        ..FlutterOptions::default()
    })
}

/// The linear model's settings of `[linear]` and the error tolerance of
/// `[flutter]`, validated.
pub fn linear_options(f: &CaseFile) -> Result<(crate::linear::LinearOptions, f64), InputError> {
    let mut problems = Vec::new();
    let l = &f.linear;
    if !(l.wake_length.is_finite() && (0.5..=10_000.0).contains(&l.wake_length)) {
        problems.push(format!(
            "linear.wake_length = {}: must be a number of chords from 0.5 to 10000",
            l.wake_length
        ));
    }
    if !(l.wake_wavelengths.is_finite() && (0.0..=20.0).contains(&l.wake_wavelengths)) {
        problems.push(format!(
            "linear.wake_wavelengths = {}: must be a number of wavelengths from 0 (off) to 20",
            l.wake_wavelengths
        ));
    }
    let t = f.flutter.error_tolerance;
    if !(t.is_finite() && t > 0.0 && t < 1.0) {
        problems.push(format!(
            "flutter.error_tolerance = {t}: must be a relative error with 0 < error_tolerance < 1"
        ));
    }
    if !problems.is_empty() {
        return Err(InputError(problems));
    }
    Ok((
        crate::linear::LinearOptions {
            wake_length: l.wake_length,
            far_wake: l.far_wake,
            wake_wavelengths: l.wake_wavelengths,
            ..Default::default()
        },
        t,
    ))
}

pub(crate) use crate::numerics::degrees_echoed as round_deg;

const CORE_MODELS: [(&str, CoreModel); 3] = [
    ("lamb_oseen", CoreModel::LambOseen),
    ("algebraic", CoreModel::Algebraic),
    ("singular", CoreModel::Singular),
];

const MOTION_KINDS: [&str; 5] = [
    "free",
    "fixed",
    "harmonic_pitch",
    "harmonic_plunge",
    "harmonic_pitch_plunge",
];

pub(crate) fn core_name(model: CoreModel) -> &'static str {
    name_in(&CORE_MODELS, model)
}

/// The name of `value` in a key's table of values (the first name if it
/// is not there: every table lists every value).
fn name_in<T: PartialEq>(table: &[(&'static str, T)], value: T) -> &'static str {
    table
        .iter()
        .find(|(_, v)| *v == value)
        .map_or(table[0].0, |(n, _)| *n)
}

/// A resolved case: the file's keys with defaults filled in, and the
/// numerics' typed case built from them.
#[derive(Debug, Clone)]
pub struct Resolved {
    /// Every key, defaults filled in (echoed as `case.resolved.toml`).
    pub file: CaseFile,
    /// The case in the numerics' units.
    pub case: Case,
    /// What resolving changed and the user should hear (a flap's hinge
    /// moved onto an element boundary).
    pub warnings: Vec<String>,
    /// The keys as the user gave them, the file's and the overrides',
    /// before any default: a case resolved again from these with more
    /// overrides derives its defaults anew (shedding's core and merge, a
    /// rig's keys), as the command line's `--set` on the same file does.
    pub given: toml::Table,
}

/// Bad input: every problem found, one per line, each naming its key.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError(pub Vec<String>);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "invalid input:")?;
        for p in &self.0 {
            writeln!(f, "  - {p}")?;
        }
        Ok(())
    }
}

impl std::error::Error for InputError {}

impl From<String> for InputError {
    fn from(s: String) -> Self {
        InputError(vec![s])
    }
}

/// Reads an optional case file, applies `--set` overrides and validates.
pub fn load(path: Option<&Path>, sets: &[String]) -> Result<Resolved, InputError> {
    match path {
        None => load_text(None, sets),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| format!("cannot read case file {}: {e}", p.display()))?;
            load_text(Some((&text, &p.display().to_string())), sets)
        }
    }
}

/// [`load`] from the text of a case file (and the name to report it by).
pub fn load_text(text: Option<(&str, &str)>, sets: &[String]) -> Result<Resolved, InputError> {
    resolve(text, sets, &[])
}

/// [`load_text`] with overrides given as typed values (`("flow.reduced_velocity",
/// 2.1)`), as the Python package passes them, applied after the `--set`
/// strings `sets`. The same schema, checks and messages.
pub fn resolve(
    text: Option<(&str, &str)>,
    sets: &[String],
    values: &[(String, toml::Value)],
) -> Result<Resolved, InputError> {
    let mut table = match text {
        None => toml::Table::new(),
        Some((text, name)) => text
            .parse::<toml::Table>()
            .map_err(|e| format!("case file {name} is not valid TOML: {e}"))?,
    };
    let mut problems = Vec::new();
    for s in sets {
        if let Err(e) = apply_override(&mut table, s) {
            problems.push(e);
        }
    }
    for (key, value) in values {
        if let Err(e) = insert_override(&mut table, key, value.clone(), key) {
            problems.push(e);
        }
    }
    // Keys that fail the schema check are reported and dropped, so that
    // the range checks of the rest are reported in the same message.
    for (section, key) in check_schema(&table, &mut problems) {
        match key {
            None => {
                table.remove(&section);
            }
            Some(k) => {
                if let Some(t) = table.get_mut(&section).and_then(|v| v.as_table_mut()) {
                    t.remove(&k);
                }
            }
        }
    }
    let given_table = table.clone();
    // Shedding's own vortex core unless the case sets one.
    let given = |key: &str| table.get("aero").and_then(|a| a.get(key)).is_some();
    let core_given = given("core_radius");
    let core_model_given = given("core_model");
    let merge_given = given("amalgamate_beyond_chords") || given("amalgamate_tolerance");
    let signs_given = given("amalgamate_signs");
    let scheme_given = given("near_wake_scheme");
    let substeps_given = given("convection_substeps");
    let file = CaseFile::deserialize(toml::Value::Table(table));
    let mut file = match file {
        Ok(f) => f,
        Err(e) => {
            problems.push(format!("case file: {e}"));
            return Err(InputError(problems));
        }
    };
    problems.extend(rig::apply_rig(&mut file));
    let shedding_core = shedding_core_radius(file.aero.elements);
    let mut warnings = Vec::new();
    if file.aero.leading_edge == "lesp" {
        if !merge_given && file.aero.far_wake == "amalgamate" {
            // Shedding's own merge, nearer the plate (see
            // `Amalgamation::SHEDDING`).
            file.aero.amalgamate_beyond_chords = Amalgamation::SHEDDING.beyond_chords;
            file.aero.amalgamate_tolerance = Amalgamation::SHEDDING.tolerance;
        }
        // A separated wake mixes both signs in a cell (see `CellSigns`).
        if !signs_given && file.aero.far_wake == "amalgamate" {
            file.aero.amalgamate_signs = cell_signs_name(Amalgamation::SHEDDING.signs).into();
        }
        // The shed layer rolls up over the plate (see `NearWake`).
        if !scheme_given {
            file.aero.near_wake_scheme = scheme_name(NearWake::SHEDDING.scheme).into();
        }
        if !substeps_given {
            file.aero.convection_substeps = NearWake::SHEDDING.substeps as i64;
        }
        if !core_model_given {
            file.aero.core_model = core_name(SHEDDING_CORE_MODEL).into();
        }
        if !core_given {
            file.aero.core_radius = shedding_core;
        } else if file.aero.core_radius < 0.5 {
            warnings.push(format!(
                "warning: aero.core_radius = {} with aero.leading_edge = \"lesp\": leading-edge \
                 vortices pass within an element of the plate's control points, and below half an \
                 element their loads spike; leave the key out for shedding's own core ({} element \
                 lengths here)",
                file.aero.core_radius, shedding_core
            ));
        }
    }
    let elements = usize::try_from(file.aero.elements).unwrap_or(0);
    warnings.extend(flap::snap_hinge(&mut file, elements));
    match to_case(&file) {
        Ok(case) if problems.is_empty() => Ok(Resolved {
            file,
            case,
            warnings,
            given: given_table,
        }),
        Ok(_) => Err(InputError(problems)),
        Err(InputError(more)) => {
            problems.extend(more);
            Err(InputError(problems))
        }
    }
}

/// The values of `aero.near_wake_scheme`.
const NEAR_WAKE_SCHEMES: [(&str, NearWakeScheme); 2] = [
    ("euler", NearWakeScheme::Euler),
    ("heun", NearWakeScheme::Heun),
];

/// The name of a near-wake scheme in `aero.near_wake_scheme`.
pub fn scheme_name(scheme: NearWakeScheme) -> &'static str {
    name_in(&NEAR_WAKE_SCHEMES, scheme)
}

/// The values of `aero.amalgamate_signs`.
const CELL_SIGNS: [(&str, CellSigns); 2] =
    [("by_sign", CellSigns::BySign), ("net", CellSigns::Net)];

/// The name of a far-wake cell's rule for its signs in
/// `aero.amalgamate_signs`.
pub fn cell_signs_name(signs: CellSigns) -> &'static str {
    name_in(&CELL_SIGNS, signs)
}

/// The vortex core model of shedding when `aero.core_model` is not set:
/// the algebraic core `1 / (r^2 + delta^2)`, Krasny's regularisation of a
/// vortex sheet, under which a sheet converges as its vortices' spacing
/// shrinks at a fixed `delta`. On Ramesh et al.'s Case 3A its lift's first
/// harmonic converges monotonically in the elements and the step (nine
/// resolutions up to 80 elements and `dtau = 0.25`), where the Gaussian
/// core's scattered by several degrees between neighbouring resolutions;
/// and it needs no near pass, which made a shedding step cost about twice
/// as much (docs/models.md).
pub const SHEDDING_CORE_MODEL: CoreModel = CoreModel::Algebraic;

/// The vortex core of shedding, in chords, when `aero.core_radius` is not
/// set: 1.3 element lengths at the default 20 elements, a step's travel
/// times the LDVM's 1.3 at the default step.
pub const SHEDDING_CORE_CHORDS: f64 = 0.065;

/// The vortex core radius, element lengths, used with leading-edge
/// shedding (`aero.leading_edge = "lesp"`) when `aero.core_radius` is not
/// set: [`SHEDDING_CORE_CHORDS`] of the chord, at least half an element.
///
/// Leading-edge vortices pass within an element of the bound vortices and
/// of each other; with the attached flow's 0.05 their induced velocities
/// at the control points spike (a plate held at 16 deg: `cl` from -814 to
/// 1879; Ramesh et al.'s Case 3A: -633 to 274), with half an element or
/// more they stay bounded (16 deg: 1.12 to 1.51 at 0.5, 1.17 to 1.56 at
/// 1.3). The core is held in chords, not tied to the step as the LDVM's
/// `1.3 U dt`: a regularised sheet converges as its vortices' spacing
/// shrinks under a fixed core, while a core that shrinks with the step
/// makes every resolution a different model (Case 3A's lift's phase moved
/// from 57 to 72.5 deg from 20 elements at `dtau = 1` to 40 at 0.5 with
/// the tied core, by 15 times its scatter between runs; with the core in
/// chords the nine resolutions up to 80 elements and 0.25 lie within 49
/// to 59 deg; docs/models.md).
pub fn shedding_core_radius(elements: i64) -> f64 {
    (SHEDDING_CORE_CHORDS * elements.max(0) as f64).max(0.5)
}

/// `section.key=value`: the value is read as a TOML value (`2.1`, `true`,
/// `"fixed"`), or else taken as a bare string (`fixed`).
fn apply_override(table: &mut toml::Table, spec: &str) -> Result<(), String> {
    let (key, raw) = spec
        .split_once('=')
        .ok_or_else(|| format!("--set {spec}: expected section.key=value"))?;
    let raw = raw.trim();
    let value = format!("v = {raw}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()));
    insert_override(table, key.trim(), value, &format!("--set {spec}"))
}

/// Sets the dotted `key` (`section.key`) of the case table to `value`;
/// `what` names the override in errors.
fn insert_override(
    table: &mut toml::Table,
    key: &str,
    value: toml::Value,
    what: &str,
) -> Result<(), String> {
    let (section, name) = key
        .split_once('.')
        .filter(|(s, n)| !s.is_empty() && !n.is_empty() && !n.contains('.'))
        .ok_or_else(|| {
            format!("{what}: the key must be section.key, e.g. flow.reduced_velocity")
        })?;
    let entry = table
        .entry(section.to_string())
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    match entry {
        toml::Value::Table(t) => {
            t.insert(name.to_string(), value);
            Ok(())
        }
        _ => Err(format!("{what}: `{section}` is not a section")),
    }
}

/// Unknown sections and keys (with the nearest valid key) and wrong value
/// types, checked against the defaults. Returns the offending
/// `(section, key)` paths (`key = None` for a whole section).
fn check_schema(table: &toml::Table, problems: &mut Vec<String>) -> Vec<(String, Option<String>)> {
    let mut bad = Vec::new();
    let defaults = schema_table();
    let all_keys = dotted_keys(&defaults);
    for (section, value) in table {
        let Some(known) = defaults.get(section).and_then(|v| v.as_table()) else {
            problems.push(format!(
                "unknown section `[{section}]`; the sections are {}",
                defaults
                    .keys()
                    .map(|k| format!("[{k}]"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
            bad.push((section.clone(), None));
            continue;
        };
        let Some(keys) = value.as_table() else {
            problems.push(format!(
                "`{section}` must be a section ([{section}]) of keys"
            ));
            bad.push((section.clone(), None));
            continue;
        };
        for (key, v) in keys {
            let path = format!("{section}.{key}");
            match known.get(key) {
                None => {
                    problems.push(unknown_key(&path, &all_keys));
                    bad.push((section.clone(), Some(key.clone())));
                }
                Some(default) => {
                    if let Some(expected) = type_mismatch(default, v) {
                        problems.push(format!("{path} = {v}: expected {expected}"));
                        bad.push((section.clone(), Some(key.clone())));
                    }
                }
            }
        }
    }
    bad
}

/// Every section and key of the schema at its default, as a TOML table:
/// the defaults' case file with the `[flap]` table, which a case without
/// a flap leaves out but whose keys are known all the same.
pub(crate) fn schema_table() -> toml::Table {
    let mut defaults = toml::Table::try_from(CaseFile::default()).expect("defaults serialise");
    defaults.insert(
        "flap".into(),
        toml::Value::try_from(schema::FlapKeys::default()).expect("defaults serialise"),
    );
    defaults
}

/// The `section.key` paths of a case table.
fn dotted_keys(table: &toml::Table) -> Vec<String> {
    table
        .iter()
        .flat_map(|(s, v)| {
            v.as_table()
                .into_iter()
                .flat_map(move |t| t.keys().map(move |k| format!("{s}.{k}")))
        })
        .collect()
}

fn type_mismatch(default: &toml::Value, v: &toml::Value) -> Option<&'static str> {
    use toml::Value as V;
    match (default, v) {
        (V::Float(_), V::Float(_) | V::Integer(_)) => None,
        (V::Float(_), _) => Some("a number"),
        (V::Integer(_), V::Integer(_)) => None,
        (V::Integer(_), _) => Some("an integer"),
        (V::String(_), V::String(_)) => None,
        (V::String(_), _) => Some("a string"),
        (V::Boolean(_), V::Boolean(_)) => None,
        (V::Boolean(_), _) => Some("true or false"),
        _ => None,
    }
}

/// The message for a dotted key that is not a case key: it names the key
/// and the nearest valid one (`unknown key `section.mass_ration`; did you
/// mean `section.mass_ratio`?`), as the case files' check does.
pub fn unknown_key_message(path: &str) -> String {
    let defaults = toml::Table::try_from(CaseFile::default()).expect("defaults serialise");
    unknown_key(path, &dotted_keys(&defaults))
}

/// [`unknown_key_message`] against the dotted keys `all_keys`.
fn unknown_key(path: &str, all_keys: &[String]) -> String {
    format!(
        "unknown key `{path}`; did you mean `{}`?",
        nearest(path, all_keys)
    )
}

/// The candidate closest to `key` in edit distance.
fn nearest<'a>(key: &str, candidates: &'a [String]) -> &'a str {
    candidates
        .iter()
        .min_by_key(|c| {
            // Compare the key name alone too, for a key under the wrong section.
            let name = key.rsplit('.').next().unwrap_or(key);
            let cname = c.rsplit('.').next().unwrap_or(c);
            strsim::levenshtein(key, c).min(strsim::levenshtein(name, cname) + 1)
        })
        .map(std::string::String::as_str)
        .unwrap_or("")
}

/// Converts the file's keys to the numerics' case and validates it.
pub fn to_case(f: &CaseFile) -> Result<Case, InputError> {
    let mut problems = Vec::new();
    let Counts {
        elements,
        steps,
        max_iterations,
        hold_steps,
        fmm_order,
        convection_substeps,
    } = counts(f, &mut problems);
    let near_wake_scheme = one_of(
        "aero.near_wake_scheme",
        &f.aero.near_wake_scheme,
        &NEAR_WAKE_SCHEMES,
        "must be \"euler\" (the paper's explicit step) or \"heun\" (second order)",
        &mut problems,
    );
    let wake_method = one_of(
        "aero.wake_method",
        &f.aero.wake_method,
        &[
            ("auto", WakeMethod::Auto),
            ("direct", WakeMethod::Direct),
            ("fmm", WakeMethod::Fmm),
        ],
        "must be one of \"auto\", \"direct\", \"fmm\"",
        &mut problems,
    );
    let load_scheme = one_of(
        "aero.load_scheme",
        &f.aero.load_scheme,
        &[
            ("paper", crate::aero::lattice::LoadScheme::Paper),
            (
                "second_order",
                crate::aero::lattice::LoadScheme::SecondOrder,
            ),
        ],
        "must be \"paper\" (the paper's scheme, first order in the elements) or \
         \"second_order\" (element-averaged potential, second-order rate)",
        &mut problems,
    );
    let (aero_model, leading_edge) = models::aero_model_of(f, &mut problems);
    let far_wake = models::far_wake_of(f, &mut problems);
    let model = one_of(
        "aero.core_model",
        &f.aero.core_model,
        &CORE_MODELS,
        &format!(
            "must be one of {}",
            CORE_MODELS.map(|(n, _)| format!("\"{n}\"")).join(", ")
        ),
        &mut problems,
    );
    let fail_on_unconverged = one_of(
        "run.on_corrector_failure",
        &f.run.on_corrector_failure,
        &[("warn", false), ("fail", true)],
        "must be \"warn\" or \"fail\"",
        &mut problems,
    );
    if !["auto", "off", "full"].contains(&f.lco.error_bar.as_str()) {
        problems.push(format!(
            "lco.error_bar = \"{}\": must be \"auto\" (companions at a half and a quarter of \
             the elements), \"off\" or \"full\" (at half and twice the elements)",
            f.lco.error_bar
        ));
    }
    if !(f.run.memory_budget_mb.is_finite() && f.run.memory_budget_mb > 0.0) {
        problems.push(format!(
            "run.memory_budget_mb = {}: must be a finite number > 0",
            f.run.memory_budget_mb
        ));
    }
    let motion = motion_of(&f.motion, &mut problems);
    let harvester = harvester::harvester_of(&f.harvester, &mut problems);
    let gust = gust::gust_of(
        &f.gust,
        elements.max(1),
        steps as f64 * f.aero.time_step.abs().min(1e9),
        &mut problems,
    );
    let mut springs = springs_of(&f.structure);
    flap::flap_springs(&f.flap, &mut springs);
    let mut initial = initial_of(&f.initial, elements, &mut problems);
    initial.beta = f.flap.initial_deg.to_radians();
    let case = Case {
        section: Section {
            flap: flap::flap_of(f, elements, &mut problems),
            ..section_of(&f.section)
        },
        springs,
        reduced_velocity: f.flow.reduced_velocity,
        preset_angle: f.flow.preset_angle_deg.to_radians(),
        aero_model,
        aero: AeroParameters {
            elements,
            time_step: f.aero.time_step,
            core: VortexKernel {
                model,
                radius: f.aero.core_radius,
            },
            shed_fraction: f.aero.shed_fraction,
            wake_length: f.aero.wake_length,
            wake_method,
            far_wake,
            fmm_order,
            load_scheme,
            leading_edge,
            near_wake: NearWake {
                scheme: near_wake_scheme,
                substeps: convection_substeps,
            },
        },
        initial,
        about_equilibrium: f.initial.about_equilibrium,
        hold_steps,
        motion,
        steps,
        corrector: CorrectorOptions {
            tolerance: f.run.corrector_tolerance,
            max_iterations,
        },
        max_pitch: f.run.max_pitch_deg.to_radians(),
        fail_on_unconverged,
        harvester,
        gust,
    };
    if let Err(e) = case.validate() {
        // Keys already reported as negative counts are not repeated.
        for p in e.0 {
            if !problems.iter().any(|q| q.starts_with(p.key)) {
                problems.push(p.to_string());
            }
        }
    }
    if problems.is_empty() {
        problems.extend(softening_problem(&case, f));
    }
    if problems.is_empty() {
        Ok(case)
    } else {
        Err(InputError(problems))
    }
}

/// The section of `[section]`.
fn section_of(k: &SectionKeys) -> Section {
    Section {
        mass_ratio: k.mass_ratio,
        frequency_ratio: k.frequency_ratio,
        radius_of_gyration: k.radius_of_gyration,
        elastic_axis: k.elastic_axis,
        cg_offset: k.cg_offset,
        heave_mass_ratio: k.heave_mass_ratio,
        flap: None,
    }
}

/// The springs of `[structure]` (the freeplay given in degrees).
fn springs_of(k: &StructureKeys) -> crate::structure::Springs {
    crate::structure::Springs {
        pitch_cubic: k.pitch_cubic,
        pitch_quadratic: k.pitch_quadratic,
        pitch_quintic: k.pitch_quintic,
        plunge_cubic: k.plunge_cubic,
        pitch_freeplay: k.pitch_freeplay_deg.to_radians(),
        pitch_damping: k.pitch_damping,
        plunge_damping: k.plunge_damping,
        ..crate::structure::Springs::default()
    }
}

/// The initial state of `[initial]` (angles given in degrees; the plunge
/// as `plunge`, element lengths, or `plunge_over_b`, semichords, one of
/// them).
fn initial_of(k: &InitialKeys, elements: usize, problems: &mut Vec<String>) -> State {
    if !k.plunge_over_b.is_finite() {
        problems.push(format!(
            "initial.plunge_over_b = {}: must be finite",
            k.plunge_over_b
        ));
    } else if k.plunge_over_b != 0.0 && k.plunge != 0.0 {
        problems.push(format!(
            "initial.plunge = {} and initial.plunge_over_b = {}: set one of them \
             (plunge in element lengths, plunge_over_b in semichords)",
            k.plunge, k.plunge_over_b
        ));
    }
    let h = if k.plunge_over_b != 0.0 && k.plunge_over_b.is_finite() {
        k.plunge_over_b * 0.5 * elements as f64
    } else {
        k.plunge
    };
    State {
        h,
        alpha: k.pitch_deg.to_radians(),
        h_dot: k.plunge_rate,
        alpha_dot: k.pitch_rate.to_radians(),
        ..State::default()
    }
}

/// The case's counts (negative ones reported in `problems` and taken as 0).
struct Counts {
    elements: usize,
    steps: usize,
    max_iterations: usize,
    hold_steps: usize,
    fmm_order: usize,
    convection_substeps: usize,
}

fn counts(f: &CaseFile, problems: &mut Vec<String>) -> Counts {
    let count = |key: &str, v: i64, problems: &mut Vec<String>| -> usize {
        if v < 0 {
            problems.push(format!("{key} = {v}: must be a positive integer"));
            0
        } else {
            v as usize
        }
    };
    let elements = count("aero.elements", f.aero.elements, problems);
    let steps = count("run.steps", f.run.steps, problems);
    let max_iterations = count(
        "run.max_corrector_iterations",
        f.run.max_corrector_iterations,
        problems,
    );
    count("output.wake_every", f.output.wake_every, problems);
    let hold_steps = count("initial.hold_steps", f.initial.hold_steps, problems);
    let fmm_order = count("aero.fmm_order", f.aero.fmm_order, problems);
    let convection_substeps = count(
        "aero.convection_substeps",
        f.aero.convection_substeps,
        problems,
    );
    let c = f.aero.lesp_critical;
    if !(c.is_finite() && c > 0.0 && c <= 10.0) {
        problems.push(format!(
            "aero.lesp_critical = {c}: must be a leading-edge suction parameter with \
             0 < lesp_critical <= 10 (0.19 for a flat plate's sharp leading edge)"
        ));
    }
    Counts {
        elements,
        steps,
        max_iterations,
        hold_steps,
        fmm_order,
        convection_substeps,
    }
}

/// The value named `value` among `options` (the first if none: the error
/// goes to `problems` as `key = "value": must`).
fn one_of<T: Copy>(
    key: &str,
    value: &str,
    options: &[(&str, T)],
    must: &str,
    problems: &mut Vec<String>,
) -> T {
    match options.iter().find(|(name, _)| *name == value) {
        Some((_, t)) => *t,
        None => {
            problems.push(format!("{key} = \"{value}\": {must}"));
            options[0].1
        }
    }
}

/// The motion of `[motion]` (free if its kind is unknown, with the error in
/// `problems`).
fn motion_of(m: &MotionKeys, problems: &mut Vec<String>) -> Motion {
    match m.kind.as_str() {
        "free" => Motion::Free,
        "fixed" => Motion::Fixed,
        "harmonic_pitch" => Motion::HarmonicPitch {
            amplitude: m.pitch_amplitude_deg.to_radians(),
            reduced_frequency: m.reduced_frequency,
        },
        "harmonic_plunge" => Motion::HarmonicPlunge {
            amplitude: m.plunge_amplitude,
            reduced_frequency: m.reduced_frequency,
        },
        "harmonic_pitch_plunge" => Motion::HarmonicPitchPlunge {
            pitch_amplitude: m.pitch_amplitude_deg.to_radians(),
            plunge_amplitude: m.plunge_amplitude_chords,
            phase: m.phase_deg.to_radians(),
            reduced_frequency: m.reduced_frequency,
        },
        other => {
            problems.push(format!(
                "motion.kind = \"{other}\": must be one of {}",
                MOTION_KINDS.map(|k| format!("\"{k}\"")).join(", ")
            ));
            Motion::Free
        }
    }
}

/// A softening spring can leave no static equilibrium where the linear one
/// has one: the key to blame, rather than a failure later.
fn softening_problem(case: &Case, f: &CaseFile) -> Option<String> {
    if case.springs.is_linear() || case.preset_angle == 0.0 {
        return None;
    }
    let at = |springs: &crate::structure::Springs| {
        let mut c = case.clone();
        c.springs = *springs;
        crate::equilibrium::case_equilibrium(&c, case.reduced_velocity)
    };
    if at(&case.springs).is_some() || at(&Default::default()).is_none() {
        return None;
    }
    let key = if case.springs.pitch_quintic < 0.0 {
        format!("structure.pitch_quintic = {}", f.structure.pitch_quintic)
    } else if case.springs.pitch_cubic < 0.0 {
        format!("structure.pitch_cubic = {}", f.structure.pitch_cubic)
    } else {
        format!("structure.plunge_cubic = {}", f.structure.plunge_cubic)
    };
    Some(format!(
        "{key}: with it the section has no static equilibrium at V = {} and preset angle {} deg \
         (the softened spring cannot balance the steady load); use a smaller softening or a lower speed",
        f.flow.reduced_velocity, f.flow.preset_angle_deg
    ))
}

#[cfg(test)]
mod tests;
