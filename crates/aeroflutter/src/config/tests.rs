use super::*;
use proptest::prelude::*;

/// `cases/table1.toml` holds exactly the schema's keys, each at its
/// default.
#[test]
fn table1_case_file_holds_every_key_at_its_default() {
    let text = include_str!("../../../../cases/table1.toml");
    let file: toml::Table = text.parse().unwrap();
    let defaults = schema_table();
    let keys = |t: &toml::Table| -> Vec<String> {
        let mut k = dotted_keys(t);
        k.sort();
        k
    };
    assert_eq!(keys(&file), keys(&defaults));
    let resolved = load_text(Some((text, "cases/table1.toml")), &[]).unwrap();
    assert_eq!(resolved.file, CaseFile::default());
}

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| format!("{v:?}")),
        any::<i64>().prop_map(|v| v.to_string()),
        (-1e3f64..1e3).prop_map(|v| v.to_string()),
        (0i64..5000).prop_map(|v| v.to_string()),
        any::<bool>().prop_map(|v| v.to_string()),
        "[a-z_]{0,12}".prop_map(|v| format!("\"{v}\"")),
        Just("[1, 2]".to_string()),
        Just("{ a = 1 }".to_string()),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e400".to_string()),
        "\\PC{0,8}",
    ]
}

fn key() -> impl Strategy<Value = String> {
    let known = toml::Table::try_from(CaseFile::default()).unwrap();
    let keys: Vec<String> = known
        .iter()
        .flat_map(|(_, v)| v.as_table().unwrap().keys().cloned().collect::<Vec<_>>())
        .collect();
    prop_oneof![
        4 => proptest::sample::select(keys),
        1 => "[a-z_]{1,20}",
    ]
}

fn section() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => proptest::sample::select(vec!["section", "flow", "aero", "initial", "run", "motion", "output", "flutter", "lco"])
            .prop_map(std::string::ToString::to_string),
        1 => "[a-z]{1,8}",
    ]
}

