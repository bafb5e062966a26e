//! `aeroflutter reproduce`: the paper's study in one command, with a report
//! that sets each claim beside our result.
//!
//! Every stage runs one of the other subcommands in-process on a case file
//! from `paper/` (compiled into the binary and copied to `DIR/paper/`), into
//! its own folder of `DIR`; a stage whose inputs are unchanged since a
//! finished run is skipped, and the sweeps reuse their finished cases.

use super::{CommandError, CommonArgs};
use crate::config::InputError;
use crate::output;
use std::path::Path;

/// The case files of the reproduction, one per figure.
const PAPER: [(&str, &str); 8] = [
    (
        "fig04_time_histories.toml",
        include_str!("../../../../paper/fig04_time_histories.toml"),
    ),
    (
        "fig05_flutter.toml",
        include_str!("../../../../paper/fig05_flutter.toml"),
    ),
    (
        "fig06_twist.toml",
        include_str!("../../../../paper/fig06_twist.toml"),
    ),
    (
        "fig07_damping.toml",
        include_str!("../../../../paper/fig07_damping.toml"),
    ),
    (
        "fig08_wake.toml",
        include_str!("../../../../paper/fig08_wake.toml"),
    ),
    (
        "fig09_12_bifurcation.toml",
        include_str!("../../../../paper/fig09_12_bifurcation.toml"),
    ),
    (
        "fig13_lco.toml",
        include_str!("../../../../paper/fig13_lco.toml"),
    ),
    (
        "fig14_lco.toml",
        include_str!("../../../../paper/fig14_lco.toml"),
    ),
];

/// Arguments of `reproduce`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Coarse settings (8 elements, fewer speeds and angles): a check that
    /// everything runs, in about a minute; labelled as such in the report.
    #[arg(long)]
    pub quick: bool,
}

/// One stage: a subcommand and its arguments.
struct Stage {
    name: &'static str,
    figure: &'static str,
    command: &'static str,
    case: &'static str,
    args: Vec<String>,
}

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(std::string::ToString::to_string).collect()
}

/// The stages' arguments, full or `--quick` (8 elements, 1200 steps).
#[derive(Debug, Clone, Copy)]
struct StageArgs {
    quick: bool,
}

impl StageArgs {
    /// `quick_args` with `--quick`, else `full`.
    fn q(self, quick_args: &[&str], full: &[&str]) -> Vec<String> {
        if self.quick { s(quick_args) } else { s(full) }
    }

    /// `extra` after the element count of `--quick`.
    fn with(self, extra: &[&str]) -> Vec<String> {
        let mut v = if self.quick {
            s(&["--set", "aero.elements=8"])
        } else {
            vec![]
        };
        v.extend(s(extra));
        v
    }

    /// [`StageArgs::with`], then the shorter runs of `--quick`.
    fn with_short(self, extra: &[&str]) -> Vec<String> {
        let mut v = self.with(extra);
        if self.quick {
            v.extend(s(&["--set", "run.steps=1200"]));
        }
        v
    }
}

fn stages(quick: bool) -> Vec<Stage> {
    let mut all = time_history_stages(quick);
    all.extend(response_stages(quick));
    all.extend(convergence_stages(quick));
    all.extend(separation_stages(quick));
    all
}

