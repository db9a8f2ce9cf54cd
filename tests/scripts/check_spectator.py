#!/usr/bin/env python3
"""A phase that takes no part changes nothing (issue #14, three-phase levels).

Usage: check_spectator.py CESF DECK3 DECK2 WORK NORMAL BOUND [--set K=V ...]

Runs DECK3 (three phases by [[coupled.phase]]: copper, gas and a vacuum the waves do not
reach) and DECK2 (the same copper-gas problem as two phases), both with the --set
options, and compares their last plotfiles in the cells with NORMAL . x < BOUND (cell
centres; NORMAL given as "nx,ny,nz"). The three-phase path reconstructs every phase's
planes on its own, renormalizes the fractions by eq. (26) with the moduli and pairs the
phases cell by cell; the two-phase path negates phase 0's planes and has sum Lambda = 1 by
construction. Both start from the same data to round-off, so they must agree to
round-off grown over the run: each field within 1e-10 of its largest magnitude (the
measured differences are 1e-14 to 2e-12 after 400 steps in 1D and 50 in 2D; an O(h)
discrepancy of the method would be 1e-2). Also checks the three-phase run's ledger
(residual below 1e-13: round-off of the sums) and that the vacuum phase was there.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "convergence"))
from cesfverify.fields import Plotfile  # noqa: E402
from cesfverify.runs import run_deck  # noqa: E402

cesf, deck3, deck2, work, normal, bound = sys.argv[1:7]
sets = [s for s in sys.argv[7:] if s != "--set"]
n = np.array([float(x) for x in normal.split(",")])
bound = float(bound)


def load(path):
    """The plotfile's fields, n . x at the cell centres, and its time."""
    pf = Plotfile(path)
    grids = np.meshgrid(*[pf.centres(d) for d in range(pf.dim)], indexing="ij")
    proj = sum(n[d] * grids[d] for d in range(pf.dim))
    return pf.data, proj, pf.time


s3, p3 = run_deck(cesf, deck3, f"{work}/three", sets)
s2, p2 = run_deck(cesf, deck2, f"{work}/two", sets)
a, proj, ta = load(p3)
b, _, tb = load(p2)
ok = True
if ta != tb:
    print(f"the runs ended at different times {ta} and {tb}")
    ok = False
mask = proj < bound
fields = ["fraction_copper", "fraction_gas", "copper_density", "copper_velocity_x", "copper_pressure",
          "gas_density", "gas_velocity_x", "gas_pressure"]
for k in fields:
    scale = np.abs(b[k][mask]).max()
    diff = np.abs(a[k][mask] - b[k][mask]).max()
    print(f"{k:20s} max |three - two| = {diff:.3e} (largest |value| {scale:.3e})")
    if not diff <= 1e-10 * scale:
        print(f"  {k}: differs by more than round-off")
        ok = False
if not a["fraction_vacuum"].max() > 0:
    print("the vacuum phase is missing from the three-phase run")
    ok = False
r = s3["metrics"]["ledger.residual_max"]
print(f"three-phase ledger residual {r:.3e}")
if not r < 1e-13:
    ok = False
sys.exit(0 if ok else 1)
