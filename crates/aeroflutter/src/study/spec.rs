//! `STUDY.toml`: the analysis, the base case, fixed overrides, the grid.

use crate::config::InputError;

/// The analysis every point runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Analysis {
    /// The classical flutter point (V-g, Theodorsen).
    Theodorsen,
    /// The linearised UVLM's flutter point and error bar.
    Stability,
    /// The flutter speed (`study.method`: time, eigen or both).
    Flutter,
    /// Damping and frequency at the case's speed (or `study.speeds`).
    Damping,
    /// One limit cycle.
    Lco,
    /// One time-domain run.
    Simulate,
}

impl Analysis {
    /// Every analysis, by name.
    pub const ALL: [(&'static str, Analysis); 6] = [
        ("theodorsen", Analysis::Theodorsen),
        ("stability", Analysis::Stability),
        ("flutter", Analysis::Flutter),
        ("damping", Analysis::Damping),
        ("lco", Analysis::Lco),
        ("simulate", Analysis::Simulate),
    ];

    /// Its name (the subcommand's).
    pub fn name(self) -> &'static str {
        Analysis::ALL
            .iter()
            .find(|(_, a)| *a == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }

    /// The analysis's document (`flutter.json`, ...).
    pub fn document(self) -> &'static str {
        match self {
            Analysis::Theodorsen => "theodorsen.json",
            Analysis::Stability => "stability.json",
            Analysis::Flutter => "flutter.json",
            Analysis::Damping => "damping.json",
            Analysis::Lco => "lco.json",
            Analysis::Simulate => "summary.json",
        }
    }
}

/// A parsed study.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StudySpec {
    /// The analysis.
    pub analysis: Analysis,
    /// The base case file, relative to the study file (`None`: Table 1).
    pub case: Option<String>,
    /// Options of the analysis: `method` (flutter), `speeds` (damping,
    /// stability), `levels` (stability), `wake_length`, `hold_semichords`
    /// (lco), `figures` (draw each point's figures).
    pub options: toml::Table,
    /// Fixed overrides, dotted keys.
    pub set: Vec<(String, toml::Value)>,
    /// Grid keys and their values (full factorial, in this order; the last
    /// varies fastest).
    pub grid: Vec<(String, Vec<toml::Value>)>,
    /// Keys varied together (one factor of the grid, after the others).
    pub zip: Vec<(String, Vec<toml::Value>)>,
}

/// The options each analysis takes (besides `figures`).
fn options_of(a: Analysis) -> &'static [&'static str] {
    match a {
        Analysis::Theodorsen | Analysis::Simulate => &[],
        Analysis::Stability => &["speeds", "levels"],
        Analysis::Flutter => &["method", "convergence_levels"],
        Analysis::Damping => &["speeds"],
        Analysis::Lco => &["wake_length", "hold_semichords"],
    }
}

/// `"start:stop:step"` (stop included when it falls on the grid, values
/// rounded to 1e-12) or a single number; `what` names it in errors.
pub fn parse_range(what: &str, text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let bad = |why: &str| {
        format!("{what} = \"{text}\": {why}; expected \"start:stop:step\", e.g. \"0.1:1.5:0.1\"")
    };
    let [a, b, h] = parts.as_slice() else {
        return Err(bad("not a range"));
    };
    let (a, b, h): (f64, f64, f64) = match (a.trim().parse(), b.trim().parse(), h.trim().parse()) {
        (Ok(a), Ok(b), Ok(h)) => (a, b, h),
        _ => return Err(bad("not three numbers")),
    };
    if !(a.is_finite() && b.is_finite() && h.is_finite()) {
        return Err(bad("not finite"));
    }
    if h == 0.0 {
        return Err(bad("the step is 0"));
    }
    if (b - a) * h < 0.0 {
        return Err(bad("the step has the wrong sign (it never reaches stop)"));
    }
    let n = crate::numerics::grid_steps(a, b, h);
    if n > 1_000_000 {
        return Err(bad("more than a million values"));
    }
    Ok(crate::numerics::grid_values(a, h, n))
}

/// Dotted keys of a table of sections (`section.key = value` in TOML is a
/// table `section` holding `key`).
fn flatten(
    name: &str,
    table: &toml::Table,
    problems: &mut Vec<String>,
) -> Vec<(String, toml::Value)> {
    let mut out = Vec::new();
    for (section, v) in table {
        match v {
            toml::Value::Table(t) => {
                for (k, v) in t {
                    out.push((format!("{section}.{k}"), v.clone()));
                }
            }
            // A quoted dotted key (`"section.key" = [...]`, valid TOML)
            // names the same key.
            _ if section.matches('.').count() == 1 && section.split('.').all(|p| !p.is_empty()) => {
                out.push((section.clone(), v.clone()));
            }
            _ => problems.push(format!(
                "[{name}] {section}: expected section.key = value (e.g. flow.reduced_velocity)"
            )),
        }
    }
    out
}

fn values(what: &str, v: &toml::Value) -> Result<Vec<toml::Value>, String> {
    match v {
        toml::Value::Array(a) if a.is_empty() => Err(format!("{what}: the list is empty")),
        toml::Value::Array(a) => Ok(a.clone()),
        toml::Value::String(s) if s.contains(':') => Ok(parse_range(what, s)?
            .into_iter()
            .map(toml::Value::Float)
            .collect()),
        _ => Err(format!(
            "{what} = {v}: expected a list of values or a range \"start:stop:step\""
        )),
    }
}