fn line() -> impl Strategy<Value = String> {
    prop_oneof![
        1 => section().prop_map(|s| format!("[{s}]")),
        5 => (key(), value()).prop_map(|(k, v)| format!("{k} = {v}")),
        1 => "\\PC{0,30}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 100_000, failure_persistence: None, ..ProptestConfig::default() })]
    /// The parser and validator never panic, whatever the case file and
    /// the overrides; every rejection names at least one problem.
    #[test]
    fn parser_and_validator_never_panic(
        lines in proptest::collection::vec(line(), 0..12),
        sets in proptest::collection::vec((section(), key(), value()).prop_map(|(s, k, v)| format!("{s}.{k}={v}")), 0..3),
        junk_set in proptest::option::of("\\PC{0,20}"),
    ) {
        let text = lines.join("\n");
        let mut sets = sets;
        sets.extend(junk_set);
        match load_text(Some((&text, "fuzz.toml")), &sets) {
            Ok(r) => prop_assert!(r.case.validate().is_ok()),
            Err(InputError(problems)) => prop_assert!(!problems.is_empty()),
        }
    }
}

#[test]
fn defaults_are_table1_and_round_trip() {
    let r = load(None, &[]).unwrap();
    assert_eq!(r.case, Case::table1());
    let text = toml::to_string(&r.file).unwrap();
    let back: CaseFile = toml::from_str(&text).unwrap();
    assert_eq!(back, r.file);
}

#[test]
fn overrides_and_errors_name_their_keys() {
    let r = load(
        None,
        &[
            "flow.reduced_velocity=2.1".into(),
            "motion.kind=fixed".into(),
        ],
    )
    .unwrap();
    assert_eq!(r.case.reduced_velocity, 2.1);
    assert_eq!(r.case.motion, Motion::Fixed);
    let e = load(
        None,
        &[
            "section.mass_ratoi=3".into(),
            "aero.elements=abc".into(),
            "section.radius_of_gyration=0.1".into(),
        ],
    )
    .unwrap_err();
    let text = e.to_string();
    assert!(text.contains("did you mean `section.mass_ratio`"), "{text}");
    assert!(text.contains("aero.elements"), "{text}");
    // Range problems are reported beside schema problems.
    assert!(text.contains("section.radius_of_gyration"), "{text}");
    let e = load(
        None,
        &[
            "section.radius_of_gyration=0.1".into(),
            "aero.elements=0".into(),
        ],
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("section.radius_of_gyration") && e.contains("singular"),
        "{e}"
    );
    assert!(
        e.contains("aero.elements = 0: must be an integer from 2"),
        "{e}"
    );
}

/// The keys' reference names every key of the schema once, and no other;
/// each row's section is one of the reference's sections, and its rows
/// come in the sections' order.
#[test]
fn the_key_reference_covers_the_schema_exactly() {
    use super::reference::{KEY_DOCS, SECTIONS, schema_defaults};
    let schema: Vec<String> = schema_defaults().into_iter().map(|(k, _)| k).collect();
    let mut documented: Vec<&str> = KEY_DOCS
        .iter()
        .flat_map(|d| d.keys.iter().copied())
        .collect();
    let missing: Vec<&String> = schema
        .iter()
        .filter(|k| !documented.contains(&k.as_str()))
        .collect();
    let extra: Vec<&&str> = documented
        .iter()
        .filter(|k| !schema.iter().any(|s| s == *k))
        .collect();
    assert!(
        missing.is_empty(),
        "keys without a reference row: {missing:?}"
    );
    assert!(extra.is_empty(), "reference rows for no key: {extra:?}");
    let n = documented.len();
    documented.sort_unstable();
    documented.dedup();
    assert_eq!(documented.len(), n, "a key documented twice");
    let order: Vec<usize> = KEY_DOCS
        .iter()
        .map(|d| {
            let section = d.keys[0].split('.').next().unwrap();
            assert!(
                d.keys.iter().all(|k| k.starts_with(&format!("{section}."))),
                "{:?}",
                d.keys
            );
            SECTIONS
                .iter()
                .position(|(s, _)| *s == section)
                .expect("a known section")
        })
        .collect();
    assert!(
        order.windows(2).all(|w| w[0] <= w[1]),
        "rows out of the sections' order"
    );
    assert!(
        KEY_DOCS
            .iter()
            .all(|d| !d.meaning.is_empty() && !d.allowed.is_empty())
    );
}

/// `initial.plunge_over_b` gives the initial plunge in semichords, the same
/// state whatever the element count; with `initial.plunge` too it is bad
/// input naming both keys.
#[test]
fn the_initial_plunge_in_semichords() {
    for (elements, h) in [(10, 0.5), (20, 1.0), (40, 2.0)] {
        let r = load(
            None,
            &[
                "initial.plunge_over_b=0.1".into(),
                format!("aero.elements={elements}"),
            ],
        )
        .unwrap();
        assert!(
            (r.case.initial.h - h).abs() < 1e-15,
            "{elements}: {}",
            r.case.initial.h
        );
    }
    let same = load(None, &["initial.plunge=1.0".into()]).unwrap();
    let over_b = load(None, &["initial.plunge_over_b=0.1".into()]).unwrap();
    assert_eq!(same.case.initial, over_b.case.initial);
    let e = load(
        None,
        &[
            "initial.plunge=1.0".into(),
            "initial.plunge_over_b=0.1".into(),
        ],
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("initial.plunge = 1") && e.contains("initial.plunge_over_b = 0.1"),
        "{e}"
    );
}

/// `Resolved::given` holds the keys as given, so that resolving it again
/// with shedding switched on gives what `--set` on the same file gives
/// (shedding's core and merge), where the file with every key written
/// keeps the attached flow's.
#[test]
fn a_case_resolved_again_from_its_given_keys_follows_new_keys() {
    let sets = |s: &[&str]| s.iter().map(ToString::to_string).collect::<Vec<_>>();
    let base = load_text(None, &sets(&["aero.elements=40"])).unwrap();
    assert_eq!(base.given.len(), 1);
    let again = |text: &str| {
        load_text(Some((text, "again")), &sets(&["aero.leading_edge=lesp"]))
            .unwrap()
            .case
    };
    let direct = load_text(None, &sets(&["aero.elements=40", "aero.leading_edge=lesp"]))
        .unwrap()
        .case;
    let given = again(&toml::to_string(&base.given).unwrap());
    assert_eq!(given, direct);
    assert_eq!(given.aero.core.radius, 2.6);
    // Every key written: the attached core is given, and kept.
    let every = again(&toml::to_string(&base.file).unwrap());
    assert_eq!(every.aero.core.radius, 0.05);
}
