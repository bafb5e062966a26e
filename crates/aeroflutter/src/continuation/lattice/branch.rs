//! The lattice's branch: the first orbit's guess marched from the case's
//! own initial state, then the orbits continued in their pitch, with the
//! steps per period re-chosen as the period drifts.

use super::state::{section, set_section};
use super::{LatticeOrbit, LatticeShooting, OrbitGuess, Pin};
use crate::continuation::ContinuationError;
use crate::coupling::{ALPHA, ALPHA_DOT, H, H_DOT};
use crate::hamming::CorrectorOptions;
use crate::simulation::Simulation;
use crate::structure::State;

/// Options of a branch of the lattice's orbits.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeBranchOptions {
    /// Reduced velocities the branch stays within.
    pub speeds: (f64, f64),
    /// Step of the pitch at the orbits' start (their maximum), radians.
    pub pitch_step: f64,
    /// Largest number of orbits.
    pub max_points: usize,
    /// Pitch amplitude beyond which the branch stops, radians.
    pub max_pitch: f64,
    /// Pitch amplitude below which the branch has reached the Hopf point.
    pub min_amplitude: f64,
}

/// A branch of the lattice's orbits, in order of amplitude.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeBranch {
    /// The orbits.
    pub orbits: Vec<LatticeOrbit>,
    /// Index of the first orbit found (at the case's speed).
    pub first: usize,
    /// Why the branch stopped towards small and large amplitudes.
    pub stops: [String; 2],
}

/// Elements from which the march to the first cycle starts from a cycle
/// of half the elements (see [`LatticeShooting::march_to_cycle`]).
pub const COARSE_START_MIN_ELEMENTS: usize = 16;

/// The relative change of the pitch maxima at which the half-element march
/// stops (a start, not a guess).
const COARSE_SETTLE: f64 = 0.05;

impl LatticeShooting {
    /// A guess from marching the case at its speed until the pitch maxima
    /// change by less than `settle` (relative) from one cycle to the next,
    /// after at least `min_steps` (the wake to be kept); `frequency` (over
    /// `w_alpha`) sets the steps per period.
    ///
    /// From [`COARSE_START_MIN_ELEMENTS`] elements on (a plain section,
    /// no flap, gust or harvester) the march starts from the state at a
    /// pitch maximum of the same case at half the elements, marched from
    /// the case's own initial state until its maxima change by 5 % (at
    /// most a twentieth of `max_steps`): the growth from rest costs a
    /// quarter as much there, and from a state near the cycle the full
    /// march settles in a few periods. At 20 elements, V = 2.21, 4 deg:
    /// 1045 steps at 10 elements and 674 at 20, against 2453 steps at 20
    /// from rest (to 2 %), the same orbit to 1e-7. Without a cycle at half the
    /// elements the march starts from the case's own state.
    pub fn march_to_cycle(
        &mut self,
        min_steps: usize,
        settle: f64,
        frequency: f64,
        max_steps: usize,
    ) -> Result<OrbitGuess, ContinuationError> {
        let start = self.coarse_start(frequency, max_steps / 20);
        self.march_from(start, min_steps, settle, frequency, max_steps)
    }

    /// Steps run at half the elements for the march's start (cost).
    pub fn coarse_steps_run(&self) -> usize {
        self.coarse_steps_run
    }

    /// The section's state at a pitch maximum of the case's cycle at half
    /// the elements (lengths in this case's element units), if there is
    /// one within `max_steps` (see [`Self::march_to_cycle`]).
    fn coarse_start(&mut self, frequency: f64, max_steps: usize) -> Option<State> {
        let n = self.case.aero.elements;
        let plain = self.case.section.flap.is_none()
            && self.case.gust == crate::aero::gust::Gust::NONE
            && self.case.harvester == crate::harvester::Harvester::NONE;
        if !self.options.coarse_start || n < COARSE_START_MIN_ELEMENTS || !plain {
            return None;
        }
        let m = n / 2;
        // Lengths are in element lengths, times in element lengths of
        // travel: `h` and `alpha'` scale with the element, `h'` does not.
        let r = m as f64 / n as f64;
        let mut coarse = self.case.clone();
        coarse.aero.elements = m;
        coarse.initial.h *= r;
        coarse.initial.alpha_dot /= r;
        let mut shooting =
            LatticeShooting::new(&coarse, self.options.clone(), coarse.aero.time_step).ok()?;
        let min = shooting.wake_vortices() + 1;
        let found = shooting.march_from(None, min, COARSE_SETTLE, frequency, max_steps);
        self.coarse_steps_run += shooting.steps_run();
        let s = section(&found.ok()?.state);
        Some(State {
            h: s[H] / r,
            alpha: s[ALPHA],
            h_dot: s[H_DOT],
            alpha_dot: s[ALPHA_DOT] * r,
            ..State::default()
        })
    }

