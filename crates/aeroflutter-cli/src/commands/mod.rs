//! One module per subcommand, and what they share.

pub mod accuracy;
pub mod bifurcation;
pub mod damping;
pub mod flutter;
pub mod lco;
pub mod lists;
pub mod reproduce;
pub mod simulate;
pub mod stability;
pub mod theodorsen;

use crate::config::InputError;
use std::path::PathBuf;

/// Arguments every subcommand takes.
#[derive(Debug, Clone, clap::Args)]
pub struct CommonArgs {
    /// Case file (TOML). Without one, the paper's Table 1 case is run.
    pub case: Option<PathBuf>,
    /// Override a case key, e.g. `--set flow.reduced_velocity=2.1` (repeatable).
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    pub set: Vec<String>,
    /// Directory for the outputs (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// No progress bar and no summary on stdout.
    #[arg(long)]
    pub quiet: bool,
}

/// How a command failed: bad input (exit code 2) or a failure at run time
/// (exit code 1).
#[derive(Debug)]
pub enum CommandError {
    /// The input was rejected before anything ran or was written.
    Input(InputError),
    /// Something failed while running or writing.
    Runtime(anyhow::Error),
    /// SIGINT or SIGTERM: what was computed is written, marked incomplete.
    Interrupted(String),
}

impl From<InputError> for CommandError {
    fn from(e: InputError) -> Self {
        CommandError::Input(e)
    }
}

impl From<anyhow::Error> for CommandError {
    fn from(e: anyhow::Error) -> Self {
        CommandError::Runtime(e)
    }
}

/// Creates the output directory before any work: a path that cannot be a
/// directory (a file on the way, no permission) is bad input (exit 2).
pub fn create_out(out: &std::path::Path) -> Result<(), CommandError> {
    std::fs::create_dir_all(out).map_err(|e| {
        CommandError::Input(InputError(vec![format!(
            "--out {}: cannot create the output directory: {e}",
            out.display()
        )]))
    })
}

/// The line a sweep prints when it reused finished cases of an earlier
/// run (`since` is [`crate::cache::reused`] at the sweep's start).
pub fn reused_note(since: usize, out: &std::path::Path) -> Option<String> {
    let n = crate::cache::reused() - since;
    (n > 0).then(|| {
        format!(
            "  {n} finished case{} reused from {} (delete it to recompute)",
            if n == 1 { "" } else { "s" },
            out.join("cases").display()
        )
    })
}

/// A progress bar on stderr, hidden with `--quiet` or when stderr is not a
/// terminal; `template` is an indicatif template.
fn bar(len: u64, quiet: bool, template: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len);
    let style = indicatif::ProgressStyle::with_template(template)
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> ");
    bar.set_style(style);
    bar
}

/// Progress of a run in time steps.
pub fn progress(len: u64, quiet: bool, what: &str) -> indicatif::ProgressBar {
    bar(
        len,
        quiet,
        &format!("{what} [{{bar:30}}] {{human_pos}}/{{human_len}} steps, eta {{eta}}"),
    )
}

/// Progress counting `unit` (runs, searches), with a message.
pub fn progress_counter(len: u64, quiet: bool, what: &str, unit: &str) -> indicatif::ProgressBar {
    bar(
        len,
        quiet,
        &format!("{what} [{{bar:30}}] {{pos}}/~{{len}} {unit}, {{elapsed}} {{msg}}"),
    )
}

/// An owned snapshot of the wake and the plate, in chords.
pub struct WakeSnapshot {
    /// Abscissae, chords.
    pub x: Vec<f64>,
    /// Ordinates, chords.
    pub y: Vec<f64>,
    /// Circulations.
    pub gamma: Vec<f64>,
    /// Leading and trailing edge, chords.
    pub plate: [(f64, f64); 2],
    /// Caption.
    pub title: String,
}

impl WakeSnapshot {
    /// The current wake of `sim`.
    pub fn of(sim: &aeroflutter::Simulation, title: String) -> Self {
        let chord = sim.case().aero.elements as f64;
        let w = sim.wake();
        let aero = sim.aerodynamics();
        let (le, te) = (
            aero.plate().position(aero.pose(), 0.0),
            aero.plate().trailing_edge(aero.pose()),
        );
        Self {
            x: w.x.iter().map(|v| v / chord).collect(),
            y: w.y.iter().map(|v| v / chord).collect(),
            gamma: w.gamma.clone(),
            plate: [(le.0 / chord, le.1 / chord), (te.0 / chord, te.1 / chord)],
            title,
        }
    }

    /// The snapshot as a figure.
    pub fn figure(&self) -> crate::plot::WakeFigure<'_> {
        crate::plot::WakeFigure {
            x: &self.x,
            y: &self.y,
            gamma: &self.gamma,
            plate: self.plate,
            title: self.title.clone(),
        }
    }
}

/// The far-wake truncation used by long runs: the `--wake-length` flag,
/// else the case's `aero.wake_length`, else `default` chords.
pub fn long_run_wake_length(
    flag: Option<f64>,
    case_value: f64,
    default: f64,
) -> Result<f64, crate::config::InputError> {
    match flag {
        Some(v) if v.is_finite() && v >= 0.0 => Ok(v),
        Some(v) => Err(format!(
            "--wake-length {v}: must be a finite number >= 0 (chords; 0 keeps every vortex)"
        )
        .into()),
        None if case_value > 0.0 => Ok(case_value),
        None => Ok(default),
    }
}

/// Radians to degrees, rounded to 1e-9 degrees so that angles given in
/// degrees come back exactly (`6.0`, not `6.000000000000001`).
pub fn degrees(rad: f64) -> f64 {
    (rad.to_degrees() * 1e9).round() / 1e9
}

#[cfg(test)]
mod tests {
    /// Regression: angles given in degrees must compare equal after a
    /// round trip through radians (6 degrees came back as 6.000000000000001
    /// and fell out of the bifurcation figures).
    #[test]
    fn degrees_round_trip_exactly() {
        for d in [0.0, 2.0, 4.58, 6.0, -5.0, 12.0, 89.9] {
            assert_eq!(super::degrees(f64::to_radians(d)), d);
        }
    }
}
