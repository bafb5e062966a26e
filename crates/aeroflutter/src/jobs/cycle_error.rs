//! Discretisation error bars of limit cycles (`lco.error_bar`): the same
//! cycle settled at other element counts (companion runs), the error of
//! the pitch amplitude and of the frequency from them
//! ([`crate::analysis::cycle_error`]), and the cycle's sensitivity to the
//! far-wake truncation.

use crate::Case;
use crate::analysis::cycle_error::{
    ErrorKind, LevelValue, MeasureError, elements_needed, estimate,
};
use crate::analysis::lco::{LimitCycle, SettleOptions};
use crate::config::{CaseFile, InputError};
use serde::Serialize;

/// Which companion runs bar a cycle (`lco.error_bar`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorBarMode {
    /// Companions at a half and a quarter of the elements (about a quarter
    /// of the run's cost more) and, for a truncated far wake, at the
    /// case's elements with the whole wake (its far part amalgamated:
    /// about half the run's cost).
    Auto,
    /// None.
    Off,
    /// Companions at half and twice the elements (about five times the
    /// run's cost more): the estimate from finer levels.
    Full,
}

impl ErrorBarMode {
    /// The mode of `lco.error_bar`.
    pub fn of(file: &CaseFile) -> Result<Self, InputError> {
        match file.lco.error_bar.as_str() {
            "auto" => Ok(Self::Auto),
            "off" => Ok(Self::Off),
            "full" => Ok(Self::Full),
            other => Err(format!(
                "lco.error_bar = \"{other}\": must be \"auto\" (companions at a half and a \
                 quarter of the elements), \"off\" or \"full\" (at half and twice the elements)"
            )
            .into()),
        }
    }

    /// `"auto"`, `"off"` or `"full"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Off => "off",
            Self::Full => "full",
        }
    }
}

/// The fewest elements a companion run may have.
pub const MIN_COMPANION_ELEMENTS: usize = 4;

/// The scheme's formal order of convergence in the elements (the time
/// step scaling with the element length): the paper's load scheme 1, the
/// second-order one 2; a continuous model's only discretisation is the
/// time step, which Hamming's method integrates at order 4.
pub fn formal_order(case: &Case) -> f64 {
    use crate::aero::lattice::LoadScheme;
    if !case.aero_info().discretised {
        return 4.0;
    }
    // A flap's kink at the hinge leaves a first-order error with either
    // scheme (measured on its flutter speed: docs/method.md, section 3a).
    if case.section.flap.is_some() {
        return 1.0;
    }
    match case.aero.load_scheme {
        LoadScheme::Paper => 1.0,
        LoadScheme::SecondOrder => 2.0,
    }
}

/// The element counts at which `case`'s flap keeps its hinge on the same
/// boundary (at the same fraction of the chord): the multiples of this
/// step (1 without a flap: every count).
fn hinge_step(case: &Case) -> usize {
    if case.section.flap.is_none() {
        return 1;
    }
    let (n, k) = (case.aero.elements, case.plate().flap_start);
    let gcd = |mut a: usize, mut b: usize| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    n / gcd(n, k).max(1)
}

/// Whether a companion of `count` elements keeps at least 2 elements on
/// each side of `case`'s hinge (always without a flap).
fn hinge_fits(case: &Case, count: usize) -> bool {
    if case.section.flap.is_none() {
        return true;
    }
    let (n, k) = (case.aero.elements, case.plate().flap_start);
    let ahead = count * k / n;
    ahead >= 2 && count - ahead >= 2
}

