"""The Bristol rig's cycles against the flow speed, in m/s and degrees.

Usage: experiments_figure.py CONTINUATION_DIR BIFURCATION_DIR [OUT.png]

Reads continuation.csv of `aeroflutter continuation cases/bristol_rig1.toml
--set aero.model=wagner --speeds 10:28m/s` (the Wagner model's branch, stable
and unstable) and bifurcation.csv of `aeroflutter bifurcation
cases/bristol_rig1.toml --speeds 13:19:1m/s --preset-angles 0 --set
initial.pitch_deg=5` (the vortex lattice, marched up and down), draws the
pitch extremes against the speed (docs/images/bristol_rig1.png by default)
and prints the Markdown table of docs/experiments.md. Needs matplotlib.
"""

import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
cont_dir, bif_dir = Path(sys.argv[1]), Path(sys.argv[2])
target = Path(sys.argv[3]) if len(sys.argv) > 3 else ROOT / "docs" / "images" / "bristol_rig1.png"


def rows(path):
    with open(path, newline="") as f:
        return [{k: (float(v) if v not in ("up", "down") else v) for k, v in r.items()} for r in csv.DictReader(f)]


orbits = rows(cont_dir / "continuation.csv")
points = rows(bif_dir / "bifurcation.csv")

fig, ax = plt.subplots(figsize=(8, 5))
for stable, style, label in [(1.0, "-", "Wagner model, stable cycles"), (0.0, "--", "Wagner model, unstable cycles")]:
    part = [o for o in orbits if o["stable"] == stable]
    ax.plot([o["speed_m_s"] for o in part], [o["pitch_amplitude_deg"] for o in part], "k" + style, label=label)
for direction, marker in [("up", "o"), ("down", "s")]:
    part = [p for p in points if p["direction"] == direction and p["settled"] == 1.0]
    ax.plot(
        [p["speed_m_s"] for p in part],
        [p["pitch_amplitude_deg"] for p in part],
        marker,
        fillstyle="none",
        label=f"vortex lattice, 20 elements, speed {direction}",
    )
ax.set_xlabel("flow speed U [m/s]")
ax.set_ylabel("pitch amplitude [deg]")
ax.set_title("Bristol rig, case 1: limit cycles against the flow speed")
ax.grid(True, alpha=0.3)
ax.legend(loc="lower right")
fig.tight_layout()
fig.savefig(target, dpi=110)

# The table: the Wagner model's cycles at whole speeds, by linear
# interpolation along each part of the branch.
print("| U (m/s) | cycle | plunge amplitude (mm) | pitch amplitude (deg) | pitch mean (deg) | frequency (Hz) |")
print("|---|---|---|---|---|---|")
for u in range(14, 19):
    for stable, name in [(0.0, "unstable"), (1.0, "stable")]:
        part = sorted((o for o in orbits if o["stable"] == stable), key=lambda o: o["speed_m_s"])
        for a, b in zip(part, part[1:]):
            if a["speed_m_s"] <= u <= b["speed_m_s"]:
                t = (u - a["speed_m_s"]) / (b["speed_m_s"] - a["speed_m_s"])
                f = lambda k: a[k] + t * (b[k] - a[k])  # noqa: E731
                mean = f("pitch_mean") * 57.29577951308232
                print(
                    f"| {u} | {name} | {f('plunge_amplitude_mm'):.2f} | {f('pitch_amplitude_deg'):.2f} | "
                    f"{mean:+.3f} | {f('frequency_hz'):.3f} |"
                )
                break
