//! Limit-cycle measures along the speed, by continuation up and down, for
//! several preset angles (the paper's Figs. 9-12), and the character of
//! the Hopf bifurcation (`aeroflutter bifurcation`, `af.bifurcation`).

use super::{Hooks, degrees};
use crate::Case;
use crate::analysis::flutter::{FlutterOptions, flutter_search};
use crate::analysis::lco::{BranchPoint, SettleOptions};
use crate::config::{self, InputError, Resolved};
use crate::sweep::{BifurcationPlan, BranchProgress, Direction, run_branch_from};
use rayon::prelude::*;
use serde::Serialize;

mod hopf;
use hopf::hopf_rows;

/// Indices of h, alpha, cl, cm in the observation vector, their names and
/// units.
pub const MAIN: [(usize, &str, &str); 4] = [
    (0, "h", " [element lengths]"),
    (1, "alpha", " [rad]"),
    (4, "cl", ""),
    (5, "cm", ""),
];

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct BifurcationRequest {
    /// Reduced velocities, in the order of the upward sweep.
    pub speeds: Vec<f64>,
    /// Preset angles, degrees.
    pub preset_angles: Vec<f64>,
    /// Continuation directions.
    pub directions: Vec<Direction>,
    /// Far-wake truncation in chords (`None`: the case's, or 60 if 0).
    pub wake_length: Option<f64>,
    /// Travel (semichords) at the static equilibrium before each branch.
    pub hold_semichords: f64,
    /// Also a flutter search (to 1e-3) per angle, beside the Hopf estimate.
    pub flutter_search: bool,
}

impl Default for BifurcationRequest {
    fn default() -> Self {
        BifurcationRequest {
            speeds: (0..=25).map(|i| 2.0 + 0.01 * i as f64).collect(),
            preset_angles: vec![0.0, 2.0, 4.0, 6.0],
            directions: vec![Direction::Up, Direction::Down],
            wake_length: None,
            hold_semichords: 40.0,
            flutter_search: true,
        }
    }
}

/// The directions named `up`, `down` or `both`.
pub fn directions(name: &str, what: &str) -> Result<Vec<Direction>, InputError> {
    match name {
        "up" => Ok(vec![Direction::Up]),
        "down" => Ok(vec![Direction::Down]),
        "both" => Ok(vec![Direction::Up, Direction::Down]),
        _ => Err(format!("{what} = \"{name}\": must be \"up\", \"down\" or \"both\"").into()),
    }
}

/// A checked continuation, ready to run.
#[derive(Debug, Clone)]
pub struct BifurcationJob {
    resolved: Resolved,
    plan: BifurcationPlan,
    base: Case,
    angles: Vec<f64>,
    settle: SettleOptions,
    hold_semichords: f64,
    flutter_search: bool,
    flutter_options: FlutterOptions,
    /// The error bars' companion sweeps: each at its element count, with
    /// its case file; and the index of the case's own count among the
    /// levels (or why there are none).
    companions: Result<(Vec<Companion>, usize), String>,
    error_bar: super::cycle_error::ErrorBarMode,
    /// Warnings for the case (an unconverged flutter speed).
    pub warnings: Vec<String>,
}

/// A companion sweep of the error bars: the same branches at another
/// element count.
#[derive(Debug, Clone)]
struct Companion {
    elements: usize,
    file: config::CaseFile,
    plan: BifurcationPlan,
}

/// What a continuation found.
#[derive(Debug, Clone)]
pub struct BifurcationReport {
    /// `(preset angle in degrees, direction, point)` for every point of
    /// the branches that succeeded.
    pub rows: Vec<(f64, Direction, BranchPoint)>,
    /// Per angle: the Hopf character, the onset of equation (20) and the
    /// flutter search's V_F (as in `bifurcation.json`).
    pub hopf: Vec<HopfRow>,
    /// Branches that failed.
    pub failures: Vec<super::Failure>,
    /// Points read back from the store (whole branches of an earlier run).
    pub reused: usize,
    /// Points of unfinished branches kept in the store in this run (an
    /// interrupted run continues from them when rerun).
    pub kept_points: usize,
    /// `bifurcation.json`.
    pub document: BifurcationDocument,
    /// The attached-flow envelope's warning, if a point leaves it.
    pub warning: Option<String>,
    /// The warning when some points' discretisation error exceeds
    /// `lco.tolerance`.
    pub error_warning: Option<String>,
}

