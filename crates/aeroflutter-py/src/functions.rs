//! The analyses: one library job each, run without the GIL.

use crate::convert::{arrays, history_dict, json_to_py};
use crate::errors::{input_error, simulation_error};
use crate::runner::blocking;
use crate::types::{Case, run_error, wake_dict};
use aeroflutter::jobs::simulate::{Outcome, Run, Timing, summary};
use aeroflutter::jobs::{self, Hooks, Progress};
use pyo3::exceptions::PyKeyboardInterrupt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The result dict every analysis returns: `doc` (the command line's JSON
/// document) and `warnings`.
fn result<'py>(
    py: Python<'py>,
    doc: &serde_json::Value,
    warnings: &[String],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("doc", json_to_py(py, doc)?)?;
    d.set_item("warnings", warnings.to_vec())?;
    Ok(d)
}

/// Raises `SimulationError` when some analyses of a job failed (the
/// others' results are in the error's `partial`), `KeyboardInterrupt` if
/// one of them stopped because of Ctrl-C (told by the typed failure).
fn check_failures(
    py: Python<'_>,
    failures: &[jobs::Failure],
    doc: &serde_json::Value,
) -> PyResult<()> {
    if failures.is_empty() {
        return Ok(());
    }
    if failures.iter().any(|f| f.interrupted) {
        return Err(PyKeyboardInterrupt::new_err("interrupted"));
    }
    Err(simulation_error(
        py,
        format!(
            "{} of the analyses failed: {}",
            failures.len(),
            jobs::Failure::join(failures)
        ),
        &[("partial", json_to_py(py, doc)?)],
    ))
}

/// A document that cannot be serialised (a bug) as a Python error.
fn to_py_error(e: serde_json::Error) -> PyErr {
    pyo3::exceptions::PyRuntimeError::new_err(format!("cannot serialise the result: {e}"))
}

fn hooks(counters: &crate::runner::Counters) -> Hooks<'_> {
    Hooks {
        progress: counters,
        store: None,
    }
}

/// One time-domain run of `case` (`run.steps` steps): history, wake,
/// summary and wake snapshots.
#[pyfunction]
#[pyo3(signature = (case, progress = None))]
pub fn simulate<'py>(
    py: Python<'py>,
    case: &Case,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let resolved = &case.resolved;
    let mut run = Run::new(resolved).map_err(|e| input_error(py, &e))?;
    let started = std::time::Instant::now();
    let steps = resolved.case.steps;
    let outcome = blocking(py, progress, |counters| {
        counters.set_total(steps as u64);
        run.run_to(steps, counters, None)
    })?;
    let wall = started.elapsed().as_secs_f64();
    match &outcome {
        Outcome::Reached => {}
        Outcome::Interrupted => return Err(PyKeyboardInterrupt::new_err("interrupted")),
        Outcome::Failed(e) => return Err(run_error(py, &run, e)),
    }
    let doc = summary(
        resolved,
        &run,
        &outcome,
        Timing {
            wall_time_s: wall,
            first_step: 0,
        },
    );
    let d = PyDict::new(py);
    d.set_item(
        "history",
        history_dict(py, &run.history, resolved.case.semichord())?,
    )?;
    d.set_item("wake", wake_dict(py, &run)?)?;
    let doc = serde_json::to_value(&doc).map_err(to_py_error)?;
    d.set_item("summary", json_to_py(py, &doc)?)?;
    d.set_item("warnings", run.simulation.warnings().to_vec())?;
    let snapshots = PyList::empty(py);
    for s in &run.snapshots {
        let a = arrays(
            py,
            vec![
                ("x", s.x.clone()),
                ("y", s.y.clone()),
                ("gamma", s.gamma.clone()),
            ],
        )?;
        a.set_item("step", s.step)?;
        a.set_item("time", s.time)?;
        snapshots.append(a)?;
    }
    d.set_item("snapshots", snapshots)?;
    Ok(d)
}

