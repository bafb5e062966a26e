//! The package's exceptions and the conversion of the library's errors.

use aeroflutter::config::InputError as LibInputError;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    _native,
    InputError,
    PyValueError,
    "Bad input: every problem found, each naming its key and the allowed range (`problems`)."
);
pyo3::create_exception!(
    _native,
    SimulationError,
    PyRuntimeError,
    "A run that failed: `step`, `time`, `quantity`, `value` when it diverged, and what was computed before (`history`, `partial`)."
);

/// An [`InputError`] with `problems` (one message per key).
pub fn input_error(py: Python<'_>, e: &LibInputError) -> PyErr {
    let err = InputError::new_err(e.to_string().trim_end().to_string());
    let _ = err.value(py).setattr("problems", e.0.clone());
    err
}

/// The error of `Case[key]` for a key that is not a case key:
/// `aeroflutter.UnknownKeyError` (an `InputError` and a `KeyError`), its
/// message naming the nearest valid key, `problems` the one message.
pub fn unknown_key_error(py: Python<'_>, key: &str) -> PyErr {
    let message = aeroflutter::config::unknown_key_message(key);
    let made = py
        .import("aeroflutter")
        .and_then(|m| m.getattr("UnknownKeyError"))
        .and_then(|cls| cls.call1((message.clone(),)));
    match made {
        Ok(value) => {
            let _ = value.setattr("problems", vec![message]);
            PyErr::from_value(value)
        }
        // The module not importable (the native part used alone).
        Err(_) => input_error(py, &LibInputError(vec![message])),
    }
}

/// A [`SimulationError`] with `message` and the attributes `attrs`.
pub fn simulation_error(
    py: Python<'_>,
    message: String,
    attrs: &[(&str, Bound<'_, PyAny>)],
) -> PyErr {
    let err = SimulationError::new_err(message);
    for (k, v) in attrs {
        let _ = err.value(py).setattr(*k, v);
    }
    err
}