/// A companion run's plan: the element counts of the levels (increasing,
/// the case's among them), the index of the case's, and whether the far
/// wake is checked. `None` with `off`, or where the case cannot be run at
/// coarser counts, with the reason. A flap's companions keep its hinge
/// where it is: their counts are the multiples of [`hinge_step`] at or
/// below a quarter and a half of the case's.
pub fn plan(case: &Case, mode: ErrorBarMode) -> Result<(Vec<usize>, usize, bool), String> {
    let n = case.aero.elements;
    let step = hinge_step(case);
    let down = |count: usize| count / step * step;
    // A truncated free wake is measured against the whole wake (the far
    // part amalgamated, which keeps it at a fraction of the cost).
    let far_wake = case.aero_info().has_wake
        && case.aero.wake_length > 0.0
        && case.aero.far_wake == crate::aero::lattice::FarWake::Free;
    match mode {
        ErrorBarMode::Off => Err("lco.error_bar = \"off\"".into()),
        ErrorBarMode::Full => {
            let coarse = down((n / 2).max(2));
            if coarse >= 2 && hinge_fits(case, coarse) {
                Ok((vec![coarse, n, 2 * n], 1, far_wake))
            } else {
                Ok((vec![n, 2 * n, 4 * n], 0, far_wake))
            }
        }
        ErrorBarMode::Auto => {
            let (quarter, half) = (down((n + 2) / 4), down(n.div_ceil(2)));
            let fits = |c: usize| c >= MIN_COMPANION_ELEMENTS && hinge_fits(case, c);
            if fits(quarter) && quarter < half && half < n {
                Ok((vec![quarter, half, n], 2, far_wake))
            } else if fits(half) && half < n {
                Ok((vec![half, n], 1, far_wake))
            } else if step > 1 {
                Err(format!(
                    "aero.elements = {n} has no coarser counts that keep the flap's hinge where \
                     it is (multiples of {step}, at least {MIN_COMPANION_ELEMENTS} elements and 2 \
                     on each side of the hinge); lco.error_bar = \"full\" uses finer ones"
                ))
            } else {
                Err(format!(
                    "aero.elements = {n} is too few for coarser companions (at least \
                     {MIN_COMPANION_ELEMENTS} elements each); lco.error_bar = \"full\" uses finer \
                     ones"
                ))
            }
        }
    }
}

/// `case` at `elements` elements: rebuilt from its case file (so that
/// every length in element units follows), with the job's far-wake
/// truncation, speed and preset angle. Shedding's default core is a length
/// in chords ([`crate::config::shedding_core_radius`]) and follows the
/// element count.
pub fn at_elements(file: &CaseFile, case: &Case, elements: usize) -> Result<Case, String> {
    let mut f = file.clone();
    let shedding_core = crate::config::shedding_core_radius(f.aero.elements);
    if f.aero.leading_edge == "lesp" && f.aero.core_radius == shedding_core {
        f.aero.core_radius = crate::config::shedding_core_radius(elements as i64);
    }
    f.aero.elements = elements as i64;
    let mut c = crate::config::to_case(&f).map_err(|e| e.to_string())?;
    c.aero.wake_length = case.aero.wake_length;
    c.reduced_velocity = case.reduced_velocity;
    c.preset_angle = case.preset_angle;
    Ok(c)
}

/// One level of a cycle's error bar.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CycleLevel {
    /// Element count.
    pub elements: usize,
    /// Pitch amplitude, radians.
    pub amplitude: f64,
    /// Frequency `w / w_alpha`.
    pub frequency: f64,
    /// Whether the cycle settled at this level.
    pub settled: bool,
    /// Its settling error, relative (`amplitude_error`).
    pub settling_error: f64,
}

impl CycleLevel {
    /// The level of `cycle` of `case`.
    pub fn of(case: &Case, cycle: &LimitCycle) -> Self {
        Self::at(case.aero.elements, cycle, case.pitch_frequency())
    }

    /// The level of `cycle` at `elements` elements, its frequency over
    /// `w_alpha` (in the same time unit).
    pub fn at(elements: usize, cycle: &LimitCycle, w_alpha: f64) -> Self {
        Self {
            elements,
            amplitude: if cycle.at_rest {
                0.0
            } else {
                cycle.measures[1].amplitude
            },
            frequency: cycle.frequency / w_alpha,
            settled: cycle.settled,
            settling_error: cycle.amplitude_error,
        }
    }
}

/// The far-wake truncation's effect on the cycle: the cycle with the
/// case's truncation minus the cycle with every vortex kept (the far wake
/// amalgamated), at the case's element count. Measured on the V = 2.21,
/// 4 deg cycle at 20 elements: truncation at 60 chords raises the
/// amplitude by 2.7 % (0.40817 against 0.39757 with the whole free wake,
/// 0.39769 amalgamated); the effect does not shrink monotonically with
/// the length (120 chords: 0.40290) and at fewer elements it is another
/// (+1.3 % at 10, -1.7 % at 5), so it is measured at the case's count.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FarWakeSensitivity {
    /// The case's truncation, chords.
    pub wake_length_chords: f64,
    /// The element count it was measured at.
    pub elements: usize,
    /// Pitch amplitude truncated minus untruncated, radians.
    pub amplitude_change: f64,
    /// Frequency truncated minus untruncated, `w / w_alpha`.
    pub frequency_change: f64,
}

