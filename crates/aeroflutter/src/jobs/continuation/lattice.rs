//! The vortex lattice's continuation at one preset angle: the orbit at
//! the case's speed from a short march, the branch through it by its
//! pitch ([`crate::continuation::lattice`]), and its rows and events.

use super::{
    BranchRow, ContinuationFailure, ContinuationJob, ContinuationRun, EventRow, HopfRow, OrbitRow,
    OrbitSource, orbit_row,
};
use crate::config::InputError;
use crate::continuation::ContinuationError;
use crate::continuation::lattice::{
    LatticeBranch, LatticeBranchOptions, LatticeOrbit, LatticeShooting, Pin,
};

impl ContinuationJob {
    /// The vortex lattice at one preset angle: the orbit at the case's
    /// speed from a short march, then the branch through it by its pitch,
    /// down to the Hopf point and up.
    pub(super) fn run_lattice(
        &self,
        case: crate::Case,
        angle: f64,
        (v_f, frequency): (f64, f64),
        progress: &dyn crate::jobs::Progress,
    ) -> Result<ContinuationRun, ContinuationFailure> {
        let mut case = case;
        let mut notes = Vec::new();
        let input = |m: String| ContinuationFailure::Input(InputError::from(m));
        if case.reduced_velocity <= v_f {
            let start = 1.05 * v_f;
            notes.push(format!(
                "flow.reduced_velocity = {} is not above the flutter speed V_F = {v_f:.5}: the \
                 vortex lattice's branch starts from the limit cycle at 1.05 V_F = {start:.5} \
                 instead (set flow.reduced_velocity to choose)",
                case.reduced_velocity
            ));
            case.reduced_velocity = start;
        }
        let v = case.reduced_velocity;
        let (lo, hi) = self.request.speeds.unwrap_or((0.98 * v_f, 2.0 * v_f));
        if !(lo <= v && v <= hi) {
            return Err(input(format!(
                "--speeds {lo}:{hi}: the range does not contain flow.reduced_velocity = {v}, \
                 where the branch starts"
            )));
        }
        let branch = match self.lattice_branch(&case, (lo, hi), frequency, &mut |o| {
            progress.message(&format!(
                "preset {angle} deg: orbit at V = {:.5}, pitch amplitude {:.4} rad",
                o.reduced_velocity, o.measures.pitch_amplitude
            ));
        }) {
            Ok(b) => b,
            Err(BranchFailure::Input(m)) => return Err(input(m)),
            Err(BranchFailure::Interrupted) => return Err(ContinuationFailure::Interrupted),
            Err(BranchFailure::Runtime(m)) => return Ok(ContinuationRun::failed(angle, m)),
        };
        // The error bars: the same branch at coarser element counts.
        let companions = self.lattice_companions(&case, (lo, hi), frequency, progress);
        let critical = self.resolved.file.aero.lesp_critical;
        let orbits: Vec<OrbitRow> = branch
            .orbits
            .iter()
            .map(|o| {
                let mut row = lattice_row(o, critical);
                row.errors = Some(orbit_error_bar(self, &case, o, &companions));
                row
            })
            .collect();
        let smallest = branch.orbits.first();
        let supercritical = smallest.is_none_or(|o| o.reduced_velocity >= v_f * (1.0 - 1e-3));
        let character = if supercritical {
            "supercritical"
        } else {
            "subcritical"
        };
        let events = lattice_events(&orbits);
        Ok(ContinuationRun {
            preset_angle_deg: angle,
            hopf: Some(HopfRow {
                reduced_velocity: v_f,
                frequency,
                lyapunov_coefficient: None,
                character,
                crossing_rate: f64::NAN,
                branch_agrees: true,
            }),
            character,
            branches: vec![BranchRow {
                period_multiple: 1,
                points: orbits.len(),
                stop: format!("down: {}; up: {}", branch.stops[0], branch.stops[1]),
            }],
            orbits,
            events,
            amplitude_discretisation_error: f64::NAN,
            error: None,
            notes,
        })
    }

