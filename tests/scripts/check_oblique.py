#!/usr/bin/python3
"""The coupled solver with the interface at an angle to the grid reproduces the 1D run.

Usage: check_oblique.py CESF CESF_EXACT DECK_MD DECK_1D N WORK CENTRE

Runs DECK_MD (a [riemann] tube along coupled.normal in 2D or 3D with its point s = 50 at
CENTRE, e.g. "50,60" or "60,60,60": the tube coordinate s = n·(x − CENTRE) + 50; Table II
inert or Table III at 30°, Table II along a body diagonal) at the cell size 100/N mm of
the 1D
tube DECK_1D on N cells (the same cell size), and compares both with the exact solution
of cesf-exact: the mean over cells of |q − q̄_exact| for ρ, the normal velocity and the
pressure, q̄_exact the exact solution averaged over the cell (8 × 8 points, the exact
profile of 2001 points interpolated; 8^D points in 2D, 5^D in 3D), over the cells whose
centres are within 20 mm of the centre line (the line along n through CENTRE) and within
45 mm of CENTRE along it (the region the plane's contact with the boundaries cannot
reach in 10 µs: see the decks).

Accepted: every multi-D error is at most 1.25 Σ|n_d| times the 1D error at the same cell
size (1.71 at 30° in 2D, 2.17 along the 3D diagonal). The method along an oblique normal has the truncation error of the
1D method to leading order (the tube is resolved by the same h, its cells cut at other
offsets, so the ratio scatters about 1 by the sub-cell phase of the waves: 25 %), and an
oblique interface cuts Σ|n_d| (1.37 at 30°, 1.73 along the diagonal) times as many cells
per unit length of the tube as an aligned one, which scales the errors that sit in the cut cells. Measured,
Table II at N = 100: ratios 0.88 (ρ), 0.78 (u_n), 0.90 (P); at N = 200: 0.86, 0.83, 0.83,
the 2D errors halving with h (orders 1.02, 0.97, 1.00). Table III at N = 100: 1.05, 1.20,
1.23; at N = 200: 1.33, 1.26, 1.31 (the 2D errors converge at 0.83, 0.92, 0.88 between
them, the 1D ones at 1.17, 0.99, 0.96: the oblique free surface lags, see
verification/solid-vacuum/README.md). The copper's velocity left unrotated
(in the grid frame: a wrong state rotation) gives errors 9–20 times the 1D ones (ρ 0.29,
u_n 0.26, P 2.0 at N = 100), far outside the bound.

Also checked: the oblique plane cuts cells down to the floor 1e-7 of eq. (27) (measured
1.0e-7 in every case), and no step is shortened by them (every step but the last at the
deck's CFL number); the ledger's residual is reported (4e-15 in 2D, 1.2e-13 in 3D).
"""
import csv
import glob
import os
import shutil
import subprocess
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "convergence"))
from cesfverify import fields as F  # noqa: E402

cesf, exact, deck2, deck1, N, work = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5]), sys.argv[6]
centre = np.array([float(v) for v in sys.argv[7].split(",")])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
# The multi-D grid at the 1D run's cell size 100/N mm: the deck's extents divided by it.
with open(deck2, "rb") as f:
    deckmd = tomllib.load(f)
g2 = deckmd["grid"]
dim = len(g2["lo"])
cells2 = [round((b - a) * N / 100) for a, b in zip(g2["lo"], g2["hi"])]
n = np.array(deckmd["coupled"]["normal"][:dim], dtype=float)
n /= np.linalg.norm(n)
subprocess.run([cesf, "run", deck2, "--set", "grid.cells=[" + ",".join(map(str, cells2)) + "]", "--out", f"{work}/md",
                "-q"], check=True)
subprocess.run([cesf, "run", deck1, "--set", f"grid.cells=[{N}]", "--out", f"{work}/1d", "-q"], check=True)
subprocess.run([exact, deck1, "--points", "2001", "--out", f"{work}/exact"], check=True, capture_output=True)
rows = [line for line in open(f"{work}/exact/exact-points.csv") if not line.startswith("#")]
table = list(csv.DictReader(rows))
ex = {k: np.array([float(r[k]) for r in table]) for k in ("x", "rho", "u", "p")}


