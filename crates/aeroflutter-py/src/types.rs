//! `Case` (a validated case, immutable) and `Simulation` (a run stepped
//! from Python).

use crate::convert::{arrays, history_dict, json_to_py, py_to_toml};
use crate::errors::{input_error, simulation_error};
use crate::runner::blocking;
use aeroflutter::aero::lattice::Origin;
use aeroflutter::config::{self, InputError as LibInputError, Resolved};
use aeroflutter::jobs::simulate::{CheckpointFile, Outcome, Run};
use aeroflutter::{SimulationError as LibSimulationError, StepRecord};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::sync::Mutex;

/// A validated case: every key of the case file, defaults filled in.
#[pyclass(module = "aeroflutter._native", frozen)]
#[derive(Clone)]
pub struct Case {
    pub resolved: Resolved,
    /// Every key written (`case.resolved.toml`), a rig's derived keys at
    /// their defaults so that the text loads again as the same case.
    text: String,
    /// The keys as given, from which `replace` resolves again (so that
    /// shedding's defaults and a rig's derived keys follow the new keys).
    source: String,
}

impl Case {
    pub fn from_resolved(resolved: Resolved) -> PyResult<Self> {
        let err = |e: toml::ser::Error| pyo3::exceptions::PyRuntimeError::new_err(e.to_string());
        let text = toml::to_string(&config::source_file(&resolved.file)).map_err(err)?;
        let source = toml::to_string(&resolved.given).map_err(err)?;
        Ok(Case {
            resolved,
            text,
            source,
        })
    }

    fn build(
        py: Python<'_>,
        text: Option<(&str, &str)>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let mut values = Vec::new();
        let mut problems = Vec::new();
        if let Some(d) = overrides {
            for (k, v) in d.iter() {
                let key: String = match k.extract() {
                    Ok(k) => k,
                    Err(_) => {
                        problems.push(format!(
                            "override key {k}: must be a str like \"flow.reduced_velocity\""
                        ));
                        continue;
                    }
                };
                match py_to_toml(&key, &v) {
                    Ok(t) => values.push((key, t)),
                    Err(e) => problems.push(e),
                }
            }
        }
        let resolved = config::resolve(text, &[], &values);
        match resolved {
            Ok(r) if problems.is_empty() => Case::from_resolved(r),
            Ok(_) => Err(input_error(py, &LibInputError(problems))),
            Err(LibInputError(more)) => {
                problems.extend(more);
                Err(input_error(py, &LibInputError(problems)))
            }
        }
    }
}

#[pymethods]
impl Case {
    /// `Case(overrides=None)`: the paper's Table 1 case, with optional
    /// dotted-key overrides, e.g. `Case({"flow.reduced_velocity": 2.1})`.
    #[new]
    #[pyo3(signature = (overrides = None))]
    fn new(py: Python<'_>, overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        Case::build(py, None, overrides)
    }

    /// The paper's Table 1 case.
    #[staticmethod]
    fn table1(py: Python<'_>) -> PyResult<Self> {
        Case::build(py, None, None)
    }

    /// A case file (TOML); the same as `Case.load`.
    #[staticmethod]
    fn from_file(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        Case::load(py, path)
    }