/// The classical flutter point (V-g and p-k) and the p-k curves.
#[pyfunction]
pub fn theodorsen<'py>(py: Python<'py>, case: &Case) -> PyResult<Bound<'py, PyDict>> {
    let report = jobs::theodorsen::theodorsen(&case.resolved);
    let doc = serde_json::to_value(&report.document).map_err(to_py_error)?;
    result(py, &doc, &[])
}

/// The flutter speed at each preset angle.
#[pyfunction]
#[pyo3(signature = (case, preset_angles = None, method = "time", convergence_levels = None, progress = None))]
pub fn flutter<'py>(
    py: Python<'py>,
    case: &Case,
    preset_angles: Option<Vec<f64>>,
    method: &str,
    convergence_levels: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    use jobs::flutter::{FlutterJob, FlutterRequest, Method};
    let request = FlutterRequest {
        preset_angles,
        method: Method::parse(method, "method").map_err(|e| input_error(py, &e))?,
        convergence_levels,
    };
    let job = FlutterJob::new(&case.resolved, &request, "preset_angles")
        .map_err(|e| input_error(py, &e))?;
    let report = blocking(py, progress, |c| job.run(hooks(c)))?;
    let doc = serde_json::to_value(&report.document).map_err(to_py_error)?;
    check_failures(py, &report.failures, &doc)?;
    result(py, &doc, &report.warnings)
}

/// Damping and frequency of the dominant mode at each speed and angle.
#[pyfunction]
#[pyo3(signature = (case, speeds, preset_angles = None, progress = None))]
pub fn damping<'py>(
    py: Python<'py>,
    case: &Case,
    speeds: Vec<f64>,
    preset_angles: Option<Vec<f64>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let job = jobs::damping::DampingJob::new(
        &case.resolved,
        &speeds,
        preset_angles.as_deref(),
        ("speeds", "preset_angles"),
    )
    .map_err(|e| input_error(py, &e))?;
    let report = blocking(py, progress, |c| job.run(hooks(c)))?;
    let doc = serde_json::to_value(&report.document).map_err(to_py_error)?;
    check_failures(py, &report.failures, &doc)?;
    result(py, &doc, &job.warnings)
}

/// Eigenvalues of the linearised UVLM along V, the flutter point and its
/// error bar, per preset angle.
#[pyfunction]
#[pyo3(signature = (case, speeds = None, preset_angles = None, levels = 3, terms = false, progress = None))]
pub fn stability<'py>(
    py: Python<'py>,
    case: &Case,
    speeds: Option<Vec<f64>>,
    preset_angles: Option<Vec<f64>>,
    levels: usize,
    terms: bool,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    use jobs::stability::{StabilityFailure, StabilityRequest, stability};
    let request = StabilityRequest {
        speeds,
        preset_angles,
        levels,
        terms,
    };
    let resolved = &case.resolved;
    let report = blocking(py, progress, |_| {
        stability(resolved, &request, ("speeds", "preset_angles"))
    })?;
    let report = match report {
        Ok(r) => r,
        Err(StabilityFailure::Input(e)) => return Err(input_error(py, &e)),
        Err(StabilityFailure::Terms(e)) => {
            return Err(simulation_error(py, format!("terms: {e}"), &[]));
        }
    };
    let doc = serde_json::to_value(&report.document).map_err(to_py_error)?;
    check_failures(py, &report.failures, &doc)?;
    let d = result(py, &doc, &report.warnings)?;
    if let Some(t) = &report.terms {
        let t = serde_json::to_value(t).map_err(to_py_error)?;
        d.set_item("terms", json_to_py(py, &t)?)?;
    }
    Ok(d)
}

