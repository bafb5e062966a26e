//! The documentation against the binary: every subcommand and flag is
//! documented, every command the README and `docs/` show parses and its
//! case validates, and `docs/keys.md` is the generated key reference.

use assert_cmd::Command;
use std::path::{Path, PathBuf};

fn aeroflutter() -> Command {
    Command::cargo_bin("aeroflutter").expect("binary built")
}

/// The repository's root.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The README and every page of `docs/`, with their paths.
fn pages() -> Vec<(String, String)> {
    let mut out = vec![(
        "README.md".to_string(),
        std::fs::read_to_string(root().join("README.md")).unwrap(),
    )];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    for p in docs {
        let name = format!("docs/{}", p.file_name().unwrap().to_string_lossy());
        out.push((name, std::fs::read_to_string(&p).unwrap()));
    }
    out
}

/// The command lines of the `sh` code blocks of `text` that run the
/// binary (`aeroflutter ...` or `cargo run ... -p aeroflutter-cli -- ...`),
/// continuations joined and comments dropped, as argument lists.
fn commands_in(text: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut in_sh = false;
    let mut pending = String::new();
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with("```") {
            in_sh = t == "```sh" || t == "```bash";
            pending.clear();
            continue;
        }
        if !in_sh {
            continue;
        }
        let t = t.split(" #").next().unwrap_or("").trim();
        if let Some(head) = t.strip_suffix('\\') {
            pending.push_str(head);
            pending.push(' ');
            continue;
        }
        let full = format!("{pending}{t}");
        pending.clear();
        let words = shell_words(&full);
        let args = if words.first().is_some_and(|w| w == "aeroflutter") {
            words[1..].to_vec()
        } else if let Some(k) = words.iter().position(|w| w == "--")
            && words.starts_with(&["cargo".into(), "run".into()])
            && words.iter().any(|w| w == "aeroflutter-cli")
        {
            words[k + 1..].to_vec()
        } else {
            continue;
        };
        out.push(args);
    }
    out
}

/// The inline code spans of `text` outside its fenced blocks that run the
/// binary (`` `aeroflutter lco --set ...` ``, across line breaks), as
/// argument lists; spans with placeholders (`[CASE]`, `...`, `=W`,
/// `my_case.toml`) are left out.
fn inline_commands_in(text: &str) -> Vec<Vec<String>> {
    let mut prose = String::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.trim().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if !fenced {
            prose.push_str(line);
            prose.push(' ');
        }
    }
    let placeholder = |w: &String| {
        w.contains('[') || w.contains("...") || w.ends_with("=W") || w == "my_case.toml"
    };
    prose
        .split('`')
        .skip(1)
        .step_by(2)
        .filter_map(|span| span.trim().strip_prefix("aeroflutter "))
        .map(shell_words)
        .filter(|words| !words.iter().any(placeholder))
        .collect()
}

/// `line` split into words as a POSIX shell would for these simple
/// commands: on spaces, with single and double quotes.
fn shell_words(line: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut word = String::new();
    let mut quote: Option<char> = None;
    let mut any = false;
    for ch in line.chars() {
        match (quote, ch) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.push(c),
            (None, '\'' | '"') => {
                quote = Some(ch);
                any = true;
            }
            (None, c) if c.is_whitespace() => {
                if any || !word.is_empty() {
                    words.push(std::mem::take(&mut word));
                    any = false;
                }
            }
            (None, c) => word.push(c),
        }
    }
    if any || !word.is_empty() {
        words.push(word);
    }
    words
}

/// Every command the README and `docs/` show (in `sh` blocks and inline)
/// parses, and
/// its case file and `--set` overrides validate (the binary's
/// `AEROFLUTTER_CHECK_ONLY=1`: nothing runs or is written).
#[test]
fn every_documented_command_parses_and_validates() {
    let mut checked = 0;
    let mut failures = Vec::new();
    for (page, text) in pages() {
        for args in commands_in(&text)
            .into_iter()
            .chain(inline_commands_in(&text))
        {
            let out = aeroflutter()
                .current_dir(root())
                .env("AEROFLUTTER_CHECK_ONLY", "1")
                .args(&args)
                .output()
                .unwrap();
            checked += 1;
            if !out.status.success() {
                failures.push(format!(
                    "{page}: aeroflutter {}\n{}",
                    args.join(" "),
                    String::from_utf8_lossy(&out.stderr)
                ));
            }
        }
    }
    eprintln!("documented commands checked: {checked}");
    assert!(checked >= 20, "only {checked} commands found");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The check-only mode refuses what a run would refuse: a misspelt key
/// (exit 2, the key named) and an unknown flag.
#[test]
fn check_only_mode_refuses_bad_input() {
    let out = aeroflutter()
        .env("AEROFLUTTER_CHECK_ONLY", "1")
        .args(["simulate", "--set", "flow.reduced_velocty=2"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("flow.reduced_velocty"));
    let out = aeroflutter()
        .env("AEROFLUTTER_CHECK_ONLY", "1")
        .args(["lco", "--wake-lenght", "3"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// Every subcommand and every flag of every subcommand's `--help` is in
/// the README or `docs/`, so the two cannot drift apart.
#[test]
fn every_flag_of_every_subcommand_is_documented() {
    let all: String = pages().into_iter().map(|(_, t)| t).collect();
    let help = |args: &[&str]| {
        let out = aeroflutter().args(args).output().unwrap();
        String::from_utf8_lossy(&out.stdout).to_string()
    };
    let top = help(&["--help"]);
    let commands: Vec<String> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|c| c != "help")
        .collect();
    assert!(commands.len() >= 8, "{commands:?}");
    let mut missing = Vec::new();
    for c in &commands {
        assert!(
            all.contains(&format!("aeroflutter {c}")),
            "subcommand {c} not in the README or docs/"
        );
        let text = help(&[c.as_str(), "--help"]);
        for word in text.split(|ch: char| ch.is_whitespace() || ch == ',' || ch == '`') {
            let flag = word.trim_end_matches(['.', ')', ':', '=']);
            if flag.starts_with("--")
                && flag.len() > 2
                && flag[2..]
                    .chars()
                    .all(|ch| ch.is_ascii_lowercase() || ch == '-')
                && !all.contains(flag)
            {
                missing.push(format!("{c} {flag}"));
            }
        }
    }
    missing.sort();
    missing.dedup();
    assert!(
        missing.is_empty(),
        "flags missing from the README and docs/: {missing:?}"
    );
}

/// `docs/keys.md` is the output of `aeroflutter keys --markdown`
/// (regenerate it with `aeroflutter keys --markdown > docs/keys.md`).
#[test]
fn the_key_reference_is_generated_from_the_schema() {
    let out = aeroflutter().args(["keys", "--markdown"]).output().unwrap();
    assert!(out.status.success());
    let generated = String::from_utf8(out.stdout).unwrap();
    let committed = std::fs::read_to_string(root().join("docs/keys.md")).unwrap();
    assert!(
        generated == committed,
        "docs/keys.md differs from `aeroflutter keys --markdown`: regenerate it"
    );
    for key in [
        "section.mass_ratio",
        "aero.far_wake",
        "harvester.dof",
        "gust.kind",
    ] {
        assert!(generated.contains(&format!("`{key}`")), "{key}");
    }
}

/// The README is a front door: at most 300 lines.
#[test]
fn the_readme_is_short() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let n = readme.lines().count();
    assert!(n <= 300, "README.md has {n} lines");
}
