//! `study submit --slurm`: the study as Slurm job arrays. Each array task
//! runs one chunk of points (`study run DIR --index I --chunk K`); arrays
//! are split at the cluster's `MaxArraySize`, the task offset of each
//! passed in the environment.

use crate::commands::CommandError;
use crate::config::InputError;
use serde_json::json;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Arguments of `study submit`.
#[derive(Debug, Clone, clap::Args)]
pub struct SubmitArgs {
    /// The study directory.
    pub dir: PathBuf,
    /// Submit to Slurm (the only scheduler so far).
    #[arg(long, required = true)]
    pub slurm: bool,
    /// Partition (`#SBATCH --partition`).
    #[arg(long)]
    pub partition: Option<String>,
    /// Time limit of each task, `[D-]HH:MM:SS` (`#SBATCH --time`).
    #[arg(long, default_value = DEFAULT_TIME)]
    pub time: String,
    /// CPUs of each task (`#SBATCH --cpus-per-task`; the task's threads).
    #[arg(long = "cpus-per-task", value_name = "N", default_value_t = 1)]
    pub cpus_per_task: usize,
    /// The `aeroflutter` the compute nodes run: a path, or a bare name
    /// found through their `PATH` (e.g. `--binary aeroflutter`). Default:
    /// this binary, with a warning when it lies under a home directory.
    #[arg(long, value_name = "PATH")]
    pub binary: Option<PathBuf>,
    /// At most this many tasks of an array run at once (`--array=...%N`).
    #[arg(long = "max-parallel", value_name = "N")]
    pub max_parallel: Option<usize>,
    /// Points per array task.
    #[arg(long, value_name = "K", default_value_t = 1)]
    pub chunk: usize,
    /// An extra `#SBATCH` argument, e.g. `--sbatch-arg=--mem=2G` (repeatable).
    #[arg(long = "sbatch-arg", value_name = "ARG", allow_hyphen_values = true)]
    pub sbatch_arg: Vec<String>,
    /// Write the scripts and print the commands, submit nothing.
    #[arg(long = "dry-run")]
    pub dry_run: bool,
    /// Print nothing.
    #[arg(long)]
    pub quiet: bool,
}

/// The default time limit of a task (`--time`).
pub const DEFAULT_TIME: &str = "01:00:00";

/// `n` and `word`, plural when `n` is not 1 (`1 point`, `3 points`).
fn count(n: usize, word: &str) -> String {
    if n == 1 {
        format!("{n} {word}")
    } else {
        format!("{n} {word}s")
    }
}

/// The binary the script runs, as its command: a bare name as it is
/// (found through `PATH`), a path quoted for the shell; and a warning when
/// the default (this binary) lies under a home directory, which compute
/// nodes often do not mount.
fn binary_command(a: &SubmitArgs) -> anyhow::Result<(String, Option<String>)> {
    let quote = |p: &Path| format!("'{}'", p.display().to_string().replace('\'', "'\\''"));
    match &a.binary {
        Some(b) if b.components().count() == 1 && !b.to_string_lossy().contains('/') => {
            Ok((b.display().to_string(), None))
        }
        Some(b) => Ok((quote(&std::path::absolute(b)?), None)),
        None => {
            let exe = std::env::current_exe()?;
            let home = std::env::var_os("HOME").map(PathBuf::from);
            let warning = home
                .filter(|h| h.as_os_str().len() > 1 && exe.starts_with(h))
                .map(|h| {
                    format!(
                        "warning: study submit: the script runs {} (this binary), under the home directory {}; \
                         if the compute nodes do not see it, pass --binary with a path they do, or --binary aeroflutter \
                         to find it through their PATH",
                        exe.display(),
                        h.display()
                    )
                });
            Ok((quote(&exe), warning))
        }
    }
}

/// The cluster's `MaxArraySize` (`scontrol show config`), else Slurm's
/// default 1001.
pub fn max_array_size() -> usize {
    let out = Command::new("scontrol").args(["show", "config"]).output();
    if let Ok(o) = out
        && o.status.success()
    {
        for line in String::from_utf8_lossy(&o.stdout).lines() {
            if let Some((k, v)) = line.split_once('=')
                && k.trim() == "MaxArraySize"
                && let Ok(n) = v.trim().parse::<usize>()
                && n > 0
            {
                return n;
            }
        }
    }
    1001
}

fn valid_time(t: &str) -> bool {
    let (days, rest) = match t.split_once('-') {
        Some((d, r)) => (Some(d), r),
        None => (None, t),
    };
    days.is_none_or(|d| !d.is_empty() && d.chars().all(|c| c.is_ascii_digit()))
        && !rest.is_empty()
        && rest.split(':').count() <= 3
        && rest
            .split(':')
            .all(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_digit()))
}