/// The Hopf bifurcation at one preset angle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HopfRow {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// `supercritical`, `subcritical` or `undetermined`.
    pub character: &'static str,
    /// The onset from the amplitudes along the branch (equation (20)).
    pub onset_equation_20: Option<f64>,
    /// The flutter speed of the time-domain search (`None` without it).
    pub flutter_speed_search: Option<f64>,
    /// Points of this angle that did not settle to `lco.tolerance` (left
    /// out of the character and the onset; drawn hollow).
    pub unsettled_points: usize,
}

/// The measures of one quantity at one point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointMeasures {
    /// Amplitude (half peak to peak).
    pub amplitude: f64,
    /// Mean.
    pub mean: f64,
    /// RMS about the mean.
    pub rms: f64,
    /// Peaks per period.
    pub peaks_per_period: f64,
}

/// The measures of the four main quantities ([`MAIN`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MainMeasures {
    /// Plunge `h`, element lengths (the lattice's unit).
    pub h: PointMeasures,
    /// Plunge over the semichord, `h / b` (peaks per period as `h`'s).
    pub h_over_b: PointMeasures,
    /// Pitch `alpha`, radians.
    pub alpha: PointMeasures,
    /// Lift coefficient.
    pub cl: PointMeasures,
    /// Moment coefficient.
    pub cm: PointMeasures,
}

/// One point of a branch in `bifurcation.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BifurcationRow {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// `up` or `down`.
    pub direction: String,
    /// Reduced velocity `V`.
    pub reduced_velocity: f64,
    /// Whether the cycle settled.
    pub settled: bool,
    /// Whether the response decayed to rest.
    pub at_rest: bool,
    /// Time steps run at this speed.
    pub steps: usize,
    /// Fundamental frequency `w / w_alpha`.
    pub frequency: f64,
    /// The measures.
    pub measures: MainMeasures,
    /// The largest `|LESP|` (leading-edge suction parameter) over the
    /// measured cycles.
    pub lesp_max: f64,
    /// The point's discretisation error bar (`lco.error_bar`).
    #[serde(flatten)]
    pub errors: super::cycle_error::CycleErrorFields,
    /// Load spikes over the measured cycles (the load guard).
    pub load_spikes: usize,
}

/// What the fields of `bifurcation.json` mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BifurcationUnits {
    /// Of `frequency`.
    pub frequency: &'static str,
    /// Of `h`.
    pub h: &'static str,
    /// Of `h_over_b`.
    pub h_over_b: &'static str,
    /// Of `alpha`.
    pub alpha: &'static str,
}

/// `bifurcation.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BifurcationDocument {
    /// Every point of the branches that succeeded.
    pub results: Vec<BifurcationRow>,
    /// The Hopf bifurcation per preset angle.
    pub hopf: Vec<HopfRow>,
    /// Branches that failed.
    pub failures: Vec<super::Failure>,
    /// Whether every point's `lesp_max` is within `aero.lesp_critical`.
    pub attached_flow_valid: bool,
    /// Points that did not settle to `lco.tolerance`, of all angles (their
    /// rows have `settled: false`; they are drawn hollow and left out of
    /// the Hopf character).
    pub unsettled_points: usize,
    /// Far-wake truncation, chords.
    pub wake_length_chords: f64,
    /// The far-wake rule every point ran with and its estimated effect.
    pub far_wake: super::far_wake::FarWakeRule,
    /// Load spikes over every point's measured cycles (the load guard).
    pub load_spikes: usize,
    /// Wall time, seconds.
    pub wall_time_s: f64,
    /// The case file as resolved.
    pub inputs: config::CaseFile,
    /// What the fields mean.
    pub units: BifurcationUnits,
}

