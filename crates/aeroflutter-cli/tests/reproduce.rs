//! `aeroflutter reproduce --quick`: every figure and every claim row of the
//! report exist, and the headline numbers are finite and in range.

use assert_cmd::Command;

/// The report `md` has a row for `claim`, with a verdict.
fn assert_claim_row(md: &str, claim: &str) {
    let row = md
        .lines()
        .find(|l| l.starts_with('|') && l.contains(claim))
        .unwrap_or_else(|| panic!("no row for {claim}"));
    assert!(
        row.ends_with("| yes |") || row.ends_with("| no |") || row.ends_with("| n/a |"),
        "{row}"
    );
}

#[test]
fn quick_reproduction_writes_every_figure_and_claim() {
    let dir = tempfile::tempdir().unwrap();
    let t = std::time::Instant::now();
    let out = Command::cargo_bin("aeroflutter")
        .unwrap()
        .args(["reproduce", "--quick", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    eprintln!("reproduce --quick: {:.1} s", t.elapsed().as_secs_f64());
    // stderr is not a terminal here: a line per stage instead of the bar.
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stages = stderr
        .lines()
        .filter(|l| l.starts_with("reproduce: stage "))
        .count();
    assert!(
        stages >= 10 && stderr.contains("reproduce: stage 1 of "),
        "{stderr}"
    );
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(md.contains("QUICK RUN"), "quick runs are labelled");
    // Every claim the paper makes about its results has a row with a verdict.
    for claim in [
        "alpha0 = 0: V_F between 2.08 and 2.10",
        "classical V-g analysis",
        "V_F grows with alpha0",
        "slow rise of V_F from 0 to 6 deg",
        "about +7 % from 6 to 12 deg",
        "mirror-image results",
        "Hopf bifurcation is supercritical",
        "LCO amplitudes (h, alpha, Cl, Cm) grow with V",
        "LCO amplitudes shrink as alpha0 grows",
        "static positions grow with V and alpha0",
        "static positions peak at V_F",
        "V = 2.21: periodic one-frequency limit cycle",
        "V = 2.90: a two-frequency response",
        "decays at V = 2.08 and grows at V = 2.10",
        "read against the equilibrium angle at flutter",
    ] {
        assert_claim_row(&md, claim);
    }
    // Every figure the report shows exists and is embedded in the HTML.
    let html = std::fs::read_to_string(dir.path().join("report.html")).unwrap();
    let figures: Vec<&str> = md
        .lines()
        .filter_map(|l| l.strip_prefix("!["))
        .filter_map(|l| l.split("](").nth(1))
        .map(|l| l.trim_end_matches(')'))
        .collect();
    assert_eq!(figures.len(), 20);
    for f in &figures {
        let bytes = std::fs::read(dir.path().join(f)).unwrap_or_else(|_| panic!("{f} missing"));
        assert_eq!(&bytes[1..4], b"PNG", "{f}");
    }
    assert_eq!(html.matches("data:image/png;base64,").count(), 20);
    // The section with leading-edge separation: a row per point of the
    // two sweeps, and the paper's claims on its limit cycles marked.
    assert!(md.contains("## With leading-edge separation"));
    for claim in [
        "V = 2.21: a periodic limit cycle of pitch amplitude 0.41 rad, with leading-edge separation",
        "V = 2.90: a two-frequency response of pitch amplitude 1.06 rad, with leading-edge separation",
        "amplitude falls as the preset angle rises, with leading-edge separation",
        "delays the onset of oscillations (Fig. 5), with leading-edge separation",
        "the flutter speed against the preset angle (Fig. 5), with leading-edge separation",
    ] {
        assert_claim_row(&md, claim);
    }
    let points = md
        .lines()
        .filter(|l| l.starts_with("| 0 deg | 2.21 |"))
        .count();
    assert_eq!(points, 1, "the sweep's rows");
    assert!(md.contains("## Why V_F rises with the preset angle"));
    // Headline numbers.
    let theo: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("theodorsen/theodorsen.json")).unwrap(),
    )
    .unwrap();
    assert!((theo["vg"]["flutter_speed"].as_f64().unwrap() - 2.0907).abs() < 5e-4);
    let fl: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("fig05/flutter.json")).unwrap(),
    )
    .unwrap();
    for r in fl["results"].as_array().unwrap() {
        let v = r["flutter_speed"].as_f64().unwrap();
        assert!(v.is_finite() && (1.9..2.8).contains(&v), "{r}");
    }
    // Data files are linked.
    assert!(
        html.contains("fig05/flutter.csv")
            && html.contains("fig09_12/bifurcation.csv")
            && html.contains("fig04_v2.08/history.npz")
    );
    // A rerun reuses every finished stage.
    let t = std::time::Instant::now();
    Command::cargo_bin("aeroflutter")
        .unwrap()
        .args(["reproduce", "--quick", "--quiet", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    assert!(
        std::fs::read_to_string(dir.path().join("report.md"))
            .unwrap()
            .contains("(reused)")
    );
    eprintln!("rerun: {:.1} s", t.elapsed().as_secs_f64());
}
