//! One module per subcommand, and what they share.

pub mod bifurcation;
pub mod continuation;
pub mod damping;
pub mod flutter;
pub mod harvest;
pub mod keys;
pub mod lco;
pub mod lists;
pub mod reproduce;
pub mod response;
pub mod simulate;
pub mod stability;
pub mod theodorsen;

use crate::config::InputError;

thread_local! {
    /// What a warning printed on this thread is about, beyond its command:
    /// a study's point (set by `study run` around each point's analysis).
    static WARNING_CONTEXT: std::cell::RefCell<Option<String>> =
        const { std::cell::RefCell::new(None) };
}

/// [`crate::config::load`], with what resolving the case says (a flap's
/// hinge moved onto an element boundary, a vortex core too small for
/// shedding) printed as warnings.
pub fn load_case(
    path: Option<&std::path::Path>,
    sets: &[String],
) -> Result<crate::config::Resolved, crate::config::InputError> {
    let resolved = crate::config::load(path, sets)?;
    for w in &resolved.warnings {
        warn(w);
    }
    Ok(resolved)
}

/// Prints a warning (a line `warning: <command>: ...`) on stderr, with the
/// context of [`with_warning_context`] after `warning: ` when there is one.
pub fn warn(line: &str) {
    WARNINGS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let context = WARNING_CONTEXT.with(|c| c.borrow().clone());
    match (context, line.strip_prefix("warning: ")) {
        (Some(c), Some(rest)) => eprintln!("warning: {c}: {}", first_clause(rest)),
        (Some(c), None) => eprintln!("{c}: {}", first_clause(line)),
        (None, _) => eprintln!("{line}"),
    }
}

/// Warnings printed by this process so far (for a count at the end).
pub fn warnings_printed() -> usize {
    WARNINGS.load(std::sync::atomic::Ordering::Relaxed)
}

static WARNINGS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// A warning cut to its first clause (before the first `; ` or `. `, at
/// most 220 characters), for one line per warning in a long listing; the
/// detail is in the outputs.
fn first_clause(text: &str) -> String {
    let cut = [text.find("; "), text.find(". ")]
        .into_iter()
        .flatten()
        .min()
        .unwrap_or(text.len());
    let short: String = text[..cut].chars().take(220).collect();
    if short.len() < text.len() {
        format!("{short} (detail in the point's outputs)")
    } else {
        short
    }
}

/// Runs `f` with the warnings it prints on this thread prefixed by
/// `context` (e.g. `study point 3 (section.mass_ratio = 10)`).
pub fn with_warning_context<T>(context: String, f: impl FnOnce() -> T) -> T {
    let previous = WARNING_CONTEXT.with(|c| c.replace(Some(context)));
    let out = f();
    WARNING_CONTEXT.with(|c| *c.borrow_mut() = previous);
    out
}
use std::path::PathBuf;

/// Arguments every subcommand takes.
#[derive(Debug, Clone, clap::Args)]
pub struct CommonArgs {
    /// Case file (TOML). Without one, the paper's Table 1 case is run.
    pub case: Option<PathBuf>,
    /// Override a case key, e.g. `--set flow.reduced_velocity=2.1` (repeatable).
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    pub set: Vec<String>,
    /// Directory for the outputs (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// No progress bar and no summary on stdout.
    #[arg(long)]
    pub quiet: bool,
}

/// How a command failed: bad input (exit code 2) or a failure at run time
/// (exit code 1).
#[derive(Debug)]
pub enum CommandError {
    /// The input was rejected before anything ran or was written.
    Input(InputError),
    /// Something failed while running or writing.
    Runtime(anyhow::Error),
    /// SIGINT or SIGTERM: what was computed is written, marked incomplete.
    Interrupted(String),
}

impl From<InputError> for CommandError {
    fn from(e: InputError) -> Self {
        CommandError::Input(e)
    }
}

impl From<anyhow::Error> for CommandError {
    fn from(e: anyhow::Error) -> Self {
        CommandError::Runtime(e)
    }
}