impl BifurcationJob {
    /// Checks the request; `what` names the speeds, the angles, the wake
    /// length and the hold in errors.
    pub fn new(
        resolved: &Resolved,
        request: &BifurcationRequest,
        what: [&str; 4],
    ) -> Result<Self, InputError> {
        let settle = config::settle_options(&resolved.file)?;
        super::check_speeds(&request.speeds, 1, what[0])?;
        let mut base = resolved.case.clone();
        base.aero.wake_length =
            super::long_run_wake_length(request.wake_length, &base, 60.0, what[2])?;
        super::check_angles(&base, &request.preset_angles, what[1])?;
        if !(request.hold_semichords.is_finite() && request.hold_semichords >= 0.0) {
            return Err(format!("{} {}: must be >= 0", what[3], request.hold_semichords).into());
        }
        if request.directions.is_empty() {
            return Err("directions: give at least one (up, down)"
                .to_string()
                .into());
        }
        let plan = BifurcationPlan::new(
            base.clone(),
            &request.preset_angles,
            &request.speeds,
            &request.directions,
            settle,
            request.hold_semichords,
        );
        let flutter_options = FlutterOptions {
            tolerance: 1e-3,
            ..config::flutter_options(&resolved.file)?
        };
        let error_bar = super::cycle_error::ErrorBarMode::of(&resolved.file)?;
        // The error bars' companion sweeps (the far wake's is `lco`'s: a
        // sweep of it would cost half the sweep again).
        let companions =
            super::cycle_error::plan(&base, error_bar).and_then(|(elements, reported, _)| {
                let mut list = Vec::new();
                for (k, &n) in elements.iter().enumerate() {
                    if k == reported {
                        continue;
                    }
                    let case = super::cycle_error::at_elements(&resolved.file, &base, n)?;
                    let mut file = resolved.file.clone();
                    file.aero.elements = n as i64;
                    list.push(Companion {
                        elements: n,
                        file,
                        plan: BifurcationPlan::new(
                            case,
                            &request.preset_angles,
                            &request.speeds,
                            &request.directions,
                            settle,
                            request.hold_semichords,
                        ),
                    });
                }
                Ok((list, reported))
            });
        // No warning about the eigen flutter speed's error bar here: it is
        // not this command's answer (`flutter --method eigen` gives it).
        let warnings = Vec::new();
        Ok(BifurcationJob {
            resolved: resolved.clone(),
            plan,
            base,
            angles: request.preset_angles.clone(),
            settle,
            hold_semichords: request.hold_semichords,
            flutter_search: request.flutter_search,
            flutter_options,
            companions,
            error_bar,
            warnings,
        })
    }

    /// The points to compute (the error bars' companions' too).
    pub fn points(&self) -> usize {
        let per_sweep: usize = self.plan.branches.iter().map(|b| b.speeds.len()).sum();
        per_sweep * (1 + self.companion_plans().len())
    }

    /// The companion sweeps (none without error bars).
    fn companion_plans(&self) -> &[Companion] {
        self.companions.as_ref().map_or(&[], |c| c.0.as_slice())
    }

    /// The number of branches.
    pub fn branches(&self) -> usize {
        self.plan.branches.len()
    }

    /// The case as run (its far-wake truncation set).
    pub fn case(&self) -> &Case {
        &self.base
    }

    /// The time-domain flutter search's speed at each preset angle (`None`
    /// where it fails), or nothing without `flutter_search`.
    fn flutter_speeds(&self) -> Vec<(f64, Option<f64>)> {
        let (resolved, angles, flutter_options) =
            (&self.resolved, &self.angles, self.flutter_options);
        if !self.flutter_search {
            return Vec::new();
        }
        angles
            .par_iter()
            .map(|&a| {
                let mut c = resolved.case.clone();
                c.preset_angle = a.to_radians();
                (
                    a,
                    flutter_search(&c, &flutter_options, &|_| {})
                        .ok()
                        .map(|r| r.flutter_speed),
                )
            })
            .collect::<Vec<_>>()
    }

