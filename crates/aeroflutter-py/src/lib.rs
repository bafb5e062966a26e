//! `aeroflutter._native`: the Python bindings of aeroflutter.
//!
//! Thin by design: every function here converts its arguments, calls one
//! library job ([`aeroflutter::jobs`]) and converts what it returns. The
//! pure-Python layer (`python/aeroflutter/__init__.py`) wraps the results
//! in small classes and shows progress bars.

mod convert;
mod errors;
mod functions;
mod runner;
mod types;

use pyo3::prelude::*;

/// The native module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("SimulationError", py.get_type::<errors::SimulationError>())?;
    m.add_class::<types::Case>()?;
    m.add_class::<types::Simulation>()?;
    m.add_function(wrap_pyfunction!(types::restore_simulation, m)?)?;
    m.add_function(wrap_pyfunction!(functions::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(functions::theodorsen, m)?)?;
    m.add_function(wrap_pyfunction!(functions::flutter, m)?)?;
    m.add_function(wrap_pyfunction!(functions::damping, m)?)?;
    m.add_function(wrap_pyfunction!(functions::stability, m)?)?;
    m.add_function(wrap_pyfunction!(functions::lco, m)?)?;
    m.add_function(wrap_pyfunction!(functions::bifurcation, m)?)?;
    m.add_function(wrap_pyfunction!(functions::harvest, m)?)?;
    m.add_function(wrap_pyfunction!(functions::continuation, m)?)?;
    m.add_function(wrap_pyfunction!(functions::response, m)?)?;
    m.add_function(wrap_pyfunction!(functions::study_plan, m)?)?;
    m.add_function(wrap_pyfunction!(functions::study_gather, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
