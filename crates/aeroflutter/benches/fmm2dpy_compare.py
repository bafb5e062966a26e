"""Times the Flatiron fmm2d (PyPI `fmm2dpy`) on the wake of `benches/fmm.rs`.

The same points and circulations as the Rust benchmark's `wake(n)`: a sheet
with a rolled-up vortex every tenth point. `cfmm2d` with charges and the
gradient (the velocity), at eps = 1e-12, best of three.

fmm2dpy needs numpy < 2, so give it its own virtual environment:

    python3 -m venv /tmp/fmm2d-venv
    /tmp/fmm2d-venv/bin/pip install "numpy<2" fmm2dpy
    OMP_NUM_THREADS=1 /tmp/fmm2d-venv/bin/python crates/aeroflutter/benches/fmm2dpy_compare.py

and run ours on one thread in the same window of time:

    FMM_SIZES=100000 FMM_ORDERS=24,32 cargo bench -p aeroflutter --bench fmm

With a second argument `uniform` (`... fmm2dpy_compare.py 100000 uniform`)
it times a compact cloud instead, one point per unit area in a square with
circulations uniform in (-1e-3, 1e-3), as `FMM_CLOUD=uniform` does for ours
(the same distribution, not the same random points).
"""

import sys
import time

import fmm2dpy
import numpy as np

n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
cloud = sys.argv[2] if len(sys.argv) > 2 else "sheet"
if cloud == "uniform":
    rng = np.random.default_rng(12345)
    side = np.sqrt(n)
    x = side * rng.random(n)
    y = side * rng.random(n)
    g = 2e-3 * (rng.random(n) - 0.5)
else:
    i = np.arange(n, dtype=float)
    x = 20.0 + 0.5 * i
    y = 2.0 * np.sin(0.05 * i)
    t = (np.arange(n) // 10) * 0.7
    rolled = (np.arange(n) % 10) == 0
    x = np.where(rolled, x + 0.3 * np.cos(t), x)
    y = np.where(rolled, y + 0.3 * np.sin(t), y)
    g = 1e-3 * np.cos(0.05 * i)
sources = np.vstack([x, y])
best = float("inf")
for _ in range(3):
    t0 = time.perf_counter()
    fmm2dpy.cfmm2d(eps=1e-12, sources=sources, charges=g.astype(complex), pg=2)
    best = min(best, time.perf_counter() - t0)
print(f"fmm2dpy cfmm2d N={n} {cloud} eps=1e-12 pg=2 (gradient): {best:.4f} s")
