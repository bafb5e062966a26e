"""The flutter speed of the Table 1 section against its preset angle of
attack (the paper's Fig. 5), with the error bar of each point and
Theodorsen's classical value, drawn with matplotlib.

    pip install ./crates/aeroflutter-py matplotlib
    python examples/python/flutter_vs_preset_angle.py --out flutter_vs_preset_angle.png
"""

import argparse
import warnings

import matplotlib

import aeroflutter as af

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--out", default="flutter_vs_preset_angle.png", help="figure file")
parser.add_argument("--elements", type=int, default=20, help="bound elements (aero.elements)")
parser.add_argument("--method", default="eigen", choices=["eigen", "time", "both"],
                    help="eigen: the linearised UVLM (a second); time: the paper's damping search (a minute)")
args = parser.parse_args()

if matplotlib.get_backend().lower() != "agg" and __name__ == "__main__":
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

case = af.Case({"aero.elements": args.elements})
angles = [0, 2, 4, 6, 8, 10, 12]
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always", af.AccuracyWarning)
    results = af.flutter(case, preset_angles=angles, method=args.method, progress=True)
classical = af.theodorsen(case)["flutter_speed"]

fig, ax = plt.subplots(figsize=(7, 4.5))
for method, marker in (("time", "o"), ("eigen", "s")):
    rows = [r for r in results if r.method == method]
    if not rows:
        continue
    a = [r.preset_angle_deg for r in rows]
    v = [r.flutter_speed for r in rows]
    # The error bar: from the reported value to the extrapolated one.
    err = [abs(r.extrapolated_flutter_speed - r.flutter_speed) if r.error_estimate_reliable else 0.0
           for r in rows]
    ax.errorbar(a, v, yerr=err, marker=marker, capsize=3, label=f"UVLM ({method}), {args.elements} elements")
first = [r for r in results if r.method == results[0].method]
ax.plot([r.preset_angle_deg for r in first if r.error_estimate_reliable],
        [r.extrapolated_flutter_speed for r in first if r.error_estimate_reliable], "k:",
        label="extrapolated in the elements")
ax.axhline(classical, color="gray", ls="--", label=f"Theodorsen (preset 0): {classical:.4f}")
ax.set_xlabel("preset angle alpha0 [deg]")
ax.set_ylabel("flutter speed V_F = U / (b w_alpha)")
ax.set_title("Flutter speed against preset angle")
ax.legend()
fig.tight_layout()
fig.savefig(args.out, dpi=120)

for r in results:
    bar = (f"extrapolated {r.extrapolated_flutter_speed:.5f}  estimated error {100 * r.estimated_error:.2f} %"
           if r.error_estimate_reliable else "no error estimate (the refinement levels disagree)")
    print(f"{r.preset_angle_deg:5.1f} deg  {r.method:5}  V_F = {r.flutter_speed:.5f}  {bar}")
for w in caught:
    print("warning:", w.message)
print(f"figure: {args.out}")
