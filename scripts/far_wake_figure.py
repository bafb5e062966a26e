"""Time per step against step, free and amalgamated far wake.

Reads target/far_wake_steps.csv, written by
`cargo bench -p aeroflutter --bench far_wake`, and writes
docs/images/far_wake_steps.png. Needs matplotlib.
"""

import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
source = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "target" / "far_wake_steps.csv"
target = ROOT / "docs" / "images" / "far_wake_steps.png"

runs = defaultdict(lambda: ([], [], []))
with open(source, newline="") as f:
    for row in csv.DictReader(f):
        step, wake, t = runs[(row["case"], row["far_wake"])]
        step.append(int(row["step"]))
        wake.append(int(row["wake_vortices"]))
        t.append(float(row["step_time_s"]) * 1e3)


def windowed(values, width=200):
    """Median over consecutive windows of `width` steps (the machine is shared)."""
    out = []
    for k in range(0, len(values) - width + 1, width):
        w = sorted(values[k : k + width])
        out.append(w[width // 2])
    return out


names = {"limit_cycle": "limit cycle (V = 2.90, 4 deg)", "calm": "calm (V = 2.0)"}
colours = {"limit_cycle": "tab:red", "calm": "tab:blue"}
styles = {"free": "-", "amalgamate": "--"}
fig, (ax_t, ax_n) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
for (case, far), (step, wake, t) in sorted(runs.items()):
    label = f"{names.get(case, case)}, {far}"
    width = 200
    med = windowed(t, width)
    centres = [step[k + width // 2] for k in range(0, len(t) - width + 1, width)]
    ax_t.plot(centres, med, styles[far], color=colours.get(case), label=label)
    ax_n.plot(step, wake, styles[far], color=colours.get(case), label=label)
# Where amalgamation starts: the first step whose amalgamated wake is
# smaller than the free one.
free, amal = runs.get(("calm", "free")), runs.get(("calm", "amalgamate"))
if free and amal:
    start = next(s for s, a, b in zip(free[0], free[1], amal[1]) if b < a)
    for ax in (ax_t, ax_n):
        ax.axvline(start, color="0.5", lw=0.8, ls=":")
    ax_n.annotate(
        "amalgamation begins\n(20 chords downstream)",
        (start, 0.5 * max(free[1])),
        xytext=(8, 0),
        textcoords="offset points",
        fontsize=8,
        color="0.3",
    )
ax_t.set_xlabel("step")
ax_t.set_ylabel("time per step (ms, median of 200 steps)")
ax_t.set_title("cost of a step")
ax_t.set_ylim(bottom=0)
ax_t.set_xlim(left=0)
ax_n.set_xlabel("step")
ax_n.set_ylabel("wake vortices")
ax_n.set_title("size of the wake")
ax_n.set_ylim(bottom=0)
ax_n.set_xlim(left=0)
ax_t.legend(loc="upper left", fontsize=8)
fig.suptitle("Far-wake amalgamation: the cost per step stops growing (Table 1 section, 20 elements)", fontsize=10)
target.parent.mkdir(parents=True, exist_ok=True)
fig.savefig(target, dpi=110)
print(f"wrote {target}")