    /// A case file (TOML).
    #[staticmethod]
    fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        let text = std::fs::read_to_string(&path).map_err(|e| {
            input_error(
                py,
                &LibInputError::from(format!("cannot read case file {}: {e}", path.display())),
            )
        })?;
        Case::build(py, Some((&text, &path.display().to_string())), None)
    }

    /// A case from the text of a case file.
    #[staticmethod]
    fn from_toml(py: Python<'_>, text: &str) -> PyResult<Self> {
        Case::build(py, Some((text, "<text>")), None)
    }

    /// A new case with the dotted keys of `overrides` changed.
    fn replace(&self, py: Python<'_>, overrides: &Bound<'_, PyDict>) -> PyResult<Self> {
        Case::build(py, Some((&self.source, "<case>")), Some(overrides))
    }

    /// Every key as a dict of sections (`case.to_dict()["flow"]["reduced_velocity"]`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v = serde_json::to_value(&self.resolved.file)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        json_to_py(py, &v)
    }

    /// The case file, every key written (`case.resolved.toml`).
    fn to_toml(&self) -> String {
        self.text.clone()
    }

    /// The value of a dotted key, e.g. `case["flow.reduced_velocity"]`.
    fn __getitem__<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        let d = self.to_dict(py)?;
        let found = key
            .split_once('.')
            .and_then(|(s, k)| d.get_item(s).ok().and_then(|t| t.get_item(k).ok()));
        match found {
            Some(v) => Ok(v),
            None => Err(crate::errors::unknown_key_error(py, key)),
        }
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Case>()
            .map(|o| o.get().text == self.text)
            .unwrap_or(false)
    }

    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        self.text.hash(&mut h);
        h.finish()
    }

    fn __repr__(&self) -> String {
        let f = &self.resolved.file;
        format!(
            "Case(reduced_velocity={}, preset_angle_deg={}, mass_ratio={}, frequency_ratio={}, elastic_axis={}, elements={})",
            f.flow.reduced_velocity,
            f.flow.preset_angle_deg,
            f.section.mass_ratio,
            f.section.frequency_ratio,
            f.section.elastic_axis,
            f.aero.elements
        )
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let ctor = py.get_type::<Case>().getattr("from_toml")?;
        // The keys as given: the same case, and `replace` on the copy
        // derives its defaults as on the original.
        let args = PyTuple::new(py, [slf.get().source.clone()])?;
        Ok((ctor, args))
    }
}

/// A record as a dict (`step, time, h, alpha, h_dot, alpha_dot, cn, cm, cl,
/// iterations, converged, total_circulation, lesp, cd, voltage, power,
/// gust_w`).
pub fn record_dict<'py>(py: Python<'py>, r: &StepRecord) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("step", r.step)?;
    d.set_item("time", r.time)?;
    d.set_item("h", r.h)?;
    d.set_item("alpha", r.alpha)?;
    d.set_item("h_dot", r.h_dot)?;
    d.set_item("alpha_dot", r.alpha_dot)?;
    d.set_item("cn", r.cn)?;
    d.set_item("cm", r.cm)?;
    d.set_item("cl", r.cl)?;
    d.set_item("iterations", r.iterations)?;
    d.set_item("converged", r.converged)?;
    d.set_item("total_circulation", r.total_circulation)?;
    d.set_item("lesp", r.lesp)?;
    d.set_item("cd", r.cd)?;
    d.set_item("voltage", r.voltage)?;
    d.set_item("power", r.power)?;
    d.set_item("gust_w", r.gust_w)?;
    Ok(d)
}

/// The wake of a run as arrays (element lengths and chords).
pub fn wake_dict<'py>(py: Python<'py>, run: &Run) -> PyResult<Bound<'py, PyDict>> {
    let w = run.simulation.wake();
    let chord = run.simulation.case().aero.elements as f64;
    let per_chord = |v: &[f64]| v.iter().map(|x| x / chord).collect::<Vec<f64>>();
    arrays(
        py,
        vec![
            ("x", w.x.clone()),
            ("y", w.y.clone()),
            ("gamma", w.gamma.clone()),
            ("x_over_c", per_chord(&w.x)),
            ("y_over_c", per_chord(&w.y)),
            (
                "leading_edge",
                (0..w.len())
                    .map(|k| f64::from(u8::from(w.origin(k) == Origin::LeadingEdge)))
                    .collect(),
            ),
        ],
    )
}

/// The error of a failed run, with the history so far.
pub fn run_error(py: Python<'_>, run: &Run, e: &LibSimulationError) -> PyErr {
    let history = history_dict(py, &run.history, run.simulation.case().semichord())
        .map(pyo3::Bound::into_any)
        .unwrap_or_else(|_| py.None().into_bound(py));
    let mut attrs = vec![("history", history)];
    if let LibSimulationError::Diverged {
        step,
        time,
        quantity,
        value,
        ..
    } = e
    {
        attrs.push((
            "step",
            step.into_pyobject(py)
                .map(pyo3::Bound::into_any)
                .ok()
                .unwrap_or_else(|| py.None().into_bound(py)),
        ));
        attrs.push(("time", pyo3::types::PyFloat::new(py, *time).into_any()));
        attrs.push((
            "quantity",
            pyo3::types::PyString::new(py, quantity).into_any(),
        ));
        attrs.push(("value", pyo3::types::PyFloat::new(py, *value).into_any()));
    }
    simulation_error(py, e.to_string(), &attrs)
}