    /// Runs every branch (and the flutter searches) in parallel.
    pub fn run(&self, hooks: Hooks<'_>) -> BifurcationReport {
        let started = std::time::Instant::now();
        let (plan, base, resolved, angles) = (&self.plan, &self.base, &self.resolved, &self.angles);
        hooks.progress.set_total(self.points() as u64);
        let reused = std::sync::atomic::AtomicUsize::new(0);
        let kept = std::sync::atomic::AtomicUsize::new(0);
        // Branches and (optionally) one flutter search per angle, all in parallel.
        let (branches, flutter): (Vec<_>, (Vec<_>, CompanionBranches)) = rayon::join(
            || {
                (0..plan.branches.len())
                    .into_par_iter()
                    .map(|i| {
                        let b = &plan.branches[i];
                        let description = (
                            &resolved.file,
                            base.aero.wake_length,
                            self.hold_semichords,
                            b.preset_angle,
                            format!("{:?}", b.direction),
                            &b.speeds,
                            "branch",
                        );
                        let (r, was_reused) = hooks.cached("branch", &description, || {
                            // An interrupted run left the branch's finished
                            // points (and the state after the last) in the
                            // store: continue from there.
                            let start = resume_point(&hooks, &description, b.speeds.len());
                            if let Some(s) = &start {
                                hooks.progress.advance(s.points.len() as u64);
                            }
                            let mut so_far: Vec<BranchPoint> =
                                start.as_ref().map(|s| s.points.clone()).unwrap_or_default();
                            run_branch_from(plan, i, start, &mut |p, checkpoint| {
                                hooks.progress.advance(1);
                                hooks.progress.message(&format!(
                                    "V = {:.3}: alpha amplitude {:.3e}",
                                    p.parameter, p.cycle.measures[1].amplitude
                                ));
                                so_far.push(p.clone());
                                if let Some(store) = hooks.store
                                    && so_far.len() < b.speeds.len()
                                {
                                    let progress = BranchProgress {
                                        points: so_far.clone(),
                                        checkpoint: checkpoint(),
                                    };
                                    if let Ok(text) = serde_json::to_string(&progress) {
                                        let key = point_key(&description, so_far.len());
                                        store.store("branch_point", &key, &text);
                                        kept.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                                    }
                                }
                            })
                            .map(|points| {
                                let mut c = base.clone();
                                c.preset_angle = b.preset_angle;
                                without_windows(&c, points)
                            })
                            .map_err(|e| super::Failure::of(&e))
                        });
                        if was_reused && let Ok(points) = &r {
                            reused.fetch_add(points.len(), std::sync::atomic::Ordering::Relaxed);
                            hooks.progress.advance(points.len() as u64);
                        }
                        (i, r)
                    })
                    .collect::<Vec<_>>()
            },
            || rayon::join(|| self.flutter_speeds(), || self.companion_branches(&hooks)),
        );
        let (flutter, companion_branches) = flutter;
        let mut failures = Vec::new();
        let mut rows: Vec<(f64, Direction, BranchPoint)> = Vec::new();
        for (i, r) in &branches {
            let b = &plan.branches[*i];
            match r {
                Ok(points) => rows.extend(
                    points
                        .iter()
                        .map(|p| (degrees(b.preset_angle), b.direction, p.clone())),
                ),
                Err(e) => failures.push(e.within(format_args!(
                    "preset {} deg, {:?}",
                    degrees(b.preset_angle),
                    b.direction
                ))),
            }
        }
        let hopf = hopf_rows(
            angles,
            &rows,
            &flutter,
            self.settle.rest_amplitude.max(1e-5),
        );
        let critical = self.resolved.file.aero.lesp_critical;
        let worst = rows
            .iter()
            .map(|(a, _, p)| (*a, p.parameter, p.cycle.lesp_max()))
            .max_by(|x, y| x.2.total_cmp(&y.2));
        let results: Vec<BifurcationRow> = rows
            .iter()
            .map(|(a, d, p)| {
                let bar = self.point_error_bar(*a, *d, p, &companion_branches);
                BifurcationRow::of(*a, *d, p, base, bar, self.settle.tolerance)
            })
            .collect();
        let load_spikes: usize = results.iter().map(|r| r.load_spikes).sum();
        let spiky = results.iter().filter(|r| r.load_spikes > 0).count();
        let error_warning = [
            self.error_warning(&results),
            (load_spikes > 0).then(|| {
                format!(
                    "warning: bifurcation: {load_spikes} steps of the measured cycles at {spiky} \
                     points carried a lift or moment coefficient above ten times the steady \
                     plate's lift at their incidence (load_spikes in bifurcation.json): a free \
                     vortex through the plate's control points (raise aero.core_radius)"
                )
            }),
        ]
        .into_iter()
        .flatten()
        .reduce(|a, b| format!("{a}\n{b}"));
        let document = BifurcationDocument {
            results,
            hopf: hopf.clone(),
            failures: failures.clone(),
            unsettled_points: rows.iter().filter(|r| !r.2.cycle.settled).count(),
            attached_flow_valid: worst.is_none_or(|w| !super::envelope::separated(w.2, critical)),
            wake_length_chords: base.aero.wake_length,
            far_wake: super::far_wake::FarWakeRule::of(base),
            load_spikes,
            wall_time_s: started.elapsed().as_secs_f64(),
            inputs: resolved.file.clone(),
            units: BifurcationUnits {
                frequency: "w / w_alpha",
                h: "element lengths (c / aero.elements; h_over_b is in semichords)",
                h_over_b: "semichords b",
                alpha: "radians",
            },
        };
        BifurcationReport {
            rows,
            hopf,
            failures,
            reused: reused.into_inner(),
            kept_points: kept.into_inner(),
            document,
            warning: worst.and_then(|(a, v, l)| {
                super::envelope::time_domain_warning(
                    base,
                    "bifurcation",
                    l,
                    critical,
                    &format!("on the limit cycle at V = {v} and preset angle {a} deg (largest |LESP| of the sweep)"),
                )
            }),
            error_warning,
        }
    }

