//! The run's guards on its own answers: load spikes (a lift or moment far
//! beyond what the flow can carry, [`crate::analysis::load_guard`]) and,
//! with leading-edge shedding, a pitch motion the step does not resolve;
//! counted over a history or a free run's observations, and their
//! warnings.

use crate::analysis::load_guard::{LoadSpikes, step_incidence};
use crate::{Case, History};

/// The load guard over a run's `history` of `case`
/// ([`crate::analysis::load_guard`]).
pub fn load_spikes(case: &Case, history: &History) -> LoadSpikes {
    count(
        case,
        (0..history.len()).map(|i| {
            (
                history.step[i],
                [
                    history.alpha[i],
                    history.h_dot[i],
                    history.alpha_dot[i],
                    history.cl[i],
                    history.cm[i],
                ],
                history.gust_w.get(i).copied().unwrap_or(0.0),
            )
        }),
    )
}

/// The load guard over `steps` of `case`: each step's number, its `alpha,
/// h_dot, alpha_dot, cl, cm` and its gust `w`.
fn count(case: &Case, steps: impl Iterator<Item = (usize, [f64; 5], f64)>) -> LoadSpikes {
    let geometry = (case.section.elastic_axis, case.semichord());
    let mut spikes = LoadSpikes::default();
    for (step, [alpha, h_dot, alpha_dot, cl, cm], w) in steps {
        let a = step_incidence(case.preset_angle, (alpha, h_dot, alpha_dot), geometry, w);
        spikes.add(step, cl, cm, a);
    }
    spikes
}

/// The load guard's warning for `spikes` of the command `what` (`None`
/// without a spike).
pub fn load_spike_warning(what: &str, spikes: &LoadSpikes) -> Option<String> {
    let first = spikes.first_step?;
    Some(format!(
        "warning: {what}: {} step{} carried a lift or moment coefficient above ten times the steady plate's \
         lift at its incidence (the first at step {first}, the worst {:.0} times its bound): a free \
         vortex passing through the plate's control points (raise aero.core_radius) or a motion \
         the time step does not resolve (lower aero.time_step); \"load_spikes\" in the output",
        spikes.count,
        if spikes.count == 1 { "" } else { "s" },
        spikes.worst_ratio
    ))
}

/// With leading-edge shedding, the warning when the step does not resolve
/// the pitch motion of `history` (`None` without shedding or when it
/// does); `what` names the command.
pub fn turn_warning(what: &str, case: &Case, pitch: &[f64]) -> Option<String> {
    if case.aero.leading_edge == crate::aero::lattice::LeadingEdge::Attached {
        return None;
    }
    let (turn, step) = crate::analysis::load_guard::unresolved_turn(pitch, case.aero.time_step)?;
    Some(format!(
        "warning: {what}: the pitch turns by up to {:.2} deg in a step (aero.time_step = {}): leading-edge \
         shedding needs about a third of a degree (Ramesh et al.'s LDVM), about aero.time_step = \
         {step:.3} here; compare the separated loads at that step",
        turn.to_degrees(),
        case.aero.time_step
    ))
}

/// The load guard over the observations of a free run of `case`, one per
/// step ([`crate::analysis::load_guard`]).
pub fn observation_spikes(case: &Case, record: &[crate::analysis::lco::Observation]) -> LoadSpikes {
    count(
        case,
        record.iter().enumerate().map(|(k, o)| {
            let v = o.values;
            (k + 1, [v[1], v[2], v[3], v[4], v[5]], 0.0)
        }),
    )
}