/// A cycle's discretisation error bar (`lco.json`'s `error_bar`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CycleErrorBar {
    /// `lco.error_bar`.
    pub mode: ErrorBarMode,
    /// The levels, by element count (the case's among them).
    pub levels: Vec<CycleLevel>,
    /// The scheme's formal order in the elements.
    pub formal_order: f64,
    /// The pitch amplitude's error (radians).
    pub amplitude: MeasureError,
    /// The frequency's error (`w / w_alpha`).
    pub frequency: MeasureError,
    /// The far-wake truncation's effect (`null`: no truncated wake, or
    /// off).
    pub far_wake: Option<FarWakeSensitivity>,
    /// The far-wake rule the cycle ran with, whose estimated effect the
    /// uncertainties add (the document's own `far_wake` states it).
    #[serde(skip)]
    pub far_wake_rule: super::far_wake::FarWakeRule,
    /// Why there is no error bar (`null`: there is one).
    pub not_computed: Option<String>,
    /// Wall seconds the companion runs took (beside the cycle's own run,
    /// on other cores where there are).
    pub companion_wall_time_s: f64,
}

impl CycleErrorBar {
    /// No error bar, for `reason`.
    pub fn none(mode: ErrorBarMode, case: &Case, reason: String) -> Self {
        let empty = || MeasureError::none(reason.clone());
        Self {
            mode,
            levels: Vec::new(),
            formal_order: formal_order(case),
            amplitude: empty(),
            frequency: empty(),
            far_wake: None,
            far_wake_rule: super::far_wake::FarWakeRule::of(case),
            not_computed: Some(reason.clone()),
            companion_wall_time_s: 0.0,
        }
    }

    /// The error bar from the cycles at each level (`levels`, by element
    /// count, `reported` the case's) and the far-wake companion's.
    pub fn of(
        mode: ErrorBarMode,
        case: &Case,
        levels: Vec<CycleLevel>,
        reported: usize,
        far_wake: Option<FarWakeSensitivity>,
        companion_wall_time_s: f64,
    ) -> Self {
        let q = formal_order(case);
        let values = |f: &dyn Fn(&CycleLevel) -> (f64, f64)| -> Vec<LevelValue> {
            levels
                .iter()
                .map(|l| {
                    let (value, noise) = f(l);
                    LevelValue {
                        elements: l.elements,
                        value,
                        noise,
                    }
                })
                .collect()
        };
        // Each level's noise: its settling error, and at least a millionth,
        // the resolution of the measures themselves (extremes refined by a
        // parabola through the samples, periods from interpolated
        // crossings): levels of the Wagner model differ by about that
        // (1.4e-6 of the amplitude at 5, 10 and 20 elements on Lee's
        // section) with settling errors reported below it.
        let floor = |e: f64| e.max(1e-6);
        let amplitude = estimate(
            &values(&|l| (l.amplitude, floor(l.settling_error) * l.amplitude)),
            reported,
            q,
        );
        let frequency = estimate(
            &values(&|l| (l.frequency, floor(0.0) * l.frequency)),
            reported,
            q,
        );
        Self {
            mode,
            levels,
            formal_order: q,
            amplitude,
            frequency,
            far_wake,
            far_wake_rule: super::far_wake::FarWakeRule::of(case),
            not_computed: None,
            companion_wall_time_s,
        }
    }
}

/// The error-bar fields of a cycle's document (flattened into it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CycleErrorFields {
    /// Estimated discretisation error of the pitch amplitude, radians
    /// (`null`: no estimate).
    pub amplitude_error_discretisation: Option<f64>,
    /// Estimated discretisation error of the frequency, `w / w_alpha`
    /// (`null`: no estimate).
    pub frequency_error_discretisation: Option<f64>,
    /// Whether the amplitude's estimate is reliable.
    pub amplitude_error_reliable: bool,
    /// Whether the frequency's estimate is reliable.
    pub frequency_error_reliable: bool,
    /// Whether both are.
    pub error_estimate_reliable: bool,
    /// The pitch amplitude's whole uncertainty, radians: its settling
    /// error, its discretisation error and the far wake's effect, added
    /// (`null` without a discretisation estimate).
    pub amplitude_uncertainty: Option<f64>,
    /// The frequency's whole uncertainty, `w / w_alpha`: its
    /// discretisation error and the far wake's effect, added (`null`
    /// without a discretisation estimate).
    pub frequency_uncertainty: Option<f64>,
    /// Elements that would bring the amplitude's discretisation error
    /// within `lco.tolerance` (`null`: no estimate, or no count up to
    /// 100 000 would).
    pub elements_needed: Option<usize>,
    /// How the estimate was had.
    pub error_bar: CycleErrorBar,
}

