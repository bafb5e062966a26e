//! The figures of `study gather`: each headline number against a single
//! varied key (Theodorsen overlaid on flutter speeds), one curve per value
//! of a short second key, and heat maps with contour lines over two keys.

use crate::plot::{self, Panel, Series};
use aeroflutter::study::{Gathered, Plan};
use serde_json::{Map, Value};
use std::path::Path;

/// Numeric headline columns worth a panel (not the keys, not the overlay).
fn numeric_columns(g: &Gathered, keys: &[String]) -> Vec<String> {
    // The flutter point first, its error bar next, the rest after.
    const FIRST: [&str; 5] = [
        "flutter_speed",
        "flutter_frequency",
        "estimated_error",
        "damping",
        "frequency",
    ];
    let rank = |c: &String| FIRST.iter().position(|f| f == c).unwrap_or(FIRST.len());
    let mut columns: Vec<String> = g
        .columns
        .iter()
        .filter(|c| {
            !keys.contains(c)
                && ![
                    "index",
                    "status",
                    "theodorsen_flutter_speed",
                    "converged",
                    "settled",
                    "extrapolated_flutter_speed",
                    // Orders of levels that have converged to round-off
                    // read anything: in the table, not worth a panel.
                    "observed_order",
                    "reference_order",
                ]
                .contains(&c.as_str())
                && g.rows
                    .iter()
                    .any(|r| r.get(*c).and_then(Value::as_f64).is_some())
        })
        .cloned()
        .collect();
    columns.sort_by_key(rank);
    columns
}

/// A headline column's label with its unit (the names that carry their
/// unit, `_deg`, `_m_s`, keep it).
fn with_unit(column: &str) -> String {
    let unit = match column {
        "flutter_speed" | "extrapolated_flutter_speed" | "theodorsen_flutter_speed" => {
            " [V = U / (b w_alpha)]"
        }
        "flutter_frequency" | "frequency" | "reduced_frequency" => " [w / w_alpha]",
        "estimated_error" => " [relative]",
        "damping" => " [damping ratio zeta]",
        "observed_order" | "reference_order" => " [order in the elements]",
        "elements_needed" => " [elements]",
        "equilibrium_lesp" => " [LESP A0]",
        c if c.ends_with("_deg") || c.ends_with("_m_s") || c.ends_with("_hz") => "",
        c if c.ends_with("h_over_b") => " [semichords b]",
        "amplitude_h" => " [element lengths]",
        "amplitude_alpha" | "mean_alpha" => " [rad]",
        "amplitude_cl" | "amplitude_cm" => " [coefficient]",
        "lesp_max" => " [LESP A0]",
        _ => "",
    };
    format!("{column}{unit}")
}

fn num(r: &Map<String, Value>, k: &str) -> f64 {
    r.get(k).and_then(Value::as_f64).unwrap_or(f64::NAN)
}

