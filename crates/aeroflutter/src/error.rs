//! Error types of the numerics.

use std::fmt;

/// One parameter outside its allowed range.
///
/// `key` is the dotted case-file path of the parameter (for example
/// `section.mass_ratio`), so that a front end can report it verbatim.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    /// Dotted case-file path of the parameter, e.g. `aero.elements`.
    pub key: &'static str,
    /// The offending value, as the user wrote it (angles in degrees).
    pub value: String,
    /// The allowed range and, where useful, why.
    pub requirement: String,
}

impl fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}: {}", self.key, self.value, self.requirement)
    }
}

/// Every problem found in a set of parameters, reported together.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", format_list(.0))]
pub struct InvalidParameters(pub Vec<InvalidParameter>);

fn format_list(list: &[InvalidParameter]) -> String {
    list.iter()
        .map(std::string::ToString::to_string)
        .collect::<Vec<_>>()
        .join("; ")
}

/// Collects parameter checks so that all problems are reported at once.
#[derive(Debug, Default)]
pub(crate) struct Checker {
    problems: Vec<InvalidParameter>,
}

impl Checker {
    /// Records a problem with `key` unless `ok` holds.
    pub(crate) fn require(
        &mut self,
        ok: bool,
        key: &'static str,
        value: impl fmt::Display,
        requirement: impl Into<String>,
    ) {
        if !ok {
            self.problems.push(InvalidParameter {
                key,
                value: value.to_string(),
                requirement: requirement.into(),
            });
        }
    }

    /// Requires a finite value strictly greater than `min`.
    pub(crate) fn greater(&mut self, key: &'static str, value: f64, min: f64) {
        self.require(
            value.is_finite() && value > min,
            key,
            value,
            format!("must be a finite number > {min}"),
        );
    }

    /// Requires a finite value `>= min`.
    pub(crate) fn at_least(&mut self, key: &'static str, value: f64, min: f64) {
        self.require(
            value.is_finite() && value >= min,
            key,
            value,
            format!("must be a finite number >= {min}"),
        );
    }

    /// Requires a finite value.
    pub(crate) fn finite(&mut self, key: &'static str, value: f64) {
        self.require(value.is_finite(), key, value, "must be a finite number");
    }

    /// Merges the problems found by another checker.
    pub(crate) fn extend(&mut self, other: Result<(), InvalidParameters>) {
        if let Err(InvalidParameters(list)) = other {
            self.problems.extend(list);
        }
    }

    /// `Ok` if nothing was recorded.
    pub(crate) fn finish(self) -> Result<(), InvalidParameters> {
        if self.problems.is_empty() {
            Ok(())
        } else {
            Err(InvalidParameters(self.problems))
        }
    }
}

/// A run that had to stop.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimulationError {
    /// A state or load became non-finite or exceeded its bound.
    #[error(
        "the simulation diverged at step {step} (time {time}): {quantity} = {value} ({reason})"
    )]
    Diverged {
        /// Step at which the problem was found (1-based; step 0 is the initial state).
        step: usize,
        /// Nondimensional time of that step.
        time: f64,
        /// Name of the quantity, as in the history columns (`alpha`, `cn`, ...).
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// What was violated.
        reason: String,
    },
    /// A stop was requested ([`crate::cancel::request`]) before this step;
    /// nothing was changed, the run can go on after [`crate::cancel::clear`].
    #[error("interrupted before step {step}")]
    Interrupted {
        /// The step that was not taken.
        step: usize,
    },
    /// The corrector did not converge and the policy is to fail.
    #[error(
        "the corrector did not converge at step {step} (time {time}) within {iterations} iterations (run.on_corrector_failure = \"fail\")"
    )]
    CorrectorFailed {
        /// Step.
        step: usize,
        /// Time.
        time: f64,
        /// Iterations performed.
        iterations: usize,
    },
}