    /// Every branch of every companion sweep, in parallel: per companion,
    /// per branch, its points (or why it failed).
    fn companion_branches(&self, hooks: &Hooks<'_>) -> CompanionBranches {
        let tasks: Vec<(usize, usize)> = self
            .companion_plans()
            .iter()
            .enumerate()
            .flat_map(|(k, c)| (0..c.plan.branches.len()).map(move |i| (k, i)))
            .collect();
        let results: Vec<Result<Vec<BranchPoint>, String>> = tasks
            .par_iter()
            .map(|&(k, i)| {
                let c = &self.companion_plans()[k];
                let b = &c.plan.branches[i];
                let description = (
                    &c.file,
                    c.plan.base.aero.wake_length,
                    self.hold_semichords,
                    b.preset_angle,
                    format!("{:?}", b.direction),
                    &b.speeds,
                    "companion branch",
                );
                let (r, reused) = hooks.cached("branch", &description, || {
                    crate::sweep::run_branch(&c.plan, i, &mut |_| hooks.progress.advance(1))
                        .map(|points| {
                            points
                                .into_iter()
                                .map(|mut p| {
                                    p.cycle.window.clear();
                                    p
                                })
                                .collect::<Vec<BranchPoint>>()
                        })
                        .map_err(|e| e.to_string())
                });
                if reused && let Ok(points) = &r {
                    hooks.progress.advance(points.len() as u64);
                }
                r
            })
            .collect();
        let mut out: CompanionBranches = self
            .companion_plans()
            .iter()
            .map(|c| (c.elements, Vec::new()))
            .collect();
        for (&(k, _), r) in tasks.iter().zip(results) {
            out[k].1.push(r);
        }
        out
    }

