//! One limit cycle in detail: the section released from its static
//! equilibrium and run until the cycle settles; its measures, spectra,
//! Poincaré section, character and the wake over a cycle (`aeroflutter
//! lco`, `af.lco`).

use super::{Hooks, WakeSnapshot};
use crate::Case;
use crate::SimulationError;
use crate::analysis::character::Character;
use crate::analysis::lco::{LimitCycle, LimitCycleSystem, Measures, SettleOptions};
use crate::config::{self, InputError, Resolved};
use serde::Serialize;

/// Indices of h, alpha, cl, cm in the observation vector, and their names.
pub const MAIN: [(usize, &str); 4] = [(0, "h"), (1, "alpha"), (4, "cl"), (5, "cm")];

/// One measure of the four main quantities (`amplitude`, `mean`, ...).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MainQuantities {
    /// Plunge `h`, element lengths (the lattice's unit).
    pub h: f64,
    /// Plunge over the semichord, `h / b`.
    pub h_over_b: f64,
    /// Pitch `alpha`, radians.
    pub alpha: f64,
    /// Lift coefficient.
    pub cl: f64,
    /// Moment coefficient about the elastic axis.
    pub cm: f64,
    /// A rig's plunge, mm (absent without a rig).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h_mm: Option<f64>,
    /// A rig's pitch, degrees (absent without a rig).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha_deg: Option<f64>,
}

impl MainQuantities {
    /// With a rig's plunge in mm and pitch in degrees (unchanged without
    /// one).
    pub fn on_rig(self, rig: Option<&crate::rig::Rig>) -> Self {
        Self {
            h_mm: rig.map(|r| r.length_mm(self.h_over_b)),
            alpha_deg: rig.map(|_| self.alpha.to_degrees()),
            ..self
        }
    }

    /// The measure `f` of `cycle`'s main quantities ([`MAIN`]); `h_over_b`
    /// is `h` over `semichord` (element lengths) when `f` is a length, and
    /// `h`'s own value when it is a count (`dimensionless`).
    pub fn of(
        cycle: &LimitCycle,
        semichord: f64,
        dimensionless: bool,
        f: impl Fn(&Measures) -> f64,
    ) -> Self {
        let q = |k: usize| f(&cycle.measures[MAIN[k].0]);
        Self {
            h: q(0),
            h_over_b: if dimensionless {
                q(0)
            } else {
                q(0) / semichord
            },
            alpha: q(1),
            cl: q(2),
            cm: q(3),
            h_mm: None,
            alpha_deg: None,
        }
    }
}

/// A free flap's cycle: its deflection and hinge moment over the measured
/// cycles (`lco.json`'s `flap`, bifurcation's `beta_*` and `ch_*` columns).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlapCycle {
    /// The flap's amplitude (half peak to peak), radians.
    pub amplitude: f64,
    /// The same, degrees.
    pub amplitude_deg: f64,
    /// The flap's mean deflection (from its preset), radians.
    pub mean: f64,
    /// The same, degrees.
    pub mean_deg: f64,
    /// The flap's RMS (about zero), radians.
    pub rms: f64,
    /// The flap's local maxima per period of the pitch.
    pub peaks_per_period: f64,
    /// The hinge-moment coefficient's amplitude.
    pub hinge_moment_amplitude: f64,
    /// Its mean.
    pub hinge_moment_mean: f64,
}

impl FlapCycle {
    /// The flap's cycle of `cycle` (`None` without a free flap).
    pub fn of(cycle: &LimitCycle) -> Option<Self> {
        cycle.flap_measures.map(|[beta, _, ch]| Self {
            amplitude: beta.amplitude,
            amplitude_deg: beta.amplitude.to_degrees(),
            mean: beta.mean,
            mean_deg: beta.mean.to_degrees(),
            rms: beta.rms,
            peaks_per_period: beta.peaks_per_period,
            hinge_moment_amplitude: ch.amplitude,
            hinge_moment_mean: ch.mean,
        })
    }
}