/// One limit cycle in detail.
#[pyfunction]
#[pyo3(signature = (case, wake_length = None, hold_semichords = 40.0, progress = None))]
pub fn lco<'py>(
    py: Python<'py>,
    case: &Case,
    wake_length: Option<f64>,
    hold_semichords: f64,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let job = jobs::lco::LcoJob::new(
        &case.resolved,
        wake_length,
        hold_semichords,
        ("wake_length", "hold_semichords"),
    )
    .map_err(|e| input_error(py, &e))?;
    let report = blocking(py, progress, |c| job.run(hooks(c)))?;
    let report = match report {
        Ok(r) => r,
        Err(aeroflutter::SimulationError::Interrupted { .. }) => {
            return Err(PyKeyboardInterrupt::new_err("interrupted"));
        }
        Err(e) => return Err(simulation_error(py, e.to_string(), &[])),
    };
    let doc = serde_json::to_value(&report.document).map_err(to_py_error)?;
    let d = result(py, &doc, &job.warnings)?;
    let window = &report.cycle.window;
    let mut columns = vec![("time", window.iter().map(|o| o.time).collect::<Vec<f64>>())];
    for (i, name) in aeroflutter::analysis::lco::QUANTITIES.iter().enumerate() {
        columns.push((name, window.iter().map(|o| o.values[i]).collect()));
    }
    columns.push(("voltage", window.iter().map(|o| o.voltage).collect()));
    columns.push(("power", window.iter().map(|o| o.power).collect()));
    d.set_item("window", arrays(py, columns)?)?;
    let (pa, pd): (Vec<f64>, Vec<f64>) = report.section.iter().copied().unzip();
    d.set_item(
        "poincare",
        arrays(py, vec![("alpha", pa), ("alpha_dot", pd)])?,
    )?;
    Ok(d)
}

/// Limit-cycle measures along V by continuation, per preset angle.
#[pyfunction]
#[pyo3(signature = (case, speeds, preset_angles = None, direction = "both", wake_length = None, hold_semichords = 40.0, flutter_search = true, progress = None))]
#[allow(clippy::too_many_arguments)]
pub fn bifurcation<'py>(
    py: Python<'py>,
    case: &Case,
    speeds: Vec<f64>,
    preset_angles: Option<Vec<f64>>,
    direction: &str,
    wake_length: Option<f64>,
    hold_semichords: f64,
    flutter_search: bool,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    use jobs::bifurcation::{BifurcationJob, BifurcationRequest, directions};
    let request = BifurcationRequest {
        speeds,
        preset_angles: jobs::angles_or_case(preset_angles.as_deref(), &case.resolved.file),
        directions: directions(direction, "direction").map_err(|e| input_error(py, &e))?,
        wake_length,
        hold_semichords,
        flutter_search,
    };
    let job = BifurcationJob::new(
        &case.resolved,
        &request,
        ["speeds", "preset_angles", "wake_length", "hold_semichords"],
    )
    .map_err(|e| input_error(py, &e))?;
    let report = blocking(py, progress, |c| job.run(hooks(c)))?;
    let doc = serde_json::to_value(&report.document).map_err(to_py_error)?;
    check_failures(py, &report.failures, &doc)?;
    result(py, &doc, &job.warnings)
}

/// A harvester's cut-in speed against its load and the power map of the
/// settled limit cycles (`aeroflutter harvest`).
#[pyfunction]
#[pyo3(signature = (case, speeds = None, loads = None, hold_semichords = 40.0, progress = None))]
pub fn harvest<'py>(
    py: Python<'py>,
    case: &Case,
    speeds: Option<Vec<f64>>,
    loads: Option<Vec<f64>>,
    hold_semichords: f64,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let job = jobs::harvest::HarvestJob::new(&case.resolved, speeds, loads, hold_semichords)
        .map_err(|e| input_error(py, &e))?;
    let doc = blocking(py, progress, |c| job.run(hooks(c)))?;
    let warnings = doc.warnings.clone();
    let doc = serde_json::to_value(&doc).map_err(to_py_error)?;
    result(py, &doc, &warnings)
}

