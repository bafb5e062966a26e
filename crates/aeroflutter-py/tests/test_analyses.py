"""Analyses against the command line's documents and against theory."""

import json
import subprocess
import sys

import numpy as np
import pytest

import aeroflutter as af
from conftest import ROOT

COARSE = {"aero.elements": 10}


def sets(overrides):
    return sum((["--set", f"{k}={v}"] for k, v in overrides.items()), [])


def test_theodorsen_equals_the_cli_and_the_classical_value(cli):
    out = subprocess.run([str(cli), "theodorsen", "--json"], check=True, capture_output=True, text=True, cwd="/tmp")
    expected = json.loads(out.stdout)
    got = af.theodorsen()
    for k in ("flutter_speed", "reduced_frequency", "flutter_frequency"):
        assert got[k] == expected[k]
    # The classical flutter point of the Table 1 section (V-g, Theodorsen).
    assert got["flutter_speed"] == pytest.approx(2.0907, abs=1e-4)
    assert got["flutter_frequency"] == pytest.approx(0.8121, abs=1e-4)


@pytest.mark.parametrize("method", ["time", "eigen"])
def test_flutter_equals_the_cli_flutter_json(run_cli, method):
    # 10 elements are about 0.8 % off: flagged against a 0.5 % tolerance.
    strict = {**COARSE, "flutter.error_tolerance": 0.005}
    out = run_cli("flutter", "--method", method, "--preset-angles", "0,4", *sets(strict))
    doc = json.loads((out / "flutter.json").read_text())
    with pytest.warns(af.AccuracyWarning, match="aero.elements="):
        res = af.flutter(af.Case(strict), preset_angles=[0, 4], method=method)
    assert len(res) == len(doc["results"]) == 2
    for r, d in zip(res, doc["results"]):
        assert r.to_dict() == d
        assert r.flutter_speed == d["flutter_speed"] and r.bracket == tuple(d["bracket"])
        assert r.points == d["points"]
        assert r.converged is False and r.elements_needed > 10


def test_flutter_at_20_elements_is_near_theodorsen_with_an_honest_error_bar():
    (r,) = af.flutter(method="both", preset_angles=[0])[:1]
    classical = af.theodorsen()["flutter_speed"]
    # The error bar brackets the classical value: the extrapolated V_F equals
    # it within its estimated error, and the reported one is off by about
    # the estimated error.
    assert abs(r.extrapolated_flutter_speed - classical) / classical < 1e-4
    assert abs(r.flutter_speed - classical) / classical == pytest.approx(r.estimated_error, rel=0.1)
    assert r.converged is True


def test_stability_and_damping_agree_on_the_flutter_speed():
    doc = af.stability(af.Case(COARSE), preset_angles=[0.0])
    vf = doc["results"][0]["flutter_speed"]
    (eigen,) = af.flutter(af.Case(COARSE), method="eigen")
    assert vf == pytest.approx(eigen.flutter_speed, rel=1e-9)
    d = af.damping(af.Case(COARSE), speeds=[vf - 0.02, vf + 0.02])
    below, above = d["results"]
    assert below["damping"] > 0 > above["damping"]
    # Results are classes with the document's keys as attributes.
    assert isinstance(d, af.DampingResult) and d.results is d["results"]
    assert d.to_dict() == dict(d) and "results" in dir(d) and repr(d) == "DampingResult(2 runs)"
    assert isinstance(doc, af.StabilityResult) and doc.results[0]["flutter_speed"] == vf
    assert "V_F" in repr(doc)
    with pytest.raises(AttributeError):
        d.no_such_key


def test_wagner_model_flutters_near_theodorsen_with_no_discretisation_error():
    # Jones's approximation of Wagner's function: 0.30 % below Theodorsen's
    # V_F for Table 1; its eigenvalues are exact for the model (no error
    # bar), and the time-domain search finds the same speed.
    case = af.Case({"aero.model": "wagner"})
    results = {r.method: r for r in af.flutter(case, method="both")}
    eigen, time = results["eigen"], results["time"]
    classical = af.theodorsen()["flutter_speed"]
    assert eigen.flutter_speed / classical - 1 == pytest.approx(-0.0030, abs=2e-4)
    assert eigen.estimated_error == 0 and eigen.converged is True
    assert time.flutter_speed == pytest.approx(eigen.flutter_speed, rel=2e-5)
    run = af.simulate(case.replace({"run.steps": 100}))
    assert len(run.history["cn"]) == 101 and len(run.wake["x"]) == 0


def test_lco_equals_the_cli(run_cli):
    overrides = {**COARSE, "flow.reduced_velocity": 2.2}
    out = run_cli("lco", *sets(overrides))
    doc = json.loads((out / "lco.json").read_text())
    got = af.lco(af.Case(overrides))
    for k in ("settled", "frequency", "amplitude", "mean", "rms", "character", "steps",
              "amplitude_error_discretisation", "frequency_error_discretisation", "amplitude_uncertainty"):
        assert got[k] == doc[k], k
        assert getattr(got, k) == doc[k], k
    assert isinstance(got, af.LcoResult) and "periodic" in repr(got)
    if got["amplitude_uncertainty"] is not None:
        assert "+-" in repr(got)
    assert got["settled"] and got["character"] == "periodic"
    assert got["window"]["alpha"].shape == got["window"]["time"].shape
    assert len(got["poincare"]["alpha"]) == doc["character_evidence"]["poincare_points"]