/// The array tasks to submit, as `(offset, task ids in 0..size)` per array:
/// tasks whose points are all done are left out.
fn arrays(tasks: &[usize], size: usize) -> Vec<(usize, Vec<usize>)> {
    let mut out: Vec<(usize, Vec<usize>)> = Vec::new();
    for &t in tasks {
        let offset = t / size * size;
        match out.last_mut() {
            Some((o, ids)) if *o == offset => ids.push(t - offset),
            _ => out.push((offset, vec![t - offset])),
        }
    }
    out
}

fn script(dir: &Path, a: &SubmitArgs, first_array: &str, binary: &str) -> anyhow::Result<String> {
    let quote = |p: &Path| format!("'{}'", p.display().to_string().replace('\'', "'\\''"));
    let logs = dir.join("slurm").join("logs");
    let mut s = String::from("#!/bin/bash\n");
    s.push_str("#SBATCH --job-name=aeroflutter-study\n");
    s.push_str(&format!("#SBATCH --time={}\n", a.time));
    s.push_str(&format!("#SBATCH --cpus-per-task={}\n", a.cpus_per_task));
    s.push_str(&format!("#SBATCH --array={first_array}\n"));
    s.push_str(&format!("#SBATCH --output={}/%A_%a.out\n", logs.display()));
    s.push_str(&format!("#SBATCH --error={}/%A_%a.err\n", logs.display()));
    if let Some(p) = &a.partition {
        s.push_str(&format!("#SBATCH --partition={p}\n"));
    }
    for x in &a.sbatch_arg {
        s.push_str(&format!("#SBATCH {x}\n"));
    }
    s.push_str(&format!(
        "# The study directory must be on a file system that the submitting host and\n\
         # every compute node share (the tasks write their results into it).\n\
         # One array task: chunk (task id + offset) of {}; the offset is\n\
         # set by `aeroflutter study submit` when the study needs several arrays.\n\
         set -euo pipefail\n\
         export RAYON_NUM_THREADS=\"${{SLURM_CPUS_PER_TASK:-1}}\"\n\
         offset=\"${{AEROFLUTTER_TASK_OFFSET:-0}}\"\n\
         exec {} study run {} --index \"$((SLURM_ARRAY_TASK_ID + offset))\" --chunk {} --jobs 1 --quiet\n",
        count(a.chunk, "point"),
        binary,
        quote(dir),
        a.chunk
    ));
    Ok(s)
}
/// Checks `--chunk`, `--max-parallel` and `--time`.
fn check(a: &SubmitArgs) -> Result<(), CommandError> {
    if a.chunk == 0 {
        return Err(InputError::from("--chunk 0: must be at least 1".to_string()).into());
    }
    if a.max_parallel == Some(0) {
        return Err(InputError::from("--max-parallel 0: must be at least 1".to_string()).into());
    }
    if !valid_time(&a.time) {
        return Err(InputError::from(format!(
            "--time {}: expected [D-]HH:MM:SS, e.g. 01:30:00",
            a.time
        ))
        .into());
    }
    if a.cpus_per_task == 0 {
        return Err(InputError::from("--cpus-per-task 0: must be at least 1".to_string()).into());
    }
    Ok(())
}

/// Runs `sbatch args` in `dir` and returns the job id it prints.
fn sbatch(args: &[String], dir: &Path) -> Result<String, CommandError> {
    let out = Command::new("sbatch")
        .args(args)
        .current_dir(dir)
        .output()
        .map_err(|e| {
            CommandError::Runtime(anyhow::anyhow!(
                "sbatch: cannot run it ({e}); is Slurm installed here? (--dry-run writes the script only)"
            ))
        })?;
    if !out.status.success() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "sbatch {} failed: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .trim()
        .split(';')
        .next()
        .unwrap_or("")
        .to_string())
}