/// A spectral peak of one quantity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QuantityPeak {
    /// `h`, `alpha`, `cl` or `cm`.
    pub quantity: &'static str,
    /// Frequency `w / w_alpha`.
    pub frequency: f64,
    /// Amplitude (the quantity's units).
    pub amplitude: f64,
}

/// A spectral peak of the pitch that is not a harmonic of the fundamental.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrequencyPeak {
    /// Frequency `w / w_alpha`.
    pub frequency: f64,
    /// Amplitude, radians.
    pub amplitude: f64,
}

/// Why the response was given its character.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CharacterEvidence {
    /// Points of the Poincaré section.
    pub poincare_points: usize,
    /// Their clusters.
    pub poincare_clusters: usize,
    /// Peaks incommensurate with the fundamental.
    pub incommensurate_peaks: Vec<FrequencyPeak>,
    /// The 0-1 test's `K` (near 0 regular, near 1 chaotic), when computed.
    pub zero_one_k: Option<f64>,
    /// Relative change of the pitch amplitude across the measure window
    /// (positive: growing; beyond 1 %, cycle after cycle: transient).
    pub amplitude_trend: f64,
    /// Why the character is what it is, in words.
    pub reason: String,
    /// What the section is.
    pub section: &'static str,
}

/// What the fields of `lco.json` mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LcoUnits {
    /// Of `frequency`.
    pub frequency: &'static str,
    /// Of `h`.
    pub h: &'static str,
    /// Of `h_over_b`.
    pub h_over_b: &'static str,
    /// Of `alpha`.
    pub alpha: &'static str,
    /// Of the spectral peaks' frequencies.
    #[serde(rename = "spectral_peaks.frequency")]
    pub spectral_peaks_frequency: &'static str,
}

/// `lco.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LcoDocument {
    /// `periodic`, `period-n`, `quasi-periodic`, `chaotic`, `at rest` (a
    /// response that decayed has no cycle to classify).
    pub character: String,
    /// Why.
    pub character_evidence: CharacterEvidence,
    /// Whether the amplitude settled to the tolerance.
    pub settled: bool,
    /// Whether the response decayed to rest.
    pub at_rest: bool,
    /// Fundamental frequency `w / w_alpha`.
    pub frequency: f64,
    /// Amplitudes (half peak to peak).
    pub amplitude: MainQuantities,
    /// Means.
    pub mean: MainQuantities,
    /// RMS about the mean.
    pub rms: MainQuantities,
    /// Peaks per period.
    pub peaks_per_period: MainQuantities,
    /// A free flap's cycle (absent without one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flap: Option<FlapCycle>,
    /// The spectral peaks of the main quantities.
    pub spectral_peaks: Vec<QuantityPeak>,
    /// Time steps run.
    pub steps: usize,
    /// Cycles detected.
    pub cycles: usize,
    /// Relative change of the amplitude over the last cycle.
    pub last_change: f64,
    /// Estimated relative error of the pitch amplitude: the change still
    /// to come by the amplitude envelope's approach (for a drift that does
    /// not slow, the change over as many cycles again as were run), at
    /// least `last_change`.
    pub amplitude_error: f64,
    /// The pitch amplitude the envelope approaches, radians (`null`: no
    /// slowing trend to extrapolate).
    pub predicted_pitch_amplitude: Option<f64>,
    /// The envelope's trend at the end: relative change of the pitch
    /// amplitude per cycle (0: none above the scatter).
    pub amplitude_drift_per_cycle: f64,
    /// The largest `|LESP|` (leading-edge suction parameter) over the
    /// measured cycles.
    pub lesp_max: f64,
    /// `aero.lesp_critical`.
    pub lesp_critical: f64,
    /// Whether `lesp_max <= lesp_critical`: the attached flow of the model
    /// holds over the cycle.
    pub attached_flow_valid: bool,
    /// What the harvester harvests over the measured cycles (`null`
    /// without one).
    pub harvester: Option<super::harvest::HarvestMeasures>,
    /// Far-wake truncation, chords (0 keeps every vortex).
    pub wake_length_chords: f64,
    /// The far-wake rule the cycle ran with and its estimated effect.
    pub far_wake: super::far_wake::FarWakeRule,
    /// Wall time, seconds.
    pub wall_time_s: f64,
    /// The case file as resolved.
    pub inputs: config::CaseFile,
    /// What the fields mean.
    pub units: LcoUnits,
    /// A rig's cycle in m/s, Hz, mm and degrees (absent without a rig).
    #[serde(flatten)]
    pub si: Option<super::si::CycleSi>,
    /// The cycle's discretisation error bar (`lco.error_bar`).
    #[serde(flatten)]
    pub errors: super::cycle_error::CycleErrorFields,
    /// Steps of the run whose `|cl|` or `|cm|` exceeded ten times the
    /// steady plate's lift at their incidence (the load guard).
    pub load_spikes: usize,
    /// The first of them (`null`: none).
    pub load_spike_first_step: Option<usize>,
}

