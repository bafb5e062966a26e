//! The report's section "with leading-edge separation": the limit cycles
//! of an attached-flow sweep beside the same sweep shedding at the leading
//! edge (stages `separation_attached` and `separation_lesp`: preset angles
//! 0-16 deg at V = 2.21 and 2.90), and the paper's two limit cycles with
//! shedding (`separation_lco_221`, `separation_lco_290`, beside `fig13` and
//! `fig14`); each claim of the paper on the nonlinear response marked as
//! surviving separation or not, and every result that changes by more
//! than 5 %.

use super::{Claim, f, stage_json, verdict};
use crate::plot::{self, Panel, Series, Style};
use std::path::Path;

/// A change larger than this (relative) is reported as one.
const CHANGE: f64 = 0.05;

/// Pitch amplitudes below this (radians) count as at rest: near an onset
/// their ratio means nothing.
const REST: f64 = 0.02;

/// One limit cycle of a sweep.
#[derive(Debug, Clone, Copy)]
pub struct Cycle {
    /// Pitch amplitude, radians (0 at rest).
    pub amplitude: f64,
    /// Whether it settled to `lco.tolerance`.
    pub settled: bool,
    /// Largest `|LESP|` over the cycle.
    pub lesp_max: f64,
}

/// One point of the two sweeps.
#[derive(Debug, Clone, Copy)]
pub struct Row {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// Reduced velocity.
    pub speed: f64,
    /// Attached flow.
    pub attached: Option<Cycle>,
    /// Shedding at the leading edge.
    pub separated: Option<Cycle>,
}

impl Row {
    /// The relative change of the pitch amplitude, where both exist and
    /// one of them is a cycle (at rest on both: no change).
    pub fn change(&self) -> Option<f64> {
        let (a, s) = (self.attached?, self.separated?);
        match (a.amplitude > REST, s.amplitude > REST) {
            (false, false) => Some(0.0),
            (true, _) => Some(s.amplitude / a.amplitude - 1.0),
            (false, true) => Some(f64::INFINITY),
        }
    }
}

fn cycles(out: &Path, stage: &str) -> Vec<(f64, f64, Cycle)> {
    let doc = stage_json(out, stage, "bifurcation.json");
    doc["results"]
        .as_array()
        .map(|rows| {
            rows.iter()
                .map(|r| {
                    let amplitude = if r["at_rest"] == true {
                        0.0
                    } else {
                        f(&r["measures"]["alpha"]["amplitude"])
                    };
                    (
                        f(&r["preset_angle_deg"]),
                        f(&r["reduced_velocity"]),
                        Cycle {
                            amplitude,
                            settled: r["settled"] == true,
                            lesp_max: f(&r["lesp_max"]),
                        },
                    )
                })
                .collect()
        })
        .unwrap_or_default()
}

/// The rows of the two sweeps under `out`, by preset angle then speed.
pub fn rows(out: &Path) -> Vec<Row> {
    let attached = cycles(out, "separation_attached");
    let separated = cycles(out, "separation_lesp");
    let find = |set: &[(f64, f64, Cycle)], a: f64, v: f64| {
        set.iter()
            .find(|r| (r.0 - a).abs() < 1e-9 && (r.1 - v).abs() < 1e-9)
            .map(|r| r.2)
    };
    let mut keys: Vec<(f64, f64)> = attached
        .iter()
        .chain(&separated)
        .map(|r| (r.0, r.1))
        .collect();
    keys.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)));
    keys.dedup();
    keys.into_iter()
        .map(|(a, v)| Row {
            preset_angle_deg: a,
            speed: v,
            attached: find(&attached, a, v),
            separated: find(&separated, a, v),
        })
        .collect()
}

/// `amplitude (settled or not)` of a cycle.
fn describe(c: Option<Cycle>) -> String {
    match c {
        None => "n/a".into(),
        Some(c) if c.amplitude <= REST => {
            format!("at rest ({:.3} rad; LESP {:.3})", c.amplitude, c.lesp_max)
        }
        Some(c) => format!(
            "{:.3} rad{} (LESP {:.3})",
            c.amplitude,
            if c.settled { "" } else { ", not settled" },
            c.lesp_max
        ),
    }
}