    /// The march of [`Self::march_to_cycle`] from `start` (the section's
    /// state, at rest otherwise) or the case's own initial state.
    fn march_from(
        &mut self,
        start: Option<State>,
        min_steps: usize,
        settle: f64,
        frequency: f64,
        max_steps: usize,
    ) -> Result<OrbitGuess, ContinuationError> {
        let mut case = self.case.clone();
        if let Some(s) = start {
            case.initial = s;
            case.about_equilibrium = false;
            case.hold_steps = 0;
        }
        case.corrector = CorrectorOptions::default();
        // The march keeps no more wake than the orbits will (its cost
        // would grow with every step); the orbit does not depend on it.
        case.aero.wake_length = self.options.wake_length_chords;
        let mut sim =
            Simulation::new(case.clone()).map_err(|e| ContinuationError::Input(e.to_string()))?;
        let mut maxima: Vec<f64> = Vec::new();
        let mut steps = 0;
        loop {
            let before = sim.current().alpha_dot;
            let cp = sim.checkpoint();
            let r = sim
                .step()
                .map_err(|e| ContinuationError::Numerical(e.to_string()))?;
            steps += 1;
            // Counted as they run: a march that finds no cycle costs too.
            self.steps_run += 1;
            if before > 0.0 && r.alpha_dot <= 0.0 {
                maxima.push(r.alpha);
                let n = maxima.len();
                let settled = n >= 3
                    && (maxima[n - 1] - maxima[n - 2]).abs() < settle * maxima[n - 1].abs()
                    && steps >= min_steps;
                if settled {
                    let state = if before.abs() < r.alpha_dot.abs() {
                        cp
                    } else {
                        sim.checkpoint()
                    };
                    let w_alpha = 2.0 / (case.aero.elements as f64 * case.reduced_velocity);
                    let period = 2.0 * std::f64::consts::PI / (frequency * w_alpha);
                    let n = (period / case.aero.time_step).round().max(8.0) as usize;
                    return Ok(OrbitGuess {
                        state,
                        speed: case.reduced_velocity,
                        steps: n,
                        time_step: period / n as f64,
                    });
                }
            }
            if steps >= max_steps {
                return Err(ContinuationError::Input(format!(
                    "flow.reduced_velocity = {}: no limit cycle to start from within {max_steps} \
                     steps (the response is at rest or still growing); the vortex lattice's \
                     branch starts from a cycle at the case's speed, above the flutter speed",
                    case.reduced_velocity
                )));
            }
        }
    }

