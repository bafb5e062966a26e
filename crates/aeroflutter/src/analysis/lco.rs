//! Limit cycles: running a system until its oscillation settles, the
//! measures of the settled cycles, and continuation along the speed.
//!
//! The analysis works on any [`LimitCycleSystem`] (the UVLM simulation, or
//! a normal form in the tests), so the same code is checked on oscillators
//! with known answers.
//!
//! Cycles are delimited by upward crossings of the pitch through its mean
//! over the recent periods; a cycle's amplitude is half its peak-to-peak.
//! The response is **settled** when `settle_cycles` consecutive cycle
//! amplitudes each change by less than `tolerance` (relative) and the
//! approach of the amplitude envelope, fitted as geometric (`A_n = A + c
//! r^n`, from the last differences when they keep their sign), predicts a
//! remaining change below `tolerance` too: near the onset of a limit cycle
//! `r` tends to 1 and the remaining change is `1 / (1 - r)` times the
//! last one, so a small change per cycle alone stops the run early. The
//! predicted limit and the remaining change are reported
//! ([`LimitCycle::predicted_amplitude`], [`LimitCycle::amplitude_error`]).
//! Or the response is **at
//! rest** when the pitch amplitude over the last period is below
//! `rest_amplitude`, or when it decays exponentially (a constant ratio per
//! cycle, within 0.02, below `1 - 10 tolerance`, over `settle_cycles`
//! cycles) after having decayed tenfold: the attractor is then the
//! equilibrium, reached only asymptotically.

use super::spectrum::{Peak, amplitude_spectrum, main_lobe, peaks};

/// Names of the observed quantities, in [`Observation::values`] order.
pub const QUANTITIES: [&str; 6] = ["h", "alpha", "h_dot", "alpha_dot", "cl", "cm"];

/// One sample of the observed quantities.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// Time.
    pub time: f64,
    /// `h, alpha, h_dot, alpha_dot, cl, cm`.
    pub values: [f64; 6],
    /// Leading-edge suction parameter `A0` (0 where the system has none).
    #[cfg_attr(feature = "serde", serde(default))]
    pub lesp: f64,
    /// The harvester's voltage (0 where the system has none).
    #[cfg_attr(feature = "serde", serde(default))]
    pub voltage: f64,
    /// The harvester's electrical power `beta v^2` (0 without one).
    #[cfg_attr(feature = "serde", serde(default))]
    pub power: f64,
    /// A flap's deflection `beta` (radians), its rate and the hinge-moment
    /// coefficient `ch`, in [`FLAP_QUANTITIES`] order (zeros without a flap).
    #[cfg_attr(feature = "serde", serde(default))]
    pub flap: [f64; 3],
}

/// Names of a flap's observed quantities, in [`Observation::flap`] order.
pub const FLAP_QUANTITIES: [&str; 3] = ["beta", "beta_dot", "ch"];

/// A system whose limit cycles are analysed.
pub trait LimitCycleSystem {
    /// Error of a step.
    type Error: std::fmt::Display;
    /// Time step.
    fn time_step(&self) -> f64;
    /// Sets the sweep parameter (the reduced velocity).
    fn set_parameter(&mut self, value: f64) -> Result<(), Self::Error>;
    /// Advances one step.
    fn advance(&mut self) -> Result<Observation, Self::Error>;
    /// A small kick away from an equilibrium (for continuation from rest).
    fn kick(&mut self);
    /// A first guess of the oscillation period, in time units.
    fn period_guess(&self) -> f64;
    /// Whether the observations carry a free flap's quantities
    /// ([`Observation::flap`]), measured then as the section's.
    fn has_flap(&self) -> bool {
        false
    }
}

/// Settings of the steady-state detection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettleOptions {
    /// Relative change of the cycle amplitude per cycle below which a cycle
    /// counts as settled.
    pub tolerance: f64,
    /// Consecutive settled cycles required.
    pub settle_cycles: usize,
    /// Pitch amplitude (radians) below which the response is at rest.
    pub rest_amplitude: f64,
    /// Fewest cycles run before a verdict.
    pub min_cycles: usize,
    /// Most cycles run (the step cap, in periods of the first guess).
    pub max_cycles: usize,
    /// Cycles over which the measures are taken.
    pub measure_cycles: usize,
}

