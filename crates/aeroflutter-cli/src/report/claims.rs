//! The paper's claims on the figures of the response (Figs. 4, 6, 9-14),
//! each set beside our result from the stage's files.

use super::{Claim, f, half_range, history_column, stage_json, verdict};
use serde_json::Value;
use std::path::Path;

/// The claim of Fig. 6: positive and negative preset angles mirror each other.
pub(super) fn mirror_claims(out: &Path, claims: &mut Vec<Claim>) {
    // Mirror symmetry from Fig. 6.
    let mut worst: Option<f64> = None;
    for col in ["h", "alpha", "cn", "cm"] {
        let (p, m) = (
            history_column(out, "fig06_p5", col),
            history_column(out, "fig06_m5", col),
        );
        if !p.is_empty() && p.len() == m.len() {
            let w = p
                .iter()
                .zip(&m)
                .fold(0.0f64, |w, (a, b)| w.max((a + b).abs()));
            worst = Some(worst.unwrap_or(0.0).max(w));
        }
    }
    claims.push(Claim {
        claim: "positive and negative alpha0 give mirror-image results".into(),
        ours: worst
            .map(|w| format!("max |x(+5 deg) + x(-5 deg)| over h, alpha, cn, cm = {w:.1e}"))
            .unwrap_or("n/a".into()),
        verdict: verdict(worst.map(|w| w < 1e-10)),
    });
}

/// The claim of Fig. 4: decay at V = 2.08 and growth at 2.10.
pub(super) fn fig04_claims(out: &Path, v0: Option<f64>, claims: &mut Vec<Claim>) {
    // Fig. 4: decay at 2.08, growth at 2.10.
    let growth = |stage: &str| {
        let a = history_column(out, stage, "alpha");
        (a.len() > 8).then(|| {
            let q = a.len() / 4;
            half_range(&a[3 * q..]) / half_range(&a[2 * q..3 * q])
        })
    };
    let (g08, g10) = (growth("fig04_v2.08"), growth("fig04_v2.10"));
    claims.push(Claim {
        claim: "alpha0 = 0: the response decays at V = 2.08 and grows at V = 2.10 (Fig. 4)".into(),
        ours: format!(
            "pitch amplitude ratio, last to third quarter: {} at 2.08, {} at 2.10",
            g08.map(|g| format!("{g:.3}")).unwrap_or("n/a".into()),
            g10.map(|g| format!("{g:.3}")).unwrap_or("n/a".into())
        ),
        verdict: verdict(match (g08, g10, v0) {
            (Some(a), Some(b), _) => Some(a < 1.0 && b > 1.0),
            _ => None,
        }),
    });
}