impl CycleErrorFields {
    /// The fields of a cycle of pitch amplitude `amplitude` (radians) with
    /// the relative settling error `settling`, at `elements` elements,
    /// barred by `bar`; `tolerance` is `lco.tolerance` (relative).
    pub fn of(
        bar: CycleErrorBar,
        amplitude: f64,
        settling: f64,
        elements: usize,
        tolerance: f64,
    ) -> Self {
        let a = &bar.amplitude;
        let rule = &bar.far_wake_rule;
        let far = bar.far_wake.map_or(0.0, |w| w.amplitude_change.abs())
            + rule.amplitude_effect(amplitude);
        let far_frequency = bar.far_wake.map_or(0.0, |w| w.frequency_change.abs())
            + bar
                .levels
                .iter()
                .find(|l| l.elements == elements)
                .map_or(0.0, |l| rule.frequency_effect(l.frequency));
        Self {
            amplitude_error_discretisation: a.error,
            frequency_error_discretisation: bar.frequency.error,
            amplitude_error_reliable: a.reliable,
            frequency_error_reliable: bar.frequency.reliable,
            error_estimate_reliable: a.reliable && bar.frequency.reliable,
            amplitude_uncertainty: a.error.map(|e| e + far + settling * amplitude.abs()),
            frequency_uncertainty: bar.frequency.error.map(|e| e + far_frequency),
            // A bound from the settling noise is not lowered by elements.
            elements_needed: a
                .error
                .filter(|_| a.kind != ErrorKind::SettlingNoise)
                .and_then(|e| {
                    elements_needed(
                        elements,
                        e,
                        tolerance * amplitude.abs(),
                        a.order_used.unwrap_or(bar.formal_order),
                    )
                }),
            error_bar: bar,
        }
    }

    /// `" +- 0.0011 rad"` after an amplitude (`" (no discretisation
    /// error estimate)"` without one), with `(unreliable)` where it is.
    pub fn amplitude_text(&self) -> String {
        match self.amplitude_uncertainty {
            Some(u) => format!(
                " +- {u:.2e} rad{}",
                if self.amplitude_error_reliable {
                    ""
                } else {
                    " (not a reliable estimate)"
                }
            ),
            None => " (no discretisation error estimate)".into(),
        }
    }

    /// The warning when the amplitude's or the frequency's discretisation
    /// error exceeds `tolerance` (relative) of the value, or when there is
    /// no estimate; `what` names the command.
    pub fn warning(
        &self,
        what: &str,
        (amplitude, frequency, elements): (f64, f64, usize),
        tolerance: f64,
    ) -> Option<String> {
        let bar = &self.error_bar;
        if bar.not_computed.is_some() || bar.levels.is_empty() {
            return None;
        }
        let n = bar.levels.iter().map(|l| l.elements).collect::<Vec<_>>();
        let mut parts = Vec::new();
        let describe = |name: &str, e: &MeasureError, value: f64, unit: &str| -> Option<String> {
            if e.kind == ErrorKind::SettlingNoise {
                return None;
            }
            match e.error {
                None => Some(format!("no estimate of the {name}'s error ({})", e.reason)),
                Some(x) if x > tolerance * value.abs() => Some(format!(
                    "the {name}'s is {x:.2e}{unit} ({} of it{})",
                    percent(x / value.abs()),
                    if e.reliable {
                        String::new()
                    } else {
                        format!("; not a reliable estimate: {}", e.reason)
                    }
                )),
                Some(_) => None,
            }
        };
        if let Some(p) = describe("pitch amplitude", &bar.amplitude, amplitude, " rad") {
            parts.push(p);
        }
        if let Some(p) = describe("frequency", &bar.frequency, frequency, " w_alpha") {
            parts.push(p);
        }
        if parts.is_empty() {
            return None;
        }
        let needed = self
            .elements_needed
            .filter(|&k| k > elements)
            .map_or(String::new(), |k| {
                format!("; about aero.elements = {k} would bring the amplitude's within")
            });
        Some(format!(
            "warning: {what}: the cycle's discretisation error exceeds lco.tolerance = {tolerance}: {}{needed} \
             (levels at {} elements; error_bar in the output)",
            parts.join("; "),
            n.iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ))
    }
}