impl Default for SettleOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-3,
            settle_cycles: 5,
            rest_amplitude: 1e-6,
            min_cycles: 8,
            max_cycles: 150,
            measure_cycles: 8,
        }
    }
}

/// Mean, dynamic amplitude and RMS of one quantity (extremes refined by a
/// parabola through the extreme samples).
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measures {
    /// Static position: the mean.
    pub mean: f64,
    /// Dynamic amplitude: half of (max - min).
    pub amplitude: f64,
    /// Root mean square (about zero).
    pub rms: f64,
    /// Local maxima above the mean per period of the dominant (pitch)
    /// frequency, counted over the whole periods of the measure window: 1
    /// for a simple cycle, an integer above 1 for strong harmonics, a
    /// non-integer for several incommensurate frequencies.
    pub peaks_per_period: f64,
}

/// A settled (or capped) response.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct LimitCycle {
    /// The cycle amplitude settled.
    pub settled: bool,
    /// The response decayed to the equilibrium.
    pub at_rest: bool,
    /// Steps run.
    pub steps: usize,
    /// Cycles detected.
    pub cycles: usize,
    /// Relative change of the amplitude over the last cycle.
    pub last_change: f64,
    /// Dominant angular frequency of the pitch (spectral peak), rad per time unit.
    pub frequency: f64,
    /// Measures of `h, alpha, h_dot, alpha_dot, cl, cm` over the last cycles.
    pub measures: [Measures; 6],
    /// Spectral peaks of each quantity over the measure window.
    pub spectral_peaks: [Vec<Peak>; 6],
    /// Measures of a free flap's `beta, beta_dot, ch` over the same window
    /// (`None` without one).
    #[cfg_attr(feature = "serde", serde(default))]
    pub flap_measures: Option<[Measures; 3]>,
    /// The samples of the measure window.
    pub window: Vec<Observation>,
    /// The largest `|A0|` over the measure window, kept when the window's
    /// samples are dropped (see [`LimitCycle::lesp_max`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub window_lesp_max: f64,
    /// Load spikes over the measure window, counted by the job that knows
    /// the section's geometry before it drops the window's samples
    /// ([`crate::analysis::load_guard`]; 0 where not counted).
    #[cfg_attr(feature = "serde", serde(default))]
    pub window_load_spikes: usize,
    /// The pitch amplitude the envelope approaches, from the slowing of
    /// its trend over the last cycles ([`envelope`]; `None`: no trend left
    /// above the scatter, or a drift that does not slow).
    #[cfg_attr(feature = "serde", serde(default))]
    pub predicted_amplitude: Option<f64>,
    /// Estimated relative error of the pitch amplitude: the change still
    /// to come by the envelope's slowing trend, or for a drift that does
    /// not slow the change over as many cycles again as were run; at least
    /// the last change per cycle.
    #[cfg_attr(feature = "serde", serde(default))]
    pub amplitude_error: f64,
    /// The envelope's trend at the end, relative change of the pitch
    /// amplitude per cycle (0: none above the scatter).
    #[cfg_attr(feature = "serde", serde(default))]
    pub amplitude_drift: f64,
}

impl LimitCycle {
    /// The largest `|A0|` (leading-edge suction parameter) over the measure
    /// window.
    pub fn lesp_max(&self) -> f64 {
        self.window
            .iter()
            .fold(self.window_lesp_max, |m, o| m.max(o.lesp.abs()))
    }
}

/// How the cycle amplitudes approach their limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Envelope {
    /// A trend that slows geometrically: the extrapolated limit and the
    /// ratio of the trend per cycle.
    Converging {
        /// The extrapolated amplitude.
        limit: f64,
        /// Ratio of the trend from one cycle to the next.
        ratio: f64,
    },
    /// A trend that does not slow (or grows): drifting.
    Drifting {
        /// The trend, relative change per cycle.
        per_cycle: f64,
    },
    /// No trend above the scatter of the amplitudes.
    Noise,
}

