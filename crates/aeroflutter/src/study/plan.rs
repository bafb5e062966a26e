//! The points of a study: the full factorial of its grid (and its zipped
//! keys), each checked against the case schema before anything runs.

use super::spec::{Analysis, StudySpec};
use crate::config::{self, InputError, Resolved};

/// One point: its index, its overrides (grid and zip values) and the hash
/// of what it runs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanPoint {
    /// Index, from 0.
    pub index: usize,
    /// Dotted keys and values of this point.
    pub overrides: Vec<(String, toml::Value)>,
    /// Hash of the analysis, its options and the resolved case.
    pub hash: String,
}

/// A planned study.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Plan {
    /// The study as parsed.
    pub spec: StudySpec,
    /// The base case with the study's `[set]` applied (TOML, the keys as
    /// given: each point fills in its own defaults).
    pub base_case: String,
    /// The points, in index order.
    pub points: Vec<PlanPoint>,
    /// Hash of the whole study (spec and base case).
    pub study_hash: String,
}

impl Plan {
    /// The varied keys, grid then zip.
    pub fn keys(&self) -> Vec<String> {
        self.spec
            .grid
            .iter()
            .chain(&self.spec.zip)
            .map(|(k, _)| k.clone())
            .collect()
    }

    /// The resolved case of point `index`.
    pub fn resolved(&self, index: usize) -> Result<Resolved, InputError> {
        let p = self
            .points
            .get(index)
            .ok_or_else(|| format!("point {index}: the plan has {} points", self.points.len()))?;
        config::resolve(Some((&self.base_case, "plan.json")), &[], &p.overrides)
    }

    /// The analysis.
    pub fn analysis(&self) -> Analysis {
        self.spec.analysis
    }
}

/// The hash of a point: its analysis, the analysis's options and its
/// resolved case.
fn point_hash(spec: &StudySpec, resolved: &Resolved) -> String {
    crate::jobs::key(&(spec.analysis.name(), &spec.options, &resolved.file))
}