/// Branches of limit cycles from the Hopf point, with Floquet multipliers
/// and located bifurcations (`aeroflutter continuation`).
#[pyfunction]
#[pyo3(signature = (case, speeds = None, preset_angles = None, step = 0.05, max_points = 300, steps_per_period = 256, wake_length = 30.0, free_wake = 1.5, progress = None))]
#[allow(clippy::too_many_arguments)]
pub fn continuation<'py>(
    py: Python<'py>,
    case: &Case,
    speeds: Option<(f64, f64)>,
    preset_angles: Option<Vec<f64>>,
    step: f64,
    max_points: usize,
    steps_per_period: usize,
    wake_length: f64,
    free_wake: f64,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    use jobs::continuation::{ContinuationFailure, ContinuationJob, ContinuationRequest};
    let request = ContinuationRequest {
        speeds,
        preset_angles,
        step,
        max_points,
        steps_per_period,
        wake_length,
        free_wake,
    };
    let job = ContinuationJob::new(&case.resolved, &request).map_err(|e| input_error(py, &e))?;
    let doc = match blocking(py, progress, |c| job.run(hooks(c)))? {
        Ok(d) => d,
        Err(ContinuationFailure::Input(e)) => return Err(input_error(py, &e)),
        Err(ContinuationFailure::Interrupted) => {
            return Err(pyo3::exceptions::PyKeyboardInterrupt::new_err(
                "continuation interrupted",
            ));
        }
    };
    let warnings = doc.warnings.clone();
    let doc = serde_json::to_value(&doc).map_err(to_py_error)?;
    result(py, &doc, &warnings)
}

/// The linear model's frequency response to a gust, pitch or plunge
/// (`aeroflutter response`).
#[pyfunction]
#[pyo3(signature = (case, input = "gust", frequencies = None))]
pub fn response<'py>(
    py: Python<'py>,
    case: &Case,
    input: &str,
    frequencies: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    use jobs::response::{ResponseJob, input_of};
    let input = input_of(input).map_err(|e| input_error(py, &e))?;
    let frequencies =
        frequencies.unwrap_or_else(|| (1..=100).map(|i| 0.02 * f64::from(i)).collect());
    let job =
        ResponseJob::new(&case.resolved, input, &frequencies).map_err(|e| input_error(py, &e))?;
    let doc = py
        .detach(|| job.run())
        .map_err(|e| simulation_error(py, e.to_string(), &[]))?;
    let warnings = doc.warnings.clone();
    let doc = serde_json::to_value(&doc).map_err(to_py_error)?;
    result(py, &doc, &warnings)
}

/// Plans the study file `study` into the directory `out` (`plan.json`,
/// `study.toml`): the number of points, the varied keys, and whether the
/// plan is new.
#[pyfunction]
pub fn study_plan<'py>(
    py: Python<'py>,
    study: std::path::PathBuf,
    out: std::path::PathBuf,
) -> PyResult<Bound<'py, PyDict>> {
    let (plan, text) = aeroflutter::study::plan_file(&study).map_err(|e| input_error(py, &e))?;
    let new =
        aeroflutter::study::write_plan(&out, &plan, &text).map_err(|e| input_error(py, &e))?;
    let d = PyDict::new(py);
    d.set_item("points", plan.points.len())?;
    d.set_item("keys", plan.keys())?;
    d.set_item("analysis", plan.analysis().name())?;
    d.set_item("new", new)?;
    Ok(d)
}

/// Gathers the study in `dir` (writes `results.csv` and `results.json`):
/// `columns`, `rows` (one dict per point), `missing`, `failed`.
#[pyfunction]
pub fn study_gather<'py>(py: Python<'py>, dir: std::path::PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let g = aeroflutter::study::gather(&dir).map_err(|e| input_error(py, &e))?;
    let d = PyDict::new(py);
    d.set_item("columns", g.columns.clone())?;
    let rows = PyList::empty(py);
    for r in &g.rows {
        rows.append(json_to_py(py, &serde_json::Value::Object(r.clone()))?)?;
    }
    d.set_item("rows", rows)?;
    d.set_item("missing", g.missing.clone())?;
    let failed = PyList::empty(py);
    for (i, m) in &g.failed {
        let f = PyDict::new(py);
        f.set_item("index", i)?;
        f.set_item("message", m)?;
        failed.append(f)?;
    }
    d.set_item("failed", failed)?;
    Ok(d)
}