/// The envelope of the last `count` of `amplitudes` (cycle by cycle), from
/// the run of changes at the end that keep one sign (at least four; fewer:
/// no trend above the scatter): a least-squares fit of `ln |A_{n+1} -
/// A_n|` over that run gives the ratio of the trend per cycle, and with a
/// ratio below one the limit follows by the geometric sum of the trend
/// still to come.
pub fn envelope(amplitudes: &[f64], count: usize) -> Envelope {
    let a = &amplitudes[amplitudes.len().saturating_sub(count + 1)..];
    let d: Vec<f64> = a.windows(2).map(|w| w[1] - w[0]).collect();
    let Some(&end) = d.last() else {
        return Envelope::Noise;
    };
    let run = d
        .iter()
        .rev()
        .take_while(|x| **x != 0.0 && x.signum() == end.signum())
        .count();
    if run < 4 {
        return Envelope::Noise;
    }
    let d = &d[d.len() - run..];
    let n = run as f64;
    let mx = (n - 1.0) / 2.0;
    let my = d.iter().map(|x| x.abs().ln()).sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, x) in d.iter().enumerate() {
        sxy += (i as f64 - mx) * (x.abs().ln() - my);
        sxx += (i as f64 - mx).powi(2);
    }
    let ratio = (sxy / sxx).exp();
    let last = a[a.len() - 1];
    if ratio.is_finite() && ratio < 0.999 {
        Envelope::Converging {
            limit: last + end * ratio / (1.0 - ratio),
            ratio,
        }
    } else {
        Envelope::Drifting {
            per_cycle: d.iter().sum::<f64>() / n / last,
        }
    }
}

/// The envelope's verdict on the last of `amplitudes`, after `cycles`
/// cycles: the predicted amplitude, the estimated relative error (the
/// change still to come by a slowing trend; for one that does not slow,
/// the change over as many cycles again; at least the last change per
/// cycle) and the trend per cycle (relative; 0 without one).
fn amplitude_estimate(amplitudes: &[f64], count: usize, cycles: f64) -> (Option<f64>, f64, f64) {
    let Some(&last) = amplitudes.last() else {
        return (None, f64::NAN, 0.0);
    };
    let change = match amplitudes {
        [.., a, b] => ((b - a) / b).abs(),
        _ => 0.0,
    };
    match envelope(amplitudes, count) {
        Envelope::Converging { limit, ratio } => (
            Some(limit),
            ((limit - last) / last).abs().max(change),
            (limit - last) * (1.0 - ratio) / ratio / last,
        ),
        Envelope::Drifting { per_cycle } => {
            (None, (per_cycle * cycles).abs().max(change), per_cycle)
        }
        Envelope::Noise => (None, change, 0.0),
    }
}

/// Upward crossings of `x` through `level`, as fractional indices.
pub fn upward_crossings(x: &[f64], level: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for i in 1..x.len() {
        let (a, b) = (x[i - 1] - level, x[i] - level);
        if a < 0.0 && b >= 0.0 {
            out.push((i - 1) as f64 + a / (a - b));
        }
    }
    out
}

/// Largest and smallest value of `x`, each refined by a parabola through
/// the extreme sample and its neighbours (so that the sampling phase does
/// not bias the amplitude of a smooth signal).
pub fn refined_extremes(x: &[f64]) -> (f64, f64) {
    if x.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let refine = |i: usize| -> f64 {
        if i == 0 || i + 1 >= x.len() {
            return x[i];
        }
        let (a, b, c) = (x[i - 1], x[i], x[i + 1]);
        let den = a - 2.0 * b + c;
        if den == 0.0 {
            return b;
        }
        let off = (0.5 * (a - c) / den).clamp(-1.0, 1.0);
        b - 0.25 * (a - c) * off
    };
    let imax = (0..x.len())
        .max_by(|&i, &j| x[i].total_cmp(&x[j]))
        .unwrap_or(0);
    let imin = (0..x.len())
        .min_by(|&i, &j| x[i].total_cmp(&x[j]))
        .unwrap_or(0);
    (refine(imin), refine(imax))
}

/// Half peak-to-peak of each cycle between consecutive upward crossings.
pub fn cycle_amplitudes(x: &[f64]) -> Vec<f64> {
    if x.is_empty() {
        return Vec::new();
    }
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let c = upward_crossings(x, mean);
    c.windows(2)
        .map(|w| {
            let (i0, i1) = (
                w[0].ceil() as usize,
                (w[1].floor() as usize).min(x.len() - 1),
            );
            // One sample of margin each side, for the parabolic refinement.
            let seg = &x[i0.saturating_sub(1)..=(i1.max(i0) + 1).min(x.len() - 1)];
            let (lo, hi) = refined_extremes(seg);
            0.5 * (hi - lo)
        })
        .collect()
}