impl LcoDocument {
    /// The document of `cycle` of `case` with its `character` and error
    /// bar `bar`, after `wall_time_s` seconds.
    pub fn of(
        resolved: &Resolved,
        case: &Case,
        (cycle, bar): (&LimitCycle, super::cycle_error::CycleErrorBar),
        character: &Character,
        wall_time_s: f64,
    ) -> Self {
        let w_alpha = case.pitch_frequency();
        let frequency = cycle.frequency / w_alpha;
        let rig = config::rig_of(&resolved.file);
        let si = rig.as_ref().map(|r| {
            let alpha: Vec<f64> = cycle.window.iter().map(|o| o.values[1]).collect();
            super::si::CycleSi::of(
                r,
                case.reduced_velocity,
                frequency,
                cycle.measures[0].amplitude / case.semichord(),
                crate::analysis::lco::refined_extremes(&alpha),
            )
        });
        let peaks: Vec<QuantityPeak> = MAIN
            .iter()
            .flat_map(|&(i, name)| {
                cycle.spectral_peaks[i].iter().map(move |p| QuantityPeak {
                    quantity: name,
                    frequency: p.frequency / w_alpha,
                    amplitude: p.amplitude,
                })
            })
            .collect();
        LcoDocument {
            // A response that decayed has no cycle to classify.
            character: if cycle.at_rest {
                "at rest".to_string()
            } else {
                character.kind.name()
            },
            character_evidence: CharacterEvidence {
                poincare_points: character.section_points,
                poincare_clusters: character.section_clusters,
                incommensurate_peaks: character
                    .incommensurate_peaks
                    .iter()
                    .map(|p| FrequencyPeak {
                        frequency: p.frequency / w_alpha,
                        amplitude: p.amplitude,
                    })
                    .collect(),
                zero_one_k: character.zero_one_k,
                amplitude_trend: character.amplitude_trend,
                reason: if cycle.at_rest {
                    "the response decayed to the equilibrium".to_string()
                } else {
                    character.reason.clone()
                },
                section: "alpha, alpha_dot at the upward crossings of h_dot = 0",
            },
            settled: cycle.settled,
            at_rest: cycle.at_rest,
            frequency,
            amplitude: MainQuantities::of(cycle, case.semichord(), false, |m| m.amplitude)
                .on_rig(rig.as_ref()),
            mean: MainQuantities::of(cycle, case.semichord(), false, |m| m.mean)
                .on_rig(rig.as_ref()),
            rms: MainQuantities::of(cycle, case.semichord(), false, |m| m.rms),
            peaks_per_period: MainQuantities::of(cycle, case.semichord(), true, |m| {
                m.peaks_per_period
            }),
            flap: FlapCycle::of(cycle),
            spectral_peaks: peaks,
            steps: cycle.steps,
            cycles: cycle.cycles,
            last_change: cycle.last_change,
            amplitude_error: cycle.amplitude_error,
            predicted_pitch_amplitude: cycle.predicted_amplitude,
            amplitude_drift_per_cycle: cycle.amplitude_drift,
            lesp_max: cycle.lesp_max(),
            lesp_critical: resolved.file.aero.lesp_critical,
            attached_flow_valid: !super::envelope::separated(
                cycle.lesp_max(),
                resolved.file.aero.lesp_critical,
            ),
            harvester: super::harvest::window_measures(&resolved.file, case, cycle),
            wake_length_chords: case.aero.wake_length,
            far_wake: super::far_wake::FarWakeRule::of(case),
            wall_time_s,
            inputs: resolved.file.clone(),
            units: LcoUnits {
                frequency: "w / w_alpha",
                h: "element lengths (c / aero.elements; h_over_b is in semichords)",
                h_over_b: "semichords b",
                alpha: "radians",
                spectral_peaks_frequency: "w / w_alpha",
            },
            si,
            load_spikes: 0,
            load_spike_first_step: None,
            errors: super::cycle_error::CycleErrorFields::of(
                bar,
                cycle.measures[1].amplitude,
                cycle.amplitude_error,
                case.aero.elements,
                resolved.file.lco.tolerance,
            ),
        }
    }
}