def test_bifurcation_equals_the_cli(run_cli):
    out = run_cli("bifurcation", "--speeds", "2.1,2.2", "--preset-angles", "0", "--direction", "up", "--no-flutter", *sets(COARSE))
    doc = json.loads((out / "bifurcation.json").read_text())
    got = af.bifurcation(af.Case(COARSE), speeds=[2.1, 2.2], preset_angles=[0], direction="up", flutter_search=False)
    assert got["results"] == doc["results"]
    assert got["hopf"] == doc["hopf"]
    assert isinstance(got, af.BifurcationResult) and got.hopf == doc["hopf"]
    assert {k: v for k, v in got.to_dict().items() if k != "wall_time_s"} == {
        k: v for k, v in doc.items() if k != "wall_time_s"
    }


LEE_CUBIC = {
    "aero.model": "wagner",
    "section.mass_ratio": 100.0,
    "section.frequency_ratio": 0.2,
    "section.elastic_axis": -0.5,
    "section.cg_offset": 0.25,
    "structure.pitch_cubic": 3.0,
}

LEE_HARVESTER = {
    **LEE_CUBIC,
    "harvester.dof": "plunge",
    "harvester.coupling": 0.05,
}


def test_harvest_equals_the_cli(run_cli):
    out = run_cli("harvest", "--speeds", "7.5", "--loads", "0.1,1", *sets(LEE_HARVESTER))
    doc = json.loads((out / "harvest.json").read_text())
    # At 1.2 V_F the cycles reach 20 deg of pitch: flagged as separated.
    with pytest.warns(af.AccuracyWarning, match="lesp_critical"):
        got = af.harvest(af.Case(LEE_HARVESTER), speeds=[7.5], loads=[0.1, 1.0])
    assert isinstance(got, af.HarvestResult) and "cut-in" in repr(got)
    assert got["cut_in"] == doc["cut_in"] and got["power"] == doc["power"]
    speeds, loads, power = got.power_map()
    assert list(speeds) == [7.5] and list(loads) == [0.1, 1.0]
    assert power.shape == (1, 2) and (power > 0).all()
    # The same cycle from lco: its harvest and its voltage and power arrays.
    cycle = af.lco(af.Case({**LEE_HARVESTER, "flow.reduced_velocity": 7.5, "harvester.load": 1.0}))
    assert cycle["harvester"]["mean_power"] == power[0, 1]
    assert cycle["window"]["power"].mean() == pytest.approx(power[0, 1], rel=1e-12)
    with pytest.raises(af.InputError, match="harvester.dof"):
        af.harvest()


def test_response_equals_the_cli_and_sears(run_cli):
    held = {"motion.kind": "fixed", "aero.load_scheme": "second_order"}
    out = run_cli("response", "--frequencies", "0.1,0.5,1", *sets(held))
    doc = json.loads((out / "response.json").read_text())
    got = af.response(af.Case(held), frequencies=[0.1, 0.5, 1.0])
    assert isinstance(got, af.ResponseResult) and "held" in repr(got)
    assert got["points"] == doc["points"]
    k, cl = got.transfer("cl")
    _, exact = got.transfer("cl_exact")
    assert list(k) == [0.1, 0.5, 1.0]
    assert np.allclose(cl, exact, rtol=0.01)
    with pytest.raises(af.InputError, match="--input"):
        af.response(input="heave")


def test_the_example_runs(tmp_path):
    pytest.importorskip("matplotlib")
    script = ROOT / "examples" / "python" / "flutter_vs_preset_angle.py"
    env = {"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"}
    subprocess.run([sys.executable, str(script), "--out", str(tmp_path / "vf.png"), "--elements", "10"], check=True, env=env)
    assert (tmp_path / "vf.png").stat().st_size > 10_000


def test_stubs_match_the_module():
    pytest.importorskip("mypy")
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "aeroflutter", "--ignore-missing-stub"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_help_is_useful():
    import pydoc

    text = pydoc.render_doc(af.flutter, renderer=pydoc.plaintext)
    assert "preset_angles" in text and "flutter speed at each preset angle" in text
    assert "Table 1" in af.Case.table1.__doc__
    assert "dotted" in af.Case.replace.__doc__
    assert "GIL" in af.Simulation.run.__doc__


def test_continuation_equals_the_cli(run_cli):
    out = run_cli("continuation", "--speeds", "5:10", *sets(LEE_CUBIC))
    doc = json.loads((out / "continuation.json").read_text())
    with pytest.warns(af.AccuracyWarning) as record:
        got = af.continuation(af.Case(LEE_CUBIC), speeds=(5.0, 10.0))
    # Past 15 deg of pitch and past the LESP criterion: both said.
    messages = [str(w.message) for w in record]
    assert any("15 deg" in m for m in messages) and any("lesp_critical" in m for m in messages)
    assert isinstance(got, af.ContinuationResult) and "supercritical" in repr(got)
    assert got["character"] == "supercritical"
    assert got["runs"][0]["orbits"] == doc["runs"][0]["orbits"]
    b = got.branch(0)
    assert b["stable"].dtype == bool and b["stable"][:-1].all()
    # Amplitudes grow from the Hopf point along the stable branch.
    assert b["pitch_amplitude"][0] < 0.01 and (np.diff(b["pitch_amplitude"]) > 0).all()
    mu = got.multipliers(0)
    assert mu.dtype == complex and mu.shape[0] == len(b["reduced_velocity"])
    assert (np.abs(mu) < 1).all()
    with pytest.raises(af.InputError, match="--speeds"):
        af.continuation(af.Case(LEE_CUBIC), speeds=(7.0, 9.0))
    # The vortex lattice with a wake shorter than one period of its cycle.
    with pytest.raises(af.InputError, match="wake-length"):
        af.continuation(af.Case({"aero.elements": 10}), wake_length=3.0)
