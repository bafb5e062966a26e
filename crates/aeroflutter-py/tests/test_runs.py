"""Runs: the history against the command line's, bit for bit; arrays;
divergence; Ctrl-C; the GIL; pickling a Simulation."""

import csv
import os
import pickle
import signal
import threading
import time

import numpy as np
import pytest

import aeroflutter as af

SHORT = {"aero.elements": 10, "run.steps": 400, "flow.reduced_velocity": 2.2}
COLUMNS = [
    "step", "time", "h", "alpha", "h_dot", "alpha_dot", "cn", "cm", "cl",
    "iterations", "converged", "total_circulation", "s", "h_over_b", "lesp", "cd",
    "voltage", "power", "gust_w",
]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_history_equals_the_cli_history_bit_for_bit(run_cli):
    out = run_cli("simulate", *sum((["--set", f"{k}={v}"] for k, v in SHORT.items()), []))
    header, rows = read_csv(out / "history.csv")
    run = af.simulate(af.Case(SHORT))
    assert header == list(run.history) == COLUMNS
    for j, name in enumerate(header):
        column = run.history[name]
        cli = np.array([float(r[j]) for r in rows])
        assert column.shape == (401,)
        # float() of the CLI's shortest round-trip text gives the same bits.
        assert np.array_equal(column.astype(np.float64), cli), name
    assert np.array_equal(run.history["alpha"].view(np.uint64), np.array([float(r[3]) for r in rows]).view(np.uint64))
    header, rows = read_csv(out / "wake.csv")
    for j, name in enumerate(header):
        if name == "origin":
            # te / le in the file, 0 / 1 in Python's `leading_edge`.
            flags = np.array([1.0 if r[j] == "le" else 0.0 for r in rows])
            assert np.array_equal(run.wake["leading_edge"], flags)
            continue
        assert np.array_equal(run.wake[name], np.array([float(r[j]) for r in rows])), name


def test_leading_edge_shedding_keys_and_wake():
    case = af.Case({
        "motion.kind": "fixed", "flow.preset_angle_deg": 20.0, "aero.elements": 10,
        "aero.core_radius": 0.5, "aero.leading_edge": "lesp", "run.steps": 100,
        # Free, so that every shed vortex is still there to count (shedding's
        # merge starts 5 chords behind the edge).
        "aero.far_wake": "free",
    })
    run = af.simulate(case)
    shed = run.summary["leading_edge_shedding_steps"]
    assert run.summary["leading_edge"] == "lesp" and shed > 90
    assert run.summary["attached_flow_valid"] is False
    assert int(run.wake["leading_edge"].sum()) == shed
    # |LESP| is held at the critical value in the shedding steps.
    lesp = np.abs(run.history["lesp"])
    assert lesp.max() <= 0.19 + 1e-12 and int(np.sum(lesp >= 0.19)) == shed


def test_dtypes_shapes_and_summary():
    run = af.simulate(af.Case(SHORT))
    h = run.history
    for name in COLUMNS:
        assert h[name].dtype == (np.int64 if name in ("step", "iterations", "converged") else np.float64), name
        assert h[name].shape == (h.rows,)
        assert h[name].flags.c_contiguous
    assert h.rows == 401 and h["step"][-1] == 400
    n = run.wake["x"].shape
    assert all(run.wake[k].shape == n for k in ("x", "y", "gamma", "x_over_c", "y_over_c", "leading_edge"))
    # One vortex shed per step over 40 chords; beyond 20 chords the far
    # wake is merged (the default rule), so fewer are kept.
    assert 200 < n[0] < 400
    assert run.summary["status"] == "completed" and run.summary["complete"] is True
    assert run.summary["steps_completed"] == 400
    assert run.summary["wake_vortices"] == n[0]
    assert run.summary["far_wake"]["rule"] == "amalgamate"
    # Kelvin's theorem: bound + wake circulation stays zero.
    assert np.max(np.abs(h["total_circulation"])) < 1e-10
    assert h["s"][-1] == pytest.approx(400 / 5.0)  # U t / b with b = 5 element lengths