    /// The branch of `case` through its cycle at its speed: the march to
    /// the cycle, its orbit, and the branch by pitch within `speeds`;
    /// `on_orbit` hears of each orbit.
    fn lattice_branch(
        &self,
        case: &crate::Case,
        (lo, hi): (f64, f64),
        frequency: f64,
        on_orbit: &mut dyn FnMut(&LatticeOrbit),
    ) -> Result<LatticeBranch, BranchFailure> {
        let v = case.reduced_velocity;
        let options = self.request.lattice_options();
        let failure = |e: ContinuationError, what: &str| match e {
            ContinuationError::Input(m) => BranchFailure::Input(m),
            ContinuationError::Interrupted => BranchFailure::Interrupted,
            e => BranchFailure::Runtime(format!("{what}: {e}")),
        };
        let mut shooting =
            LatticeShooting::new(case, options, case.aero.time_step).map_err(|e| match e {
                ContinuationError::Interrupted => BranchFailure::Interrupted,
                ContinuationError::Input(m) => BranchFailure::Input(m),
                e => BranchFailure::Input(e.to_string()),
            })?;
        let w_alpha = 2.0 / (case.aero.elements as f64 * v);
        let period_steps = 2.0 * std::f64::consts::PI / (frequency * w_alpha) / case.aero.time_step;
        if (shooting.wake_vortices() as f64) < period_steps {
            return Err(BranchFailure::Input(format!(
                "--wake-length {}: the wake kept is shorter than one period of the cycle \
                 ({period_steps:.0} steps, {:.1} chords)",
                self.request.wake_length,
                period_steps * case.aero.time_step / case.aero.elements as f64
            )));
        }
        let guess = shooting
            .march_to_cycle(
                shooting.wake_vortices() + 1,
                0.02,
                frequency,
                (400.0 * period_steps) as usize,
            )
            .map_err(|e| failure(e, "the first cycle's march"))?;
        let first = shooting
            .shoot(&guess, Pin::Speed(v))
            .map_err(|e| failure(e, "the first orbit"))?;
        shooting
            .branch(
                first,
                &LatticeBranchOptions {
                    speeds: (lo, hi),
                    pitch_step: self.request.step,
                    max_points: self.request.max_points,
                    max_pitch: case.max_pitch,
                    min_amplitude: 0.02,
                },
                on_orbit,
            )
            .map_err(|e| failure(e, "the branch"))
    }

    /// The companion branches of the orbits' error bars (`lco.error_bar`):
    /// per coarser level its element count and its orbits, or why there
    /// are none; and the index of the case's own count among the levels.
    fn lattice_companions(
        &self,
        case: &crate::Case,
        speeds: (f64, f64),
        frequency: f64,
        progress: &dyn crate::jobs::Progress,
    ) -> LatticeCompanions {
        let mode = match crate::jobs::cycle_error::ErrorBarMode::of(&self.resolved.file) {
            Ok(m) => m,
            Err(e) => return Err(e.to_string()),
        };
        let (elements, reported, _) = crate::jobs::cycle_error::plan(case, mode)?;
        let mut levels = Vec::new();
        for (k, &n) in elements.iter().enumerate() {
            if k == reported {
                continue;
            }
            progress.message(&format!("the error bar's companion branch at {n} elements"));
            let c = crate::jobs::cycle_error::at_elements(&self.resolved.file, case, n)?;
            let branch = self
                .lattice_branch(&c, speeds, frequency, &mut |_| {})
                .map_err(|f| match f {
                    BranchFailure::Input(m) | BranchFailure::Runtime(m) => {
                        format!("the companion branch at {n} elements failed: {m}")
                    }
                    BranchFailure::Interrupted => "interrupted".to_string(),
                })?;
            levels.push((n, branch.orbits));
        }
        Ok((mode, levels, reported))
    }
}

/// Why a lattice branch failed: bad input, an interruption, or a failure
/// at run time (in words).
enum BranchFailure {
    Input(String),
    Interrupted,
    Runtime(String),
}

/// The companion branches: the mode, per coarser level its element count
/// and orbits, the index of the case's level; or why there are none.
type LatticeCompanions = Result<
    (
        crate::jobs::cycle_error::ErrorBarMode,
        Vec<(usize, Vec<LatticeOrbit>)>,
        usize,
    ),
    String,
>;

/// The pitch amplitude and frequency of the branch `orbits` at the speed
/// `v`, interpolated linearly between the two neighbouring orbits (in
/// pitch order) whose speeds bracket it; where the branch folds and several
/// pairs do, the one nearest the amplitude `near`. `None` outside the
/// branch.
fn on_branch(orbits: &[LatticeOrbit], v: f64, near: f64) -> Option<(f64, f64)> {
    let mut sorted: Vec<&LatticeOrbit> = orbits.iter().collect();
    sorted.sort_by(|a, b| {
        a.measures
            .pitch_amplitude
            .total_cmp(&b.measures.pitch_amplitude)
    });
    sorted
        .windows(2)
        .filter_map(|w| {
            let (a, b) = (w[0], w[1]);
            let (va, vb) = (a.reduced_velocity, b.reduced_velocity);
            if (v - va) * (v - vb) > 0.0 || va == vb {
                return None;
            }
            let t = (v - va) / (vb - va);
            let lerp = |x: f64, y: f64| x + t * (y - x);
            Some((
                lerp(a.measures.pitch_amplitude, b.measures.pitch_amplitude),
                lerp(a.frequency, b.frequency),
            ))
        })
        .min_by(|x, y| (x.0 - near).abs().total_cmp(&(y.0 - near).abs()))
}

