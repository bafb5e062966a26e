//! What `flutter`, `stability` and `damping` say about a section with
//! pitch freeplay (`structure.pitch_freeplay_deg > 0`): the `freeplay`
//! object of their JSON documents and its warning.

use crate::Case;
use crate::linear::LinearOptions;
use crate::linear::freeplay::{DescribingPoint, freeplay_analysis};
use serde::Serialize;

/// The `freeplay` object of `flutter.json`, `stability.json` and
/// `damping.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FreeplayDocument {
    /// Freeplay half-width, degrees.
    pub freeplay_deg: f64,
    /// The key of the freeplay described (`structure.pitch_freeplay_deg`
    /// or `flap.freeplay_deg`).
    pub freeplay_key: &'static str,
    /// The linearisation's condition, in words.
    pub linearisation: String,
    /// Static pitch at the stiff section's flutter speed and the case's
    /// preset angle, with the freeplay, degrees.
    pub static_pitch_deg: Option<f64>,
    /// Whether that equilibrium lies inside the dead zone.
    pub equilibrium_in_freeplay: bool,
    /// What the eigen analyses compute: the linear flutter speed of the
    /// section without the dead zone.
    pub stiff_flutter_speed: Option<f64>,
    /// The lowest speed of a limit cycle by the describing function
    /// (oscillation about the freeplay's centre, preset angle 0).
    pub describing_function_onset_speed: Option<f64>,
    /// Its amplitude, degrees: the pitch's, or the flap's for a flap's
    /// freeplay (`freeplay_key`).
    pub describing_function_onset_amplitude_deg: Option<f64>,
    /// The describing function's limit cycles: amplitude against speed.
    pub describing_function: Vec<DescribingPoint>,
    /// What the time-domain `flutter_speed` of such a section is.
    pub time_domain_meaning: &'static str,
}

/// The freeplay document of `case` and its warning for `command`, or
/// `None` without freeplay.
pub fn freeplay_document(
    case: &Case,
    options: &LinearOptions,
    command: &str,
) -> Option<(FreeplayDocument, String)> {
    if case.springs.pitch_freeplay <= 0.0 && case.springs.flap_freeplay > 0.0 {
        return Some(flap_document(case, options, command));
    }
    let delta = case.springs.pitch_freeplay;
    if delta <= 0.0 {
        return None;
    }
    let analysis = freeplay_analysis(case, options);
    let delta_deg = delta.to_degrees();
    // The equilibrium at the stiff section's flutter speed, with the dead
    // zone, at the case's preset angle.
    let static_pitch = analysis
        .stiff_flutter_speed
        .and_then(|v| crate::equilibrium::case_equilibrium(case, v).map(|(_, a)| a));
    let inside = static_pitch.is_none_or(|a| a.abs() <= delta);
    let linearisation = match static_pitch {
        Some(a) if !inside => format!(
            "the static pitch {:.3} deg lies outside the freeplay (+-{delta_deg} deg): small \
             oscillations about it see the full pitch spring, so the eigen flutter speed is that \
             of the section without the dead zone (whose equilibrium is {delta_deg} deg nearer \
             zero pitch) for pitch amplitudes below {:.3} deg; larger ones enter the dead zone",
            a.to_degrees(),
            a.abs().to_degrees() - delta_deg
        ),
        _ => format!(
            "the static equilibrium lies inside the freeplay (+-{delta_deg} deg), where the pitch \
             spring has no stiffness: the linearisation there is of a section without a pitch \
             spring, which has no flutter speed; the eigen analysis is made of the section \
             without the dead zone instead"
        ),
    };
    let onset = onset_sentence(&analysis, "pitch");
    let computed = if command == "flutter" {
        "flutter's results, by either method, are the linear flutter speed of the section \
         without the dead zone (its time-domain searches are run on that section too: with the \
         dead zone the damping identified depends on the response's amplitude, and a zero of it \
         is where a response of that size neither grows nor decays, not a flutter speed)"
    } else {
        "the eigen results are the linear flutter speed of the section without the dead zone; a \
         damping identified in the time domain depends on the response's amplitude \
         (initial.pitch_deg against the freeplay), so a zero of it is where a response of that \
         size neither grows nor decays, not a flutter speed"
    };
    let warning = format!(
        "warning: {command}: structure.pitch_freeplay_deg = {delta_deg}: a section with freeplay \
         has no single linear flutter speed. {}{onset}. Here {computed}; `aeroflutter \
         bifurcation` sweeps the limit cycles themselves (\"freeplay\" in the JSON holds these \
         numbers).",
        capitalised(&linearisation)
    );
    let document = FreeplayDocument::of(
        case,
        analysis,
        (delta_deg, linearisation),
        (static_pitch, inside),
        if command == "flutter" {
            "flutter's time-domain searches are of the section without the dead zone"
        } else {
            "a zero of the damping identified with the dead zone is where a free response of the \
             case's initial amplitude neither grows nor decays (amplitude-dependent)"
        },
    );
    Some((document, warning))
}