/// Writes `DIR/slurm/array.sbatch`, submits the arrays and records them in
/// `DIR/slurm/jobs.json`.
pub fn submit(a: &SubmitArgs) -> Result<(), CommandError> {
    let plan = aeroflutter::study::read_plan(&a.dir)?;
    check(a)?;
    let dir = std::fs::canonicalize(&a.dir).map_err(|e| CommandError::Runtime(e.into()))?;
    let n = plan.points.len();
    let counts = super::counts(&dir, &plan);
    let pending: Vec<usize> = {
        let mut v: Vec<usize> = counts
            .missing
            .iter()
            .chain(counts.stale.iter())
            .chain(counts.failed.iter().map(|f| &f.0))
            .map(|&i| i / a.chunk)
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let size = max_array_size();
    let groups = arrays(&pending, size);
    let limit = a.max_parallel.map(|m| format!("%{m}")).unwrap_or_default();
    let spec = |ids: &[usize]| format!("{}{limit}", super::ranges(ids));
    let first = groups
        .first()
        .map(|g| spec(&g.1))
        .unwrap_or_else(|| format!("0-{}{limit}", n.div_ceil(a.chunk) - 1));
    let slurm_dir = dir.join("slurm");
    std::fs::create_dir_all(slurm_dir.join("logs")).map_err(|e| CommandError::Runtime(e.into()))?;
    let path = slurm_dir.join("array.sbatch");
    let (binary, warning) = binary_command(a)?;
    if let Some(w) = warning
        && !a.quiet
    {
        eprintln!("{w}");
    }
    crate::output::write_atomic(&path, script(&dir, a, &first, &binary)?.as_bytes())?;
    if groups.is_empty() {
        if !a.quiet {
            println!(
                "study submit: all {} are done; nothing to submit ({} written)",
                count(n, "point"),
                path.display()
            );
        }
        return Ok(());
    }
    let mut jobs = Vec::new();
    for (offset, ids) in &groups {
        let args = vec![
            "--parsable".to_string(),
            format!("--array={}", spec(ids)),
            format!("--export=ALL,AEROFLUTTER_TASK_OFFSET={offset}"),
            path.display().to_string(),
        ];
        if a.dry_run {
            if !a.quiet {
                println!("sbatch {}", args.join(" "));
            }
            continue;
        }
        let id = sbatch(&args, &dir)?;
        jobs.push(json!({"job_id": id, "offset": offset, "tasks": ids, "chunk": a.chunk}));
    }
    if a.dry_run {
        if !a.quiet {
            println!(
                "study submit --dry-run: {} for {} of {} each (MaxArraySize {size}); script {}",
                count(groups.len(), "array"),
                count(pending.len(), "task"),
                count(a.chunk, "point"),
                path.display()
            );
        }
        return Ok(());
    }
    // Earlier submissions are kept: status asks squeue about all of them.
    let record = slurm_dir.join("jobs.json");
    let mut all: Vec<serde_json::Value> = std::fs::read_to_string(&record)
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .and_then(|v| v["jobs"].as_array().cloned())
        .unwrap_or_default();
    all.extend(jobs.iter().cloned());
    crate::output::write_atomic(
        &record,
        serde_json::to_string_pretty(&json!({"jobs": all, "max_array_size": size}))
            .unwrap_or_default()
            .as_bytes(),
    )?;
    if !a.quiet {
        println!(
            "study submit: {} ({}) for {} of up to {}; logs in {}",
            count(jobs.len(), "array job"),
            jobs.iter()
                .map(|j| j["job_id"].as_str().unwrap_or("").to_string())
                .collect::<Vec<_>>()
                .join(", "),
            count(pending.len(), "task"),
            count(a.chunk, "point"),
            slurm_dir.join("logs").display()
        );
    }
    Ok(())
}

/// Queued and running array tasks of the study's jobs, from `squeue`
/// (`None` without jobs or without `squeue`).
pub fn queue_state(dir: &Path) -> Option<(usize, usize)> {
    let text = std::fs::read_to_string(dir.join("slurm").join("jobs.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let ids: Vec<String> = v["jobs"]
        .as_array()?
        .iter()
        .filter_map(|j| j["job_id"].as_str().map(String::from))
        .collect();
    if ids.is_empty() {
        return None;
    }
    let out = Command::new("squeue")
        .args(["-h", "-r", "-o", "%T", "-j", &ids.join(",")])
        .output()
        .ok()?;
    if !out.status.success() {
        // squeue refuses ids it has forgotten: nothing of them is queued.
        return Some((0, 0));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let queued = text.lines().filter(|l| l.trim() == "PENDING").count();
    let running = text
        .lines()
        .filter(|l| matches!(l.trim(), "RUNNING" | "CONFIGURING" | "COMPLETING"))
        .count();
    Some((queued, running))
}

#[cfg(test)]
mod tests {
    #[test]
    fn arrays_split_at_the_maximum_size() {
        let tasks: Vec<usize> = (0..10).collect();
        let a = super::arrays(&tasks, 4);
        assert_eq!(
            a,
            vec![
                (0, vec![0, 1, 2, 3]),
                (4, vec![0, 1, 2, 3]),
                (8, vec![0, 1])
            ]
        );
        assert_eq!(
            super::arrays(&[1, 5, 6], 4),
            vec![(0, vec![1]), (4, vec![1, 2])]
        );
    }

    #[test]
    fn plurals() {
        assert_eq!(super::count(1, "point"), "1 point");
        assert_eq!(super::count(0, "task"), "0 tasks");
        assert_eq!(super::count(4, "array job"), "4 array jobs");
    }

    #[test]
    fn time_limits() {
        for t in ["01:30:00", "2-00:00:00", "30", "10:00"] {
            assert!(super::valid_time(t), "{t}");
        }
        for t in ["", "1h", "-01:00:00", "01::00"] {
            assert!(!super::valid_time(t), "{t}");
        }
    }
}
