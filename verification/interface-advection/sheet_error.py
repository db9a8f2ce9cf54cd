#!/usr/bin/env python3
"""The shape error of a sphere in LeVeque's 3D deformation field at any time of a run,
against the exact fractions of that time, and where on the sphere it comes from.

Usage: sheet_error.py RUN_DIR [--plot N ...] [--samples S] [--steps K] [--axis X,Y,Z]
                      [--slices X1,X2,... --png FILE]

RUN_DIR is the output folder of a `physics = "vof"` run of deformation-sphere-3d.toml (any
resolution and options): its deck.resolved.toml gives the field's period T and the first
phase's sphere, its plotfiles the fractions (component 0) and their times.

The exact fractions at time t: the field is smooth and its flow map invertible, so a point
x is inside the deformed sphere at t when its pre-image at t = 0 is inside the sphere.
Each cell of a band — the cells with Λ > 0 and those within four cells of them whose
centre's pre-image is inside, grown by two cells — is sampled at S³ midpoints, each
traced back from t to 0 by K steps of the classical Runge–Kutta method (the field's own
period and formula, as src/advection/VelocityField.hpp states it). The sampling is the estimate's only error of
note: the L1 at t = 0, where a run's fractions are the sphere's exact ones, is that error
itself, and the sum of the exact fractions is printed beside the sphere's volume 4πr³/3
(RK4's error at K = 150, against K = 1200 on random points: 1.6e-7 in position
from T/2, 8e-7 from T, below 1e-4 of a 128³ cell).

Printed per plotfile: Σ|Λ − Λ_exact| V over the band, and split by cone about the sphere's
centre — the angle between `axis` (default (1, 1, 1)) and the direction of the cell
centre's pre-image from the centre — the L1 error, its positive (material in excess) and
negative (material missing) parts, and the exact volume of the cone. With --png, slices
x = const of the numerical fractions with the exact interface drawn over them, and the
exact region coloured by the cone angle of its pre-image.
"""
import argparse
import glob
import math
import os
import sys
import tomllib

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "scripts"))
from compare_runs import domain_values  # noqa: E402


def velocity(p, t, period):
    """LeVeque's deformation field at points p (3 × n) and time t (VelocityField.hpp)."""
    x, y, z = p
    g = math.cos(math.pi * t / period)
    s = np.sin
    return np.array([2 * s(np.pi * x) ** 2 * s(2 * np.pi * y) * s(2 * np.pi * z) * g,
                     -s(2 * np.pi * x) * s(np.pi * y) ** 2 * s(2 * np.pi * z) * g,
                     -s(2 * np.pi * x) * s(2 * np.pi * y) * s(np.pi * z) ** 2 * g])


def pre_image(p, t, period, steps):
    """The points p (3 × n) at time t traced back to t = 0 (RK4, `steps` equal steps)."""
    h = -t / steps
    tau = t
    for _ in range(steps):
        k1 = velocity(p, tau, period)
        k2 = velocity(p + 0.5 * h * k1, tau + 0.5 * h, period)
        k3 = velocity(p + 0.5 * h * k2, tau + 0.5 * h, period)
        k4 = velocity(p + h * k3, tau + h, period)
        p = p + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        tau += h
    return p


def cone_angle(p0, centre, axis):
    """The angle (degrees) between axis and p0 − centre, and |p0 − centre|."""
    d = p0 - centre[:, None]
    r = np.sqrt((d ** 2).sum(0))
    c = (axis[:, None] * d).sum(0) / np.maximum(r, 1e-300)
    return np.degrees(np.arccos(np.clip(c, -1, 1))), r


def dilate(mask, iterations):
    """mask grown by `iterations` cells through faces (no wrap at the domain's edges)."""
    out = mask.copy()
    for _ in range(iterations):
        grown = out.copy()
        for ax in range(out.ndim):
            lo = [slice(None)] * out.ndim
            hi = [slice(None)] * out.ndim
            lo[ax], hi[ax] = slice(0, -1), slice(1, None)
            grown[tuple(lo)] |= out[tuple(hi)]
            grown[tuple(hi)] |= out[tuple(lo)]
        out = grown
    return out