/// A checked limit-cycle job.
#[derive(Debug, Clone)]
pub struct LcoJob {
    resolved: Resolved,
    settle: SettleOptions,
    hold_semichords: f64,
    error_bar: super::cycle_error::ErrorBarMode,
    /// The case as run (its far-wake truncation set).
    pub case: Case,
    /// Warnings for the case (an unconverged flutter speed).
    pub warnings: Vec<String>,
}

/// What a limit-cycle job found.
#[derive(Debug, Clone)]
pub struct LcoReport {
    /// The cycle: measures, spectra, the measure window.
    pub cycle: LimitCycle,
    /// Its frequency, `w / w_alpha`.
    pub frequency: f64,
    /// The Poincaré section (alpha, alpha_dot at the upward crossings of
    /// `h_dot = 0`) over the measure window.
    pub section: Vec<(f64, f64)>,
    /// The character of the response and its evidence.
    pub character: Character,
    /// The wake at four phases of one more cycle.
    pub snapshots: Vec<WakeSnapshot>,
    /// Animation frames of the wake over two more cycles.
    pub frames: Vec<WakeSnapshot>,
    /// `lco.json`.
    pub document: LcoDocument,
    /// The attached-flow envelope's warning, if the cycle leaves it.
    pub warning: Option<String>,
    /// The warning when the cycle's discretisation error exceeds
    /// `lco.tolerance`.
    pub error_warning: Option<String>,
}

impl LcoJob {
    /// Checks the inputs: `wake_length` in chords (`None`: the case's, or
    /// 60 if that is 0), the travel at the static equilibrium before the
    /// release in semichords; `what` names the two in errors.
    pub fn new(
        resolved: &Resolved,
        wake_length: Option<f64>,
        hold_semichords: f64,
        what: (&str, &str),
    ) -> Result<Self, InputError> {
        let settle = config::settle_options(&resolved.file)?;
        let error_bar = super::cycle_error::ErrorBarMode::of(&resolved.file)?;
        let mut case = resolved.case.clone();
        case.aero.wake_length = super::long_run_wake_length(wake_length, &case, 60.0, what.0)?;
        if !(hold_semichords.is_finite() && hold_semichords >= 0.0) {
            return Err(format!("{} {hold_semichords}: must be >= 0", what.1).into());
        }
        // No warning about the eigen flutter speed's error bar here: it is
        // not this command's answer (`flutter --method eigen` gives it).
        let warnings = Vec::new();
        Ok(LcoJob {
            resolved: resolved.clone(),
            settle,
            hold_semichords,
            error_bar,
            case,
            warnings,
        })
    }

    /// The case file as resolved.
    pub fn resolved_file(&self) -> &config::CaseFile {
        &self.resolved.file
    }

    /// Runs the case to its limit cycle, then two more cycles for the wake.
    pub fn run(&self, hooks: Hooks<'_>) -> Result<LcoReport, SimulationError> {
        self.run_into(hooks, &mut Vec::new())
    }

