#!/usr/bin/env python3
"""The contained explosion's measures from a run's plotfiles (issue #14, §5.4.2).

Usage: fig16-18-can.py RUN_DIR [--station X] [--json OUT] [--figures PREFIX --times T1,T2,T3]

From every plotfile of RUN_DIR (a run of verification/contained-explosion/can-quarter.toml):
  - the detonation front along the axis: the largest x at which the explosive's pressure
    in the axis row (the cells next to y = 0, z = 0) exceeds 1 GPa (the unreacted
    explosive is at 1e-4 GPa, the CJ pressure is 37.7 GPa); the detonation speed is the
    least-squares slope of front position against time over the plotfiles whose front is
    between 3 mm past the ignition disk and 2 mm before the explosive's far end;
  - the can's outer radius at the station x (default 17, mid-can): the largest r = y of
    the cells in the z = 0 row with a copper fraction above 1/2;
  - the departure from the y <-> z symmetry of the quarter can (max |f(x,y,z) - f(x,z,y)|
    of the pressure and the copper fraction): grid-orientation effects.
--figures writes, for each of --times (the plotfiles at those times), the pressure on the
two symmetry planes (z = 0: x-y; y = 0: x-z) side by side, mixed cells drawn by their
cell-average pressure with the copper's fraction contour 1/2 over them (PNG).
"""
import argparse
import glob
import json
import os

import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "convergence"))
from cesfverify.fields import Plotfile  # noqa: E402


def load(path):
    """The plotfile's fields (indexed [i, j, k], x first), its time and its cell size."""
    pf = Plotfile(path)
    return pf.data, pf.time, float(pf.dx[0])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--station", type=float, default=17.0)
    ap.add_argument("--json")
    ap.add_argument("--figures")
    ap.add_argument("--times", default="1.30,2.39,4.43")
    a = ap.parse_args()
    files = sorted(f for f in glob.glob(os.path.join(a.run, "plt*.h5")) if "_failed" not in f)
    rows = []
    for f in files:
        u, t, dx = load(f)
        p = u["explosive_pressure"][:, 0, 0]  # the axis row (j = 0, k = 0), along x
        x = (np.arange(p.size) + 0.5) * dx
        hot = np.nonzero(p > 1.0)[0]
        front = float(x[hot[-1]] + 0.5 * dx) if hot.size else float("nan")
        cu = u["fraction_copper"][int(a.station / dx), :, 0]  # z = 0 row at the station, along y
        inside = np.nonzero(cu > 0.5)[0]
        radius = float((inside[-1] + 1) * dx) if inside.size else float("nan")
        # The can is axisymmetric and the quarter's two symmetry planes are alike, so the
        # solution is even under y <-> z: its departure measures grid-orientation effects.
        asym_p = float(np.abs(u["pressure"] - u["pressure"].transpose(0, 2, 1)).max())
        asym_f = float(np.abs(u["fraction_copper"] - u["fraction_copper"].transpose(0, 2, 1)).max())
        rows.append({"t": t, "front": front, "radius": radius, "yz_asymmetry_pressure": asym_p,
                     "yz_asymmetry_copper_fraction": asym_f, "max_pressure": float(u["pressure"].max())})
    fit = [r for r in rows if 7.7 + 3 < r["front"] < 27.1 - 2]
    D = float(np.polyfit([r["t"] for r in fit], [r["front"] for r in fit], 1)[0]) if len(fit) >= 2 else float("nan")
    for r in rows:
        print(f"t = {r['t']:7.4f}  front x = {r['front']:7.3f}  outer radius at x = {a.station}: {r['radius']:7.3f}  "
              f"y<->z asymmetry: pressure {r['yz_asymmetry_pressure']:.3g} (max {r['max_pressure']:.3g}), copper "
              f"fraction {r['yz_asymmetry_copper_fraction']:.3g}")
    print(f"detonation speed along the axis {D:.4f} km/s from {len(fit)} plotfiles "
          f"(D_CJ = 8.8860; {100 * (D / 8.8859634 - 1):+.2f} %)")
    if a.json:
        with open(a.json + ".tmp", "w") as fo:
            json.dump({"rows": rows, "detonation_speed": D, "fit_points": len(fit)}, fo, indent=1)
        os.replace(a.json + ".tmp", a.json)
    if a.figures:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        times = [float(s) for s in a.times.split(",")]
        for tt in times:
            best = min(files, key=lambda f: abs(load(f)[1] - tt))
            u, t, dx = load(best)
            fig, ax = plt.subplots(1, 2, figsize=(11, 3.6))
            for axis, (name, sl) in zip(ax, [("z = 0 (x-y)", (slice(None), slice(None), 0)),
                                              ("y = 0 (x-z)", (slice(None), 0, slice(None)))]):
                P = u["pressure"][sl].T  # rows: y (or z)
                L = u["fraction_copper"][sl].T
                ny, nx = P.shape
                ext = [0, nx * dx, 0, ny * dx]
                im = axis.imshow(P, origin="lower", extent=ext, cmap="inferno", vmin=0, vmax=40, aspect="equal")
                axis.contour((np.arange(nx) + 0.5) * dx, (np.arange(ny) + 0.5) * dx, L, levels=[0.5], colors="c",
                             linewidths=0.8)
                axis.set_title(f"pressure [GPa] on {name}, t = {t:.2f} µs")
                axis.set_xlabel("x [mm]")
            fig.colorbar(im, ax=ax, shrink=0.8)
            out = f"{a.figures}-t{tt:.2f}.png"
            fig.savefig(out + ".tmp.png", dpi=110)
            os.replace(out + ".tmp.png", out)
            plt.close(fig)
            print("wrote", out)


if __name__ == "__main__":
    main()