/// The classical point and the time histories below and above flutter, the flutter speed against the preset angle and the twists (Figs. 4-6).
fn time_history_stages(quick: bool) -> Vec<Stage> {
    let a = StageArgs { quick };
    vec![
        Stage {
            name: "theodorsen",
            figure: "classical flutter",
            command: "theodorsen",
            case: "fig05_flutter.toml",
            args: vec![],
        },
        Stage {
            name: "fig04_v2.08",
            figure: "Fig. 4",
            command: "simulate",
            case: "fig04_time_histories.toml",
            args: a.with_short(&["--set", "flow.reduced_velocity=2.08"]),
        },
        Stage {
            name: "fig04_v2.10",
            figure: "Fig. 4",
            command: "simulate",
            case: "fig04_time_histories.toml",
            args: a.with_short(&["--set", "flow.reduced_velocity=2.10"]),
        },
        Stage {
            name: "fig05",
            figure: "Fig. 5",
            command: "flutter",
            case: "fig05_flutter.toml",
            args: {
                let mut v = a.with(&[]);
                v.extend(a.q(
                    &[
                        "--preset-angles",
                        "0,6,12",
                        "--set",
                        "flutter.tolerance=5e-3",
                        "--set",
                        "flutter.cycles=6",
                    ],
                    &["--preset-angles", "0,2,4,6,8,10,12"],
                ));
                v
            },
        },
        Stage {
            name: "fig06_0",
            figure: "Fig. 6",
            command: "simulate",
            case: "fig06_twist.toml",
            args: a.with_short(&["--set", "flow.reduced_velocity=2.05"]),
        },
        Stage {
            name: "fig06_p5",
            figure: "Fig. 6",
            command: "simulate",
            case: "fig06_twist.toml",
            args: a.with_short(&[
                "--set",
                "flow.reduced_velocity=2.05",
                "--set",
                "flow.preset_angle_deg=5",
            ]),
        },
        Stage {
            name: "fig06_m5",
            figure: "Fig. 6",
            command: "simulate",
            case: "fig06_twist.toml",
            args: a.with_short(&[
                "--set",
                "flow.reduced_velocity=2.05",
                "--set",
                "flow.preset_angle_deg=-5",
                "--set",
                "initial.pitch_deg=-0.5",
            ]),
        },
    ]
}

/// Damping, static positions, bifurcations and limit cycles (Figs. 7-14) and the linear stability.
fn response_stages(quick: bool) -> Vec<Stage> {
    let a = StageArgs { quick };
    vec![
        Stage {
            name: "fig07",
            figure: "Fig. 7",
            command: "damping",
            case: "fig07_damping.toml",
            args: {
                let mut v = a.with(&["--preset-angles", "0,4,8"]);
                v.extend(a.q(
                    &["--speeds", "1.9:2.3:0.1", "--set", "flutter.cycles=6"],
                    &["--speeds", "1.9:2.3:0.02"],
                ));
                v
            },
        },
        Stage {
            name: "fig08_p5",
            figure: "Fig. 8",
            command: "simulate",
            case: "fig08_wake.toml",
            args: a.with(&[
                "--set",
                "flow.reduced_velocity=2.22",
                "--set",
                "flow.preset_angle_deg=5",
            ]),
        },
        Stage {
            name: "fig08_0",
            figure: "Fig. 8",
            command: "simulate",
            case: "fig08_wake.toml",
            args: a.with(&["--set", "flow.reduced_velocity=2.22"]),
        },
        Stage {
            name: "fig08_m5",
            figure: "Fig. 8",
            command: "simulate",
            case: "fig08_wake.toml",
            args: a.with(&[
                "--set",
                "flow.reduced_velocity=2.22",
                "--set",
                "flow.preset_angle_deg=-5",
                "--set",
                "initial.pitch_deg=-0.5",
            ]),
        },
        Stage {
            name: "fig09_12",
            figure: "Figs. 9-12",
            command: "bifurcation",
            case: "fig09_12_bifurcation.toml",
            args: {
                let mut v = a.with(&[]);
                v.extend(a.q(
                    &[
                        "--speeds",
                        "2.0:2.25:0.05",
                        "--preset-angles",
                        "0,4",
                        "--set",
                        "lco.max_cycles=80",
                    ],
                    &[],
                ));
                v
            },
        },
        Stage {
            name: "fig13",
            figure: "Fig. 13",
            command: "lco",
            case: "fig13_lco.toml",
            args: a.with(&[]),
        },
        Stage {
            name: "fig14",
            figure: "Fig. 14",
            command: "lco",
            case: "fig14_lco.toml",
            args: a.with(&[]),
        },
        Stage {
            name: "stability",
            figure: "linear stability",
            command: "stability",
            case: "fig05_flutter.toml",
            args: {
                let mut v = a.with(&["--terms"]);
                v.extend(a.q(
                    &["--preset-angles", "0,3,6,9,12"],
                    &["--preset-angles", "0,1,2,3,4,5,6,7,8,9,10,11,12,13,14"],
                ));
                v
            },
        },
    ]
}