/// A time-domain run stepped from Python: `step()`, `run(n)`, `state`,
/// `history`, `wake`. Pickles (its checkpoint) and resumes bit for bit.
#[pyclass(module = "aeroflutter._native")]
pub struct Simulation {
    run: Mutex<Run>,
    case: Case,
}

impl Simulation {
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, Run>> {
        self.run.lock().map_err(|_| {
            pyo3::exceptions::PyRuntimeError::new_err("the simulation is in use by another thread")
        })
    }
}

#[pymethods]
impl Simulation {
    /// A new run of `case`, at step 0.
    #[new]
    fn new(py: Python<'_>, case: &Case) -> PyResult<Self> {
        let run = Run::new(&case.resolved).map_err(|e| input_error(py, &e))?;
        Ok(Simulation {
            run: Mutex::new(run),
            case: case.clone(),
        })
    }

    /// One time step; returns the new state (a dict).
    fn step<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let mut run = self.lock()?;
        match run.step() {
            Ok(r) => record_dict(py, &r),
            Err(e) => Err(run_error(py, &run, &e)),
        }
    }

    /// `steps` more time steps (default: up to the case's `run.steps`),
    /// without the GIL; Ctrl-C stops it after a whole step (the simulation
    /// stays usable) and raises `KeyboardInterrupt`. `progress(done,
    /// total, message)` is called about every 50 ms. Returns the state.
    #[pyo3(signature = (steps = None, progress = None))]
    fn run<'py>(
        &self,
        py: Python<'py>,
        steps: Option<usize>,
        progress: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let mut guard = self.lock()?;
        let run: &mut Run = &mut guard;
        let start = run.step_number();
        let target = match steps {
            Some(n) => start + n,
            None => self.case.resolved.case.steps.max(start),
        };
        let outcome = blocking(py, progress, |counters| {
            aeroflutter::jobs::Progress::set_total(counters, (target - start) as u64);
            run.run_to(target, counters, None)
        })?;
        match outcome {
            Outcome::Reached => record_dict(py, run.simulation.current()),
            Outcome::Interrupted => Err(pyo3::exceptions::PyKeyboardInterrupt::new_err(
                "interrupted",
            )),
            Outcome::Failed(e) => Err(run_error(py, run, &e)),
        }
    }

    /// The current state (a dict, as a row of `history.csv`).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let run = self.lock()?;
        record_dict(py, run.simulation.current())
    }

    /// The history so far: the columns of `history.csv` as numpy arrays.
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let run = self.lock()?;
        history_dict(py, &run.history, self.case.resolved.case.semichord())
    }

    /// The wake now: `x`, `y` (element lengths), `gamma`, `x_over_c`,
    /// `y_over_c` as numpy arrays.
    #[getter]
    fn wake<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let run = self.lock()?;
        wake_dict(py, &run)
    }

    /// The case.
    #[getter]
    fn case(&self) -> Case {
        self.case.clone()
    }

    /// Resolution warnings for the case (steps per period, corrector).
    #[getter]
    fn warnings(&self) -> PyResult<Vec<String>> {
        Ok(self.lock()?.simulation.warnings().to_vec())
    }

    /// The checkpoint (JSON text) that `restore_simulation` continues from.
    fn checkpoint(&self) -> PyResult<String> {
        let run = self.lock()?;
        serde_json::to_string(&run.checkpoint())
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let this = slf.borrow();
        let restore = py
            .import("aeroflutter._native")?
            .getattr("restore_simulation")?;
        let args = PyTuple::new(py, [this.case.text.clone(), this.checkpoint()?])?;
        Ok((restore, args))
    }

    fn __repr__(&self) -> String {
        let step = self.run.lock().map(|r| r.step_number()).unwrap_or(0);
        format!("Simulation(step={step}, {})", self.case.__repr__())
    }
}

/// The simulation saved by `Simulation.checkpoint()` (what unpickling calls).
#[pyfunction]
pub fn restore_simulation(
    py: Python<'_>,
    case_toml: &str,
    checkpoint: &str,
) -> PyResult<Simulation> {
    let case = Case::from_toml(py, case_toml)?;
    let file: CheckpointFile = serde_json::from_str(checkpoint)
        .map_err(|e| input_error(py, &LibInputError::from(format!("not a checkpoint: {e}"))))?;
    let run = Run::resume(&case.resolved, &file).map_err(|e| input_error(py, &e))?;
    Ok(Simulation {
        run: Mutex::new(run),
        case,
    })
}