/// Creates the output directory before any work: a path that cannot be a
/// directory (a file on the way, no permission) is bad input (exit 2).
pub fn create_out(out: &std::path::Path) -> Result<(), CommandError> {
    std::fs::create_dir_all(out).map_err(|e| {
        CommandError::Input(InputError(vec![format!(
            "--out {}: cannot create the output directory: {e}",
            out.display()
        )]))
    })?;
    // An existing directory that cannot be written to is bad input too
    // (exit 2, before anything runs), like one that cannot be created.
    let probe = out.join(format!(".aeroflutter-write-check-{}", std::process::id()));
    match std::fs::File::create(&probe) {
        Ok(_) => {
            let _ = std::fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => Err(CommandError::Input(InputError(vec![format!(
            "--out {}: the output directory is not writable: {e}",
            out.display()
        )]))),
    }
}

/// Stops the work on Ctrl-C (SIGINT) or SIGTERM instead of killing the
/// process: every simulation stops at its next step, and the command says
/// what it kept ([`interrupted`]).
pub fn stop_on_interrupt() {
    let _ = ctrlc::set_handler(aeroflutter::cancel::request);
}

/// The error of a command stopped by [`stop_on_interrupt`], if it was:
/// what it kept (`kept`) and how to continue, exit code 130.
pub fn interrupted(command: &str, kept: &str) -> Option<CommandError> {
    aeroflutter::cancel::requested()
        .then(|| CommandError::Interrupted(format!("{command}: interrupted; {kept}")))
}

/// The line a sweep prints when it reused finished cases of an earlier
/// run (`since` is [`crate::cache::reused`] at the sweep's start).
pub fn reused_note(since: usize, out: &std::path::Path) -> Option<String> {
    let n = crate::cache::reused() - since;
    (n > 0).then(|| {
        format!(
            "  {n} finished case{} reused from {} (delete it to recompute)",
            if n == 1 { "" } else { "s" },
            out.join("cases").display()
        )
    })
}

/// A progress bar on stderr, hidden with `--quiet` or when stderr is not a
/// terminal; `template` is an indicatif template.
fn bar(len: u64, quiet: bool, template: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len);
    let style = indicatif::ProgressStyle::with_template(template)
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> ");
    bar.set_style(style);
    bar
}

/// Progress of a run in time steps.
pub fn progress(len: u64, quiet: bool, what: &str) -> indicatif::ProgressBar {
    bar(
        len,
        quiet,
        &format!("{what} [{{bar:30}}] {{human_pos}}/{{human_len}} steps, eta {{eta}}"),
    )
}

/// Progress counting `unit` (runs, searches), with a message.
pub fn progress_counter(len: u64, quiet: bool, what: &str, unit: &str) -> indicatif::ProgressBar {
    bar(
        len,
        quiet,
        &format!("{what} [{{bar:30}}] {{pos}}/~{{len}} {unit}, {{elapsed}} {{msg}}"),
    )
}

pub use aeroflutter::jobs::{WakeSnapshot, degrees};

/// The aerodynamics of a long run, for figure titles: the discretisation
/// and wake truncation of the vortex lattice, or the Wagner model.
pub fn aero_label(case: &aeroflutter::Case) -> String {
    let aero = if !case.aero_info().has_wake {
        format!("{} aerodynamics", case.aero_model_label())
    } else {
        let kept = if case.aero.wake_length > 0.0 {
            format!("wake cut at {} chords", case.aero.wake_length)
        } else {
            "whole wake".to_string()
        };
        format!(
            "{} elements, {kept}{}",
            case.aero.elements,
            case.aero.far_wake.caption()
        )
    };
    format!("{aero}{}", structure_label(case))
}

/// A rig's flutter point in words (`""` without one): `; U_F = 17.957
/// m/s, f_F = 2.462 Hz`.
pub fn rig_flutter(si: Option<&aeroflutter::jobs::si::FlutterSi>) -> String {
    si.map_or(String::new(), |s| {
        format!(
            "; U_F = {:.3} m/s, f_F = {:.3} Hz{}",
            s.flutter_speed_m_s,
            s.flutter_frequency_hz,
            s.extrapolated_flutter_speed_m_s
                .map_or(String::new(), |u| format!(" (extrapolated {u:.3} m/s)"))
        )
    })
}

/// A panel against the reduced velocity redrawn against a rig's flow
/// speed in m/s (unchanged without a rig): every abscissa scaled by `b
/// w_alpha`, the vertical flutter-speed lines' labels given in m/s too.
pub fn against_m_s(
    mut panel: crate::plot::Panel,
    rig: Option<&aeroflutter::rig::Rig>,
) -> crate::plot::Panel {
    let Some(r) = rig else {
        return panel;
    };
    for s in &mut panel.series {
        for p in &mut s.points {
            p.0 = r.speed_m_s(p.0);
        }
        if s.style == crate::plot::Style::Vertical
            && let Some(p) = s.points.first()
        {
            s.label = format!("{} = {:.2} m/s", s.label, p.0);
        }
    }
    panel.x_label = "flow speed U [m/s]".into();
    panel
}

/// `n` with its noun, singular or plural: `1 point`, `2 points`.
pub fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// A number in a title: as given when it has at most four decimals, else
/// to four significant digits (a rig's derived 92.5175825353591 reads
/// 92.52).
fn short(v: f64) -> String {
    if (v * 1e4).round() == v * 1e4 {
        format!("{v}")
    } else {
        let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
        format!("{v:.digits$}")
    }
}