/// The error bar of the orbit `o` of `case` from the companion branches
/// at its speed.
fn orbit_error_bar(
    job: &ContinuationJob,
    case: &crate::Case,
    o: &LatticeOrbit,
    companions: &LatticeCompanions,
) -> crate::jobs::cycle_error::CycleErrorFields {
    use crate::jobs::cycle_error::{CycleErrorBar, CycleErrorFields, CycleLevel, ErrorBarMode};
    let amplitude = o.measures.pitch_amplitude;
    let bar = match companions {
        Err(reason) => CycleErrorBar::none(ErrorBarMode::Auto, case, reason.clone()),
        Ok((mode, levels, reported)) => {
            let mut list = Vec::new();
            let mut missing = None;
            for (n, orbits) in levels {
                match on_branch(orbits, o.reduced_velocity, amplitude) {
                    Some((a, f)) => list.push(CycleLevel {
                        elements: *n,
                        amplitude: a,
                        frequency: f,
                        settled: true,
                        settling_error: 0.0,
                    }),
                    None => missing = Some(*n),
                }
            }
            match missing {
                Some(n) => CycleErrorBar::none(
                    *mode,
                    case,
                    format!(
                        "the companion branch at {n} elements does not reach V = {:.5}",
                        o.reduced_velocity
                    ),
                ),
                None => {
                    list.insert(
                        *reported,
                        CycleLevel {
                            elements: case.aero.elements,
                            amplitude,
                            frequency: o.frequency,
                            settled: true,
                            settling_error: o.closure,
                        },
                    );
                    let mut ran = case.clone();
                    ran.aero.far_wake = o.far_wake;
                    CycleErrorBar::of(*mode, &ran, list, *reported, None, 0.0)
                }
            }
        }
    };
    CycleErrorFields::of(
        bar,
        amplitude,
        o.closure,
        case.aero.elements,
        job.settle_tolerance(),
    )
}

/// The row of a lattice orbit. Its multipliers are the section estimate's:
/// their uncertainty adds the estimate's change from one period fewer
/// (`multiplier_uncertainty` of the orbit), and where the
/// estimate's trivial multiplier is off by 0.1 or more the stability is
/// left unsettled whatever the others read.
fn lattice_row(o: &LatticeOrbit, critical: f64) -> OrbitRow {
    orbit_row(
        OrbitSource {
            branch: 0,
            reduced_velocity: o.reduced_velocity,
            period: o.period,
            frequency: o.frequency,
            measures: &o.measures,
            multipliers: o.multipliers.as_ref(),
            estimate_uncertainty: o.multiplier_uncertainty,
            trivial_limit: 0.1,
            closure: o.closure,
            arclength: 0.0,
        },
        critical,
    )
}

/// Events of a lattice branch, between its orbits: a fold where the speed
/// turns (at the vertex of a parabola through three orbits), a
/// period doubling or Neimark-Sacker point where the largest multiplier
/// crosses the circle with its stability settled on both sides (at the
/// linear interpolation of its modulus), each with half the interval as
/// its uncertainty.
fn lattice_events(orbits: &[OrbitRow]) -> Vec<EventRow> {
    let mut events = Vec::new();
    for k in 1..orbits.len().saturating_sub(1) {
        let (a, b, c) = (&orbits[k - 1], &orbits[k], &orbits[k + 1]);
        let (d1, d2) = (
            b.reduced_velocity - a.reduced_velocity,
            c.reduced_velocity - b.reduced_velocity,
        );
        if d1 * d2 < 0.0 {
            events.push(EventRow {
                kind: "fold",
                branch: 0,
                reduced_velocity: b.reduced_velocity,
                speed_uncertainty: 0.5 * d1.abs().max(d2.abs()),
                located: false,
                pitch_amplitude: b.pitch_amplitude,
                frequency: b.frequency,
                multiplier: [1.0, 0.0],
                torus_frequency: None,
            });
        }
    }
    for w in orbits.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if a.stable == b.stable || !(a.stability_certain && b.stability_certain) {
            continue;
        }
        let (ma, mb) = (a.max_multiplier_modulus, b.max_multiplier_modulus);
        let t = (1.0 - ma) / (mb - ma);
        let crossing = if a.stable {
            &b.multipliers
        } else {
            &a.multipliers
        };
        let mu = crossing.first().copied().unwrap_or([f64::NAN, 0.0]);
        let kind = if mu[1].abs() > 1e-7 * (mu[0].hypot(mu[1])) {
            "neimark_sacker"
        } else if mu[0] < 0.0 {
            "period_doubling"
        } else {
            "fold"
        };
        let period = a.period + t * (b.period - a.period);
        events.push(EventRow {
            kind,
            branch: 0,
            reduced_velocity: a.reduced_velocity + t * (b.reduced_velocity - a.reduced_velocity),
            speed_uncertainty: 0.5 * (b.reduced_velocity - a.reduced_velocity).abs(),
            located: false,
            pitch_amplitude: a.pitch_amplitude + t * (b.pitch_amplitude - a.pitch_amplitude),
            frequency: 2.0 * std::f64::consts::PI / period,
            multiplier: mu,
            torus_frequency: (kind == "neimark_sacker").then(|| mu[1].atan2(mu[0]) / period),
        });
    }
    events
}
