//! `aeroflutter keys`: the case keys' reference, from the schema: every
//! key with its default, meaning, unit and allowed values, grouped by
//! section; with a case file or `--set`, the case's value beside the
//! default. `--markdown` prints the reference as `docs/keys.md` holds it.

use super::{CommandError, CommonArgs};
use crate::output;
use aeroflutter::config::CaseFile;
use aeroflutter::config::reference::{KEY_DOCS, SECTIONS, dotted_values, schema_defaults};
use std::collections::BTreeMap;

/// Arguments of `keys`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Print the reference as Markdown (the text of `docs/keys.md`) instead of a plain list.
    #[arg(long)]
    pub markdown: bool,
}

/// Prints the reference (and writes it as `keys.md` in `--out` when a
/// case file or `--set` was given, beside the case's values).
pub fn run(args: &Args) -> Result<(), CommandError> {
    let given = args.common.case.is_some() || !args.common.set.is_empty();
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let values = given.then(|| values_of(&resolved.file));
    let text = if args.markdown {
        markdown(values.as_ref())
    } else {
        plain(values.as_ref())
    };
    if given {
        let out = &args.common.out;
        super::create_out(out)?;
        output::write_atomic(&out.join("keys.md"), markdown(values.as_ref()).as_bytes())
            .map_err(CommandError::Runtime)?;
    }
    if !args.common.quiet || args.markdown {
        print!("{text}");
    }
    Ok(())
}

/// Every dotted key's value in `file`, as TOML text.
fn values_of(file: &CaseFile) -> BTreeMap<String, String> {
    dotted_values(file).into_iter().collect()
}

/// The values of `keys` in `values` (defaults or a case's), joined.
fn joined(keys: &[&str], defaults: &BTreeMap<String, String>) -> String {
    keys.iter()
        .map(|k| defaults.get(*k).cloned().unwrap_or_default())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The reference as Markdown: a table per section. With `values`, a
/// column of the case's values.
pub fn markdown(values: Option<&BTreeMap<String, String>>) -> String {
    let defaults: BTreeMap<String, String> = schema_defaults().into_iter().collect();
    let mut s = String::from(
        "# Case keys\n\n\
         Every key of a case file, grouped by section: its default (the paper's Table 1 case), \
         what it means with its unit, and the values it accepts. Generated from the schema by \
         `aeroflutter keys --markdown` (a test checks that this file equals its output). \
         Units are the paper's nondimensional ones (see `docs/case-files.md`); angles in case \
         files are in degrees.\n",
    );
    for (section, about) in SECTIONS {
        s.push_str(&format!("\n## `[{section}]`: {about}\n\n"));
        if values.is_some() {
            s.push_str("| key | default | this case | meaning and unit | allowed |\n|---|---|---|---|---|\n");
        } else {
            s.push_str("| key | default | meaning and unit | allowed |\n|---|---|---|---|\n");
        }
        for doc in KEY_DOCS
            .iter()
            .filter(|d| d.keys[0].split('.').next() == Some(section))
        {
            let names = doc
                .keys
                .iter()
                .map(|k| format!("`{k}`"))
                .collect::<Vec<_>>()
                .join(", ");
            let cell = |t: &str| t.replace('|', "\\|");
            let default = cell(&joined(doc.keys, &defaults));
            let this = values
                .map(|v| format!(" {} |", cell(&joined(doc.keys, v))))
                .unwrap_or_default();
            s.push_str(&format!(
                "| {names} | {default} |{this} {} | {} |\n",
                cell(doc.meaning),
                cell(doc.allowed)
            ));
        }
    }
    s
}

/// The reference as a plain list: `key = default` (and the case's value
/// where it differs), then the allowed values, section by section.
fn plain(values: Option<&BTreeMap<String, String>>) -> String {
    let defaults: BTreeMap<String, String> = schema_defaults().into_iter().collect();
    let mut s = String::new();
    for (section, about) in SECTIONS {
        s.push_str(&format!("[{section}]  # {about}\n"));
        for doc in KEY_DOCS
            .iter()
            .filter(|d| d.keys[0].split('.').next() == Some(section))
        {
            for key in doc.keys {
                let default = defaults.get(*key).cloned().unwrap_or_default();
                let name = key.split_once('.').map_or(*key, |(_, k)| k);
                let mut line = format!("  {name} = {default}");
                if let Some(v) = values.and_then(|v| v.get(*key)).filter(|v| **v != default) {
                    line.push_str(&format!("   (this case: {v})"));
                }
                s.push_str(&format!(
                    "{line:<44}  allowed: {}\n",
                    doc.allowed.replace('`', "")
                ));
            }
        }
    }
    s
}
