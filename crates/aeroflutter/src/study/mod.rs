//! Parameter studies: a grid over any case keys, planned into a directory,
//! run point by point (locally or as Slurm array tasks, any order, any
//! split) and gathered into one table.
//!
//! A study is a directory, so this is the one part of the library that
//! reads and writes files (each write atomic: a file under its final name
//! is always whole). Each point is a pure function of the plan and its
//! index: its case is the planned base case with the point's overrides,
//! and its hash (of the analysis, its options and the resolved case) says
//! whether a stored result belongs to it. The shells run a point's
//! analysis (the command line writes the analysis's usual files beside
//! `result.json`); [`headline`] picks the numbers a table shows.

mod files;
mod headline;
mod plan;
mod spec;

pub use files::{
    Gathered, PointState, error_path, gather, point_dir, point_state, read_plan, result_path,
    write_atomic, write_error, write_plan, write_result,
};
pub use headline::{headline, headline_order};
pub use plan::{Plan, PlanPoint, plan, plan_file};
pub use spec::{Analysis, StudySpec, parse_range, parse_spec};