/// A prescribed motion in words (`"free"` for the aeroelastic response):
/// `held at the preset angle`, `harmonic pitch 2 deg at k = 0.5`.
pub fn motion_label(case: &aeroflutter::Case) -> String {
    use aeroflutter::motion::Motion;
    match case.motion {
        Motion::Free => "free".into(),
        Motion::Fixed => "held at the preset angle".into(),
        Motion::HarmonicPitch {
            amplitude,
            reduced_frequency,
        } => format!(
            "harmonic pitch {} deg at k = {reduced_frequency}",
            degrees(amplitude)
        ),
        Motion::HarmonicPlunge {
            amplitude,
            reduced_frequency,
        } => format!(
            "harmonic plunge {} b at k = {reduced_frequency}",
            amplitude / case.semichord()
        ),
        Motion::HarmonicPitchPlunge {
            pitch_amplitude,
            plunge_amplitude,
            reduced_frequency,
            ..
        } => format!(
            "harmonic pitch {} deg and plunge {} c at k = {reduced_frequency}",
            degrees(pitch_amplitude),
            plunge_amplitude
        ),
    }
}

/// The non-default structure of `case` for figure titles (`""` for the
/// paper's linear, undamped springs): `, freeplay +-1 deg, pitch cubic 20`.
pub fn structure_label(case: &aeroflutter::Case) -> String {
    let s = &case.springs;
    // In words; in symbols where the words would not fit a title (a rig
    // has most of them).
    let label = |symbols: bool| -> String {
        let mut parts = Vec::new();
        if s.pitch_freeplay != 0.0 {
            parts.push(format!("freeplay +-{} deg", degrees(s.pitch_freeplay)));
        }
        if let Some(f) = case.section.flap {
            parts.push(if symbols {
                format!(
                    "flap c {} w_b/w_a {}",
                    short(f.hinge),
                    short(f.frequency_ratio)
                )
            } else {
                format!(
                    "flap hinged at c = {}, w_beta/w_alpha {}",
                    short(f.hinge),
                    short(f.frequency_ratio)
                )
            });
            if s.flap_freeplay != 0.0 {
                parts.push(format!("flap freeplay +-{} deg", degrees(s.flap_freeplay)));
            }
            for (value, name, symbol) in [
                (s.flap_cubic, "flap cubic", "c_b"),
                (s.flap_damping, "flap damping", "zeta_b"),
            ] {
                if value != 0.0 {
                    parts.push(format!(
                        "{} {}",
                        if symbols { symbol } else { name },
                        short(value)
                    ));
                }
            }
        }
        let r = case.section.heave_mass_ratio;
        if r != 1.0 {
            parts.push(if symbols {
                format!("m_T/m_w {}", short(r))
            } else {
                format!("heave mass {} m_w", short(r))
            });
        }
        for (value, name, symbol) in [
            (s.pitch_quadratic, "pitch quadratic", "q"),
            (s.pitch_cubic, "pitch cubic", "c"),
            (s.pitch_quintic, "pitch quintic", "c5"),
            (s.plunge_cubic, "plunge cubic", "c_h"),
            (s.pitch_damping, "pitch damping", "zeta_a"),
            (s.plunge_damping, "plunge damping", "zeta_h"),
        ] {
            if value != 0.0 {
                parts.push(format!(
                    "{} {}",
                    if symbols { symbol } else { name },
                    short(value)
                ));
            }
        }
        parts.iter().map(|p| format!(", {p}")).collect()
    };
    let words = label(false);
    if words.len() > 60 { label(true) } else { words }
}

/// The wake snapshot as a figure.
pub fn wake_figure(s: &WakeSnapshot) -> crate::plot::WakeFigure<'_> {
    crate::plot::WakeFigure {
        x: &s.x,
        y: &s.y,
        gamma: &s.gamma,
        leading_edge: &s.leading_edge,
        plate: s.plate,
        hinge: s.hinge,
        title: s.title.clone(),
    }
}

/// The progress bar as the library's progress sink.
pub struct BarProgress(pub indicatif::ProgressBar);

impl aeroflutter::jobs::Progress for BarProgress {
    fn set_total(&self, total: u64) {
        self.0.set_length(total);
    }
    fn advance(&self, n: u64) {
        self.0.inc(n);
    }
    fn message(&self, text: &str) {
        self.0.set_message(text.to_string());
    }
}

#[cfg(test)]
mod tests {
    /// Regression: angles given in degrees must compare equal after a
    /// round trip through radians (6 degrees came back as 6.000000000000001
    /// and fell out of the bifurcation figures).
    #[test]
    fn degrees_round_trip_exactly() {
        for d in [0.0, 2.0, 4.58, 6.0, -5.0, 12.0, 89.9] {
            assert_eq!(super::degrees(f64::to_radians(d)), d);
        }
    }
}