    /// The branch through the orbit at the case's speed, followed by its
    /// pitch maximum down towards the Hopf point and up, within `options`.
    pub fn branch(
        &mut self,
        first: LatticeOrbit,
        options: &LatticeBranchOptions,
        progress: &mut dyn FnMut(&LatticeOrbit),
    ) -> Result<LatticeBranch, ContinuationError> {
        progress(&first);
        let mut sides: [Vec<LatticeOrbit>; 2] = [Vec::new(), Vec::new()];
        let mut stops = [String::new(), String::new()];
        for (side, sign) in [-1.0f64, 1.0].iter().enumerate() {
            let mut last = vec![first.clone()];
            let mut step = options.pitch_step;
            loop {
                if 1 + sides[0].len() + sides[1].len() >= options.max_points {
                    stops[side] = format!("reached {} orbits", options.max_points);
                    break;
                }
                let p = last.last().expect("an orbit");
                let pitch = section(&p.guess.state)[ALPHA] + sign * step;
                let guess = self.regrid(extrapolate(&last, pitch))?;
                // An orbit closing to 1000 times the tolerance is kept (its
                // closure is reported and warned of); a worse one retried
                // with a smaller step.
                let orbit = match self.shoot(&guess, Pin::Pitch(pitch)) {
                    Ok(o) if o.closure < 1000.0 * self.options.tolerance => o,
                    Ok(_) | Err(ContinuationError::Numerical(_))
                        if step > 0.2 * options.pitch_step =>
                    {
                        step *= 0.5;
                        continue;
                    }
                    Ok(o) => {
                        stops[side] = format!(
                            "the orbit at pitch {pitch:.4} did not close (closure {:.1e})",
                            o.closure
                        );
                        break;
                    }
                    Err(ContinuationError::Numerical(m)) => {
                        stops[side] = m;
                        break;
                    }
                    Err(e) => return Err(e),
                };
                progress(&orbit);
                let v = orbit.reduced_velocity;
                let a = orbit.measures.pitch_amplitude;
                let outside = v < options.speeds.0 || v > options.speeds.1;
                if outside {
                    stops[side] = format!("left the speed range at V = {v:.5}");
                    break;
                }
                sides[side].push(orbit.clone());
                if a > options.max_pitch {
                    stops[side] = format!("pitch amplitude {a:.4} rad beyond run.max_pitch_deg");
                    break;
                }
                if a < options.min_amplitude {
                    stops[side] = format!(
                        "reached the Hopf point (pitch amplitude {a:.4} rad at V = {v:.5})"
                    );
                    break;
                }
                last.push(orbit);
                if last.len() > 2 {
                    last.remove(0);
                }
            }
        }
        let [mut down, up] = sides;
        down.reverse();
        let first_index = down.len();
        down.push(first);
        down.extend(up);
        Ok(LatticeBranch {
            orbits: down,
            first: first_index,
            stops,
        })
    }
}

impl LatticeShooting {
    /// The guess with its steps per period changed when its time step has
    /// drifted more than 5 % from the case's: the integrator restarted at
    /// the case's step from the guess's state and one period of the new
    /// count run (the wake's near part then has the case's spacing).
    fn regrid(&mut self, guess: OrbitGuess) -> Result<OrbitGuess, ContinuationError> {
        let dt0 = self.case.aero.time_step;
        if (guess.time_step / dt0 - 1.0).abs() <= 0.05 {
            return Ok(guess);
        }
        let period = guess.steps as f64 * guess.time_step;
        let steps = (period / dt0).round().max(8.0) as usize;
        let mut state = guess.state.clone();
        if let Some(h) = state.integrator.as_mut() {
            h.steps = 0;
            h.last_pc = None;
        }
        let end = self.run(
            &state,
            (period / steps as f64, guess.speed, steps),
            false,
            None,
        )?;
        Ok(OrbitGuess {
            state: end,
            speed: guess.speed,
            steps,
            time_step: period / steps as f64,
        })
    }
}

/// The guess for the orbit with its start at `pitch`, extrapolated
/// linearly in the pitch from the last two orbits (or the last one).
fn extrapolate(last: &[LatticeOrbit], pitch: f64) -> OrbitGuess {
    let b = last.last().expect("an orbit");
    let mut g = b.guess.clone();
    if let [a, b] = last {
        let (sa, sb) = (section(&a.guess.state), section(&b.guess.state));
        let d = sb[ALPHA] - sa[ALPHA];
        if d.abs() > 0.0 {
            let t = (pitch - sb[ALPHA]) / d;
            let target = [
                sb[H] + t * (sb[H] - sa[H]),
                pitch,
                sb[H_DOT] + t * (sb[H_DOT] - sa[H_DOT]),
                0.0,
            ];
            set_section(&mut g.state, |s| *s = target);
            g.speed = b.reduced_velocity + t * (b.reduced_velocity - a.reduced_velocity);
            // The period, not the step: the two may differ in steps.
            let (pa, pb) = (a.steps as f64 * a.time_step, b.steps as f64 * b.time_step);
            g.time_step = (pb + t * (pb - pa)) / b.steps as f64;
        }
    }
    g
}