    /// The error bar of point `p` of the branch at `angle` (degrees) going
    /// `direction`, from the companion sweeps' points at the same speed.
    fn point_error_bar(
        &self,
        angle: f64,
        direction: Direction,
        p: &BranchPoint,
        companions: &CompanionBranches,
    ) -> super::cycle_error::CycleErrorBar {
        use super::cycle_error::{CycleErrorBar, CycleLevel};
        let mode = self.error_bar;
        let reported = match &self.companions {
            Ok((_, r)) => *r,
            Err(reason) => return CycleErrorBar::none(mode, &self.base, reason.clone()),
        };
        if p.cycle.at_rest {
            return CycleErrorBar::none(
                mode,
                &self.base,
                "the response is at rest: no cycle".into(),
            );
        }
        let branch = self
            .plan
            .branches
            .iter()
            .position(|b| degrees(b.preset_angle) == angle && b.direction == direction);
        let mut levels = Vec::new();
        for (c, (elements, branches)) in self.companion_plans().iter().zip(companions) {
            let found = branch.and_then(|i| branches.get(i)).map(|r| match r {
                Ok(points) => points
                    .iter()
                    .find(|q| q.parameter == p.parameter)
                    .map(|q| {
                        CycleLevel::at(
                            *elements,
                            &q.cycle,
                            c.plan.base.pitch_frequency_at(q.parameter),
                        )
                    })
                    .ok_or_else(|| {
                        format!("the companion at {elements} elements has no point here")
                    }),
                Err(e) => Err(format!(
                    "the companion branch at {elements} elements failed: {e}"
                )),
            });
            match found {
                Some(Ok(l)) => levels.push(l),
                Some(Err(reason)) => return CycleErrorBar::none(mode, &self.base, reason),
                None => {
                    return CycleErrorBar::none(mode, &self.base, "no companion branch".into());
                }
            }
        }
        levels.insert(
            reported,
            CycleLevel::at(
                self.base.aero.elements,
                &p.cycle,
                self.base.pitch_frequency_at(p.parameter),
            ),
        );
        CycleErrorBar::of(mode, &self.base, levels, reported, None, 0.0)
    }

    /// One warning for the points whose discretisation error exceeds
    /// `lco.tolerance` (the worst named).
    fn error_warning(&self, rows: &[BifurcationRow]) -> Option<String> {
        let tolerance = self.settle.tolerance;
        let over: Vec<&BifurcationRow> = rows
            .iter()
            .filter(|r| {
                !r.at_rest
                    && r.errors.error_bar.not_computed.is_none()
                    && r.errors.error_bar.amplitude.kind
                        != crate::analysis::cycle_error::ErrorKind::SettlingNoise
                    && r.errors
                        .amplitude_error_discretisation
                        .is_none_or(|e| e > tolerance * r.measures.alpha.amplitude.abs())
            })
            .collect();
        let worst = over.iter().max_by(|a, b| {
            let rel = |r: &BifurcationRow| {
                r.errors
                    .amplitude_error_discretisation
                    .map_or(f64::INFINITY, |e| e / r.measures.alpha.amplitude.abs())
            };
            rel(a).total_cmp(&rel(b))
        })?;
        let none = over
            .iter()
            .filter(|r| r.errors.amplitude_error_discretisation.is_none())
            .count();
        Some(format!(
            "warning: bifurcation: the pitch amplitude's discretisation error exceeds lco.tolerance = \
             {tolerance} at {} of {} cycles ({none} of them without an estimate); the worst at V \
             = {} and preset {} deg{} (amplitude_error_discretisation in bifurcation.csv)",
            over.len(),
            rows.iter().filter(|r| !r.at_rest).count(),
            worst.reduced_velocity,
            worst.preset_angle_deg,
            match (
                worst.errors.amplitude_error_discretisation,
                worst.errors.elements_needed
            ) {
                (Some(e), Some(n)) => format!(
                    ": {e:.2e} rad ({}), about aero.elements = {n} would bring it within",
                    super::cycle_error::percent(e / worst.measures.alpha.amplitude.abs())
                ),
                (Some(e), None) => format!(
                    ": {e:.2e} rad ({}), which no element count up to {} would bring within \
                     (a cycle of nearly no amplitude, or an error that falls too slowly)",
                    super::cycle_error::percent(e / worst.measures.alpha.amplitude.abs()),
                    crate::analysis::cycle_error::MAX_ELEMENTS_NEEDED
                ),
                _ => format!(": {}", worst.errors.error_bar.amplitude.reason),
            }
        ))
    }
}

