"""Cases: construction, overrides, the shared schema's errors, round trips."""

import pickle

import pytest

import aeroflutter as af
from conftest import ROOT


def test_table1_defaults_and_the_case_file_agree():
    c = af.Case.table1()
    assert c == af.Case.load(ROOT / "cases" / "table1.toml")
    assert c["section.mass_ratio"] == 20.0
    assert c["flow.reduced_velocity"] == 2.0
    assert c.to_dict()["aero"]["elements"] == 20


def test_replace_gives_a_new_case_and_keeps_the_old():
    c = af.Case.table1()
    d = c.replace({"flow.reduced_velocity": 2.1, "aero.elements": 10, "aero.core_model": "algebraic"})
    assert d["flow.reduced_velocity"] == 2.1 and d["aero.elements"] == 10
    assert d["aero.core_model"] == "algebraic"
    assert c["flow.reduced_velocity"] == 2.0
    assert d != c
    assert af.Case({"flow.reduced_velocity": 2.1, "aero.elements": 10, "aero.core_model": "algebraic"}) == d


def test_replace_derives_the_defaults_anew():
    # Shedding's core (0.065 chord), core model and merge follow the keys
    # given, as `--set` on the command line: every key written would keep
    # the attached flow's core of 0.05 and load spikes.
    c = af.Case.table1().replace({"aero.elements": 40})
    s = c.replace({"aero.leading_edge": "lesp"})
    assert s["aero.core_radius"] == 2.6
    assert s["aero.core_model"] == "algebraic"
    assert s["aero.amalgamate_signs"] == "net"
    assert s == af.Case({"aero.elements": 40, "aero.leading_edge": "lesp"})
    assert pickle.loads(pickle.dumps(c)).replace({"aero.leading_edge": "lesp"}) == s


def test_toml_and_pickle_round_trips():
    d = af.Case.table1().replace({"flow.preset_angle_deg": 4.0, "initial.about_equilibrium": True})
    assert af.Case.from_toml(d.to_toml()) == d
    assert pickle.loads(pickle.dumps(d)) == d
    assert hash(pickle.loads(pickle.dumps(d))) == hash(d)


@pytest.mark.parametrize(
    "overrides, needle",
    [
        ({"flow.reduced_velocty": 2.0}, "did you mean `flow.reduced_velocity`"),
        ({"aero.elements": "ten"}, "aero.elements"),
        ({"aero.elements": 2.5}, "aero.elements"),
        ({"section.mass_ratio": -1.0}, "section.mass_ratio = -1"),
        ({"flow.reduced_velocity": [2.0]}, "flow.reduced_velocity: expected a number"),
        ({"flow": 2.0}, "section.key"),
        ({"motion.kind": "wobble"}, "motion.kind"),
    ],
)
def test_bad_input_is_an_input_error_naming_the_key(overrides, needle, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(af.InputError) as e:
        af.Case.table1().replace(overrides)
    assert isinstance(e.value, ValueError)
    assert needle in str(e.value)
    assert any(needle in p for p in e.value.problems)
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_every_problem_is_listed_at_once():
    with pytest.raises(af.InputError) as e:
        af.Case({"section.mass_ratio": -1.0, "aero.elements": 1, "flow.nope": 1})
    assert len(e.value.problems) == 3


def test_bad_case_file_and_missing_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[flow]\nreduced_velocity = -2\n")
    with pytest.raises(af.InputError, match="flow.reduced_velocity"):
        af.Case.load(bad)
    with pytest.raises(af.InputError, match="cannot read case file"):
        af.Case.load(tmp_path / "missing.toml")
    with pytest.raises(af.InputError, match="not valid TOML"):
        af.Case.from_toml("[flow\n")


def test_analysis_arguments_are_checked():
    c = af.Case({"aero.elements": 10})
    with pytest.raises(af.InputError, match="method"):
        af.flutter(c, method="fast")
    with pytest.raises(af.InputError, match="speeds: reduced velocity -1"):
        af.damping(c, speeds=[-1.0])
    with pytest.raises(af.InputError, match="preset_angles"):
        af.stability(c, preset_angles=[95.0])
    with pytest.raises(af.InputError, match="direction"):
        af.bifurcation(c, speeds=[2.1], direction="sideways")
    with pytest.raises(af.InputError, match="hold_semichords"):
        af.lco(c, hold_semichords=-1.0)
    with pytest.raises(TypeError):
        af.simulate(3)


def test_a_rig_in_si_units_runs_and_answers_in_si():
    case = af.Case.from_file(ROOT / "cases" / "bristol_rig1.toml").replace({"flow.speed_m_s": 16})
    v16 = case["flow.reduced_velocity"]
    assert abs(v16 - 16.0 / (0.15 * (54.1162 / 0.1724) ** 0.5)) < 1e-9
    # A rig key changed: its section derived anew.
    stiffer = case.replace({"rig.pitch_stiffness_nm_rad": 60.0})
    assert stiffer["section.frequency_ratio"] < case["section.frequency_ratio"]
    run = af.simulate(case.replace({"aero.elements": 10, "run.steps": 200}))
    assert run.history["alpha"].shape == (201,)
    r = af.flutter(case.replace({"aero.model": "wagner"}), method="eigen")[0]
    assert abs(r.flutter_speed_m_s - 17.957265) < 1e-4
    assert r.flutter_frequency_hz > 2.0
    assert af.flutter(af.Case.table1(), method="eigen")[0].flutter_speed_m_s is None
    with pytest.raises(af.InputError, match="flow.speed_m_s"):
        af.Case({"flow.speed_m_s": 15})
