#!/usr/bin/env python3
"""L1 errors and observed orders of the shock tubes against their exact cell averages.

Usage: convergence.py BUILD_DIR OUT_DIR [DECK ...]   (default: every deck of this folder)
For each deck and each of 100, 200, 400, 800, 1600 cells: `cesf run` (final plotfile)
and `cesf-exact --cells N` (exact cell averages); the L1 error of density, velocity and
pressure, and the order between successive resolutions, as a Markdown table.
"""
import csv
import glob
import os
import subprocess
import sys

import h5py
import numpy as np

CELLS = [100, 200, 400, 800, 1600]


def final_plotfile(run_dir):
    files = sorted(f for f in os.listdir(run_dir) if f.startswith("plt") and f.endswith(".h5"))
    return os.path.join(run_dir, files[-1])


def numerical(path):
    with h5py.File(path, "r") as f:
        names = [f.attrs[f"component_{i}"].decode() for i in range(int(f.attrs["num_components"]))]
        lev = f["level_0"]
        boxes, offsets, data = lev["boxes"][:], lev["data:offsets=0"][:], lev["data:datatype=0"][:]
        n = int(lev.attrs["prob_domain"][1]) + 1
        out = np.zeros((len(names), n))
        for b, box in enumerate(boxes):
            lo, hi = int(box[0]), int(box[1])
            out[:, lo:hi + 1] = data[offsets[b]:offsets[b + 1]].reshape(len(names), hi - lo + 1)
    return {k: out[i] for i, k in enumerate(names)}


def exact(path):
    with open(path) as f:
        rows = list(csv.reader(l for l in f if not l.startswith("#")))
    head = rows[0]
    vals = np.array([[float(x) for x in r] for r in rows[1:]])
    return {k: vals[:, i] for i, k in enumerate(head)}


def main():
    build, out = sys.argv[1], sys.argv[2]
    here = os.path.dirname(os.path.abspath(__file__))
    decks = sys.argv[3:] or sorted(glob.glob(os.path.join(here, "*.toml")))
    print("| tube | cells | L1(rho) | order | L1(u) | order | L1(p) | order |")
    print("|---|---|---|---|---|---|---|---|")
    for deck in decks:
        name = os.path.splitext(os.path.basename(deck))[0]
        prev = None
        for n in CELLS:
            rd, ed = os.path.join(out, f"{name}-{n}"), os.path.join(out, f"{name}-{n}-exact")
            subprocess.run([f"{build}/cesf", "run", deck, "--set", f"grid.cells=[{n}]", "--set",
                            "output.plot_interval=0", "--out", rd, "-q"], check=True, stdout=subprocess.DEVNULL)
            subprocess.run([f"{build}/cesf-exact", deck, "--cells", str(n), "--points", "2", "--out", ed],
                           check=True, stdout=subprocess.DEVNULL)
            num, ex = numerical(final_plotfile(rd)), exact(os.path.join(ed, "exact-cells.csv"))
            e = [np.mean(np.abs(num["density"] - ex["rho"])),
                 np.mean(np.abs(num["velocity_x"] - ex["u"])),
                 np.mean(np.abs(num["pressure"] - ex["p"]))]
            assert min(num["density"].min(), num["pressure"].min()) > 0, f"{name} {n}: non-positive state"
            orders = ["" if prev is None else f"{np.log2(p / c):.2f}" for p, c in zip(prev or e, e)]
            print(f"| {name} | {n} | {e[0]:.3e} | {orders[0]} | {e[1]:.3e} | {orders[1]} | {e[2]:.3e} | {orders[2]} |",
                  flush=True)
            prev = e


if __name__ == "__main__":
    main()