/// [`freeplay_document`] of a flap's freeplay (`flap.freeplay_deg`): the
/// eigen analyses are of the section without the dead zone; the
/// describing function's onset is in the flap's amplitude.
fn flap_document(
    case: &Case,
    options: &LinearOptions,
    command: &str,
) -> (FreeplayDocument, String) {
    let analysis = freeplay_analysis(case, options);
    let delta_deg = case.springs.flap_freeplay.to_degrees();
    let linearisation = format!(
        "the flap's equilibrium lies inside its freeplay (+-{delta_deg} deg) where the hinge has \
         no stiffness: the eigen analysis is made of the section without the dead zone instead"
    );
    let onset = onset_sentence(&analysis, "flap");
    let warning = format!(
        "warning: {command}: flap.freeplay_deg = {delta_deg}: a section with freeplay has no \
         single linear flutter speed. {}{onset}. Here the results are the linear flutter speed \
         of the section without the dead zone (\"freeplay\" in the JSON holds these numbers).",
        capitalised(&linearisation)
    );
    let document = FreeplayDocument::of(
        case,
        analysis,
        (delta_deg, linearisation),
        (None, true),
        "the time domain is not searched for a flapped section",
    );
    (document, warning)
}

impl FreeplayDocument {
    /// The document of `case`'s freeplay analysis: the half-width (deg)
    /// and what the linearisation means, the static pitch (radians) at
    /// the stiff section's flutter speed and whether it lies in the dead
    /// zone, and what the time domain means.
    fn of(
        case: &Case,
        analysis: crate::linear::freeplay::FreeplayAnalysis,
        (freeplay_deg, linearisation): (f64, String),
        (static_pitch, inside): (Option<f64>, bool),
        time_domain_meaning: &'static str,
    ) -> Self {
        FreeplayDocument {
            freeplay_deg,
            freeplay_key: case.springs.freeplay_key().unwrap_or(""),
            linearisation,
            static_pitch_deg: static_pitch.map(f64::to_degrees),
            equilibrium_in_freeplay: inside,
            stiff_flutter_speed: analysis.stiff_flutter_speed,
            describing_function_onset_speed: analysis.onset_speed,
            describing_function_onset_amplitude_deg: analysis
                .onset_pitch_amplitude
                .map(f64::to_degrees),
            describing_function: analysis.curve,
            time_domain_meaning,
        }
    }
}

/// The describing function's onset of cycles as a clause of the warning
/// (empty without one), the amplitude named as `what`'s.
fn onset_sentence(analysis: &crate::linear::freeplay::FreeplayAnalysis, what: &str) -> String {
    match (
        analysis.onset_speed,
        analysis.onset_pitch_amplitude,
        analysis.stiff_flutter_speed,
    ) {
        (Some(v), Some(a), Some(s)) => format!(
            "; by the describing function, limit cycles exist from V = {v:.4} ({:.0} % of the \
             stiff section's V_F = {s:.4}), of {what} amplitude {:.3} deg there",
            100.0 * v / s,
            a.to_degrees()
        ),
        _ => String::new(),
    }
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().collect::<String>() + c.as_str())
        .unwrap_or_default()
}