/// The convergence checks in the elements, the core radius and the time step.
fn convergence_stages(quick: bool) -> Vec<Stage> {
    let a = StageArgs { quick };
    vec![
        Stage {
            name: "convergence_elements",
            figure: "convergence",
            command: "flutter",
            case: "fig05_flutter.toml",
            args: a.q(
                &[
                    "--set",
                    "aero.elements=8",
                    "--convergence",
                    "--set",
                    "flutter.tolerance=5e-3",
                    "--set",
                    "flutter.cycles=6",
                ],
                &["--convergence", "--set", "flutter.tolerance=1e-4"],
            ),
        },
        Stage {
            name: "convergence_core",
            figure: "convergence",
            command: "flutter",
            case: "fig05_flutter.toml",
            args: {
                let mut v = a.with(&["--set", "aero.core_radius=0.1"]);
                v.extend(a.q(
                    &[
                        "--set",
                        "flutter.tolerance=5e-3",
                        "--set",
                        "flutter.cycles=6",
                    ],
                    &["--set", "flutter.tolerance=1e-4"],
                ));
                v
            },
        },
        Stage {
            name: "convergence_time_step",
            figure: "convergence",
            command: "flutter",
            case: "fig05_flutter.toml",
            args: {
                let mut v = a.with(&["--set", "aero.time_step=0.5"]);
                v.extend(a.q(
                    &[
                        "--set",
                        "flutter.tolerance=5e-3",
                        "--set",
                        "flutter.cycles=6",
                    ],
                    &["--set", "flutter.tolerance=1e-4"],
                ));
                v
            },
        },
    ]
}

/// With leading-edge separation (`aero.leading_edge = "lesp"`): the
/// paper's two limit cycles, and the limit cycles at V = 2.21 and 2.90
/// against the preset angle, shedding and attached (report section "with
/// leading-edge separation").
fn separation_stages(quick: bool) -> Vec<Stage> {
    let a = StageArgs { quick };
    // Shedding at its defaults (its own vortex core).
    let shedding = ["--set", "aero.leading_edge=lesp"];
    let bounded = [
        "--wake-length",
        "30",
        "--set",
        "lco.max_cycles=40",
        "--set",
        "run.max_pitch_deg=179",
    ];
    let sweep = |lesp: bool| {
        let mut v = a.with(&[
            "--direction",
            "up",
            "--no-flutter",
            "--speeds",
            "2.21,2.9",
            "--preset-angles",
            if quick { "0,8,16" } else { "0,4,8,12,16" },
        ]);
        v.extend(s(&bounded));
        if lesp {
            v.extend(s(&shedding));
        }
        v
    };
    let lco = |case: &'static str, name: &'static str| Stage {
        name,
        figure: "with separation",
        command: "lco",
        case,
        args: {
            let mut v = a.with(&bounded);
            v.extend(s(&shedding));
            v
        },
    };
    vec![
        Stage {
            name: "separation_attached",
            figure: "with separation",
            command: "bifurcation",
            case: "fig09_12_bifurcation.toml",
            args: sweep(false),
        },
        Stage {
            name: "separation_lesp",
            figure: "with separation",
            command: "bifurcation",
            case: "fig09_12_bifurcation.toml",
            args: sweep(true),
        },
        lco("fig13_lco.toml", "separation_lco_221"),
        lco("fig14_lco.toml", "separation_lco_290"),
    ]
}

/// Runs a subcommand in-process, quietly, by parsing its argument list.
fn run_stage(
    command: &str,
    case: &Path,
    args: &[String],
    extra_sets: &[String],
    out: &Path,
) -> Result<(), CommandError> {
    use clap::Parser;
    let mut argv: Vec<String> = vec![
        "aeroflutter".into(),
        command.into(),
        case.display().to_string(),
    ];
    argv.extend(args.iter().cloned());
    for s in extra_sets {
        argv.push("--set".into());
        argv.push(s.clone());
    }
    argv.extend(["--quiet".into(), "--out".into(), out.display().to_string()]);
    let cli = crate::Cli::try_parse_from(&argv)
        .map_err(|e| InputError::from(format!("reproduce: {e}")))?;
    crate::dispatch(&cli.command)
}