/// `study.analysis` (`None`, with the reason in `problems`, when missing
/// or unknown).
fn analysis_of(study: &toml::Table, problems: &mut Vec<String>) -> Option<Analysis> {
    match study.get("analysis").and_then(|v| v.as_str()) {
        Some(n) => match Analysis::ALL.iter().find(|(a, _)| *a == n) {
            Some((_, a)) => Some(*a),
            None => {
                problems.push(format!(
                    "study.analysis = \"{n}\": must be one of {}",
                    Analysis::ALL
                        .iter()
                        .map(|(n, _)| format!("\"{n}\""))
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
                None
            }
        },
        None => {
            problems.push(
                "study.analysis: missing; one of \"theodorsen\", \"stability\", \"flutter\", \"damping\", \"lco\", \"simulate\""
                    .to_string(),
            );
            None
        }
    }
}

/// Parses the text of a study file (`name` to report it by).
pub fn parse_spec(text: &str, name: &str) -> Result<StudySpec, InputError> {
    let table: toml::Table = text
        .parse()
        .map_err(|e| format!("study file {name} is not valid TOML: {e}"))?;
    let mut problems = Vec::new();
    for k in table.keys() {
        if !["study", "set", "grid", "zip"].contains(&k.as_str()) {
            problems.push(format!(
                "unknown section [{k}] in {name}; the sections are [study], [set], [grid], [zip]"
            ));
        }
    }
    let empty = toml::Table::new();
    let section = |k: &str, problems: &mut Vec<String>| match table.get(k) {
        None => empty.clone(),
        Some(toml::Value::Table(t)) => t.clone(),
        Some(_) => {
            problems.push(format!("{k} must be a section [{k}]"));
            empty.clone()
        }
    };
    let study = section("study", &mut problems);
    let analysis = analysis_of(&study, &mut problems);
    let case = match study.get("case") {
        None => None,
        Some(toml::Value::String(s)) => Some(s.clone()),
        Some(v) => {
            problems.push(format!(
                "study.case = {v}: expected the path of a case file"
            ));
            None
        }
    };
    let mut options = toml::Table::new();
    for (k, v) in &study {
        if k == "analysis" || k == "case" {
            continue;
        }
        let allowed = analysis.map(options_of).unwrap_or(&[]);
        if k == "figures" || allowed.contains(&k.as_str()) {
            options.insert(k.clone(), v.clone());
        } else {
            problems.push(format!(
                "study.{k}: not an option of {}; its options are {}",
                analysis.map(Analysis::name).unwrap_or("this analysis"),
                allowed
                    .iter()
                    .chain(&["figures"])
                    .map(|o| format!("study.{o}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
    }
    let set = flatten("set", &section("set", &mut problems), &mut problems);
    let factor = |name: &str, problems: &mut Vec<String>| {
        let t = section(name, problems);
        flatten(name, &t, problems)
            .into_iter()
            .filter_map(|(k, v)| match values(&format!("{name}.{k}"), &v) {
                Ok(vals) => Some((k, vals)),
                Err(e) => {
                    problems.push(e);
                    None
                }
            })
            .collect::<Vec<_>>()
    };
    let grid = factor("grid", &mut problems);
    let zip = factor("zip", &mut problems);
    if grid.is_empty() && zip.is_empty() && problems.is_empty() {
        problems.push(format!(
            "{name}: the grid is empty; give [grid] keys (section.key = [values] or \"start:stop:step\") or [zip] keys"
        ));
    }
    if let Some((_, first)) = zip.first()
        && let Some((k, v)) = zip.iter().find(|(_, v)| v.len() != first.len())
    {
        problems.push(format!(
            "zip.{k}: {} values, but zip.{} has {}: keys varied together need equally many",
            v.len(),
            zip[0].0,
            first.len()
        ));
    }
    for (k, _) in &grid {
        if zip.iter().any(|(z, _)| z == k) || set.iter().any(|(s, _)| s == k) {
            problems.push(format!(
                "grid.{k}: also given in [set] or [zip]; give each key once"
            ));
        }
    }
    match analysis {
        Some(analysis) if problems.is_empty() => Ok(StudySpec {
            analysis,
            case,
            options,
            set,
            grid,
            zip,
        }),
        _ => Err(InputError(problems)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quoted dotted key names the same key as the bare one, in
    /// `[grid]`, `[zip]` and `[set]`; a quoted key with no section is refused.
    #[test]
    fn quoted_dotted_keys_are_the_bare_ones() {
        let bare = parse_spec(
            "[study]\nanalysis = \"theodorsen\"\n[set]\naero.elements = 10\n[grid]\nsection.frequency_ratio = [0.2, 1.0]\n[zip]\nsection.mass_ratio = [10.0, 20.0]\nsection.radius_of_gyration = [0.4, 0.5]\n",
            "bare.toml",
        )
        .unwrap();
        let quoted = parse_spec(
            "[study]\nanalysis = \"theodorsen\"\n[set]\n\"aero.elements\" = 10\n[grid]\n\"section.frequency_ratio\" = [0.2, 1.0]\n[zip]\n\"section.mass_ratio\" = [10.0, 20.0]\nsection.radius_of_gyration = [0.4, 0.5]\n",
            "quoted.toml",
        )
        .unwrap();
        assert_eq!(bare.set, quoted.set);
        assert_eq!(bare.grid, quoted.grid);
        let names = |z: &[(String, Vec<toml::Value>)]| {
            let mut n: Vec<String> = z.iter().map(|(k, _)| k.clone()).collect();
            n.sort();
            n
        };
        assert_eq!(names(&bare.zip), names(&quoted.zip));
        let e = parse_spec(
            "[study]\nanalysis = \"theodorsen\"\n[grid]\n\"frequency_ratio\" = [0.2]\n",
            "bad.toml",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("expected section.key = value"),
            "{e}"
        );
    }
}