/// Measures of `x` over whole samples, with the dominant period in samples.
pub fn measures(x: &[f64], period_samples: f64) -> Measures {
    let n = x.len().max(1) as f64;
    let mean = x.iter().sum::<f64>() / n;
    let (lo, hi) = refined_extremes(x);
    let rms = (x.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
    let amplitude = 0.5 * (hi - lo);
    // Local maxima above the mean that stand out of round-off, counted
    // over whole periods that start at the lowest sample of the first
    // period (far from any maximum: a maximum at a window edge, or a
    // partial period, would bias the count).
    let floor = 1e-9 * (amplitude + mean.abs());
    let first = (period_samples.ceil() as usize).min(x.len());
    let start = (0..first)
        .min_by(|&a, &b| x[a].total_cmp(&x[b]))
        .unwrap_or(0);
    let whole = if period_samples > 0.0 {
        ((x.len() - start) as f64 / period_samples).floor()
    } else {
        0.0
    };
    let end = (start + (whole * period_samples).round() as usize).min(x.len());
    // A maximum is the largest sample within a twentieth of a period on
    // either side (so that a flat stretch sampled unevenly does not count
    // as several).
    let k = ((period_samples / 20.0).round() as usize).max(1);
    let maxima = (start..end)
        .filter(|&i| {
            let (lo, hi) = (i.saturating_sub(k), (i + k + 1).min(x.len()));
            x[i] - mean > floor
                && x[lo..i].iter().all(|&v| v < x[i])
                && x[i + 1..hi].iter().all(|&v| v <= x[i])
        })
        .count();
    let periods = whole;
    Measures {
        mean,
        amplitude,
        rms,
        peaks_per_period: if periods > 0.0 {
            maxima as f64 / periods
        } else {
            0.0
        },
    }
}

/// The measures of the settled response in `record`: its dominant
/// frequency (from the last `2 measure_cycles` guessed periods), the
/// window of the last `measure_cycles` periods, and each quantity's
/// measures and spectral peaks over it (with `flap`, a free flap's measures
/// too, over the same periods).
fn measure(
    record: &[Observation],
    options: &SettleOptions,
    dt: f64,
    guess_steps: f64,
    check_every: usize,
    flap: bool,
) -> Measured {
    let alpha: Vec<f64> = record.iter().map(|o| o.values[1]).collect();
    let probe = &alpha[alpha
        .len()
        .saturating_sub((check_every * options.measure_cycles * 2).max(8))..];
    let (f, a) = amplitude_spectrum(probe, dt);
    let spectral = peaks(&f, &a, 0.0, 1, 0.0)
        .first()
        .map(|p| p.frequency)
        .unwrap_or(0.0);
    let dominant = crossing_frequency(probe, spectral * dt).map_or(spectral, |w| w / dt);
    let period_samples = if dominant > 0.0 {
        2.0 * std::f64::consts::PI / dominant / dt
    } else {
        guess_steps
    };
    let window_len =
        ((options.measure_cycles as f64 * period_samples).round() as usize).clamp(4, record.len());
    let window = record[record.len() - window_len..].to_vec();
    let mut ms = [Measures::default(); 6];
    let mut sp: [Vec<Peak>; 6] = Default::default();
    for q in 0..6 {
        let x: Vec<f64> = window.iter().map(|o| o.values[q]).collect();
        ms[q] = measures(&x, period_samples);
        let (f, a) = amplitude_spectrum(&x, dt);
        sp[q] = peaks(&f, &a, 1e-3, 8, main_lobe(x.len(), dt));
    }
    // A free flap's quantities over the same window, with the same periods.
    let flap = flap.then(|| {
        std::array::from_fn(|q| {
            let x: Vec<f64> = window.iter().map(|o| o.flap[q]).collect();
            measures(&x, period_samples)
        })
    });
    (dominant, window, ms, sp, flap)
}

/// What [`measure`] gives: the dominant frequency, the measure window, the
/// section's measures and spectral peaks, and a free flap's measures.
type Measured = (
    f64,
    Vec<Observation>,
    [Measures; 6],
    [Vec<Peak>; 6],
    Option<[Measures; 3]>,
);

/// The angular frequency (radians per sample) of `x` from its upward
/// crossings of its mean, when each period crosses once: every interval
/// between crossings within 5 % of the spectral estimate's period
/// (`spectral`, radians per sample), at least three of them. The
/// crossings of a periodic signal share their interpolation error, so the
/// mean period over whole periods is exact to the signal's drift, where
/// the spectral peak is only as fine as its window (1e-4 over 16
/// periods). `None` otherwise (several crossings a period, a
/// quasi-periodic or irregular signal): the spectral peak stands.
fn crossing_frequency(x: &[f64], spectral: f64) -> Option<f64> {
    if spectral.is_nan() || spectral <= 0.0 || x.is_empty() {
        return None;
    }
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let t = upward_crossings(x, mean);
    let period = 2.0 * std::f64::consts::PI / spectral;
    let regular = t.len() >= 4
        && t.windows(2)
            .all(|w| ((w[1] - w[0]) / period - 1.0).abs() < 0.05);
    regular.then(|| 2.0 * std::f64::consts::PI * (t.len() - 1) as f64 / (t[t.len() - 1] - t[0]))
}

/// Runs `system` until its response settles or comes to rest (or the cap).
pub fn settle<S: LimitCycleSystem>(
    system: &mut S,
    options: &SettleOptions,
) -> Result<LimitCycle, S::Error> {
    settle_into(system, options, &mut Vec::new())
}

/// [`settle`], recording every step's observation into `record` (cleared
/// first), so that a run that fails leaves what it computed.
pub fn settle_into<S: LimitCycleSystem>(
    system: &mut S,
    options: &SettleOptions,
    record: &mut Vec<Observation>,
) -> Result<LimitCycle, S::Error> {
    let dt = system.time_step();
    let guess_steps = (system.period_guess() / dt).max(4.0);
    let max_steps = (options.max_cycles as f64 * guess_steps).ceil() as usize;
    let min_steps = (options.min_cycles as f64 * guess_steps).ceil() as usize;
    let check_every = guess_steps.ceil() as usize;
    record.clear();
    record.reserve(min_steps * 2);
    let mut settled = false;
    let mut at_rest = false;
    let mut last_change = f64::NAN;
    let mut cycles = 0;
    let mut steps = 0;
    let mut largest = 0.0f64;
    while steps < max_steps {
        record.push(system.advance()?);
        steps += 1;
        if steps < min_steps || steps % check_every != 0 {
            continue;
        }
        let alpha: Vec<f64> = record.iter().map(|o| o.values[1]).collect();
        // At rest: the last period's pitch amplitude is below the floor.
        let tail = &alpha[alpha.len().saturating_sub(check_every)..];
        let m = measures(tail, 0.0);
        if m.amplitude < options.rest_amplitude {
            at_rest = true;
            settled = true;
            break;
        }
        // Only the recent part matters for the cycle amplitudes: the last
        // `settle_cycles + 3` guessed periods, widened when the cycle is
        // slower than the guess (a flutter frequency well below w_alpha).
        let mut span = check_every * (options.settle_cycles + 3);
        let amps = loop {
            let amps = cycle_amplitudes(&alpha[alpha.len().saturating_sub(span)..]);
            if amps.len() > options.settle_cycles || span >= alpha.len() {
                break amps;
            }
            span *= 2;
        };
        cycles = upward_crossings(&alpha, alpha.iter().sum::<f64>() / alpha.len() as f64).len();
        if amps.len() > options.settle_cycles {
            let tail = &amps[amps.len() - options.settle_cycles - 1..];
            let changes: Vec<f64> = tail
                .windows(2)
                .map(|w| (w[1] - w[0]).abs() / w[1].abs().max(1e-300))
                .collect();
            last_change = *changes.last().unwrap_or(&f64::NAN);
            // Settled: small changes, and little left to come by the
            // envelope's approach.
            if changes.iter().all(|&c| c < options.tolerance)
                && envelope_settled(
                    &alpha,
                    span.max(check_every * (2 * options.settle_cycles + 3)),
                    options,
                    steps as f64 / guess_steps,
                )
            {
                settled = true;
                break;
            }
            largest = largest.max(amps.iter().fold(0.0f64, |m, &a| m.max(a)));
            if decays_to_rest(tail, largest, options.tolerance) {
                at_rest = true;
                settled = true;
                break;
            }
        }
    }
    // The measure window (the last `measure_cycles` periods) must lie in
    // the settled part of the run, which begins about `settle_cycles + 1`
    // periods before the settling was detected: run on until it holds the
    // window (else a long window would take in the transient).
    if settled && !at_rest {
        let settled_from = steps.saturating_sub(check_every * (options.settle_cycles + 1));
        let want = (1.05 * options.measure_cycles as f64 * guess_steps).ceil() as usize;
        while steps - settled_from < want {
            record.push(system.advance()?);
            steps += 1;
        }
    }
    let (dominant, window, ms, sp, flap_measures) = measure(
        record,
        options,
        dt,
        guess_steps,
        check_every,
        system.has_flap(),
    );
    let (predicted_amplitude, amplitude_error, amplitude_drift) = if at_rest {
        (Some(0.0), 0.0, 0.0)
    } else {
        let alpha: Vec<f64> = record.iter().map(|o| o.values[1]).collect();
        let span = (check_every * 4 * (options.settle_cycles + 3)).min(alpha.len());
        amplitude_estimate(
            &cycle_amplitudes(&alpha[alpha.len() - span..]),
            2 * options.settle_cycles,
            steps as f64 / guess_steps,
        )
    };
    Ok(LimitCycle {
        predicted_amplitude,
        amplitude_error,
        amplitude_drift,
        settled,
        at_rest,
        steps,
        cycles,
        last_change,
        frequency: dominant,
        measures: ms,
        spectral_peaks: sp,
        flap_measures,
        window_lesp_max: window.iter().fold(0.0f64, |m, o| m.max(o.lesp.abs())),
        window_load_spikes: 0,
        window,
    })
}

/// Decaying to rest: the cycle amplitudes `tail` shrink by a constant
/// ratio below one per cycle (an exponential decay, unlike the approach to
/// a smaller cycle, whose ratio tends to one), after a decay by 10x at
/// least from `largest`.
fn decays_to_rest(tail: &[f64], largest: f64, tolerance: f64) -> bool {
    let (rlo, rhi) = tail
        .windows(2)
        .map(|w| w[1] / w[0])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
            (a.min(r), b.max(r))
        });
    rhi < 1.0 - 10.0 * tolerance && rhi - rlo < 0.02 && tail[tail.len() - 1] < 0.1 * largest
}

