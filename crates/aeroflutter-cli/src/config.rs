//! Case files: the library's schema, overrides and validation
//! ([`aeroflutter::config`]), shared with every other front end.

pub use aeroflutter::config::*;

/// [`aeroflutter::config::load`], with what resolving the case says (a
/// flap's hinge moved onto an element boundary, a vortex core too small
/// for shedding) printed as warnings.
pub fn load(path: Option<&std::path::Path>, sets: &[String]) -> Result<Resolved, InputError> {
    let resolved = aeroflutter::config::load(path, sets)?;
    for w in &resolved.warnings {
        crate::commands::warn(w);
    }
    Ok(resolved)
}
