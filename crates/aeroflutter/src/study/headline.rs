//! The numbers a study's table shows for each analysis, picked from the
//! analysis's document.

use super::spec::Analysis;
use serde_json::{Map, Value};

fn copy(out: &mut Map<String, Value>, from: &Value, keys: &[&str]) {
    for k in keys {
        out.insert(
            (*k).to_string(),
            from.get(*k).cloned().unwrap_or(Value::Null),
        );
    }
}

const ERROR_BAR: [&str; 7] = [
    "extrapolated_flutter_speed",
    "estimated_error",
    "observed_order",
    "converged",
    "elements_needed",
    "reference_order",
    "error_estimate_kind",
];

/// A cycle's error-bar columns, after its pitch amplitude.
const LCO_ERROR_BAR: [&str; 6] = [
    "amplitude_uncertainty",
    "amplitude_error_discretisation",
    "frequency_error_discretisation",
    "frequency_uncertainty",
    "error_estimate_reliable",
    "amplitude_error",
];

/// The order of the headline columns of `analysis` in `results.csv`:
/// the answer first, then its error bar, the comparisons and the envelope
/// (columns not listed, such as a damping sweep's `damping_at_V`, follow
/// in the order found).
pub fn headline_order(analysis: Analysis) -> Vec<&'static str> {
    let with_error_bar =
        |answer: &[&'static str], rest: &[&'static str]| [answer, &ERROR_BAR[..], rest].concat();
    match analysis {
        Analysis::Theodorsen => vec![
            "flutter_speed",
            "reduced_frequency",
            "flutter_frequency",
            "pk_flutter_speed",
        ],
        Analysis::Stability => with_error_bar(
            &["flutter_speed", "flutter_frequency"],
            &[
                "theodorsen_flutter_speed",
                "equilibrium_angle_deg",
                "equilibrium_lesp",
                "attached_flow_valid",
            ],
        ),
        Analysis::Flutter => with_error_bar(
            &["method", "flutter_speed", "flutter_frequency"],
            &[
                "eigen_flutter_speed",
                "theodorsen_flutter_speed",
                "equilibrium_lesp",
                "attached_flow_valid",
                "far_wake",
            ],
        ),
        Analysis::Damping => vec!["damping", "frequency", "far_wake"],
        Analysis::Lco => [
            &["settled", "character", "frequency", "amplitude_alpha"][..],
            &LCO_ERROR_BAR,
            &[
                "far_wake_amplitude_change",
                "far_wake",
                "load_spikes",
                "amplitude_h_over_b",
                "amplitude_h",
                "amplitude_cl",
                "amplitude_cm",
                "mean_alpha",
                "lesp_max",
                "attached_flow_valid",
            ][..],
            &HARVEST,
        ]
        .concat(),
        Analysis::Simulate => [
            &[
                "status",
                "trend",
                "ratio",
                "amplitude_alpha",
                "mean_alpha",
                "final_alpha",
                "lesp_max",
                "attached_flow_valid",
                "leading_edge_shedding_steps",
                "load_spikes",
                "far_wake",
            ][..],
            &HARVEST,
        ]
        .concat(),
    }
}

