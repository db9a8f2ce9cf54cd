#!/usr/bin/env python3
"""The copper ring (issue #14): no grid-orientation artefact in its expansion.

Usage: check_ring.py CESF DECK WORK

Runs DECK (verification/three-phase/copper-ring.toml: explosive inside a copper ring,
vacuum outside, ignited at the centre; a quarter plane) at its own cells (80 x 80, 0.3 per
cell) and at twice the resolution. The exact solution is axisymmetric, so the ring's
outer radius must not depend on the angle to the grid beyond the discretization error.
For 9 sectors of 10 degrees each the script integrates the non-vacuum area A_k (each cell
sampled at 8 x 8 points, its fraction taken uniform), r_k = sqrt(2 A_k / dtheta), the
sector's equivalent outer radius; likewise the inner radius from the explosive's area
and the copper's mass per sector.

Asserted, at t_end:
- both runs end with every state admissible and the ledger balanced (the run checks
  both after each step and fails otherwise; the residual is reported);
- the ring moved out by more than a cell (so the measures below see a moving interface);
- the spread max_k r_k - min_k r_k is below one cell at 80 x 80: a grid-orientation
  artefact no larger than the interface's own resolution;
- the spread at 160 x 160 is at most half that at 80 x 80: the artefact is a
  discretization error, converging at first order or better (a bias of the method
  towards the grid's directions would not shrink).
Reported too: the x <-> y mirror asymmetry of the copper fraction (the quarter plane is
symmetric about the diagonal; the method's sweeps are not, and the detonation front,
physically unstable, amplifies their round-off).
Writes WORK/ring-measures.json.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "convergence"))
from cesfverify.fields import Plotfile  # noqa: E402
from cesfverify.runs import run_deck  # noqa: E402

SECTORS = 9
SUB = 8


def sector_measures(path):
    """Per 10-degree sector: outer and inner equivalent radii and the copper's mass."""
    p = Plotfile(path)
    dx = p.dx
    x, y = p.centres(0), p.centres(1)
    o = (np.arange(SUB) + 0.5) / SUB - 0.5
    X = x[:, None, None, None] + o[None, None, :, None] * dx[0] + 0 * y[None, :, None, None]
    Y = y[None, :, None, None] + o[None, None, None, :] * dx[1] + 0 * x[:, None, None, None]
    sector = np.minimum((np.arctan2(Y, X) / (np.pi / 2) * SECTORS).astype(int), SECTORS - 1)
    w = dx[0] * dx[1] / SUB**2
    dtheta = np.pi / 2 / SECTORS

    def per_sector(f):
        F = np.broadcast_to(f[:, :, None, None], sector.shape)
        return np.array([F[sector == k].sum() * w for k in range(SECTORS)])

    alpha_cu = p.field("fraction_copper")
    r_out = np.sqrt(2 * per_sector(1 - p.field("fraction_vacuum")) / dtheta)
    r_in = np.sqrt(2 * per_sector(p.field("fraction_explosive")) / dtheta)
    mass = per_sector(alpha_cu * p.field("copper_density"))
    asym = np.abs(alpha_cu - alpha_cu.T)
    return {"t": p.time, "dx": float(dx[0]), "r_out": r_out.tolist(), "r_in": r_in.tolist(),
            "r_out_spread": float(r_out.max() - r_out.min()), "r_in_spread": float(r_in.max() - r_in.min()),
            "r_out_mean": float(r_out.mean()), "r_in_mean": float(r_in.mean()),
            "copper_mass_spread": float((mass.max() - mass.min()) / mass.mean()),
            "mirror_asymmetry_max": float(asym.max()), "mirror_asymmetry_mean": float(asym.mean())}


def main():
    cesf, deck, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    ok = True
    results = {}
    for cells in (80, 160):
        summary, last = run_deck(cesf, deck, f"{work}/ring{cells}",
                                 [f"grid.cells=[{cells},{cells}]", f"grid.max_box_size={cells // 2}"])
        m = sector_measures(last)
        m["steps"] = summary["steps"]
        m["ledger_residual"] = summary["metrics"]["ledger.residual_max"]
        results[cells] = m
        print(f"{cells} x {cells}: t = {m['t']:.3f} after {m['steps']} steps; outer radius {m['r_out_mean']:.3f} "
              f"(spread over angle {m['r_out_spread']:.3f}), inner {m['r_in_mean']:.3f} "
              f"(spread {m['r_in_spread']:.3f}); copper mass spread {m['copper_mass_spread']:.2e}; "
              f"x<->y asymmetry of the copper fraction max {m['mirror_asymmetry_max']:.2e} "
              f"mean {m['mirror_asymmetry_mean']:.2e}; ledger {m['ledger_residual']:.2e}")
        print("   outer radius by sector (0-10, ..., 80-90 degrees):", np.round(m["r_out"], 3).tolist())
        if summary["status"] != "ok":
            print("  the run failed")
            ok = False
    coarse, fine = results[80], results[160]
    if not coarse["r_out_mean"] - 14.0 > coarse["dx"]:
        print("the ring did not move out by a cell")
        ok = False
    if not coarse["r_out_spread"] < coarse["dx"]:
        print(f"outer radius varies over angle by {coarse['r_out_spread']:.3f}, more than a cell ({coarse['dx']})")
        ok = False
    if not fine["r_out_spread"] <= 0.5 * coarse["r_out_spread"]:
        print("the spread over angle does not converge at first order")
        ok = False
    with open(f"{work}/ring-measures.json.tmp", "w") as f:
        json.dump(results, f, indent=1)
    os.replace(f"{work}/ring-measures.json.tmp", f"{work}/ring-measures.json")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