/// The companion runs of a cycle's error bar, run before or beside the
/// cycle itself (they do not depend on it).
#[derive(Debug, Clone, PartialEq)]
pub struct Companions {
    mode: ErrorBarMode,
    /// The plan ([`plan`]) or why there is none.
    plan: Result<(Vec<usize>, usize, bool), String>,
    /// The companions' cycles (the case's level left out), or why they
    /// failed.
    levels: Result<Vec<CycleLevel>, String>,
    /// The far-wake companion's.
    far: Option<CycleLevel>,
    /// Their wall time, seconds.
    pub wall_time_s: f64,
}

/// The companion runs of [`plan`] for `case` (`file` its case file), each
/// released and settled as the case is (`settle`, `hold_semichords`), in
/// parallel.
/// `with_far_wake: false` leaves the far-wake companion out (a map of
/// cycles, where it would cost half the map again).
pub fn companions(
    file: &CaseFile,
    case: &Case,
    (settle, hold_semichords): (&SettleOptions, f64),
    mode: ErrorBarMode,
    with_far_wake: bool,
) -> Companions {
    let started = std::time::Instant::now();
    let plan = plan(case, mode).map(|(e, r, w)| (e, r, w && with_far_wake));
    let Ok((elements, reported, far_wake)) = &plan else {
        return Companions {
            mode,
            plan,
            levels: Ok(Vec::new()),
            far: None,
            wall_time_s: 0.0,
        };
    };
    // Each companion: an element count, and whether it is the far-wake
    // one (the case's count, every vortex kept, the far wake amalgamated).
    let run = |n: usize, whole_wake: bool| -> Result<CycleLevel, String> {
        let mut c = at_elements(file, case, n)?;
        if whole_wake {
            c.aero.wake_length = 0.0;
            c.aero.far_wake = crate::aero::lattice::FarWake::Amalgamate(
                crate::config::schema::DEFAULT_AMALGAMATION,
            );
        }
        let (cycle, _) = crate::sweep::limit_cycle(&c, settle, hold_semichords)
            .map_err(|e| format!("the companion at {n} elements failed: {e}"))?;
        Ok(CycleLevel::of(&c, &cycle))
    };
    use rayon::prelude::*;
    let mut jobs: Vec<(usize, bool)> = elements
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != *reported)
        .map(|(_, &n)| (n, false))
        .collect();
    let companions = jobs.len();
    if *far_wake {
        jobs.push((case.aero.elements, true));
    }
    let results: Vec<Result<CycleLevel, String>> =
        jobs.par_iter().map(|&(n, w)| run(n, w)).collect();
    let far = results.get(companions).cloned().and_then(Result::ok);
    let levels = results.into_iter().take(companions).collect();
    Companions {
        mode,
        plan,
        levels,
        far,
        wall_time_s: started.elapsed().as_secs_f64(),
    }
}

/// The error bar of the cycle `base` of `case` from its `companions`.
pub fn error_bar(case: &Case, base: &LimitCycle, companions: Companions) -> CycleErrorBar {
    let mode = companions.mode;
    if base.at_rest {
        return CycleErrorBar::none(mode, case, "the response is at rest: no cycle".into());
    }
    let reported = match &companions.plan {
        Ok(p) => p.1,
        Err(reason) => return CycleErrorBar::none(mode, case, reason.clone()),
    };
    let mut levels = match companions.levels {
        Ok(l) => l,
        Err(reason) => return CycleErrorBar::none(mode, case, reason),
    };
    levels.insert(reported, CycleLevel::of(case, base));
    let far_wake = companions.far.and_then(|f| {
        let full = levels.get(reported)?;
        Some(FarWakeSensitivity {
            wake_length_chords: case.aero.wake_length,
            elements: f.elements,
            amplitude_change: full.amplitude - f.amplitude,
            frequency_change: full.frequency - f.frequency,
        })
    });
    CycleErrorBar::of(
        mode,
        case,
        levels,
        reported,
        far_wake,
        companions.wall_time_s,
    )
}

/// A relative error in per cent: `0.27 %`, or `3.1e-4 %` below 0.01 %.
pub fn percent(x: f64) -> String {
    if 100.0 * x >= 0.01 {
        format!("{:.2} %", 100.0 * x)
    } else {
        format!("{:.1e} %", 100.0 * x)
    }
}
