#!/usr/bin/env python3
"""Checks verification/interface-advection/sheet_error.py, the deformation sphere's error at
any time against exact fractions by back-tracing, on two short runs of cesf.

Usage: check_sheet_error.py CESF DECK OUT_DIR

1. A whole period at 16³ (the flow map over [0, T] is the identity): the tool's exact
   fractions at T are its fractions at 0 (same samples, pre-images equal to RK4's error),
   so by the triangle inequality its L1 at T differs from the run's own shape error
   Σ|Λ(T) − Λ(0)| V by at most its L1 at t = 0, Σ|Λ_S − Λ(0)| V (the sampling error; the
   run's initial fractions are the sphere's exact ones).
2. The field itself, at 32³ to t = 0.1 (the sphere has moved about 0.05, a third of its
   radius): the tool's L1 then is the scheme's error over 13 steps plus sampling (measured
   2.8e-4), far below the volume the interface swept, V_s = t ∫|u·n| dA over the sphere
   (1.5e-2); a tracer whose field had the wrong sign would miss by about 2 V_s (measured
   2.5e-2), one with u's factor 2 dropped by 5.8e-3. Asserted: L1 ≤ 0.25 V_s (3.8e-3), and
   the sampling's share (the L1 at t = 0, 1.1e-4) ≤ 0.25 V_s.
"""
import json
import math
import os
import subprocess
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
tool = os.path.join(here, "..", "..", "verification", "interface-advection", "sheet_error.py")
sys.path.insert(0, os.path.join(here, "..", "..", "verification", "interface-advection"))
from sheet_error import velocity  # noqa: E402

cesf, deck, out = sys.argv[1], sys.argv[2], sys.argv[3]
fail = []
os.makedirs(out, exist_ok=True)


def run(name, cells, t_end):
    d = os.path.join(out, name)
    subprocess.run([cesf, "run", deck, "--out", d, "-q", "--set", f"grid.cells=[{cells},{cells},{cells}]",
                    "--set", f"run.t_end={t_end}", "--set", "vof.flux=polyhedra",
                    "--set", "vof.reconstruction=elvira-slab"], check=True)
    j = os.path.join(out, name + ".json")
    subprocess.run([sys.executable, tool, d, "--json", j], check=True, stdout=subprocess.DEVNULL)
    with open(j) as f:
        res = json.load(f)["plotfiles"]
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    return res, summary


# 1. The period.
res, summary = run("period-16", 16, 3.0)
first, last = res[0], res[-1]
shape = summary["metrics"]["sphere.shape_error_L1"] if "metrics" in summary else None
if shape is None:
    fail.append("summary.json has no metrics.sphere.shape_error_L1")
else:
    diff = abs(last["L1"] - shape)
    print(f"period at 16^3: tool L1(T) {last['L1']:.4e}, run's shape error {shape:.4e}, "
          f"|difference| {diff:.2e} <= tool L1(0) {first['L1']:.2e}")
    if not diff <= first["L1"] * (1 + 1e-9):
        fail.append(f"L1(T) {last['L1']} and the shape error {shape} differ by more than L1(0) {first['L1']}")

# 2. The field at t = 0.1.
t_end = 0.1
res, _ = run("short-32", 32, t_end)
first, last = res[0], res[-1]
# V_s: t ∫|u·n| dA over the sphere at t = 0 (u changes by cos(πt/T) ≥ 0.99 over the run).
c, r = np.array([0.35, 0.35, 0.35]), 0.15
th, ph = np.meshgrid((np.arange(400) + 0.5) * math.pi / 400, (np.arange(800) + 0.5) * 2 * math.pi / 800, indexing="ij")
n = np.array([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)]).reshape(3, -1)
u = velocity(c[:, None] + r * n, 0.0, 3.0)
dA = (r * r * np.sin(th) * (math.pi / 400) * (2 * math.pi / 800)).ravel()
vs = t_end * float((np.abs((u * n).sum(0)) * dA).sum())
print(f"t = {last['time']:.3g} at 32^3: tool L1 {last['L1']:.3e}, at t = 0 {first['L1']:.3e}, swept volume {vs:.3e}")
if not last["L1"] <= 0.25 * vs:
    fail.append(f"L1 at t = {last['time']} is {last['L1']}, above a quarter of the swept volume {vs}")
if not first["L1"] <= 0.25 * vs:
    fail.append(f"the sampling error {first['L1']} is above a quarter of the swept volume {vs}")
if fail:
    sys.exit("FAIL: " + "; ".join(fail))
print("ok")