/// The points of a sweep of `case` without their measure windows (the
/// measures and figures do not need them), their load spikes counted
/// first.
fn without_windows(case: &Case, points: Vec<BranchPoint>) -> Vec<BranchPoint> {
    points
        .into_iter()
        .map(|mut p| {
            let mut c = case.clone();
            c.reduced_velocity = p.parameter;
            p.cycle.window_load_spikes =
                super::guard::observation_spikes(&c, &p.cycle.window).count;
            p.cycle.window.clear();
            p
        })
        .collect()
}

/// Per companion sweep, its element count and per branch its points.
type CompanionBranches = Vec<(usize, Vec<Result<Vec<BranchPoint>, String>>)>;

impl BifurcationRow {
    /// The row of point `p` of the branch at `preset_angle_deg` (degrees)
    /// going `direction` of a sweep of the section `base`: the frequency
    /// over the point's own `w_alpha` (at its speed), `h_over_b` over the
    /// semichord.
    /// `bar` is its error bar, `tolerance` `lco.tolerance`.
    pub fn of(
        preset_angle_deg: f64,
        direction: Direction,
        p: &BranchPoint,
        base: &Case,
        bar: super::cycle_error::CycleErrorBar,
        tolerance: f64,
    ) -> Self {
        let semichord = base.semichord();
        let c = &p.cycle;
        let m = |k: usize| {
            let q = &c.measures[MAIN[k].0];
            PointMeasures {
                amplitude: q.amplitude,
                mean: q.mean,
                rms: q.rms,
                peaks_per_period: q.peaks_per_period,
            }
        };
        let h = m(0);
        BifurcationRow {
            preset_angle_deg,
            direction: format!("{direction:?}").to_lowercase(),
            reduced_velocity: p.parameter,
            settled: c.settled,
            at_rest: c.at_rest,
            steps: c.steps,
            frequency: c.frequency / base.pitch_frequency_at(p.parameter),
            measures: MainMeasures {
                h,
                h_over_b: PointMeasures {
                    amplitude: h.amplitude / semichord,
                    mean: h.mean / semichord,
                    rms: h.rms / semichord,
                    peaks_per_period: h.peaks_per_period,
                },
                alpha: m(1),
                cl: m(2),
                cm: m(3),
            },
            lesp_max: c.lesp_max(),
            load_spikes: c.window_load_spikes,
            errors: super::cycle_error::CycleErrorFields::of(
                bar,
                c.measures[1].amplitude,
                c.amplitude_error,
                base.aero.elements,
                tolerance,
            ),
        }
    }
}

/// The store's key of the branch `description` after its first `points`
/// points (this build's: another's are not this one's).
fn point_key(description: &impl Serialize, points: usize) -> String {
    super::key(&(super::BUILD_ID, description, points))
}

/// The furthest stored progress of the branch `description` (of `len`
/// speeds) that an interrupted run left, if any.
fn resume_point(
    hooks: &Hooks<'_>,
    description: &impl Serialize,
    len: usize,
) -> Option<BranchProgress> {
    let store = hooks.store?;
    (1..len).rev().find_map(|k| {
        store
            .load("branch_point", &point_key(description, k))
            .and_then(|t| serde_json::from_str::<BranchProgress>(&t).ok())
            .filter(|p| p.points.len() == k)
    })
}
