//! The reproduction report: the paper's claims about its results beside
//! our results, the convergence evidence, the Theodorsen comparison, the
//! figures and links to every data file; as Markdown and as self-contained
//! HTML (figures embedded).

use serde_json::Value;
use std::path::Path;

/// One row of the claims table.
pub struct Claim {
    /// What the paper says.
    pub claim: String,
    /// What we find.
    pub ours: String,
    /// `yes`, `no` or `n/a`.
    pub verdict: &'static str,
}

/// The gathered report.
pub struct Report {
    quick: bool,
    wall: f64,
    timings: Vec<(String, f64, bool)>,
    /// Each stage's far-wake rule, in the order of `timings`.
    wake_rules: Vec<String>,
    failures: Vec<String>,
    /// The claims table.
    pub claims: Vec<Claim>,
    headline: Vec<(String, String)>,
    convergence: Vec<(String, String)>,
    /// The preset-angle term study: name, description, V_F at 0/6/12 deg,
    /// share of the 0-12 rise, 6-12 rise in percent.
    terms: Vec<(String, String, [f64; 3], f64, f64)>,
    /// The sweeps with and without leading-edge separation.
    separation: Vec<separation::Row>,
    /// The paper's claims on its limit cycles, with separation.
    pub separation_claims: Vec<Claim>,
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn verdict(ok: Option<bool>) -> &'static str {
    match ok {
        Some(true) => "yes",
        Some(false) => "no",
        None => "n/a",
    }
}

/// Figures of the report: (caption, path relative to the output folder).
const FIGURES: [(&str, &str); 19] = [
    (
        "Fig. 5: flutter speed against preset angle",
        "fig05/flutter.png",
    ),
    (
        "Linear UVLM: damping and frequency of the structural branches (a V-g diagram of the UVLM)",
        "stability/stability_damping.png",
    ),
    (
        "Linear UVLM: root locus across V",
        "stability/root_locus.png",
    ),
    (
        "Classical (Theodorsen p-k) damping and frequency",
        "theodorsen/theodorsen.png",
    ),
    (
        "Fig. 4: free response at V = 2.08",
        "fig04_v2.08/history.png",
    ),
    (
        "Fig. 4: free response at V = 2.10",
        "fig04_v2.10/history.png",
    ),
    (
        "Fig. 6: time series at V = 2.05, preset 0",
        "fig06_0/history.png",
    ),
    (
        "Fig. 6: time series at V = 2.05, preset +5 deg",
        "fig06_p5/history.png",
    ),
    (
        "Fig. 6: time series at V = 2.05, preset -5 deg",
        "fig06_m5/history.png",
    ),
    (
        "Fig. 7: damping and frequency against V",
        "fig07/damping.png",
    ),
    (
        "Fig. 8: wake at V = 2.22, preset +5 deg",
        "fig08_p5/wake.png",
    ),
    ("Fig. 8: wake at V = 2.22, preset 0", "fig08_0/wake.png"),
    (
        "Fig. 8: wake at V = 2.22, preset -5 deg",
        "fig08_m5/wake.png",
    ),
    (
        "Fig. 9: dynamic amplitudes against V",
        "fig09_12/bifurcation_amplitude.png",
    ),
    (
        "Fig. 10: dynamic amplitudes against preset angle",
        "fig09_12/amplitude_vs_preset_angle.png",
    ),
    (
        "Fig. 11: static positions against V",
        "fig09_12/bifurcation_static.png",
    ),
    (
        "Fig. 12: RMS values against V",
        "fig09_12/bifurcation_rms.png",
    ),
    (
        "Fig. 13: limit cycle at V = 2.21, 4 deg (phase portraits)",
        "fig13/lco_phase.png",
    ),
    (
        "Fig. 14: response at V = 2.90, 4 deg (spectra)",
        "fig14/lco_spectrum.png",
    ),
];