fn describe(overrides: &[(String, toml::Value)]) -> String {
    overrides
        .iter()
        .map(|(k, v)| format!("{k} = {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn check_options(spec: &StudySpec) -> Vec<String> {
    let mut problems = Vec::new();
    let o = &spec.options;
    let positive_list = |k: &str, problems: &mut Vec<String>| {
        if let Some(v) = o.get(k) {
            let ok = v.as_array().is_some_and(|a| {
                !a.is_empty()
                    && a.iter().all(|x| {
                        x.as_float()
                            .or(x.as_integer().map(|i| i as f64))
                            .is_some_and(|f| f.is_finite() && f > 0.0)
                    })
            });
            if !ok {
                problems.push(format!(
                    "study.{k} = {v}: expected a list of reduced velocities > 0"
                ));
            }
        }
    };
    positive_list("speeds", &mut problems);
    if let Some(v) = o.get("method")
        && !matches!(v.as_str(), Some("time" | "eigen" | "both"))
    {
        problems.push(format!(
            "study.method = {v}: must be \"time\", \"eigen\" or \"both\""
        ));
    }
    for k in ["levels", "convergence_levels"] {
        if let Some(v) = o.get(k)
            && !matches!(v.as_integer(), Some(2 | 3))
        {
            problems.push(format!("study.{k} = {v}: must be 2 or 3"));
        }
    }
    for k in ["wake_length", "hold_semichords"] {
        if let Some(v) = o.get(k)
            && !v
                .as_float()
                .or(v.as_integer().map(|i| i as f64))
                .is_some_and(|f| f.is_finite() && f >= 0.0)
        {
            problems.push(format!("study.{k} = {v}: must be a number >= 0"));
        }
    }
    if let Some(v) = o.get("figures")
        && v.as_bool().is_none()
    {
        problems.push(format!("study.figures = {v}: must be true or false"));
    }
    problems
}

/// Plans `spec` over the base case (`base`: the text of its case file and
/// the name to report it by; `None`: Table 1): every point is resolved
/// and checked; problems name the point and the key.
pub fn plan(spec: StudySpec, base: Option<(&str, &str)>) -> Result<Plan, InputError> {
    let mut problems = check_options(&spec);
    let resolved_base = config::resolve(base, &[], &spec.set).map_err(|e| {
        InputError(
            e.0.iter()
                .map(|p| format!("[set] / base case: {p}"))
                .collect(),
        )
    })?;
    // The keys as given, so that each point's defaults follow its own
    // keys (shedding's core follows a point's elements, a point that
    // switches shedding on gets shedding's defaults), as `--set` would.
    let base_case = toml::to_string(&resolved_base.given)
        .map_err(|e| format!("base case: cannot be written back as TOML: {e}"))?;
    // The full factorial, the last grid key fastest, the zipped keys as
    // one factor after the grid.
    let mut factors: Vec<Vec<Vec<(String, toml::Value)>>> = spec
        .grid
        .iter()
        .map(|(k, vals)| vals.iter().map(|v| vec![(k.clone(), v.clone())]).collect())
        .collect();
    if let Some((_, first)) = spec.zip.first() {
        factors.push(
            (0..first.len())
                .map(|i| {
                    spec.zip
                        .iter()
                        .map(|(k, vals)| (k.clone(), vals[i].clone()))
                        .collect()
                })
                .collect(),
        );
    }
    let total: usize = factors.iter().map(std::vec::Vec::len).product();
    if total > 1_000_000 {
        return Err(format!("the grid has {total} points; at most 1000000").into());
    }
    let mut points = Vec::with_capacity(total);
    // Each problem once, with the first point that shows it.
    let mut seen: Vec<(String, usize, usize)> = Vec::new();
    for index in 0..total {
        let mut rest = index;
        let mut overrides = Vec::new();
        for f in factors.iter().rev() {
            overrides.splice(0..0, f[rest % f.len()].iter().cloned());
            rest /= f.len();
        }
        match config::resolve(Some((&base_case, "base case")), &[], &overrides) {
            Ok(r) => {
                let hash = point_hash(&spec, &r);
                points.push(PlanPoint {
                    index,
                    overrides,
                    hash,
                });
            }
            Err(InputError(ps)) => {
                for p in ps {
                    match seen.iter_mut().find(|(m, _, _)| *m == p) {
                        Some(s) => s.2 += 1,
                        None => seen.push((p, index, 1)),
                    }
                }
                points.push(PlanPoint {
                    index,
                    overrides,
                    hash: String::new(),
                });
            }
        }
    }
    for (message, first, count) in &seen {
        let more = if *count > 1 {
            format!(
                " and {} more point{}",
                count - 1,
                if *count > 2 { "s" } else { "" }
            )
        } else {
            String::new()
        };
        problems.push(format!(
            "point {first} ({}){more}: {message}",
            describe(&points[*first].overrides)
        ));
    }
    if !problems.is_empty() {
        return Err(InputError(problems));
    }
    let study_hash = crate::jobs::key(&(&spec, &base_case));
    Ok(Plan {
        spec,
        base_case,
        points,
        study_hash,
    })
}

/// Reads and plans the study file at `path` (its `study.case` relative to
/// it): the plan and the study's text.
pub fn plan_file(path: &std::path::Path) -> Result<(Plan, String), InputError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read study file {}: {e}", path.display()))?;
    let spec = super::spec::parse_spec(&text, &path.display().to_string())?;
    let base = match &spec.case {
        Some(c) => {
            let p = path.parent().unwrap_or(std::path::Path::new(".")).join(c);
            let t = std::fs::read_to_string(&p)
                .map_err(|e| format!("study.case = \"{c}\": cannot read {}: {e}", p.display()))?;
            Some((t, p.display().to_string()))
        }
        None => None,
    };
    let plan = plan(spec, base.as_ref().map(|(t, n)| (t.as_str(), n.as_str())))?;
    Ok((plan, text))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each point fills in its own defaults: with shedding set for the
    /// study, the core follows each point's elements (0.065 chord), and a
    /// point that switches shedding on gets shedding's core.
    #[test]
    fn points_fill_in_their_own_defaults() {
        let cores = |rest: &str| -> Vec<f64> {
            let text = format!("[study]\nanalysis = \"simulate\"\n{rest}");
            let p = plan(crate::study::parse_spec(&text, "s.toml").unwrap(), None).unwrap();
            (0..p.points.len())
                .map(|i| p.resolved(i).unwrap().case.aero.core.radius)
                .collect()
        };
        assert_eq!(
            cores("[set]\naero.leading_edge = \"lesp\"\n[grid]\naero.elements = [20, 40]\n"),
            [1.3, 2.6]
        );
        assert_eq!(
            cores("[grid]\naero.leading_edge = [\"attached\", \"lesp\"]\n"),
            [0.05, 1.3]
        );
    }
}
