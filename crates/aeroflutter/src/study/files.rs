//! A study directory: `plan.json` and `study.toml` (its echo),
//! `points/<index>/result.json` (or `error.json`), `results.csv` and
//! `results.json`. Every write is atomic (a temporary name, then a
//! rename), so a file under its final name is always whole.

use super::headline::headline;
use super::plan::Plan;
use crate::config::InputError;
use serde_json::{Map, Value, json};
use std::path::{Path, PathBuf};

/// Writes `bytes` to `path` atomically (the parent directories created):
/// a temporary file, written and synced to disk, then renamed, so a file
/// under its final name is whole even after a crash.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(
        ".{name}.{}.{:?}.tmp",
        std::process::id(),
        std::thread::current().id()
    ));
    let written = (|| {
        use std::io::Write;
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()
    })();
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, path)
}

/// `DIR/points/<index>`.
pub fn point_dir(dir: &Path, index: usize) -> PathBuf {
    dir.join("points").join(index.to_string())
}

/// `DIR/points/<index>/result.json`.
pub fn result_path(dir: &Path, index: usize) -> PathBuf {
    point_dir(dir, index).join("result.json")
}

/// `DIR/points/<index>/error.json`.
pub fn error_path(dir: &Path, index: usize) -> PathBuf {
    point_dir(dir, index).join("error.json")
}

