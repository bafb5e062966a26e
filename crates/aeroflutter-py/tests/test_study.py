"""Studies from Python: the same plan and gather as the command line."""

import subprocess

import pytest

import aeroflutter as af

STUDY = """
[study]
analysis = "theodorsen"

[grid]
section.frequency_ratio = [0.4, 0.6, 0.8]
section.mass_ratio = [10.0, 20.0]
"""


def test_plan_run_and_gather_equal_the_cli(cli, tmp_path):
    study = tmp_path / "s.toml"
    study.write_text(STUDY)
    info = af.study_plan(study, tmp_path / "py")
    assert info == {"points": 6, "keys": ["section.frequency_ratio", "section.mass_ratio"],
                    "analysis": "theodorsen", "new": True}
    assert af.study_plan(study, tmp_path / "py")["new"] is False
    subprocess.run([str(cli), "study", "plan", str(study), "--out", str(tmp_path / "cli"), "--quiet"], check=True)
    assert (tmp_path / "py" / "plan.json").read_bytes() == (tmp_path / "cli" / "plan.json").read_bytes()
    # Nothing run yet: every point missing.
    g = af.study_gather(tmp_path / "py")
    assert g["missing"] == list(range(6)) and all(r["status"] == "missing" for r in g["rows"])
    for d in ("py", "cli"):
        subprocess.run([str(cli), "study", "run", str(tmp_path / d), "--all", "--quiet"], check=True)
    g = af.study_gather(tmp_path / "py")
    subprocess.run([str(cli), "study", "gather", str(tmp_path / "cli"), "--quiet"], check=True)
    assert (tmp_path / "py" / "results.csv").read_bytes() == (tmp_path / "cli" / "results.csv").read_bytes()
    row = next(r for r in g["rows"] if r["section.frequency_ratio"] == 0.6 and r["section.mass_ratio"] == 20.0)
    assert row["flutter_speed"] == af.theodorsen()["flutter_speed"]
    assert g["missing"] == [] and g["failed"] == []


def test_a_bad_study_is_an_input_error(tmp_path):
    study = tmp_path / "s.toml"
    study.write_text(STUDY.replace("mass_ratio", "mass_ration"))
    with pytest.raises(af.InputError, match="did you mean `section.mass_ratio`"):
        af.study_plan(study, tmp_path / "d")
    assert not (tmp_path / "d").exists()
