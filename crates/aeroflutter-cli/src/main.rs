//! `aeroflutter`: the command line of the aeroflutter solver.

mod cache;
mod commands;
mod config;
mod output;
mod plot;
mod report;
mod study;

use clap::{Parser, Subcommand};
use commands::CommandError;
use std::process::ExitCode;

/// Aeroelasticity of rigid pitch-plunge airfoils in a free-wake unsteady
/// vortex-lattice flow. Without a case file every subcommand runs the
/// paper's Table 1 case.
#[derive(Debug, Parser)]
#[command(name = "aeroflutter", version, about, long_about = None)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
}

#[derive(Debug, Subcommand)]
pub(crate) enum Command {
    /// Time-domain simulation of one case: history, wake, summary, figures.
    Simulate(commands::simulate::Args),
    /// Flutter speed against preset angle (time-domain damping and/or eigenvalues).
    Flutter(commands::flutter::Args),
    /// Eigenvalues of the linearised UVLM along V: branches, flutter speed, error bar.
    Stability(commands::stability::Args),
    /// Coupled damping and frequency against reduced velocity (UVLM).
    Damping(commands::damping::Args),
    /// Classical flutter of the section by Theodorsen's theory (V-g, p-k).
    Theodorsen(commands::theodorsen::Args),
    /// One limit cycle in detail: measures, phase portraits, spectra, wake.
    Lco(commands::lco::Args),
    /// Limit-cycle measures along the speed (continuation up and down).
    Bifurcation(commands::bifurcation::Args),
    /// Branches of limit cycles from the Hopf point: Floquet stability, folds, period doublings, tori.
    Continuation(commands::continuation::Args),
    /// A piezoelectric harvester: cut-in speed against load, power of the limit cycles.
    Harvest(commands::harvest::Args),
    /// Frequency response of lift, moment, plunge and pitch to a gust, pitch or plunge (linear model).
    Response(commands::response::Args),
    /// The paper's whole study, with a report setting its claims beside ours.
    Reproduce(commands::reproduce::Args),
    /// Parameter studies over any case keys: plan, run (locally or on Slurm), gather.
    Study(study::Args),
    /// The case keys' reference: defaults, meanings, units, allowed values (`--markdown`: docs/keys.md).
    Keys(commands::keys::Args),
}

impl Command {
    /// The arguments every case-running subcommand takes (none for `study`).
    fn common(&self) -> Option<&commands::CommonArgs> {
        Some(match self {
            Command::Simulate(a) => &a.common,
            Command::Flutter(a) => &a.common,
            Command::Stability(a) => &a.common,
            Command::Damping(a) => &a.common,
            Command::Theodorsen(a) => &a.common,
            Command::Lco(a) => &a.common,
            Command::Bifurcation(a) => &a.common,
            Command::Continuation(a) => &a.common,
            Command::Harvest(a) => &a.common,
            Command::Response(a) => &a.common,
            Command::Reproduce(a) => &a.common,
            Command::Keys(a) => &a.common,
            Command::Study(_) => return None,
        })
    }
}

/// With `AEROFLUTTER_CHECK_ONLY=1` set, a command line is parsed and its
/// case (file and `--set` overrides) resolved and validated, and nothing
/// runs or is written: the documentation's tests check every command they
/// show this way.
fn check_only(command: &Command) -> Result<(), CommandError> {
    if let Some(common) = command.common() {
        config::load(common.case.as_deref(), &common.set)?;
    }
    Ok(())
}

/// Refuses a case with a flap where the command cannot take one yet,
/// naming the key: everything but `simulate`, `lco`, `bifurcation`,
/// `continuation`, `stability` and `flutter --method eigen` (`damping`,
/// `harvest`, `response`, `reproduce` and the studies do not take one).
fn refuse_flap(command: &Command) -> Result<(), CommandError> {
    if matches!(
        command,
        Command::Simulate(_)
            | Command::Keys(_)
            | Command::Lco(_)
            | Command::Bifurcation(_)
            | Command::Continuation(_)
            | Command::Stability(_)
    ) {
        return Ok(());
    }
    let Some(common) = command.common() else {
        return Ok(());
    };
    let resolved = config::load(common.case.as_deref(), &common.set)?;
    if resolved.case.section.flap.is_none() {
        return Ok(());
    }
    if let Command::Flutter(args) = command
        && args.method == "eigen"
    {
        return Ok(());
    }
    Err(config::InputError::from(format!(
        "flap.hinge = {}: a section with a flap runs in `aeroflutter simulate`, and its flutter \
         speed in `aeroflutter flutter --method eigen` (the Wagner model, or the linearised \
         lattice about the unloaded equilibrium), its branches in `stability`, and its cycles in \
         `lco`, `bifurcation` and `continuation`; the other analyses do not take a flap yet \
         (leave [flap] out for this command)",
        resolved.file.flap.hinge
    ))
    .into())
}

/// Runs a parsed subcommand.
pub(crate) fn dispatch(command: &Command) -> Result<(), CommandError> {
    refuse_flap(command)?;
    match command {
        Command::Simulate(args) => commands::simulate::run(args),
        Command::Flutter(args) => commands::flutter::run(args),
        Command::Stability(args) => commands::stability::run(args),
        Command::Damping(args) => commands::damping::run(args),
        Command::Theodorsen(args) => commands::theodorsen::run(args),
        Command::Lco(args) => commands::lco::run(args),
        Command::Bifurcation(args) => commands::bifurcation::run(args),
        Command::Continuation(args) => commands::continuation::run(args),
        Command::Harvest(args) => commands::harvest::run(args),
        Command::Response(args) => commands::response::run(args),
        Command::Reproduce(args) => commands::reproduce::run(args),
        Command::Study(args) => study::run(args),
        Command::Keys(args) => commands::keys::run(args),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = if std::env::var_os("AEROFLUTTER_CHECK_ONLY").is_some_and(|v| v == "1") {
        check_only(&cli.command)
    } else {
        dispatch(&cli.command)
    };

    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CommandError::Input(e)) => {
            eprint!("error: {e}");
            ExitCode::from(2)
        }
        Err(CommandError::Runtime(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
        Err(CommandError::Interrupted(message)) => {
            eprintln!("{message}");
            ExitCode::from(130)
        }
    }
}
