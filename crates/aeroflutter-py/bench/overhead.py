"""Python's overhead on the default case, measured in one run against the
command line (interleaved repetitions, medians).

    python crates/aeroflutter-py/bench/overhead.py [--repeat 5] [--bin target/release/aeroflutter]

Reports the wall time of `aeroflutter simulate --quiet` (a process: start,
run, files and figures), of `af.simulate()` (the same run, arrays instead of
files), and the part of `af.simulate()` outside the time loop (case
checks, the solver's set-up, the conversion of the history and the wake to
numpy arrays), as a fraction of the command line's time.
"""

import argparse
import pathlib
import statistics
import subprocess
import tempfile
import time

import aeroflutter as af

root = pathlib.Path(__file__).resolve().parents[3]
parser = argparse.ArgumentParser()
parser.add_argument("--repeat", type=int, default=5)
parser.add_argument("--bin", default=str(root / "target" / "release" / "aeroflutter"))
args = parser.parse_args()

case = af.Case.table1()
cli, py, outside = [], [], []
with tempfile.TemporaryDirectory() as tmp:
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        subprocess.run([args.bin, "simulate", "--quiet", "--out", tmp], check=True)
        cli.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        run = af.simulate(case)
        py.append(time.perf_counter() - t0)
        outside.append(py[-1] - run.summary["wall_time_s"])

c, p, o = (statistics.median(x) for x in (cli, py, outside))
print(f"default case ({run.history.rows - 1} steps), medians of {args.repeat}:")
print(f"  aeroflutter simulate --quiet : {c:.3f} s")
print(f"  af.simulate()                : {p:.3f} s  ({100 * (p / c - 1):+.1f} % against the CLI)")
print(f"  outside the time loop        : {o * 1e3:.1f} ms  ({100 * o / c:.2f} % of the CLI's time)")
