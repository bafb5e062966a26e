//! `aeroflutter study`: parameter studies over any case keys, planned into
//! a directory, run locally or as Slurm job arrays, and gathered.

mod figures;
mod run;
mod slurm;

use crate::commands::CommandError;
use std::path::PathBuf;

/// Arguments of `study`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub command: StudyCommand,
}

/// The steps of a study.
#[derive(Debug, Clone, clap::Subcommand)]
pub enum StudyCommand {
    /// Expand STUDY.toml into DIR/plan.json (every point checked first).
    Plan(PlanArgs),
    /// Run points of a planned study (all, or one array task's chunk).
    Run(run::RunArgs),
    /// Submit the study to Slurm as job arrays.
    Submit(slurm::SubmitArgs),
    /// Done, failed and missing points (and queued/running from squeue).
    Status(StatusArgs),
    /// One table of every point's headline numbers, and figures.
    Gather(GatherArgs),
}

/// Arguments of `study plan`.
#[derive(Debug, Clone, clap::Args)]
pub struct PlanArgs {
    /// The study file.
    pub study: PathBuf,
    /// The study directory.
    #[arg(long, value_name = "DIR", default_value = "study")]
    pub out: PathBuf,
    /// Print nothing.
    #[arg(long)]
    pub quiet: bool,
}

/// Arguments of `study status`.
#[derive(Debug, Clone, clap::Args)]
pub struct StatusArgs {
    /// The study directory.
    pub dir: PathBuf,
    /// Print nothing (the exit code still tells: 0 all done, 1 not).
    #[arg(long)]
    pub quiet: bool,
}

/// Arguments of `study gather`.
#[derive(Debug, Clone, clap::Args)]
pub struct GatherArgs {
    /// The study directory.
    pub dir: PathBuf,
    /// Print nothing.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs a study subcommand.
pub fn run(args: &Args) -> Result<(), CommandError> {
    match &args.command {
        StudyCommand::Plan(a) => plan(a),
        StudyCommand::Run(a) => run::run(a),
        StudyCommand::Submit(a) => slurm::submit(a),
        StudyCommand::Status(a) => status(a),
        StudyCommand::Gather(a) => gather(a),
    }
}

fn plan(a: &PlanArgs) -> Result<(), CommandError> {
    let (plan, text) = aeroflutter::study::plan_file(&a.study)?;
    let new = aeroflutter::study::write_plan(&a.out, &plan, &text)?;
    if !a.quiet {
        println!(
            "study plan: {} points of {} over {}{}",
            plan.points.len(),
            plan.analysis().name(),
            plan.keys().join(", "),
            if new {
                String::new()
            } else {
                " (already planned: unchanged)".to_string()
            }
        );
        println!(
            "  next: aeroflutter study run {} --all   (or study submit {} --slurm)",
            a.out.display(),
            a.out.display()
        );
    }
    Ok(())
}

/// Counts of points by state.
pub struct Counts {
    pub done: Vec<usize>,
    pub failed: Vec<(usize, String)>,
    pub missing: Vec<usize>,
    pub stale: Vec<usize>,
}

/// Where every point of the study in `dir` stands.
pub fn counts(dir: &std::path::Path, plan: &aeroflutter::study::Plan) -> Counts {
    use aeroflutter::study::PointState;
    let mut c = Counts {
        done: Vec::new(),
        failed: Vec::new(),
        missing: Vec::new(),
        stale: Vec::new(),
    };
    for p in &plan.points {
        match aeroflutter::study::point_state(dir, plan, p.index) {
            PointState::Done(_) => c.done.push(p.index),
            PointState::Failed(m, _) => c.failed.push((p.index, m)),
            PointState::Missing => c.missing.push(p.index),
            PointState::Stale(_) => c.stale.push(p.index),
        }
    }
    c
}

/// Index ranges `0-3,7,9-10` of a sorted list.
pub fn ranges(v: &[usize]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < v.len() {
        let mut j = i;
        while j + 1 < v.len() && v[j + 1] == v[j] + 1 {
            j += 1;
        }
        out.push(if i == j {
            v[i].to_string()
        } else {
            format!("{}-{}", v[i], v[j])
        });
        i = j + 1;
    }
    out.join(",")
}

fn status(a: &StatusArgs) -> Result<(), CommandError> {
    let plan = aeroflutter::study::read_plan(&a.dir)?;
    let c = counts(&a.dir, &plan);
    let queue = slurm::queue_state(&a.dir);
    if !a.quiet {
        println!(
            "study {}: {} points of {}: {} done, {} failed, {} missing{}",
            a.dir.display(),
            plan.points.len(),
            plan.analysis().name(),
            c.done.len(),
            c.failed.len(),
            c.missing.len() + c.stale.len(),
            match &queue {
                Some((q, r)) => format!("; Slurm: {q} array tasks queued, {r} running"),
                None => String::new(),
            }
        );
        for (i, m) in c.failed.iter().take(10) {
            println!("  failed {i}: {m}");
        }
        if !c.missing.is_empty() {
            println!("  missing: {}", ranges(&c.missing));
        }
        if !c.stale.is_empty() {
            println!(
                "  results of a different plan (recomputed by the next run): {}",
                ranges(&c.stale)
            );
        }
    }
    if c.done.len() == plan.points.len() {
        Ok(())
    } else {
        Err(CommandError::Runtime(anyhow::anyhow!(
            "{} of {} points not done",
            plan.points.len() - c.done.len(),
            plan.points.len()
        )))
    }
}

fn gather(a: &GatherArgs) -> Result<(), CommandError> {
    let g = aeroflutter::study::gather(&a.dir)?;
    let plan = aeroflutter::study::read_plan(&a.dir)?;
    figures::draw(&a.dir, &plan, &g)?;
    let done = g.rows.len() - g.missing.len() - g.failed.len();
    if !a.quiet {
        println!(
            "study gather: {done} of {} points in {} and {}",
            g.rows.len(),
            a.dir.join("results.csv").display(),
            a.dir.join("results.json").display()
        );
    }
    if !g.missing.is_empty() || !g.failed.is_empty() {
        let failed: Vec<usize> = g.failed.iter().map(|f| f.0).collect();
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{} points missing ({}), {} failed ({}); the table holds the others",
            g.missing.len(),
            ranges(&g.missing),
            failed.len(),
            ranges(&failed)
        )));
    }
    Ok(())
}
