//! One module per subcommand, and what they share.

pub mod damping;
pub mod flutter;
pub mod lists;
pub mod simulate;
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
        &format!("{what} [{{bar:40}}] {{pos}}/{{len}} steps, {{per_sec}}, eta {{eta}}"),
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