/// The paper's claims on its limit cycles, with separation.
pub fn claims(out: &Path, rows: &[Row]) -> Vec<Claim> {
    let mut claims = Vec::new();
    for (stage, attached_stage, claim) in [
        (
            "separation_lco_221",
            "fig13",
            "alpha0 = 4 deg, V = 2.21: a periodic limit cycle of pitch amplitude 0.41 rad",
        ),
        (
            "separation_lco_290",
            "fig14",
            "alpha0 = 4 deg, V = 2.90: a two-frequency response of pitch amplitude 1.06 rad",
        ),
    ] {
        let (s, a) = (
            stage_json(out, stage, "lco.json"),
            stage_json(out, attached_stage, "lco.json"),
        );
        let (sa, aa) = (f(&s["amplitude"]["alpha"]), f(&a["amplitude"]["alpha"]));
        let change = sa / aa - 1.0;
        claims.push(Claim {
            claim: format!("{claim}, with leading-edge separation"),
            ours: format!(
                "shedding: pitch amplitude {sa:.3} rad ({:+.0} % from attached {aa:.3}), w = {:.3} w_alpha \
                 (attached {:.3}), character {} (attached {}), settled {}",
                100.0 * change,
                f(&s["frequency"]),
                f(&a["frequency"]),
                s["character"].as_str().unwrap_or("n/a"),
                a["character"].as_str().unwrap_or("n/a"),
                s["settled"]
            ),
            verdict: verdict(
                (!s.is_null() && !a.is_null())
                    .then(|| change.abs() <= CHANGE && s["character"] == a["character"]),
            ),
        });
    }
    // Figs. 9-12: above flutter the amplitude falls as the preset angle rises.
    let falls = |speed: f64, pick: fn(&Row) -> Option<Cycle>| -> Option<bool> {
        let a: Vec<f64> = rows
            .iter()
            .filter(|r| (r.speed - speed).abs() < 1e-9)
            .map(|r| pick(r).map(|c| c.amplitude))
            .collect::<Option<_>>()?;
        (a.len() >= 2).then(|| a.windows(2).all(|w| w[1] <= w[0]))
    };
    let (att, sep) = (falls(2.9, |r| r.attached), falls(2.9, |r| r.separated));
    claims.push(Claim {
        claim: "above flutter, the limit cycle's amplitude falls as the preset angle rises, with \
                leading-edge separation (V = 2.90)"
            .into(),
        ours: format!(
            "attached: {}; shedding: {}",
            att.map_or("n/a".into(), |b| b.to_string()),
            sep.map_or("n/a".into(), |b| b.to_string())
        ),
        verdict: verdict(sep),
    });
    // The onset: below the critical value nothing is shed, so where the
    // static equilibrium at the attached flutter speed is attached, the
    // onset is the attached one.
    let st = stage_json(out, "stability", "stability.json");
    let at_vf: Vec<(f64, f64)> = st["results"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|r| (f(&r["preset_angle_deg"]), f(&r["equilibrium_lesp"]).abs()))
                .filter(|r| r.1.is_finite())
                .collect()
        })
        .unwrap_or_default();
    let kept = at_vf
        .iter()
        .filter(|r| r.1 < 0.19)
        .map(|r| r.0)
        .fold(f64::NAN, f64::max);
    let shed = at_vf
        .iter()
        .filter(|r| r.1 >= 0.19)
        .map(|r| r.0)
        .fold(f64::NAN, f64::min);
    claims.push(Claim {
        claim: "the flutter speed against the preset angle (Fig. 5), with leading-edge separation"
            .into(),
        ours: format!(
            "unchanged up to {kept} deg: the static equilibrium at V_F stays below LESP 0.19, so \
             nothing is shed until a limit cycle grows; from {shed} deg the equilibrium at V_F \
             itself sheds (the linear analysis, attached, no longer describes the onset)"
        ),
        verdict: verdict(kept.is_finite().then(|| shed.is_nan())),
    });
    // Fig. 5: a preset angle delays flutter. With separation, a section at
    // rest in attached flow that oscillates when shedding contradicts it.
    let earlier: Vec<String> = rows
        .iter()
        .filter(|r| {
            r.attached.is_some_and(|c| c.amplitude <= REST)
                && r.separated.is_some_and(|c| c.amplitude > REST)
        })
        .map(|r| format!("{} deg at V = {}", r.preset_angle_deg, r.speed))
        .collect();
    claims.push(Claim {
        claim:
            "a larger preset angle delays the onset of oscillations (Fig. 5), with leading-edge \
                separation"
                .into(),
        ours: if earlier.is_empty() {
            "no point at rest in attached flow oscillates when shedding".into()
        } else {
            format!(
                "at rest in attached flow but in a limit cycle when shedding (stall flutter below \
                 the attached onset): {}",
                earlier.join(", ")
            )
        },
        verdict: verdict((!rows.is_empty()).then_some(earlier.is_empty())),
    });
    claims
}