/// The headline numbers of `analysis` from its document `doc`: flutter
/// speeds and frequencies with their error bars (and Theodorsen's flutter
/// speed beside them), damping, amplitudes.
pub fn headline(analysis: Analysis, doc: &Value) -> Map<String, Value> {
    let mut out = Map::new();
    let theodorsen = |out: &mut Map<String, Value>| {
        out.insert(
            "theodorsen_flutter_speed".into(),
            doc["theodorsen"]["flutter_speed"].clone(),
        );
    };
    match analysis {
        Analysis::Theodorsen => {
            copy(
                &mut out,
                &doc["vg"],
                &["flutter_speed", "reduced_frequency", "flutter_frequency"],
            );
            out.insert(
                "pk_flutter_speed".into(),
                doc["pk"]["flutter_speed"].clone(),
            );
        }
        Analysis::Stability => {
            let r = &doc["results"][0];
            copy(&mut out, r, &["flutter_speed", "flutter_frequency"]);
            copy(&mut out, r, &ERROR_BAR);
            copy(
                &mut out,
                r,
                &[
                    "equilibrium_angle_deg",
                    "equilibrium_lesp",
                    "attached_flow_valid",
                ],
            );
            theodorsen(&mut out);
        }
        Analysis::Flutter => {
            let results = doc["results"].as_array().cloned().unwrap_or_default();
            let of = |m: &str| results.iter().find(|r| r["method"] == m).cloned();
            let main = of("time").or_else(|| of("eigen")).unwrap_or(Value::Null);
            copy(
                &mut out,
                &main,
                &["method", "flutter_speed", "flutter_frequency"],
            );
            copy(&mut out, &main, &ERROR_BAR);
            copy(
                &mut out,
                &main,
                &["equilibrium_lesp", "attached_flow_valid"],
            );
            if let (Some(_), Some(e)) = (of("time"), of("eigen")) {
                out.insert("eigen_flutter_speed".into(), e["flutter_speed"].clone());
            }
            far_wake_rule(&mut out, doc);
            theodorsen(&mut out);
        }
        Analysis::Damping => {
            let results = doc["results"].as_array().cloned().unwrap_or_default();
            if results.len() == 1 {
                copy(&mut out, &results[0], &["damping", "frequency"]);
            } else {
                for r in &results {
                    let v = r["reduced_velocity"].as_f64().unwrap_or(f64::NAN);
                    out.insert(format!("damping_at_{v}"), r["damping"].clone());
                    out.insert(format!("frequency_at_{v}"), r["frequency"].clone());
                }
            }
            far_wake_rule(&mut out, doc);
        }
        Analysis::Lco => {
            copy(&mut out, doc, &["settled", "character", "frequency"]);
            for q in ["h", "alpha", "cl", "cm"] {
                out.insert(format!("amplitude_{q}"), doc["amplitude"][q].clone());
            }
            if let Some(h) = doc["amplitude"].get("h_over_b") {
                out.insert("amplitude_h_over_b".into(), h.clone());
            }
            out.insert("mean_alpha".into(), doc["mean"]["alpha"].clone());
            copy(&mut out, doc, &LCO_ERROR_BAR);
            copy(&mut out, doc, &["load_spikes"]);
            if let Some(w) = doc["error_bar"].get("far_wake").filter(|w| !w.is_null()) {
                out.insert(
                    "far_wake_amplitude_change".into(),
                    w["amplitude_change"].clone(),
                );
            }
            copy(&mut out, doc, &["lesp_max", "attached_flow_valid"]);
            far_wake_rule(&mut out, doc);
            harvest(&mut out, doc);
        }
        Analysis::Simulate => {
            copy(&mut out, doc, &["status"]);
            out.insert("trend".into(), doc["response"]["trend"].clone());
            out.insert("ratio".into(), doc["response"]["ratio"].clone());
            out.insert("amplitude_alpha".into(), doc["amplitude"]["alpha"].clone());
            out.insert("mean_alpha".into(), doc["mean"]["alpha"].clone());
            out.insert("final_alpha".into(), doc["final"]["alpha"].clone());
            copy(
                &mut out,
                doc,
                &[
                    "lesp_max",
                    "attached_flow_valid",
                    "leading_edge_shedding_steps",
                    "load_spikes",
                ],
            );
            far_wake_rule(&mut out, doc);
            harvest(&mut out, doc);
        }
    }
    out
}

/// The far-wake rule of a time-domain document (`"amalgamate"`, `"free"`,
/// `"none"`; `null` where it has none, as the eigen method's).
fn far_wake_rule(out: &mut Map<String, Value>, doc: &Value) {
    out.insert("far_wake".into(), doc["far_wake"]["rule"].clone());
}

/// The harvester's headline numbers.
const HARVEST: [&str; 3] = ["mean_power", "voltage_amplitude", "mean_power_w"];

/// The harvester's [`HARVEST`] numbers of a document that has one
/// (`lco.json`, `summary.json`).
fn harvest(out: &mut Map<String, Value>, doc: &Value) {
    let h = &doc["harvester"];
    if h.is_object() {
        for k in HARVEST {
            out.insert(k.into(), h[k].clone());
        }
    }
}