fn distinct(g: &Gathered, k: &str) -> Vec<f64> {
    let mut v: Vec<f64> = g
        .rows
        .iter()
        .map(|r| num(r, k))
        .filter(|x| x.is_finite())
        .collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// Draws the figures for the gathered table into `dir`.
pub fn draw(dir: &Path, plan: &Plan, g: &Gathered) -> anyhow::Result<()> {
    let keys = plan.keys();
    let columns = numeric_columns(g, &keys);
    if columns.is_empty() {
        return Ok(());
    }
    let analysis = plan.analysis().name();
    let done = |r: &&Map<String, Value>| r.get("status").and_then(Value::as_str) == Some("done");
    match keys.as_slice() {
        [x] => lines(dir, analysis, g, x, None, &columns, done),
        [a, b] => {
            // Curves against the key with more values, one per value of the
            // other when it has few.
            let (na, nb) = (distinct(g, a).len(), distinct(g, b).len());
            let (x, by) = if na >= nb { (a, b) } else { (b, a) };
            if distinct(g, by).len() <= 8 {
                lines(dir, analysis, g, x, Some(by), &columns, done)?;
            }
            for c in columns.iter().take(4) {
                heat(dir, analysis, g, (a, b), c)?;
            }
            // The speed extrapolated in the elements, beside the computed one.
            if g.rows.iter().any(|r| {
                r.get("extrapolated_flutter_speed")
                    .and_then(Value::as_f64)
                    .is_some()
            }) {
                heat(dir, analysis, g, (a, b), "extrapolated_flutter_speed")?;
            }
            Ok(())
        }
        _ => Ok(()),
    }
}

fn lines(
    dir: &Path,
    analysis: &str,
    g: &Gathered,
    x: &str,
    by: Option<&String>,
    columns: &[String],
    done: impl Fn(&&Map<String, Value>) -> bool,
) -> anyhow::Result<()> {
    let groups: Vec<Option<f64>> = match by {
        Some(b) => distinct(g, b).into_iter().map(Some).collect(),
        None => vec![None],
    };
    let in_group = |r: &&Map<String, Value>, grp: &Option<f64>| match (by, grp) {
        (Some(b), Some(v)) => num(r, b) == *v,
        _ => true,
    };
    let curve = |grp: &Option<f64>, y: &str| -> Vec<(f64, f64)> {
        let mut pts: Vec<(f64, f64)> = g
            .rows
            .iter()
            .filter(&done)
            .filter(|r| in_group(r, grp))
            .map(|r| (num(r, x), num(r, y)))
            .filter(|p| p.1.is_finite())
            .collect();
        pts.sort_by(|p, q| p.0.total_cmp(&q.0));
        pts
    };
    let label = |what: &str, grp: &Option<f64>| match (by, grp) {
        (Some(b), Some(v)) => format!("{what}, {b} = {v}"),
        _ => what.to_string(),
    };
    let mut panels = Vec::new();
    for c in columns.iter().take(6) {
        let mut series: Vec<Series> = groups
            .iter()
            .map(|grp| Series {
                label: label(c, grp),
                points: curve(grp, c),
                style: crate::plot::Style::Line,
            })
            .collect();
        if c == "flutter_speed" {
            for grp in &groups {
                let points = curve(grp, "extrapolated_flutter_speed");
                if !points.is_empty() {
                    series.push(Series {
                        label: label("extrapolated in the elements", grp),
                        points,
                        style: crate::plot::Style::Line,
                    });
                }
            }
            // Theodorsen's flutter speed of each section (it does not
            // depend on the preset angle: one curve when only that varies
            // between the groups).
            let mut seen: Vec<Vec<(f64, f64)>> = Vec::new();
            for grp in &groups {
                let points = curve(grp, "theodorsen_flutter_speed");
                if !points.is_empty() && !seen.contains(&points) {
                    seen.push(points.clone());
                    series.push(Series {
                        label: label("Theodorsen (V-g)", grp),
                        points,
                        style: crate::plot::Style::Dashed,
                    });
                }
            }
        }
        panels.push(Panel {
            x_label: x.to_string(),
            y_label: with_unit(c),
            series,
            legend_right: false,
        });
    }
    plot::curves(
        &dir.join("study.png"),
        &format!("Study ({analysis}): headline numbers against {x}"),
        &panels,
    )
}

fn heat(
    dir: &Path,
    analysis: &str,
    g: &Gathered,
    (a, b): (&str, &str),
    c: &str,
) -> anyhow::Result<()> {
    let (xs, ys) = (distinct(g, a), distinct(g, b));
    let mut z = vec![vec![f64::NAN; xs.len()]; ys.len()];
    // Cells whose flutter speed is flagged unconverged (estimated error
    // above flutter.error_tolerance).
    let mut marked = vec![vec![false; xs.len()]; ys.len()];
    for r in &g.rows {
        let (i, j) = (
            xs.iter().position(|v| *v == num(r, a)),
            ys.iter().position(|v| *v == num(r, b)),
        );
        if let (Some(i), Some(j)) = (i, j) {
            z[j][i] = num(r, c);
            marked[j][i] = r.get("converged").and_then(Value::as_bool) == Some(false);
        }
    }
    plot::heatmap(
        &dir.join(format!("heatmap_{c}.png")),
        &format!("Study ({analysis}): {c} over {a} and {b}"),
        (a, b, c),
        &xs,
        &ys,
        &z,
        6,
        (
            &marked,
            "not converged: estimated discretisation error above flutter.error_tolerance",
        ),
    )
}