/// The section in Markdown: the rows, the results that change by more
/// than 5 %, and the claims.
pub fn markdown(rows: &[Row], claims: &[Claim]) -> String {
    let mut m = String::from(
        "\n## With leading-edge separation\n\nThe same section with `aero.leading_edge = \"lesp\"` \
         (vortices shed at the leading edge whenever |LESP| would exceed 0.19; shedding's own \
         vortex core, algebraic and 0.065 chord, and its near wake in two Heun sub-steps per step; 30-chord wake, at most 40 \
         cycles per point) beside attached flow. The linear \
         flutter analysis stays attached: below the critical LESP nothing is shed, so the onset \
         of a section whose equilibrium is attached does not change.\n\n\
         | preset angle | V | attached | shedding | change |\n|---|---|---|---|---|\n",
    );
    for r in rows {
        m.push_str(&format!(
            "| {} deg | {} | {} | {} | {} |\n",
            r.preset_angle_deg,
            r.speed,
            describe(r.attached),
            describe(r.separated),
            match r.change() {
                Some(c) if c.is_infinite() => "oscillates only when shedding".into(),
                Some(c) => format!("{:+.0} %", 100.0 * c),
                None => "n/a".into(),
            }
        ));
    }
    let changed: Vec<String> = rows
        .iter()
        .filter(|r| r.change().is_some_and(|c| c.abs() > CHANGE))
        .map(|r| format!("{} deg / V = {}", r.preset_angle_deg, r.speed))
        .collect();
    m.push_str(&format!(
        "\nAttached-flow results that change by more than 5 % with separation: {}.\n\n",
        if changed.is_empty() {
            "none".into()
        } else {
            changed.join(", ")
        }
    ));
    m.push_str(&super::claims_markdown(
        claims,
        "with separation",
        "survives?",
    ));
    m.push_str("\n![limit cycles with separation](separation.png)\n");
    m
}

/// `separation.png`: pitch amplitude against the preset angle at each
/// speed, attached (line) and shedding (dashed markers; hollow where not
/// settled).
pub fn figure(out: &Path, rows: &[Row]) -> anyhow::Result<()> {
    let mut speeds: Vec<f64> = rows.iter().map(|r| r.speed).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    let mut series = Vec::new();
    let mut unsettled = Vec::new();
    for v in speeds {
        let at = |pick: fn(&Row) -> Option<Cycle>, settled: bool| -> Vec<(f64, f64)> {
            rows.iter()
                .filter(|r| (r.speed - v).abs() < 1e-9)
                .filter_map(|r| pick(r).map(|c| (r.preset_angle_deg, c)))
                .filter(|(_, c)| c.settled == settled)
                .map(|(a, c)| (a, c.amplitude))
                .collect()
        };
        let all = |pick: fn(&Row) -> Option<Cycle>| -> Vec<(f64, f64)> {
            let mut p = at(pick, true);
            p.extend(at(pick, false));
            p.sort_by(|x, y| x.0.total_cmp(&y.0));
            p
        };
        series.push(Series {
            label: format!("attached, V = {v}"),
            points: all(|r| r.attached),
            style: Style::Line,
        });
        series.push(Series {
            label: format!("shedding, V = {v}"),
            points: all(|r| r.separated),
            style: Style::Line,
        });
        unsettled.extend(at(|r| r.separated, false));
    }
    // One legend entry for every speed's unsettled points (hollow).
    if !unsettled.is_empty() {
        series.push(Series {
            label: "shedding, not settled (hollow)".into(),
            points: unsettled,
            style: Style::Hollow,
        });
    }
    plot::curves(
        &out.join("separation.png"),
        "limit cycles with leading-edge separation (LESP 0.19) against attached flow",
        &[Panel {
            x_label: "preset angle alpha0 (deg)".into(),
            y_label: "pitch amplitude (rad)".into(),
            series,
            legend_right: true,
        }],
    )
}
