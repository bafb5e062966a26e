//! Case files: the library's schema, overrides and validation
//! ([`aeroflutter::config`]), shared with every other front end.

pub use aeroflutter::config::*;