def test_to_pandas():
    pd = pytest.importorskip("pandas")
    df = af.simulate(af.Case(SHORT)).history.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns) == COLUMNS and len(df) == 401


def test_a_diverging_run_raises_with_step_quantity_and_history():
    case = af.Case({"aero.elements": 10, "flow.reduced_velocity": 3.0, "run.max_pitch_deg": 3.0, "run.steps": 5000})
    with pytest.raises(af.SimulationError) as e:
        af.simulate(case)
    err = e.value
    assert isinstance(err, RuntimeError)
    assert err.quantity == "alpha" and abs(err.value) > np.radians(3.0)
    assert 0 < err.step < 5000
    assert "diverged at step" in str(err)
    assert err.history.rows == err.step  # the rows before the failed step
    assert np.all(np.abs(err.history["alpha"]) <= np.radians(3.0))


def test_step_by_step_equals_a_whole_run():
    case = af.Case(SHORT)
    sim = af.Simulation(case)
    states = [sim.step() for _ in range(10)]
    sim.run(390)
    run = af.simulate(case)
    assert states[0]["step"] == 1 and sim.state["step"] == 400
    for k in ("alpha", "h", "cl", "cm"):
        assert np.array_equal(sim.history[k], run.history[k])
    assert sim.state["alpha"] == run.history["alpha"][-1]


def test_pickle_round_trip_resumes_bit_for_bit():
    case = af.Case(SHORT)
    sim = af.Simulation(case)
    sim.run(150)
    copy = pickle.loads(pickle.dumps(sim))
    assert copy.state == sim.state
    sim.run(100)
    copy.run(100)
    assert copy.state == sim.state
    for k in COLUMNS:
        assert np.array_equal(copy.history[k], sim.history[k]), k
    assert np.array_equal(copy.wake["gamma"], sim.wake["gamma"])


def _interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_raises_keyboard_interrupt_promptly_and_keeps_the_simulation():
    case = af.Case({"aero.elements": 20, "run.steps": 10_000_000, "aero.wake_length": 5.0})
    sim = af.Simulation(case)
    timer = _interrupt_after(0.5)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    latency = time.monotonic() - t0 - 0.5
    timer.join()
    assert latency < 0.5, latency
    reached = sim.state["step"]
    assert 0 < reached < 10_000_000
    # Usable afterwards, and on the same trajectory as an uninterrupted run.
    sim.run(20)
    other = af.Simulation(case)
    other.run(reached + 20)
    assert other.state == sim.state


def test_ctrl_c_stops_an_analysis():
    timer = _interrupt_after(0.5)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        af.damping(af.Case({"aero.elements": 40}), speeds=[1.9, 2.0, 2.1, 2.2, 2.3, 2.4])
    timer.join()
    assert time.monotonic() - t0 < 1.0
    # The next call runs normally (the stop request was withdrawn).
    assert af.simulate(af.Case(SHORT)).summary["status"] == "completed"


def test_long_calls_release_the_gil():
    count = 0
    stop = threading.Event()

    def spin():
        nonlocal count
        while not stop.is_set():
            count += 1

    t = threading.Thread(target=spin)
    t.start()
    try:
        time.sleep(0.05)
        before = count
        t0 = time.monotonic()
        # Long enough to measure on a fast machine (1500 steps took 0.18 s).
        af.simulate(af.Case({"aero.elements": 20, "run.steps": 5000}))
        elapsed = time.monotonic() - t0
        during = count - before
    finally:
        stop.set()
        t.join()
    # A thread holding the GIL for the whole call would leave the counter
    # nearly still (one switch interval, 5 ms, at most); a free interpreter
    # counts millions per second.
    assert elapsed > 0.2
    assert during > 50_000 * elapsed, (during, elapsed)


def test_progress_callback_is_called():
    seen = []
    sim = af.Simulation(af.Case({"aero.elements": 20, "run.steps": 3000}))
    sim.run(progress=lambda done, total, message: seen.append((done, total)))
    assert seen and seen[-1] == (3000, 3000)
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:]))


def test_progress_true_shows_a_bar(capsys):
    af.simulate(af.Case(SHORT), progress=True)
    assert "simulate" in capsys.readouterr().err