/// Writes `plan.json` and `study.toml` (the study's text) into `dir`. A
/// directory that holds the plan of a different study is refused (exit 2,
/// nothing overwritten); the same study again changes nothing.
pub fn write_plan(dir: &Path, plan: &Plan, study_text: &str) -> Result<bool, InputError> {
    let path = dir.join("plan.json");
    if path.exists() {
        let old = read_plan(dir)?;
        if old.study_hash != plan.study_hash {
            return Err(format!(
                "{}: this directory holds the plan of a different study (hash {} against {}); \
                 plan into a new directory, or delete this one",
                dir.display(),
                old.study_hash,
                plan.study_hash
            )
            .into());
        }
        return Ok(false);
    }
    let io = |e: std::io::Error| InputError::from(format!("{}: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(io)?;
    let text = serde_json::to_string_pretty(&plan_json(plan)).map_err(|e| e.to_string())?;
    write_atomic(&dir.join("study.toml"), study_text.as_bytes()).map_err(io)?;
    write_atomic(&path, text.as_bytes()).map_err(io)?;
    Ok(true)
}

/// `plan.json`: the plan, and per point its index, overrides and hash in a
/// form any tool can read.
fn plan_json(plan: &Plan) -> Value {
    json!({
        "plan": plan,
        "analysis": plan.spec.analysis.name(),
        "keys": plan.keys(),
        "study_hash": plan.study_hash,
        "points": plan.points.iter().map(|p| json!({
            "index": p.index,
            "overrides": overrides_json(&p.overrides),
            "hash": p.hash,
        })).collect::<Vec<_>>(),
    })
}

fn overrides_json(o: &[(String, toml::Value)]) -> Value {
    let mut m = Map::new();
    for (k, v) in o {
        m.insert(k.clone(), serde_json::to_value(v).unwrap_or(Value::Null));
    }
    Value::Object(m)
}

/// Reads `DIR/plan.json`.
pub fn read_plan(dir: &Path) -> Result<Plan, InputError> {
    let path = dir.join("plan.json");
    let text = std::fs::read_to_string(&path).map_err(|e| {
        format!(
            "{}: cannot read it ({e}); plan the study first (aeroflutter study plan STUDY.toml --out {})",
            path.display(),
            dir.display()
        )
    })?;
    let v: Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: not a plan: {e}", path.display()))?;
    serde_json::from_value(v["plan"].clone())
        .map_err(|e| format!("{}: not a plan: {e}", path.display()).into())
}

/// Writes a point's `result.json` into `point_dir` (the point's directory,
/// or the temporary one it is computed in): its index, hash, overrides,
/// the headline numbers of its analysis document `doc`, and the time it
/// took.
pub fn write_result(
    point_dir: &Path,
    plan: &Plan,
    index: usize,
    doc: &Value,
    wall_time_s: f64,
) -> std::io::Result<()> {
    let p = &plan.points[index];
    let v = json!({
        "index": index,
        "hash": p.hash,
        "analysis": plan.spec.analysis.name(),
        "overrides": overrides_json(&p.overrides),
        "headline": headline(plan.spec.analysis, doc),
        "wall_time_s": wall_time_s,
    });
    write_atomic(
        &point_dir.join("result.json"),
        serde_json::to_string_pretty(&v)
            .unwrap_or_default()
            .as_bytes(),
    )
}

/// Writes a point's `error.json` into `point_dir`: the message and the
/// exit code the analysis would have given (2 bad input, 1 a failure at
/// run time, 130 interrupted).
pub fn write_error(
    point_dir: &Path,
    plan: &Plan,
    index: usize,
    message: &str,
    exit_code: i32,
) -> std::io::Result<()> {
    let p = &plan.points[index];
    let v = json!({
        "index": index,
        "hash": p.hash,
        "overrides": overrides_json(&p.overrides),
        "message": message,
        "exit_code": exit_code,
    });
    write_atomic(
        &point_dir.join("error.json"),
        serde_json::to_string_pretty(&v)
            .unwrap_or_default()
            .as_bytes(),
    )
}

/// Where a point stands.
#[derive(Debug, Clone, PartialEq)]
pub enum PointState {
    /// A result with the plan's hash, and its headline numbers.
    Done(Map<String, Value>),
    /// A result with another hash: it belongs to a different plan.
    Stale(String),
    /// `error.json`: the message and the exit code.
    Failed(String, i64),
    /// Nothing yet.
    Missing,
}

/// The state of point `index`.
pub fn point_state(dir: &Path, plan: &Plan, index: usize) -> PointState {
    let read = |p: PathBuf| -> Option<Value> {
        std::fs::read_to_string(p)
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok())
    };
    if let Some(r) = read(result_path(dir, index)) {
        let hash = r["hash"].as_str().unwrap_or("").to_string();
        if hash == plan.points[index].hash {
            return PointState::Done(r["headline"].as_object().cloned().unwrap_or_default());
        }
        return PointState::Stale(hash);
    }
    if let Some(e) = read(error_path(dir, index)) {
        return PointState::Failed(
            e["message"].as_str().unwrap_or("").to_string(),
            e["exit_code"].as_i64().unwrap_or(1),
        );
    }
    PointState::Missing
}

fn csv_field(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::String(s) if s.contains([',', '"', '\n']) => {
            format!("\"{}\"", s.replace('"', "\"\""))
        }
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// What [`gather`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct Gathered {
    /// The columns of `results.csv`.
    pub columns: Vec<String>,
    /// One row per point, by column name.
    pub rows: Vec<Map<String, Value>>,
    /// Points without a result.
    pub missing: Vec<usize>,
    /// Points that failed, with their messages.
    pub failed: Vec<(usize, String)>,
}

/// Reads every point's result and writes `DIR/results.csv` and
/// `DIR/results.json`: one row per point (`index`, the varied keys,
/// `status`, the headline numbers). Missing and failed points are listed
/// (their rows carry only the keys and the status).
pub fn gather(dir: &Path) -> Result<Gathered, InputError> {
    let plan = read_plan(dir)?;
    let keys = plan.keys();
    let mut columns: Vec<String> = std::iter::once("index".to_string())
        .chain(keys.iter().cloned())
        .chain(std::iter::once("status".to_string()))
        .collect();
    let mut rows = Vec::new();
    let (mut missing, mut failed) = (Vec::new(), Vec::new());
    for p in &plan.points {
        let mut row = Map::new();
        row.insert("index".into(), json!(p.index));
        for (k, v) in &p.overrides {
            row.insert(k.clone(), serde_json::to_value(v).unwrap_or(Value::Null));
        }
        let status = match point_state(dir, &plan, p.index) {
            PointState::Done(h) => {
                for (k, v) in h {
                    if !columns.contains(&k) {
                        columns.push(k.clone());
                    }
                    row.insert(k, v);
                }
                "done"
            }
            PointState::Failed(m, _) => {
                failed.push((p.index, m));
                "failed"
            }
            PointState::Stale(_) | PointState::Missing => {
                missing.push(p.index);
                "missing"
            }
        };
        row.insert("status".into(), json!(status));
        rows.push(row);
    }
    // The headline columns in the analysis's fixed order (the results
    // store them as JSON objects, by name), the unlisted ones after.
    let fixed = 2 + keys.len();
    let order = super::headline_order(plan.spec.analysis);
    let rank = |c: &String| order.iter().position(|o| o == c).unwrap_or(order.len());
    columns[fixed..].sort_by_key(rank);
    let mut csv = columns.join(",");
    csv.push('\n');
    for r in &rows {
        let line: Vec<String> = columns
            .iter()
            .map(|c| csv_field(r.get(c).unwrap_or(&Value::Null)))
            .collect();
        csv.push_str(&line.join(","));
        csv.push('\n');
    }
    let doc = json!({
        "analysis": plan.spec.analysis.name(),
        "keys": keys,
        "columns": columns,
        "results": rows,
        "missing": missing,
        "failed": failed.iter().map(|(i, m)| json!({"index": i, "message": m})).collect::<Vec<_>>(),
    });
    let io = |e: std::io::Error| InputError::from(format!("{}: {e}", dir.display()));
    write_atomic(&dir.join("results.csv"), csv.as_bytes()).map_err(io)?;
    write_atomic(
        &dir.join("results.json"),
        serde_json::to_string_pretty(&doc)
            .unwrap_or_default()
            .as_bytes(),
    )
    .map_err(io)?;
    Ok(Gathered {
        columns,
        rows,
        missing,
        failed,
    })
}