def exact_average(key, X, h, s_of, m):
    """The exact profile averaged over each cell (m points per direction)."""
    g = (np.arange(m) + 0.5) / m
    acc = 0.0
    for offs in np.array(np.meshgrid(*([g] * len(X)), indexing="ij")).reshape(len(X), -1).T:
        acc = acc + np.interp(s_of([X[d] + (offs[d] - 0.5) * h[d] for d in range(len(X))]), ex["x"], ex[key])
    return acc / m ** len(X)


def errors(folder, multi):
    pf = F.Plotfile(sorted(glob.glob(f"{folder}/plt*.h5"))[-1])
    if multi:
        X = np.meshgrid(*[pf.centres(d) for d in range(dim)], indexing="ij")
        h = pf.dx
        s_of = lambda x: sum((x[d] - centre[d]) * n[d] for d in range(dim)) + 50  # noqa: E731
        along = s_of(X) - 50
        off2 = sum((X[d] - centre[d] - along * n[d]) ** 2 for d in range(dim))
        mask = (off2 < 20.0 ** 2) & (np.abs(along) < 45)
        un = sum(pf.field("velocity_" + "xyz"[d]) * n[d] for d in range(dim))
        m = 8 if dim == 2 else 5
    else:
        X = [pf.centres(0)]
        h = [pf.dx[0]]
        s_of = lambda x: x[0]  # noqa: E731
        mask = np.abs(X[0] - 50) < 45
        un = pf.field("velocity_x")
        m = 8
    out = {}
    for name, key, val in (("rho", "rho", pf.field("density")), ("u_n", "u", un), ("p", "p", pf.field("pressure"))):
        ref = exact_average(key, X, h, s_of, m)
        keep = mask & np.isfinite(ref)  # the oracle has no velocity in vacuum
        out[name] = float(np.abs(val - ref)[keep].mean())
    return out


# The bound: 25 % for the sub-cell phase scatter, times Σ|n_d|, the number of cells an
# oblique interface cuts per unit length of the tube relative to an aligned one (errors
# that sit in the cut cells, such as a free surface's, scale with it).
BOUND = 1.25 * float(np.abs(n).sum())
e2, e1 = errors(f"{work}/md", True), errors(f"{work}/1d", False)
bad = []
for k in e1:
    ratio = e2[k] / e1[k]
    print(f"{k}: {dim}D oblique {e2[k]:.3e}, 1D {e1[k]:.3e}, ratio {ratio:.2f} (bound {BOUND:.2f})")
    if not ratio <= BOUND:
        bad.append(k)
# Tiny cut cells: an oblique plane cuts cells at every offset, down to the floor of eq. 27
# (1e-7); they must neither shorten the step (every step but the last, which lands on
# t_end, at the deck's CFL number: the stable step of §5.4 ignores the fractions) nor
# break conservation (the ledger: the run itself stops above 1e-10; reported here).
import json  # noqa: E402
with open(f"{work}/md/summary.json") as f:
    summary = json.load(f)
smallest = summary["metrics"]["coupled.smallest_fraction"]
cfl = deckmd["run"]["cfl"]
steps = [line.split() for line in open(f"{work}/md/run.log") if not line.startswith("#") and line.strip()]
short = [st[0] for st in steps[:-1] if abs(float(st[3]) - cfl) > 5e-5]  # printed to 4 decimals
print(f"smallest fraction {smallest:.3e}; {len(steps)} steps, {len(short)} shorter than CFL {cfl} before the last; "
      f"ledger residual at most {summary['metrics']['ledger.residual_max']:.1e}")
if not smallest < 1e-5:
    bad.append(f"no tiny cut cell (smallest fraction {smallest:.3e}): the case does not test them")
if short:
    bad.append(f"steps {short[:5]} ran below the CFL number: small cells limited the step")
if bad:
    print("the oblique run fails: " + "; ".join(bad))
    sys.exit(1)