fn history_column(out: &Path, stage: &str, column: &str) -> Vec<f64> {
    let Ok(text) = std::fs::read_to_string(out.join(stage).join("history.csv")) else {
        return Vec::new();
    };
    let mut lines = text.lines();
    let Some(idx) = lines
        .next()
        .and_then(|h| h.split(',').position(|c| c == column))
    else {
        return Vec::new();
    };
    lines
        .filter_map(|l| l.split(',').nth(idx)?.parse().ok())
        .collect()
}

fn half_range(x: &[f64]) -> f64 {
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    0.5 * (hi - lo)
}

impl Report {
    /// Reads the stages' outputs and decides each claim.
    pub fn gather(
        out: &Path,
        quick: bool,
        wall: f64,
        timings: &[(&str, f64, bool)],
        failures: &[String],
    ) -> Self {
        let theo = stage_json(out, "theodorsen", "theodorsen.json");
        let fl = stage_json(out, "fig05", "flutter.json");
        let results: Vec<(f64, f64)> = fl["results"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|r| (f(&r["preset_angle_deg"]), f(&r["flutter_speed"])))
                    .collect()
            })
            .unwrap_or_default();
        let vf = |deg: f64| {
            results
                .iter()
                .find(|r| (r.0 - deg).abs() < 1e-9)
                .map(|r| r.1)
        };
        let (tv, tk, tw) = (
            f(&theo["vg"]["flutter_speed"]),
            f(&theo["vg"]["reduced_frequency"]),
            f(&theo["vg"]["flutter_frequency"]),
        );
        let mut claims = Vec::new();
        let v0 = vf(0.0);
        let terms = flutter_claims(out, &results, (tv, tk, tw), &mut claims);
        mirror_claims(out, &mut claims);
        fig04_claims(out, v0, &mut claims);
        bifurcation_claims(out, &vf, &mut claims);
        lco_claims(out, &mut claims);
        let headline = headline_rows(out, &results, (tv, tk, tw));
        let convergence = convergence_rows(out, v0);
        let separation = separation::rows(out);
        let separation_claims = if separation.is_empty() {
            Vec::new()
        } else {
            if let Err(e) = separation::figure(out, &separation) {
                eprintln!("warning: reproduce: the separation figure: {e}");
            }
            separation::claims(out, &separation)
        };
        Self {
            separation,
            separation_claims,
            quick,
            wall,
            timings: timings
                .iter()
                .map(|(n, t, c)| (n.to_string(), *t, *c))
                .collect(),
            wake_rules: timings
                .iter()
                .map(|(n, _, _)| stage_wake_rule(out, n))
                .collect(),
            failures: failures.to_vec(),
            claims,
            headline,
            convergence,
            terms,
        }
    }

    /// The report in Markdown.
    pub fn markdown(&self) -> String {
        let mut m = String::new();
        m.push_str("# aeroflutter: reproduction of Bichiou, Nuhait, Abdelkefi & Hajj (2014)\n\n");
        if self.quick {
            m.push_str("**QUICK RUN: coarse settings (8 elements, few speeds and angles). The numbers below check that the study runs; they are not converged results.**\n\n");
        }
        m.push_str(&format!(
            "Wall time {:.0} s. Section: the paper's Table 1. Case files: `paper/`.\n\n",
            self.wall
        ));
        m.push_str("## Headline numbers\n\n| quantity | value |\n|---|---|\n");
        for (k, v) in &self.headline {
            m.push_str(&format!("| {k} | {v} |\n"));
        }
        m.push_str("\n## Claims of the paper beside our results\n\n");
        m.push_str(&claims_markdown(&self.claims, "our result", "agrees?"));
        m.push_str("\n## Convergence of the flutter speed at alpha0 = 0\n\n| refinement | result |\n|---|---|\n");
        for (k, v) in &self.convergence {
            m.push_str(&format!("| {k} | {v} |\n"));
        }
        if !self.terms.is_empty() {
            m.push_str("\n## Why V_F rises with the preset angle (linear model, one term off at a time)\n\n| term off | what changes | V_F at 0 / 6 / 12 deg | share of the 0-12 rise | 6 to 12 deg |\n|---|---|---|---|---|\n");
            for (name, what, v, share, r612) in &self.terms {
                m.push_str(&format!(
                    "| {name} | {what} | {:.4} / {:.4} / {:.4} | {:.0} % | {r612:+.1} % |\n",
                    v[0],
                    v[1],
                    v[2],
                    100.0 * share
                ));
            }
            m.push_str("\nShares need not add up: the terms interact.\n");
        }
        if !self.separation.is_empty() {
            m.push_str(&separation::markdown(
                &self.separation,
                &self.separation_claims,
            ));
        }
        m.push_str("\n## Figures\n\n");
        for (caption, path) in FIGURES {
            m.push_str(&format!("### {caption}\n\n![{caption}]({path})\n\n"));
        }
        m.push_str("## Data files\n\n");
        for ((name, t, cached), rule) in self.timings.iter().zip(&self.wake_rules) {
            m.push_str(&format!(
                "- `{name}/` ({}): ",
                if *cached {
                    "reused".to_string()
                } else {
                    format!("{t:.1} s")
                }
            ));
            m.push_str(&format!("[{name}]({name}/); far wake: {rule}\n"));
        }
        if !self.failures.is_empty() {
            m.push_str("\n## Failures\n\n");
            for f in &self.failures {
                m.push_str(&format!("- {f}\n"));
            }
        }
        m
    }

    /// The report as one self-contained HTML page (figures embedded).
    pub fn html(&self, out: &Path) -> String {
        let mut h = String::from(
            "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>aeroflutter reproduction</title><style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px 8px;vertical-align:top}th{background:#eee}.yes{background:#d9f2d9}.no{background:#f8d7d7}.na{background:#eee}img{max-width:100%;border:1px solid #ddd}.quick{background:#fff3cd;padding:1em;border:1px solid #e0c36a}</style></head><body>",
        );
        h.push_str(
            "<h1>aeroflutter: reproduction of Bichiou, Nuhait, Abdelkefi &amp; Hajj (2014)</h1>",
        );
        if self.quick {
            h.push_str("<p class=\"quick\"><b>QUICK RUN</b>: coarse settings (8 elements, few speeds and angles). The numbers check that the study runs; they are not converged results.</p>");
        }
        h.push_str(&format!("<p>Wall time {:.0} s. Section: the paper's Table 1. Case files: <code>paper/</code>.</p>", self.wall));
        h.push_str("<h2>Headline numbers</h2><table><tr><th>quantity</th><th>value</th></tr>");
        for (k, v) in &self.headline {
            h.push_str(&format!("<tr><td>{}</td><td>{}</td></tr>", esc(k), esc(v)));
        }
        h.push_str("</table><h2>Claims of the paper beside our results</h2>");
        h.push_str(&claims_table(&self.claims, "agrees?"));
        h.push_str("<table>");
        h.push_str("</table><h2>Convergence of the flutter speed at alpha0 = 0</h2><table><tr><th>refinement</th><th>result</th></tr>");
        for (k, v) in &self.convergence {
            h.push_str(&format!("<tr><td>{}</td><td>{}</td></tr>", esc(k), esc(v)));
        }
        if !self.terms.is_empty() {
            h.push_str("</table><h2>Why V_F rises with the preset angle (linear model, one term off at a time)</h2><table><tr><th>term off</th><th>what changes</th><th>V_F at 0 / 6 / 12 deg</th><th>share of the 0-12 rise</th><th>6 to 12 deg</th></tr>");
            for (name, what, v, share, r612) in &self.terms {
                h.push_str(&format!(
                    "<tr><td>{}</td><td>{}</td><td>{:.4} / {:.4} / {:.4}</td><td>{:.0} %</td><td>{r612:+.1} %</td></tr>",
                    esc(name),
                    esc(what),
                    v[0],
                    v[1],
                    v[2],
                    100.0 * share
                ));
            }
            h.push_str("</table><p>Shares need not add up: the terms interact.</p><table>");
        }
        h.push_str("</table>");
        if !self.separation.is_empty() {
            h.push_str("<h2>With leading-edge separation</h2><p>The section with <code>aero.leading_edge = \"lesp\"</code> beside attached flow (see <code>report.md</code> for the table of points).</p>");
            h.push_str(&claims_table(&self.separation_claims, "survives?"));
            if let Ok(bytes) = std::fs::read(out.join("separation.png")) {
                h.push_str(&format!(
                    "<img alt=\"separation\" src=\"data:image/png;base64,{}\">",
                    base64(&bytes)
                ));
            }
        }
        h.push_str("<h2>Figures</h2>");
        for (caption, path) in FIGURES {
            h.push_str(&format!("<h3>{}</h3>", esc(caption)));
            match std::fs::read(out.join(path)) {
                Ok(bytes) => h.push_str(&format!(
                    "<img alt=\"{}\" src=\"data:image/png;base64,{}\">",
                    esc(caption),
                    base64(&bytes)
                )),
                Err(_) => h.push_str("<p>(figure missing)</p>"),
            }
        }
        h.push_str("<h2>Data files</h2><ul>");
        for (name, _, _) in &self.timings {
            let mut files: Vec<String> = std::fs::read_dir(out.join(name))
                .map(|d| {
                    d.filter_map(std::result::Result::ok)
                        .map(|e| e.file_name().to_string_lossy().into_owned())
                        .filter(|n| {
                            n.ends_with(".csv") || n.ends_with(".npz") || n.ends_with(".json")
                        })
                        .collect()
                })
                .unwrap_or_default();
            files.sort();
            h.push_str(&format!(
                "<li><b>{}</b>: {}</li>",
                esc(name),
                files
                    .iter()
                    .map(|f| format!("<a href=\"{name}/{f}\">{f}</a>"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        h.push_str("</ul></body></html>\n");
        h
    }
}

/// `s` with `&`, `<` and `>` escaped for HTML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A Markdown table of `claims`, the result and verdict columns headed
/// `result` and `verdict`.
fn claims_markdown(claims: &[Claim], result: &str, verdict: &str) -> String {
    let mut m = format!("| claim of the paper | {result} | {verdict} |\n|---|---|---|\n");
    for c in claims {
        m.push_str(&format!(
            "| {} | {} | {} |\n",
            c.claim,
            c.ours.replace('|', "\\|"),
            c.verdict
        ));
    }
    m
}

/// An HTML table of `claims`, the verdict column headed `verdict`.
fn claims_table(claims: &[Claim], verdict: &str) -> String {
    let mut h =
        format!("<table><tr><th>claim of the paper</th><th>our result</th><th>{verdict}</th></tr>");
    for c in claims {
        let class = match c.verdict {
            "yes" => "yes",
            "no" => "no",
            _ => "na",
        };
        h.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td class=\"{class}\">{}</td></tr>",
            esc(&c.claim),
            esc(&c.ours),
            c.verdict
        ));
    }
    h.push_str("</table>");
    h
}

/// Standard base64 (RFC 4648) of `bytes`, for the figures embedded in the
/// HTML report.
fn base64(bytes: &[u8]) -> String {
    use base64::Engine;
    base64::engine::general_purpose::STANDARD.encode(bytes)
}
/// A time-domain flutter speed of `results` (preset angle in degrees, V_F)
/// at the preset angle `deg`.
fn speed_at(results: &[(f64, f64)], deg: f64) -> Option<f64> {
    results
        .iter()
        .find(|r| (r.0 - deg).abs() < 1e-9)
        .map(|r| r.1)
}

/// The paper's claims on the flutter speed (Fig. 5, the classical point,
/// the rise with the preset angle, also against the equilibrium angle),
/// and the preset-angle term study's rows.
#[allow(clippy::type_complexity)]
fn flutter_claims(
    out: &Path,
    results: &[(f64, f64)],
    (tv, tk, tw): (f64, f64, f64),
    claims: &mut Vec<Claim>,
) -> Vec<(String, String, [f64; 3], f64, f64)> {
    let vf = |deg: f64| speed_at(results, deg);
    let v0 = vf(0.0);
    claims.push(Claim {
        claim: "alpha0 = 0: V_F between 2.08 and 2.10".into(),
        ours: v0
            .map(|v| format!("V_F = {v:.4}"))
            .unwrap_or("not computed".into()),
        verdict: verdict(v0.map(|v| (2.08..=2.10).contains(&v))),
    });
    claims.push(Claim {
        claim: "classical V-g analysis: V_F = 2.0907, k = 0.388, w_F = 0.812 w_alpha; the UVLM at alpha0 = 0 agrees".into(),
        ours: format!(
            "Theodorsen V-g: V_F = {tv:.4}, k = {tk:.4}, w_F = {tw:.4}; UVLM differs by {}",
            v0.map(|v| format!("{:+.2} %", 100.0 * (v / tv - 1.0))).unwrap_or("n/a".into())
        ),
        verdict: verdict(v0.map(|v| (tv - 2.0907).abs() < 5e-4 && (v / tv - 1.0).abs() < 0.005)),
    });
    let monotone = results.len() >= 2 && results.windows(2).all(|w| w[1].1 >= w[0].1 - 1e-9);
    claims.push(Claim {
        claim: "V_F grows with alpha0".into(),
        ours: results
            .iter()
            .map(|(a, v)| format!("{a} deg: {v:.4}"))
            .collect::<Vec<_>>()
            .join(", "),
        verdict: verdict((results.len() >= 2).then_some(monotone)),
    });
    let rise = |a: f64, b: f64| match (vf(a), vf(b)) {
        (Some(x), Some(y)) => Some(100.0 * (y / x - 1.0)),
        _ => None,
    };
    let (r06, r612) = (rise(0.0, 6.0), rise(6.0, 12.0));
    claims.push(Claim {
        claim: "slow rise of V_F from 0 to 6 deg".into(),
        ours: r06
            .map(|r| format!("{r:+.1} % from 0 to 6 deg"))
            .unwrap_or("n/a".into()),
        verdict: verdict(match (r06, r612) {
            (Some(a), Some(b)) => Some(a < 0.5 * b),
            _ => None,
        }),
    });
    claims.push(Claim {
        claim: "about +7 % from 6 to 12 deg".into(),
        ours: r612
            .map(|r| format!("{r:+.1} % from 6 to 12 deg"))
            .unwrap_or("n/a".into()),
        verdict: verdict(r612.map(|r| (5.0..=9.0).contains(&r))),
    });
    // The same rise read against the equilibrium angle at flutter
    // (preset angle plus static twist), from the linear model.
    let pt = stage_json(out, "stability", "preset_angle_terms.json");
    let by = &pt["by_equilibrium_angle"];
    let (e06, e612) = (
        by["rise_0_6_percent"].as_f64(),
        by["rise_6_12_percent"].as_f64(),
    );
    let theta_at = |deg: f64| {
        pt["equilibrium_angle"].as_array().and_then(|a| {
            a.iter()
                .find(|p| (f(&p["preset_angle_deg"]) - deg).abs() < 1e-9)
                .map(|p| f(&p["equilibrium_angle_deg"]))
        })
    };
    claims.push(Claim {
        claim: "the same two claims, with V_F read against the equilibrium angle at flutter (alpha0 + static twist; linear model)".into(),
        ours: match (e06, e612) {
            (Some(a), Some(b)) => format!(
                "{a:+.1} % from 0 to 6 deg, {b:+.1} % from 6 to 12 deg (the equilibrium angle at flutter is {} and {} deg for alpha0 = 6 and 12 deg)",
                theta_at(6.0).map(|t| format!("{t:.2}")).unwrap_or("n/a".into()),
                theta_at(12.0).map(|t| format!("{t:.2}")).unwrap_or("n/a".into()),
            ),
            _ => "n/a".into(),
        },
        verdict: verdict(match (e06, e612) {
            (Some(a), Some(b)) => Some(a < 0.5 * b && (5.0..=9.0).contains(&b)),
            _ => None,
        }),
    });
    let terms: Vec<(String, String, [f64; 3], f64, f64)> = pt["variants"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|v| {
                    let at = |i: usize| f(&v["flutter_speeds"][i]["flutter_speed"]);
                    (
                        v["name"].as_str().unwrap_or("").to_string(),
                        v["description"].as_str().unwrap_or("").to_string(),
                        [at(0), at(1), at(2)],
                        f(&v["share_0_12"]),
                        f(&v["rise_6_12_percent"]),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    terms
}

/// The headline table: Theodorsen's and our flutter speeds, the linear
/// model's at 0, 6 and 12 degrees with their error bars.
fn headline_rows(
    out: &Path,
    results: &[(f64, f64)],
    (tv, tk, tw): (f64, f64, f64),
) -> Vec<(String, String)> {
    let vf = |deg: f64| speed_at(results, deg);
    let v0 = vf(0.0);
    let mut headline = vec![
        (
            "Theodorsen V-g flutter speed".to_string(),
            format!("{tv:.4} (k = {tk:.4}, w_F = {tw:.4} w_alpha)"),
        ),
        (
            "UVLM flutter speed at alpha0 = 0".to_string(),
            v0.map(|v| format!("{v:.4}")).unwrap_or("n/a".into()),
        ),
        (
            "UVLM flutter speed at alpha0 = 6 deg".to_string(),
            vf(6.0).map(|v| format!("{v:.4}")).unwrap_or("n/a".into()),
        ),
        (
            "UVLM flutter speed at alpha0 = 12 deg".to_string(),
            vf(12.0).map(|v| format!("{v:.4}")).unwrap_or("n/a".into()),
        ),
    ];
    let st = stage_json(out, "stability", "stability.json");
    for deg in [0.0, 6.0, 12.0] {
        if let Some(r) = st["results"].as_array().and_then(|a| {
            a.iter()
                .find(|r| (f(&r["preset_angle_deg"]) - deg).abs() < 1e-9)
        }) {
            let ve = f(&r["flutter_speed"]);
            let search = vf(deg)
                .map(|v| format!(" (time-domain search {:+.3} %)", 100.0 * (v / ve - 1.0)))
                .unwrap_or_default();
            let estimate = if r["error_estimate_reliable"].as_bool() == Some(false) {
                "; no reliable error estimate (the second-order scheme is not in its asymptotic \
                 range at these element counts)"
                    .to_string()
            } else if r["error_estimate_kind"] == "levels_agree" {
                format!(
                    "; converged within {:.2} % (the refinement levels agree)",
                    100.0 * f(&r["estimated_error"]),
                )
            } else {
                format!(
                    " +- {:.2} % (estimated error); extrapolated in the elements {:.4}",
                    100.0 * f(&r["estimated_error"]),
                    f(&r["extrapolated_flutter_speed"]),
                )
            };
            headline.push((
                format!("linear UVLM (eigenvalues) at alpha0 = {deg} deg"),
                format!("{ve:.4}{estimate}{search}"),
            ));
        }
    }
    headline
}

/// The convergence table: elements, core radius and time step, against
/// the default case's flutter speed `v0`.
fn convergence_rows(out: &Path, v0: Option<f64>) -> Vec<(String, String)> {
    let mut convergence = Vec::new();
    let ce = stage_json(out, "convergence_elements", "flutter.json");
    if let Some(c) = ce["convergence"].as_array().and_then(|a| a.first()) {
        // The searches' own values and changes, not an extrapolation: the
        // report's one extrapolation is the eigen one of the headline
        // table (from the second-order scheme, whose order is checked).
        let speeds: Vec<f64> = c["flutter_speed"]
            .as_array()
            .map(|a| a.iter().map(f).collect())
            .unwrap_or_default();
        let changes: Vec<String> = speeds
            .windows(2)
            .map(|w| format!("{:+.3} %", 100.0 * (w[1] / w[0] - 1.0)))
            .collect();
        convergence.push((
            "elements (time-domain searches)".to_string(),
            format!(
                "{} elements: V_F = {}; changes {} (the paper's scheme is not yet in its \
                 asymptotic range here, so these are not extrapolated: the extrapolation is the \
                 eigen one above)",
                c["elements"]
                    .as_array()
                    .map(|a| a
                        .iter()
                        .map(std::string::ToString::to_string)
                        .collect::<Vec<_>>()
                        .join(", "))
                    .unwrap_or_default(),
                speeds
                    .iter()
                    .map(|v| format!("{v:.5}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                changes.join(", "),
            ),
        ));
    }
    for (name, label) in [
        ("convergence_core", "core radius 0.1 (default 0.05)"),
        ("convergence_time_step", "time step 0.5 (default 1)"),
    ] {
        let d = stage_json(out, name, "flutter.json");
        if let Some(r) = d["results"].as_array().and_then(|a| a.first()) {
            let v = f(&r["flutter_speed"]);
            convergence.push((
                label.to_string(),
                format!(
                    "V_F = {v:.5} ({})",
                    v0.map(|b| format!("{:+.3} % from the default", 100.0 * (v / b - 1.0)))
                        .unwrap_or_default()
                ),
            ));
        }
    }
    convergence
}

/// The far-wake rule the stage `name` ran with, from its output document's
/// `far_wake` (the time-domain runs), or what stands in for it.
fn stage_wake_rule(out: &Path, name: &str) -> String {
    for file in [
        "summary.json",
        "lco.json",
        "bifurcation.json",
        "flutter.json",
        "damping.json",
    ] {
        let doc = stage_json(out, name, file);
        if doc.is_null() {
            continue;
        }
        let rule = &doc["far_wake"];
        return match rule["rule"].as_str() {
            Some("amalgamate") => format!(
                "amalgamated beyond {} chords ({})",
                f(&rule["beyond_chords"]),
                match rule["estimated_relative_effect"].as_f64() {
                    Some(e) => format!("estimated effect below {e:.0e}"),
                    None if f(&rule["wake_length_chords"]) > 0.0 => format!(
                        "cut at {} chords as well: effect not estimated",
                        f(&rule["wake_length_chords"])
                    ),
                    None => "looser than the defaults: effect not estimated".into(),
                }
            ),
            Some("free") if f(&rule["wake_length_chords"]) > 0.0 => {
                format!("free, cut at {} chords", f(&rule["wake_length_chords"]))
            }
            Some("free") => "free (the paper's model)".into(),
            Some(other) => other.to_string(),
            None if file == "flutter.json" => "the linear model's own".into(),
            None => "as the case file".into(),
        };
    }
    "none (no time-domain run)".into()
}

/// JSON of the output file `file` of the reproduction's stage `name` under
/// `out` (Null if missing or unreadable).
fn stage_json(out: &Path, name: &str, file: &str) -> Value {
    std::fs::read_to_string(out.join(name).join(file))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(Value::Null)
}

mod claims;
mod separation;
use claims::{bifurcation_claims, fig04_claims, lco_claims, mirror_claims};

#[cfg(test)]
mod tests;
