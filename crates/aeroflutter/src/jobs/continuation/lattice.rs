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
    LatticeBranchOptions, LatticeOrbit, LatticeShooting, LatticeShootingOptions, Pin,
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
        let options = LatticeShootingOptions {
            wake_length_chords: self.request.wake_length,
            ..Default::default()
        };
        let fail = |e: ContinuationError| match e {
            ContinuationError::Input(m) => input(m),
            ContinuationError::Interrupted => ContinuationFailure::Interrupted,
            e => input(e.to_string()),
        };
        let mut shooting =
            LatticeShooting::new(&case, options, case.aero.time_step).map_err(fail)?;
        let w_alpha = 2.0 / (case.aero.elements as f64 * v);
        let period_steps = 2.0 * std::f64::consts::PI / (frequency * w_alpha) / case.aero.time_step;
        if (shooting.wake_vortices() as f64) < period_steps {
            return Err(input(format!(
                "--wake-length {}: the wake kept is shorter than one period of the cycle \
                 ({period_steps:.0} steps, {:.1} chords)",
                self.request.wake_length,
                period_steps * case.aero.time_step / case.aero.elements as f64
            )));
        }
        let runtime =
            |e: ContinuationError, what: &str| -> Result<ContinuationRun, ContinuationFailure> {
                match e {
                    ContinuationError::Interrupted => Err(ContinuationFailure::Interrupted),
                    ContinuationError::Input(m) => Err(input(m)),
                    e => Ok(ContinuationRun::failed(angle, format!("{what}: {e}"))),
                }
            };
        let guess = match shooting.march_to_cycle(
            shooting.wake_vortices() + 1,
            0.02,
            frequency,
            (400.0 * period_steps) as usize,
        ) {
            Ok(g) => g,
            Err(e) => return runtime(e, "the first cycle's march"),
        };
        let first = match shooting.shoot(&guess, Pin::Speed(v)) {
            Ok(o) => o,
            Err(e) => return runtime(e, "the first orbit"),
        };
        let branch = match shooting.branch(
            first,
            &LatticeBranchOptions {
                speeds: (lo, hi),
                pitch_step: self.request.step,
                max_points: self.request.max_points,
                max_pitch: case.max_pitch,
                min_amplitude: 0.02,
            },
            &mut |o| {
                progress.message(&format!(
                    "preset {angle} deg: orbit at V = {:.5}, pitch amplitude {:.4} rad",
                    o.reduced_velocity, o.measures.pitch_amplitude
                ));
            },
        ) {
            Ok(b) => b,
            Err(e) => return runtime(e, "the branch"),
        };
        let critical = self.resolved.file.aero.lesp_critical;
        let orbits: Vec<OrbitRow> = branch
            .orbits
            .iter()
            .map(|o| lattice_row(o, critical))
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
}

/// The row of a lattice orbit. Its multipliers are the section estimate's:
/// their uncertainty adds the extrapolation's correction, and where the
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