/// The claims of Figs. 9-12: the Hopf character, the LCO amplitudes and the
/// static positions; `vf` gives the time-domain flutter speed at a preset
/// angle (degrees).
pub(super) fn bifurcation_claims(
    out: &Path,
    vf: &dyn Fn(f64) -> Option<f64>,
    claims: &mut Vec<Claim>,
) {
    // Bifurcations.
    let bif = stage_json(out, "fig09_12", "bifurcation.json");
    let hopf = bif["hopf"].as_array().cloned().unwrap_or_default();
    let all_super = !hopf.is_empty() && hopf.iter().all(|h| h["character"] == "supercritical");
    claims.push(Claim {
        claim: "the Hopf bifurcation is supercritical for every alpha0".into(),
        ours: hopf
            .iter()
            .map(|h| {
                format!(
                    "{} deg: {} (eq. 20 onset {:.4}, search {:.4})",
                    h["preset_angle_deg"],
                    h["character"].as_str().unwrap_or("?"),
                    f(&h["onset_equation_20"]),
                    f(&h["flutter_speed_search"])
                )
            })
            .collect::<Vec<_>>()
            .join("; "),
        verdict: verdict((!hopf.is_empty()).then_some(all_super)),
    });
    let rows = bif["results"].as_array().cloned().unwrap_or_default();
    let oscillating =
        |r: &Value| r["settled"] == true && r["at_rest"] == false && r["direction"] == "up";
    let angles: Vec<f64> = {
        let mut a: Vec<f64> = rows.iter().map(|r| f(&r["preset_angle_deg"])).collect();
        a.sort_by(f64::total_cmp);
        a.dedup();
        a
    };
    let amp = |r: &Value| f(&r["measures"]["alpha"]["amplitude"]);
    // A point's error bar: its amplitude's whole uncertainty (NaN: none).
    let bar = |r: &Value| f(&r["amplitude_uncertainty"]);
    // Steps between neighbours that their error bars decide (the change
    // exceeds both bars added), and all steps.
    let count = |d: &mut (usize, usize), a: (f64, f64), b: (f64, f64)| {
        d.1 += 1;
        if (b.0 - a.0).abs() > a.1 + b.1 {
            d.0 += 1;
        }
    };
    let mut decided = (0usize, 0usize);
    let mut grows_with_v = true;
    for &a in &angles {
        let mut pts: Vec<(f64, f64, f64)> = rows
            .iter()
            .filter(|r| oscillating(r) && f(&r["preset_angle_deg"]) == a)
            .map(|r| (f(&r["reduced_velocity"]), amp(r), bar(r)))
            .collect();
        pts.sort_by(|p, q| p.0.total_cmp(&q.0));
        grows_with_v &= pts.windows(2).all(|w| w[1].1 > w[0].1);
        for w in pts.windows(2) {
            count(&mut decided, (w[0].1, w[0].2), (w[1].1, w[1].2));
        }
    }
    let growth_decided = decided;
    claims.push(Claim {
        claim: "LCO amplitudes (h, alpha, Cl, Cm) grow with V".into(),
        ours: format!(
            "pitch amplitude increases with V on every settled up branch: {grows_with_v}; {}",
            bars_decide(growth_decided)
        ),
        verdict: verdict((!rows.is_empty()).then_some(grows_with_v)),
    });
    decided = (0, 0);
    let mut shrink_checks = 0;
    let mut shrink_ok = true;
    let speeds: Vec<f64> = {
        let mut v: Vec<f64> = rows.iter().map(|r| f(&r["reduced_velocity"])).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    for &v in &speeds {
        let at: Vec<(f64, f64)> = angles
            .iter()
            .filter_map(|&a| {
                rows.iter()
                    .find(|r| {
                        oscillating(r)
                            && f(&r["preset_angle_deg"]) == a
                            && (f(&r["reduced_velocity"]) - v).abs() < 1e-9
                    })
                    .map(|r| (amp(r), bar(r)))
            })
            .collect();
        if at.len() == angles.len() && at.len() >= 2 {
            shrink_checks += 1;
            shrink_ok &= at.windows(2).all(|w| w[1].0 < w[0].0);
            for w in at.windows(2) {
                count(&mut decided, w[0], w[1]);
            }
        }
    }
    claims.push(Claim {
        claim: "LCO amplitudes shrink as alpha0 grows".into(),
        ours: format!(
            "checked at {shrink_checks} speeds where every angle oscillates: {}; {}",
            if shrink_ok {
                "amplitude falls with alpha0 at each"
            } else {
                "not at every speed"
            },
            bars_decide(decided)
        ),
        verdict: verdict((shrink_checks > 0).then_some(shrink_ok)),
    });
    static_claims(&rows, &angles, &speeds, &hopf, vf, claims);
}

/// The claims on the static positions of Figs. 11-12: they grow with the
/// preset angle and with V, and peak at the flutter speed.
pub(super) fn static_claims(
    rows: &[Value],
    angles: &[f64],
    speeds: &[f64],
    hopf: &[Value],
    vf: &dyn Fn(f64) -> Option<f64>,
    claims: &mut Vec<Claim>,
) {
    // Static positions: grow with alpha0 (at the lowest speed) and with V (at rest).
    let mean_alpha = |r: &Value| f(&r["measures"]["alpha"]["mean"]);
    let low = speeds.first().copied().unwrap_or(f64::NAN);
    let at_low: Vec<f64> = angles
        .iter()
        .filter_map(|&a| {
            rows.iter()
                .find(|r| {
                    r["direction"] == "up"
                        && f(&r["preset_angle_deg"]) == a
                        && f(&r["reduced_velocity"]) == low
                })
                .map(mean_alpha)
        })
        .collect();
    let grows_alpha0 = at_low.len() >= 2 && at_low.windows(2).all(|w| w[1] > w[0]);
    let top = angles.last().copied().unwrap_or(0.0);
    let mut rest_means: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| {
            r["direction"] == "up" && f(&r["preset_angle_deg"]) == top && r["at_rest"] == true
        })
        .map(|r| (f(&r["reduced_velocity"]), mean_alpha(r)))
        .collect();
    rest_means.sort_by(|p, q| p.0.total_cmp(&q.0));
    let grows_v = rest_means.len() >= 2 && rest_means.windows(2).all(|w| w[1].1 > w[0].1);
    claims.push(Claim {
        claim: "static positions grow with V and alpha0".into(),
        ours: format!(
            "mean pitch at V = {low}: {}; at {top} deg below flutter it grows with V: {grows_v}",
            at_low
                .iter()
                .map(|m| format!("{m:.2e}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        verdict: verdict((!rows.is_empty() && top != 0.0).then_some(grows_alpha0 && grows_v)),
    });
    let mut all_means: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| {
            r["direction"] == "up" && f(&r["preset_angle_deg"]) == top && r["settled"] == true
        })
        .map(|r| (f(&r["reduced_velocity"]), mean_alpha(r)))
        .collect();
    all_means.sort_by(|p, q| p.0.total_cmp(&q.0));
    let peak_v = all_means
        .iter()
        .fold((f64::NAN, f64::NEG_INFINITY), |b, p| {
            if p.1 > b.1 { *p } else { b }
        })
        .0;
    let vf_top = hopf
        .iter()
        .find(|h| f(&h["preset_angle_deg"]) == top)
        .map(|h| f(&h["flutter_speed_search"]))
        .filter(|v| v.is_finite())
        .or_else(|| vf(top));
    claims.push(Claim {
        claim: "static positions peak at V_F".into(),
        ours: format!(
            "at {top} deg the mean pitch peaks at V = {peak_v:.3} (V_F = {})",
            vf_top.map(|v| format!("{v:.3}")).unwrap_or("n/a".into())
        ),
        verdict: verdict(
            vf_top
                .filter(|_| peak_v.is_finite())
                .map(|v| (peak_v - v).abs() <= 0.03),
        ),
    });
}

/// The claims of Figs. 13-14: the limit cycles in detail.
pub(super) fn lco_claims(out: &Path, claims: &mut Vec<Claim>) {
    // LCOs in detail.
    let harmonic = |lco: &Value, quantity: &str| -> Option<bool> {
        let w = f(&lco["frequency"]);
        let peaks = lco["spectral_peaks"].as_array()?;
        let strongest = peaks
            .iter()
            .filter(|p| p["quantity"] == quantity)
            .map(|p| f(&p["amplitude"]))
            .fold(0.0, f64::max);
        Some(
            peaks
                .iter()
                .filter(|p| p["quantity"] == quantity && f(&p["amplitude"]) > 0.05 * strongest)
                .all(|p| {
                    let r = f(&p["frequency"]) / w;
                    (r - r.round()).abs() < 0.05
                }),
        )
    };
    // The pitch amplitude with its error bar: `0.408 +- 0.012 rad` (the
    // bar's reliability said).
    let with_bar = |lco: &Value| -> String {
        let a = f(&lco["amplitude"]["alpha"]);
        match lco["amplitude_uncertainty"].as_f64() {
            Some(u) => format!(
                "{a:.3} +- {u:.3} rad{}",
                if lco["amplitude_error_reliable"] == true {
                    ""
                } else {
                    " (the discretisation part not a reliable estimate)"
                }
            ),
            None => format!("{a:.3} rad (no error bar)"),
        }
    };
    let l13 = stage_json(out, "fig13", "lco.json");
    let one =
        l13["settled"] == true && l13["at_rest"] == false && harmonic(&l13, "alpha") == Some(true);
    claims.push(Claim {
        claim: "alpha0 = 4 deg, V = 2.21: periodic one-frequency limit cycle".into(),
        ours: format!(
            "settled {}, w = {:.4} w_alpha, pitch amplitude {}, spectral peaks at multiples of w only: {}",
            l13["settled"], f(&l13["frequency"]), with_bar(&l13), harmonic(&l13, "alpha").map(|b| b.to_string()).unwrap_or("n/a".into())
        ),
        verdict: verdict((!l13.is_null()).then_some(one)),
    });
    let l14 = stage_json(out, "fig14", "lco.json");
    let two = harmonic(&l14, "cm").map(|h| !h);
    claims.push(Claim {
        claim:
            "alpha0 = 4 deg, V = 2.90: a two-frequency response (secondary Hopf), clearest in Cm"
                .into(),
        ours: format!(
            "{}: w = {:.4} w_alpha, pitch amplitude {}; Cm peaks: {} (the same with the full \
             wake over 100 cycles at 20 and 40 elements and dtau 1 and 0.5: see docs/nonlinear.md)",
            l14["character"].as_str().unwrap_or("character n/a"),
            f(&l14["frequency"]),
            with_bar(&l14),
            l14["spectral_peaks"]
                .as_array()
                .map(|p| p
                    .iter()
                    .filter(|p| p["quantity"] == "cm")
                    .take(4)
                    .map(|p| format!("{:.3}", f(&p["frequency"])))
                    .collect::<Vec<_>>()
                    .join(", "))
                .unwrap_or_default()
        ),
        verdict: verdict(two),
    });
}

/// What the points' error bars decide of a trend: `(decided, steps)`,
/// the steps between neighbours whose change exceeds both bars added.
fn bars_decide((decided, steps): (usize, usize)) -> String {
    if steps == 0 {
        return "no steps to check against the error bars".into();
    }
    if decided == steps {
        format!("every step ({steps}) exceeds the points' error bars")
    } else {
        format!(
            "{decided} of {steps} steps exceed the points' error bars; the bars cannot decide the \
             other {} alone (neighbouring points share most of their discretisation error, so \
             the trend as computed is the better guide there)",
            steps - decided
        )
    }
}
