#!/usr/bin/python3
"""The coupled solver with the interface at an angle to the grid reproduces the 1D run.

Usage: check_oblique.py CESF CESF_EXACT DECK_2D DECK_1D N WORK

Runs DECK_2D (a [riemann] tube along coupled.normal with its point s = 50 at (50, 60),
the tube coordinate s = n·(x − (50, 60)) + 50: Table II inert or Table III at 30°) at the
cell size 100/N mm of the 1D
tube DECK_1D on N cells (the same cell size), and compares both with the exact solution
of cesf-exact: the mean over cells of |q − q̄_exact| for ρ, the normal velocity and the
pressure, q̄_exact the exact solution averaged over the cell (8 × 8 points, the exact
profile of 2001 points interpolated), over the cells whose centres are within 20 mm of
the centre line along the plane and within 45 mm of the tube's centre along it (the
region the boundaries' corners cannot reach in 10 µs: see the deck).

Accepted: every 2D error is at most 1.25 (|n_x| + |n_y|) = 1.71 times the 1D error at
the same cell size. The method along an oblique normal has the truncation error of the
1D method to leading order (the tube is resolved by the same h, its cells cut at other
offsets, so the ratio scatters about 1 by the sub-cell phase of the waves: 25 %), and an
oblique interface cuts |n_x| + |n_y| = 1.37 times as many cells per unit length of the
tube as an aligned one, which scales the errors that sit in the cut cells. Measured,
Table II at N = 100: ratios 0.88 (ρ), 0.78 (u_n), 0.90 (P); at N = 200: 0.86, 0.83, 0.83,
the 2D errors halving with h (orders 1.02, 0.97, 1.00). Table III at N = 100: 1.05, 1.20,
1.23; at N = 200: 1.33, 1.26, 1.31 (the 2D errors converge at 0.83, 0.92, 0.88 between
them, the 1D ones at 1.17, 0.99, 0.96: the oblique free surface lags, see
verification/solid-vacuum/README.md). The copper's velocity left unrotated
(in the grid frame: a wrong state rotation) gives errors 9–20 times the 1D ones (ρ 0.29,
u_n 0.26, P 2.0 at N = 100), far outside the bound.
"""
import csv
import glob
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "convergence"))
from cesfverify import fields as F  # noqa: E402

cesf, exact, deck2, deck1, N, work = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5]), sys.argv[6]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
# The 2D grid at the 1D run's cell size 100/N mm: the deck's extents divided by it.
import tomllib  # noqa: E402
with open(deck2, "rb") as f:
    g2 = tomllib.load(f)["grid"]
cells2 = [round((b - a) * N / 100) for a, b in zip(g2["lo"], g2["hi"])]
subprocess.run([cesf, "run", deck2, "--set", f"grid.cells=[{cells2[0]},{cells2[1]}]", "--out", f"{work}/2d", "-q"],
               check=True)
subprocess.run([cesf, "run", deck1, "--set", f"grid.cells=[{N}]", "--out", f"{work}/1d", "-q"], check=True)
subprocess.run([exact, deck1, "--points", "2001", "--out", f"{work}/exact"], check=True, capture_output=True)
rows = [line for line in open(f"{work}/exact/exact-points.csv") if not line.startswith("#")]
table = list(csv.DictReader(rows))
ex = {k: np.array([float(r[k]) for r in table]) for k in ("x", "rho", "u", "p")}

n = np.array([np.sqrt(3) / 2, 0.5])
t = np.array([-0.5, np.sqrt(3) / 2])
centre = np.array([50.0, 60.0])
g = (np.arange(8) + 0.5) / 8


def exact_average(key, X, Y, h, s_of):
    acc = 0.0
    for a in g:
        for b in g:
            acc = acc + np.interp(s_of(X + (a - 0.5) * h[0], Y + (b - 0.5) * h[1]), ex["x"], ex[key])
    return acc / 64


def errors(folder, two_d):
    pf = F.Plotfile(sorted(glob.glob(f"{folder}/plt*.h5"))[-1])
    if two_d:
        X, Y = np.meshgrid(pf.centres(0), pf.centres(1), indexing="ij")
        h = pf.dx
        s_of = lambda x, y: (x - centre[0]) * n[0] + (y - centre[1]) * n[1] + 50  # noqa: E731
        s = s_of(X, Y)
        mask = (np.abs((X - centre[0]) * t[0] + (Y - centre[1]) * t[1]) < 20) & (np.abs(s - 50) < 45)
        un = pf.field("velocity_x") * n[0] + pf.field("velocity_y") * n[1]
    else:
        X = pf.centres(0)
        Y = np.zeros_like(X)
        h = [pf.dx[0], 0.0]
        s_of = lambda x, y: x  # noqa: E731
        mask = np.abs(X - 50) < 45
        un = pf.field("velocity_x")
    out = {}
    for name, key, val in (("rho", "rho", pf.field("density")), ("u_n", "u", un), ("p", "p", pf.field("pressure"))):
        ref = exact_average(key, X, Y, h, s_of)
        keep = mask & np.isfinite(ref)  # the oracle has no velocity in vacuum
        out[name] = float(np.abs(val - ref)[keep].mean())
    return out


# The bound: 25 % for the sub-cell phase scatter, times |n_x| + |n_y| = 1.37, the number
# of cells an oblique interface cuts per unit length of the tube relative to an aligned
# one (errors that sit in the cut cells, such as a free surface's, scale with it).
BOUND = 1.25 * (abs(n[0]) + abs(n[1]))
e2, e1 = errors(f"{work}/2d", True), errors(f"{work}/1d", False)
bad = []
for k in e1:
    ratio = e2[k] / e1[k]
    print(f"{k}: 2D at 30 degrees {e2[k]:.3e}, 1D {e1[k]:.3e}, ratio {ratio:.2f}")
    if not ratio <= BOUND:
        bad.append(k)
if bad:
    print("the oblique run is not as accurate as the 1D one in " + ", ".join(bad))
    sys.exit(1)