def read_run(run):
    path = os.path.join(run, "deck.resolved.toml")
    if not os.path.isfile(path):
        sys.exit(f"{run}: no deck.resolved.toml (not the output folder of a cesf run)")
    with open(path, "rb") as f:
        deck = tomllib.load(f)
    vel = deck.get("advection", {}).get("velocity", {})
    if vel.get("kind") != "analytic" or vel.get("name") != "deformation":
        sys.exit(f"{run}: advection.velocity is not the analytic 'deformation' field")
    shape = deck["vof"]["phase"][0]["shape"]
    if shape.get("type") != "sphere":
        sys.exit(f"{run}: the first vof.phase is not a sphere")
    return float(vel["period"]), np.array(shape["center"], float), float(shape["radius"])


def exact_fractions(cells, N, lo, dx, t, period, centre, radius, S, steps, chunk=4000):
    """The exact fractions of the cells (k, j, i arrays) at time t by S³ midpoint samples."""
    kk, jj, ii = cells
    off = (np.arange(S) + 0.5) / S
    oz, oy, ox = (o.ravel() for o in np.meshgrid(off, off, off, indexing="ij"))
    out = np.empty(len(ii))
    for c0 in range(0, len(ii), chunk):
        sl = slice(c0, c0 + chunk)
        p = np.array([(lo[0] + (ii[sl, None] + ox[None]) * dx[0]).ravel(),
                      (lo[1] + (jj[sl, None] + oy[None]) * dx[1]).ravel(),
                      (lo[2] + (kk[sl, None] + oz[None]) * dx[2]).ravel()])
        p0 = pre_image(p, t, period, steps)
        inside = ((p0 - centre[:, None]) ** 2).sum(0) < radius ** 2
        out[sl] = inside.reshape(-1, S ** 3).mean(1)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--plot", type=int, nargs="*", help="plotfile indices in time order (default: all)")
    ap.add_argument("--samples", type=int, default=4, help="S: S^3 samples per cell (default 4)")
    ap.add_argument("--steps", type=int, default=150, help="K: RK4 steps of the back-trace (default 150)")
    ap.add_argument("--axis", default="1,1,1", help="the cones' axis (default 1,1,1)")
    ap.add_argument("--slices", default="", help="x of the slices of --png, e.g. 0.45,0.65,0.8")
    ap.add_argument("--png", default="", help="a figure of the slices of the last plotfile chosen")
    ap.add_argument("--json", default="", help="also write the numbers to this file")
    a = ap.parse_args()
    if a.samples < 1 or a.steps < 1:
        sys.exit("--samples and --steps must be at least 1")
    period, centre, radius = read_run(a.run)
    axis = np.array([float(v) for v in a.axis.split(",")])
    if axis.shape != (3,) or not np.linalg.norm(axis) > 0:
        sys.exit(f"--axis {a.axis}: three numbers, not all 0")
    axis /= np.linalg.norm(axis)
    files = sorted(glob.glob(os.path.join(a.run, "plt*.h5")))
    if not files:
        sys.exit(f"{a.run}: no plotfiles")
    chosen = [files[i] for i in a.plot] if a.plot else files
    bins = [0, 30, 60, 90, 120, 150, 180.0001]
    results = []
    print(f"# {a.run}: T = {period}, sphere r = {radius} at {centre.tolist()}, "
          f"{a.samples}^3 samples per cell, axis {np.round(axis, 4).tolist()}")
    for path in chosen:
        with h5py.File(path, "r") as f:
            t = float(f.attrs["time"])
            lo = np.array(list(f.attrs["prob_lo"]), float)
            dx = np.array(list(f["level_0"].attrs["vec_dx"]), float)
        lam = domain_values(path)[0]
        N = lam.shape
        V = float(np.prod(dx))
        def centres(cells):
            kc, jc, ic = cells
            return np.array([lo[0] + (ic + 0.5) * dx[0], lo[1] + (jc + 0.5) * dx[1], lo[2] + (kc + 0.5) * dx[2]])
        # The band: the cells with Λ > 0 and those within 4 cells of them whose centre's
        # pre-image is inside the sphere, grown by 2 — within 6 cells of Λ > 0, where the
        # centres are traced back once (their radius picks the band, their angle its cones).
        reach = dilate(lam > 0, 6)
        ang_c = np.full(N, np.nan)
        r_c = np.full(N, np.inf)
        ang_c[reach], r_c[reach] = cone_angle(pre_image(centres(np.nonzero(reach)), t, period, a.steps), centre, axis)
        band = dilate((lam > 0) | (dilate(lam > 0, 4) & (r_c < radius)), 2)
        cells = np.nonzero(band)
        ex = exact_fractions(cells, N, lo, dx, t, period, centre, radius, a.samples, a.steps)
        num = lam[band]
        ang = ang_c[band]
        e = num - ex
        res = {"plotfile": os.path.basename(path), "time": t, "L1": float(np.abs(e).sum() * V),
               "exact_volume": float(ex.sum() * V), "volume": float(lam.sum() * V), "cones": []}
        results.append(res)
        print(f"{os.path.basename(path)} t = {t:.6g}: L1 {np.abs(e).sum() * V:.4e} over {band.sum()} cells; "
              f"exact volume {ex.sum() * V:.6e} (sphere {4 / 3 * math.pi * radius ** 3:.6e}), "
              f"numerical {lam.sum() * V:.6e}")
        for b0, b1 in zip(bins[:-1], bins[1:]):
            s = (ang >= b0) & (ang < b1)
            res["cones"].append({"from": b0, "to": min(b1, 180), "L1": float(np.abs(e[s]).sum() * V),
                                 "excess": float(e[s & (e > 0)].sum() * V),
                                 "missing": float(-e[s & (e < 0)].sum() * V), "exact_volume": float(ex[s].sum() * V)})
            print(f"  cone {b0:3.0f}-{min(b1, 180):3.0f} deg: L1 {np.abs(e[s]).sum() * V:.3e}  "
                  f"excess {e[s & (e > 0)].sum() * V:.3e}  missing {-e[s & (e < 0)].sum() * V:.3e}  "
                  f"exact volume {ex[s].sum() * V:.3e}")
    if a.json:
        import json
        with open(a.json + ".tmp", "w") as f:
            json.dump({"run": a.run, "samples": a.samples, "plotfiles": results}, f, indent=1)
        os.replace(a.json + ".tmp", a.json)
    if a.png:
        slice_figure(lam, lo, dx, t, period, centre, radius, axis, a.steps,
                     [float(v) for v in a.slices.split(",") if v], a.png)