    /// [`Self::run`], recording the free run's observations into `record`,
    /// which holds what was computed when the run fails.
    pub fn run_into(
        &self,
        hooks: Hooks<'_>,
        record: &mut Vec<crate::analysis::lco::Observation>,
    ) -> Result<LcoReport, SimulationError> {
        let started = std::time::Instant::now();
        let case = &self.case;
        let resolved = &self.resolved;
        hooks.progress.set_total(1);
        hooks.progress.message(&format!(
            "V = {}, preset {} deg",
            case.reduced_velocity,
            super::degrees(case.preset_angle)
        ));
        // The error bar's companion runs beside the cycle's own.
        let (run, companions) = rayon::join(
            || crate::sweep::limit_cycle_into(case, &self.settle, self.hold_semichords, record),
            || {
                super::cycle_error::companions(
                    &resolved.file,
                    case,
                    (&self.settle, self.hold_semichords),
                    self.error_bar,
                    true,
                )
            },
        );
        let (cycle, mut system) = run?;
        let bar = super::cycle_error::error_bar(case, &cycle, companions);
        let w_alpha = case.pitch_frequency();
        let frequency = cycle.frequency / w_alpha;
        // One more pair of cycles for the wake: four snapshots over one, and
        // animation frames over two.
        let period_steps = if cycle.frequency > 0.0 {
            (2.0 * std::f64::consts::PI / cycle.frequency / case.aero.time_step).round() as usize
        } else {
            (2.0 * std::f64::consts::PI / (0.8 * w_alpha) / case.aero.time_step).round() as usize
        };
        let frames_wanted = 48usize;
        let frame_every = (2 * period_steps / frames_wanted).max(1);
        let mut snapshots = Vec::new();
        let mut frames = Vec::new();
        for k in 0..2 * period_steps {
            let o = system.advance()?;
            let caption = |phase: f64| {
                format!(
                    "tau = {:.0}, phase {:.2} of a cycle, alpha = {:.4} rad",
                    o.time, phase, o.values[1]
                )
            };
            if k < period_steps && k % (period_steps / 4).max(1) == 0 && snapshots.len() < 4 {
                snapshots.push(WakeSnapshot::of(
                    &system.simulation,
                    caption(k as f64 / period_steps as f64),
                ));
            }
            if k % frame_every == 0 {
                frames.push(WakeSnapshot::of(
                    &system.simulation,
                    caption((k % period_steps) as f64 / period_steps as f64),
                ));
            }
        }
        // The character of the response: Poincaré section (alpha, alpha_dot at
        // the upward crossings of h_dot = 0), spectrum, 0-1 test.
        let window_col = |i: usize| {
            cycle
                .window
                .iter()
                .map(|o| o.values[i])
                .collect::<Vec<f64>>()
        };
        let (w_alpha_sig, w_alpha_dot, w_h_dot) = (window_col(1), window_col(3), window_col(2));
        let section =
            crate::analysis::character::poincare_section(&w_h_dot, &w_alpha_sig, &w_alpha_dot);
        let character = crate::analysis::character::classify(
            &w_alpha_sig,
            &w_alpha_dot,
            case.aero.time_step,
            &section,
        );
        let mut document = LcoDocument::of(
            resolved,
            case,
            (&cycle, bar),
            &character,
            started.elapsed().as_secs_f64(),
        );
        let spikes = super::guard::observation_spikes(case, record);
        document.load_spikes = spikes.count;
        document.load_spike_first_step = spikes.first_step;
        hooks.progress.advance(1);
        let warning = super::envelope::time_domain_warning(
            case,
            "lco",
            cycle.lesp_max(),
            resolved.file.aero.lesp_critical,
            "over the measured limit cycle (largest |LESP|)",
        );
        let error_warning = document.errors.warning(
            "lco",
            (cycle.measures[1].amplitude, frequency, case.aero.elements),
            resolved.file.lco.tolerance,
        );
        let pitch: Vec<f64> = record.iter().map(|o| o.values[1]).collect();
        let error_warning = [
            error_warning,
            super::guard::load_spike_warning("lco", &spikes),
            super::guard::turn_warning("lco", case, &pitch),
        ]
        .into_iter()
        .flatten()
        .reduce(|a, b| format!("{a}\n{b}"));
        Ok(LcoReport {
            cycle,
            frequency,
            section,
            character,
            snapshots,
            frames,
            document,
            warning,
            error_warning,
        })
    }
}
