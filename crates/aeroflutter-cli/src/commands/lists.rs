//! Parsing of value lists on the command line.

/// `"0,2,4"` into numbers; `flag` names the option in errors.
pub fn parse_list(flag: &str, text: &str) -> Result<Vec<f64>, String> {
    let values: Result<Vec<f64>, _> = text.split(',').map(|t| t.trim().parse::<f64>()).collect();
    match values {
        Ok(v) if !v.is_empty() && v.iter().all(|x| x.is_finite()) => Ok(v),
        _ => Err(format!(
            "{flag} {text}: expected comma-separated numbers, e.g. 0,2,4"
        )),
    }
}

/// `"start:stop:step"` (stop included when it falls on the grid) or a
/// comma-separated list.
pub fn parse_range(flag: &str, text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() == 1 {
        return parse_list(flag, text);
    }
    let bad = || {
        format!(
            "{flag} {text}: expected start:stop:step with step > 0 and stop >= start, e.g. 1.9:2.3:0.02"
        )
    };
    let [a, b, h] = parts.as_slice() else {
        return Err(bad());
    };
    let (a, b, h): (f64, f64, f64) = match (a.trim().parse(), b.trim().parse(), h.trim().parse()) {
        (Ok(a), Ok(b), Ok(h)) => (a, b, h),
        _ => return Err(bad()),
    };
    if !(a.is_finite() && b.is_finite() && h.is_finite() && h > 0.0 && b >= a) {
        return Err(bad());
    }
    let n = aeroflutter::numerics::grid_steps(a, b, h);
    if n > 10_000 {
        return Err(format!("{flag} {text}: more than 10000 values"));
    }
    Ok(aeroflutter::numerics::grid_values(a, h, n))
}

/// `--speeds`: a range or list of reduced velocities `V = U / (b
/// w_alpha)`, or, with the unit written after it (`14:18:0.5m/s`,
/// `14,16,18 m/s`), of flow speeds in m/s on the case's `[rig]`,
/// converted to reduced velocities (each job checks them,
/// [`aeroflutter::jobs::check_speeds`], naming `--speeds`).
pub fn parse_speeds(
    text: &str,
    file: &aeroflutter::config::CaseFile,
) -> Result<Vec<f64>, crate::config::InputError> {
    let (numbers, rig) = in_m_s(text, file)?;
    let values = parse_range("--speeds", numbers)?;
    Ok(match rig {
        Some(r) => values.iter().map(|u| r.reduced_velocity(*u)).collect(),
        None => values,
    })
}

/// `text` without a trailing `m/s`, and the rig that converts it (`None`
/// without the unit: reduced velocities); the unit without a `[rig]` is
/// refused.
pub fn in_m_s<'a>(
    text: &'a str,
    file: &aeroflutter::config::CaseFile,
) -> Result<(&'a str, Option<aeroflutter::rig::Rig>), crate::config::InputError> {
    let trimmed = text.trim();
    let Some(numbers) = trimmed.strip_suffix("m/s") else {
        return Ok((trimmed, None));
    };
    match aeroflutter::config::rig_of(file) {
        Some(r) => Ok((numbers.trim(), Some(r))),
        None => Err(format!(
            "--speeds {text}: speeds in m/s need a [rig] in the case (its semichord and pitch \
             frequency); without one give reduced velocities V = U / (b w_alpha), without the unit"
        )
        .into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists() {
        assert_eq!(
            parse_range("--speeds", "1.9:2.0:0.05").unwrap(),
            vec![1.9, 1.95, 2.0]
        );
        assert_eq!(parse_range("--speeds", "2.1").unwrap(), vec![2.1]);
        assert_eq!(
            parse_list("--preset-angles", "0, -2,4").unwrap(),
            vec![0.0, -2.0, 4.0]
        );
        assert!(parse_range("--speeds", "2:1:0.1").is_err());
        assert!(parse_list("--preset-angles", "a").is_err());
    }
}
