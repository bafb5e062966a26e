//! The attached-flow envelope of every result: the leading-edge suction
//! parameter (LESP, thin-aerofoil theory's `A0`) at the static equilibrium
//! and over limit cycles, against `aero.lesp_critical`, and the warning
//! when the leading edge would separate.

use crate::Case;
use crate::aero::SteadyLoads;
use crate::aero::lattice::LeadingEdge;

/// Whether `case` sheds vortices at its leading edge by the LESP
/// criterion (`aero.leading_edge = "lesp"`): its time-domain results then
/// model the separation instead of leaving their envelope there.
pub fn sheds(case: &Case) -> bool {
    matches!(case.aero.leading_edge, LeadingEdge::Lesp { .. })
}

/// Whether a largest `|LESP|` of `lesp_max` means the leading edge
/// separated (or, in attached flow, would have): `|LESP|` reached the
/// critical value (with shedding it is held exactly there).
pub fn separated(lesp_max: f64, critical: f64) -> bool {
    lesp_max.abs() >= critical
}

/// [`warning`] for a time-domain result of `case`: none when the case
/// sheds at the leading edge (its separation is modelled).
pub fn time_domain_warning(
    case: &Case,
    what: &str,
    lesp: f64,
    critical: f64,
    at: &str,
) -> Option<String> {
    if sheds(case) {
        None
    } else {
        warning(what, lesp, critical, at)
    }
}

/// The steady `A0` at incidence `theta` (radians) under the steady loads
/// `loads`: `sin(theta)` for the flat plate, `theta` for a linear model.
fn steady_lesp_under(loads: SteadyLoads, theta: f64) -> f64 {
    match loads {
        SteadyLoads::Plate(_) => theta.sin(),
        SteadyLoads::Linear(_) => theta,
    }
}

/// The steady `A0` of `case`'s model at incidence `theta` (radians).
pub fn steady_lesp(case: &Case, theta: f64) -> f64 {
    steady_lesp_under(case.build_model(Default::default()).steady_loads(), theta)
}

/// The steady `A0` at `case`'s static equilibrium at `speed` (its preset
/// angle plus the static pitch), or `None` without an equilibrium.
pub fn equilibrium_lesp(case: &Case, speed: f64) -> Option<f64> {
    let model = case.build_model(Default::default());
    crate::equilibrium::model_equilibrium(&*model, case, speed)
        .map(|(_, alpha)| steady_lesp_under(model.steady_loads(), case.preset_angle + alpha))
}

/// `lesp` with three decimals, or as many more as it takes to tell it
/// from `critical` (0.1903, not 0.190, against 0.19).
pub fn lesp_shown(lesp: f64, critical: f64) -> String {
    (3..=9)
        .map(|d| format!("{lesp:.d$}"))
        .find(|t| t.parse::<f64>().is_ok_and(|v| v.abs() > critical))
        .unwrap_or_else(|| format!("{lesp}"))
}

/// The warning for `what` when `|lesp|` exceeds `critical`, naming where
/// (`at`).
pub fn warning(what: &str, lesp: f64, critical: f64, at: &str) -> Option<String> {
    (lesp.abs() > critical).then(|| {
        let lesp = lesp_shown(lesp, critical);
        format!(
            "warning: {what}: the leading edge would separate here: LESP {lesp} exceeds \
             aero.lesp_critical = {critical} {at}; the model keeps the flow attached, so this \
             result is outside its envelope (\"attached_flow_valid\": false; \
             aero.leading_edge = \"lesp\" sheds vortices there in time-domain runs)"
        )
    })
}