/// Runs the study and writes the report.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let out = &args.common.out;
    // A case file given to `reproduce` overrides the paper's cases key by key.
    let mut extra: Vec<String> = Vec::new();
    if let Some(p) = &args.common.case {
        let text = std::fs::read_to_string(p)
            .map_err(|e| InputError::from(format!("cannot read case file {}: {e}", p.display())))?;
        let table: toml::Table = text.parse().map_err(|e| {
            InputError::from(format!("case file {} is not valid TOML: {e}", p.display()))
        })?;
        for (section, keys) in &table {
            let Some(keys) = keys.as_table() else {
                return Err(InputError::from(format!(
                    "`{section}` must be a section ([{section}]) of keys"
                ))
                .into());
            };
            for (k, v) in keys {
                extra.push(format!("{section}.{k}={v}"));
            }
        }
    }
    extra.extend(args.common.set.iter().cloned());
    // Validate the overrides once, against the default case.
    let resolved = super::load_case(None, &extra)?;
    if resolved.case.aero_info() != aeroflutter::aero::lattice::INFO {
        return Err(InputError::from(
            "aero.model = \"wagner\": `reproduce` runs the paper's study of the vortex lattice \
             (its wake lengths, term study and claims are the UVLM's); run the individual \
             commands (flutter, bifurcation, lco, ...) with the Wagner model instead"
                .to_string(),
        )
        .into());
    }
    super::create_out(&out.join("paper"))?;
    for (name, text) in PAPER {
        output::write_atomic(&out.join("paper").join(name), text.as_bytes())?;
    }
    let plan = stages(args.quick);
    let bar = super::progress_counter(plan.len() as u64, args.common.quiet, "reproduce", "stages");
    bar.enable_steady_tick(std::time::Duration::from_millis(500));
    let started = std::time::Instant::now();
    let mut failures = Vec::new();
    let mut timings = Vec::new();
    // Without a terminal (a log, CI, nohup) the bar is hidden: a line per
    // stage on stderr instead, so that a long run shows it is alive.
    let lines = {
        use std::io::IsTerminal;
        !args.common.quiet && !std::io::stderr().is_terminal()
    };
    let total = plan.len();
    for (k, st) in plan.iter().enumerate() {
        if lines {
            eprintln!(
                "reproduce: stage {} of {total}: {} ({}), {:.0} s so far",
                k + 1,
                st.figure,
                st.name,
                started.elapsed().as_secs_f64()
            );
        }
        bar.set_message(format!("{} ({})", st.figure, st.name));
        let dir = out.join(st.name);
        let key = aeroflutter::jobs::key(&(
            st.command,
            st.case,
            &st.args,
            &extra,
            env!("CARGO_PKG_VERSION"),
            aeroflutter::jobs::BUILD_ID,
        ));
        let marker = dir.join(".done");
        let t = std::time::Instant::now();
        if std::fs::read_to_string(&marker).ok().as_deref() == Some(key.as_str()) {
            timings.push((st.name, 0.0, true));
            bar.inc(1);
            continue;
        }
        match run_stage(
            st.command,
            &out.join("paper").join(st.case),
            &st.args,
            &extra,
            &dir,
        ) {
            Ok(()) => {
                let _ = output::write_atomic(&marker, key.as_bytes());
            }
            Err(CommandError::Input(e)) => return Err(CommandError::Input(e)),
            Err(CommandError::Interrupted(m)) => return Err(CommandError::Interrupted(m)),
            Err(CommandError::Runtime(e)) => failures.push(format!("{}: {e:#}", st.name)),
        }
        timings.push((st.name, t.elapsed().as_secs_f64(), false));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let report = crate::report::Report::gather(out, args.quick, wall, &timings, &failures);
    output::write_atomic(&out.join("report.md"), report.markdown().as_bytes())?;
    output::write_atomic(&out.join("report.html"), report.html(out).as_bytes())?;
    if !args.common.quiet {
        let reused = timings.iter().filter(|t| t.2).count();
        println!(
            "reproduce: {} stages in {wall:.0} s{}{}",
            plan.len(),
            if args.quick { " (quick settings)" } else { "" },
            if reused > 0 {
                format!(
                    "; {reused} of them reused from an earlier run in {} (their inputs are unchanged)",
                    out.display()
                )
            } else {
                String::new()
            }
        );
        for row in &report.claims {
            println!("  [{}] {}: {}", row.verdict, row.claim, row.ours);
        }
        println!("  report: {}", out.join("report.html").display());
    }
    if !failures.is_empty() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{} stages failed: {}",
            failures.len(),
            failures.join("; ")
        )));
    }
    Ok(())
}