def slice_figure(lam, lo, dx, t, period, centre, radius, axis, steps, xs, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if not xs:
        sys.exit("--png needs --slices")
    nz, ny, nx = lam.shape
    M = 400
    fig, ax = plt.subplots(2, len(xs), figsize=(5 * len(xs), 10), squeeze=False)
    for c, x0 in enumerate(xs):
        i = min(nx - 1, max(0, int((x0 - lo[0]) / dx[0])))
        xc = lo[0] + (i + 0.5) * dx[0]
        ext = [lo[1], lo[1] + ny * dx[1], lo[2], lo[2] + nz * dx[2]]
        Y, Z = np.meshgrid(np.linspace(ext[0], ext[1], M), np.linspace(ext[2], ext[3], M))
        ang, r = cone_angle(pre_image(np.array([np.full(M * M, xc), Y.ravel(), Z.ravel()]), t, period, steps),
                            centre, axis)
        inside = (r < radius).reshape(M, M)
        ax[0, c].imshow(lam[:, :, i], origin="lower", extent=ext, cmap="Greys", vmin=0, vmax=1)
        if inside.any() and not inside.all():
            ax[0, c].contour(Y, Z, inside.astype(float), [0.5], colors="r", linewidths=0.6)
        ax[0, c].set_title(f"x = {xc:.3f}, t = {t:.3g}: Λ (grey), exact (red)")
        im = ax[1, c].imshow(np.where(inside, ang.reshape(M, M), np.nan), origin="lower", extent=ext,
                             cmap="jet", vmin=0, vmax=180)
        ax[1, c].set_title("exact, by the cone angle at t = 0 [deg]")
        for q in ax[:, c]:
            q.set_xlabel("y")
            q.set_ylabel("z")
    fig.colorbar(im, ax=ax[1, :].tolist(), shrink=0.6)
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=70)
    os.replace(tmp, out)


if __name__ == "__main__":
    main()
