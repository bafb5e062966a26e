//! A `[rig]` in a case file: its conversion into the nondimensional keys
//! it replaces, the check that none of them is set beside it, and the
//! case file as its author would write it again.

use super::CaseFile;

/// The keys of `[section]` and `[structure]` that a `[rig]` replaces,
/// with the rig's derived value of each.
fn rig_replaces(r: &crate::rig::Rig) -> Vec<(&'static str, f64)> {
    let mut keys = vec![
        ("section.mass_ratio", r.mass_ratio),
        ("section.frequency_ratio", r.frequency_ratio),
        ("section.radius_of_gyration", r.radius_of_gyration),
        ("section.elastic_axis", r.parameters.elastic_axis),
        ("section.cg_offset", r.cg_offset),
        ("section.heave_mass_ratio", r.heave_mass_ratio),
        ("structure.pitch_quadratic", r.pitch_quadratic),
        ("structure.pitch_cubic", r.pitch_cubic),
        ("structure.pitch_damping", r.pitch_damping),
        ("structure.plunge_damping", r.plunge_damping),
    ];
    if let Some(f) = r.flap {
        keys.extend([
            ("flap.radius_of_gyration", f.radius_of_gyration),
            ("flap.static_unbalance", f.static_unbalance),
            ("flap.frequency_ratio", f.frequency_ratio),
            ("flap.damping", f.damping),
        ]);
    }
    keys
}

/// The rig of a case file, converted (`None` without a `[rig]`; an
/// invalid rig is refused when the case is loaded).
pub fn rig_of(f: &CaseFile) -> Option<crate::rig::Rig> {
    let p = f.rig;
    if p.is_given() { p.convert().ok() } else { None }
}

/// The derived numbers of a rig as TOML comment lines (for
/// `case.resolved.toml`, whose `[section]` and `[structure]` already hold
/// them as keys): the pitch and heave frequencies in rad/s and Hz, and
/// the speed's two forms. `None` without a rig.
pub fn rig_comment(f: &CaseFile) -> Option<String> {
    let r = rig_of(f)?;
    let hz = |w: f64| w / (2.0 * std::f64::consts::PI);
    Some(format!(
        "\n# The [rig] above, converted (docs/case-files.md): mass ratio mu = {:.6}, heave-mass \
         ratio m_T/m_w = {:.6}, r_a = {:.6}, x_a = {:.6}, w_h/w_alpha = {:.6}, damping ratios \
         zeta_alpha = {:.6} and zeta_h = {:.6}, spring coefficients q = {:.6} /rad and c = {:.6} \
         /rad^2;\n# w_alpha = {:.6} rad/s ({:.6} Hz), w_h = {:.6} rad/s ({:.6} Hz); \
         flow.reduced_velocity = {} is U = {:.6} m/s.\n",
        r.mass_ratio,
        r.heave_mass_ratio,
        r.radius_of_gyration,
        r.cg_offset,
        r.frequency_ratio,
        r.pitch_damping,
        r.plunge_damping,
        r.pitch_quadratic,
        r.pitch_cubic,
        r.pitch_frequency_rad_s,
        hz(r.pitch_frequency_rad_s),
        r.heave_frequency_rad_s,
        hz(r.heave_frequency_rad_s),
        f.flow.reduced_velocity,
        r.speed_m_s(f.flow.reduced_velocity),
    ))
}

/// The field of `file` behind a key that a `[rig]` replaces (a name of
/// [`rig_replaces`]).
fn slot<'a>(file: &'a mut CaseFile, key: &str) -> &'a mut f64 {
    match key {
        "section.mass_ratio" => &mut file.section.mass_ratio,
        "section.frequency_ratio" => &mut file.section.frequency_ratio,
        "section.radius_of_gyration" => &mut file.section.radius_of_gyration,
        "section.elastic_axis" => &mut file.section.elastic_axis,
        "section.cg_offset" => &mut file.section.cg_offset,
        "section.heave_mass_ratio" => &mut file.section.heave_mass_ratio,
        "structure.pitch_quadratic" => &mut file.structure.pitch_quadratic,
        "structure.pitch_cubic" => &mut file.structure.pitch_cubic,
        "structure.pitch_damping" => &mut file.structure.pitch_damping,
        "flap.radius_of_gyration" => &mut file.flap.radius_of_gyration,
        "flap.static_unbalance" => &mut file.flap.static_unbalance,
        "flap.frequency_ratio" => &mut file.flap.frequency_ratio,
        "flap.damping" => &mut file.flap.damping,
        _ => &mut file.structure.plunge_damping,
    }
}

/// Converts the `[rig]` of `file` (if any) into its section, springs and
/// speed, once and exactly: `[section]`, the replaced `[structure]` keys
/// and `flow.reduced_velocity` (from `flow.speed_m_s`) take the rig's
/// derived values. A replaced key holding neither its default nor the
/// rig's value was set beside the rig and is refused (a resolved case,
/// which echoes the derived values, loads again). Returns the problems.
pub(super) fn apply_rig(file: &mut CaseFile) -> Vec<String> {
    let mut problems = Vec::new();
    let p = file.rig;
    let speed = file.flow.speed_m_s;
    if speed != 0.0 && !(speed.is_finite() && speed > 0.0) {
        problems.push(format!("flow.speed_m_s = {speed}: must be > 0 (m/s)"));
    }
    if !p.is_given() {
        if speed != 0.0 {
            problems.push(format!(
                "flow.speed_m_s = {speed}: a speed in m/s needs a [rig] (its semichord and pitch \
                 frequency); without one give flow.reduced_velocity"
            ));
        }
        return problems;
    }
    let rig = match p.convert() {
        Ok(r) => r,
        Err(mut e) => {
            problems.append(&mut e);
            return problems;
        }
    };
    let mut defaults = CaseFile::default();
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1e-12);
    for (key, value) in rig_replaces(&rig) {
        let given = *slot(file, key);
        if !same(given, value) && given != *slot(&mut defaults, key) {
            problems.push(format!(
                "{key} = {given}: the [rig] gives this case's section (its {key} is {value}); a \
                 case uses [rig] or the nondimensional keys it replaces, not both (remove {key})"
            ));
        }
    }
    if speed > 0.0 {
        let v = rig.reduced_velocity(speed);
        let given = file.flow.reduced_velocity;
        if !same(given, v) && given != defaults.flow.reduced_velocity {
            problems.push(format!(
                "flow.reduced_velocity = {given}: flow.speed_m_s = {speed} gives V = {v}; give \
                 one speed, not both"
            ));
        }
        file.flow.reduced_velocity = v;
    }
    for (key, value) in rig_replaces(&rig) {
        *slot(file, key) = value;
    }
    problems
}

/// The case file `file` as its author would write it again: a rig's
/// derived keys back at their defaults (so that changing a rig key or
/// `flow.speed_m_s` and resolving again derives them anew). Without a rig,
/// the file itself.
pub fn source_file(file: &CaseFile) -> CaseFile {
    let mut f = file.clone();
    if let Some(rig) = rig_of(file) {
        let mut d = CaseFile::default();
        for (key, _) in rig_replaces(&rig) {
            *slot(&mut f, key) = *slot(&mut d, key);
        }
        if f.flow.speed_m_s > 0.0 {
            f.flow.reduced_velocity = d.flow.reduced_velocity;
        }
    }
    f
}