/// Whether the envelope of the last `span` samples of the pitch `alpha`
/// leaves less than `options.tolerance` to come, after `cycles` cycles.
fn envelope_settled(alpha: &[f64], span: usize, options: &SettleOptions, cycles: f64) -> bool {
    let amps = cycle_amplitudes(&alpha[alpha.len().saturating_sub(span)..]);
    amplitude_estimate(&amps, 2 * options.settle_cycles, cycles).1 < options.tolerance
}

/// One point of a continuation.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct BranchPoint {
    /// The parameter (reduced velocity).
    pub parameter: f64,
    /// The settled response there.
    pub cycle: LimitCycle,
}

/// Continuation along `parameters` (in the order given): each point starts
/// from the state the previous one settled on; a response at rest is
/// kicked before the next point. The first point is kicked too if
/// `kick_first`. `report` is called after every point.
pub fn continuation<S: LimitCycleSystem>(
    system: &mut S,
    parameters: &[f64],
    options: &SettleOptions,
    kick_first: bool,
    report: &mut dyn FnMut(&BranchPoint),
) -> Result<Vec<BranchPoint>, S::Error> {
    continuation_from(
        system,
        parameters,
        options,
        kick_first,
        Vec::new(),
        &mut |p, _| report(p),
    )
}

/// [`continuation`] resumed after the points `done` (the first
/// `done.len()` parameters, `system` in the state the last of them left
/// it in), with `report` given each new point and the system after it.
pub fn continuation_from<S: LimitCycleSystem>(
    system: &mut S,
    parameters: &[f64],
    options: &SettleOptions,
    kick_first: bool,
    done: Vec<BranchPoint>,
    report: &mut dyn FnMut(&BranchPoint, &S),
) -> Result<Vec<BranchPoint>, S::Error> {
    let mut out = done;
    out.reserve(parameters.len().saturating_sub(out.len()));
    for (i, &p) in parameters.iter().enumerate().skip(out.len()) {
        system.set_parameter(p)?;
        let rest = out.last().map(|b| b.cycle.at_rest).unwrap_or(kick_first);
        if (i == 0 && kick_first) || (i > 0 && rest) {
            system.kick();
        }
        let cycle = settle(system, options)?;
        let point = BranchPoint {
            parameter: p,
            cycle,
        };
        report(&point, system);
        out.push(point);
    }
    Ok(out)
}

#[cfg(test)]
pub(crate) mod tests;
