"""The same 1D problem run on a 1D, a 2D and a 3D grid (uniform in y and z, periodic there)
gives the 1D solution in every row: each plot field of the 2D and 3D runs equals the 1D
run's to TOL of the field's range. The steps are fixed (run.steps), so every run takes
the same Δt. This checks the D > 1 paths of a run (ELVIRA, the space-time apertures,
the extension over 3^D neighbourhoods, the cut-cell update, the CTU transverse terms,
which vanish for uniform rows) against the 1D one.

Usage: check_dims.py CESF DECK N STEPS WORK TOL
"""
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "convergence"))
from cesfverify import fields as F  # noqa: E402


def run(cesf, deck, dim, n, steps, out, lo, hi):
    shutil.rmtree(out, ignore_errors=True)
    cells = [n] + [2] * (dim - 1)
    h = (hi - lo) / n
    args = [cesf, "run", deck, "--set", f"run.dim={dim}", "--set", f"run.steps={steps}", "--set",
            "output.plot_interval=0", "--set", f"grid.cells=[{','.join(map(str, cells))}]",
            "--set", f"grid.lo=[{','.join([repr(lo)] + ['0.0'] * (dim - 1))}]",
            "--set", f"grid.hi=[{','.join([repr(hi)] + [repr(2 * h)] * (dim - 1))}]", "--out", out, "-q"]
    for ax in "yz"[: dim - 1]:
        args += ["--set", f"boundary.{ax}_lo=periodic", "--set", f"boundary.{ax}_hi=periodic"]
    subprocess.run(args, check=True)
    plots = sorted(p for p in os.listdir(out) if p.startswith("plt") and p.endswith(".h5"))
    return F.Plotfile(os.path.join(out, plots[-1]))


def main():
    cesf, deck, n, steps, work, tol = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5], float(sys.argv[6])
    import tomllib
    with open(deck, "rb") as f:
        g = tomllib.load(f)["grid"]
    lo, hi = float(g.get("lo", [0.0])[0]), float(g.get("hi", [1.0])[0])
    one = run(cesf, deck, 1, n, steps, os.path.join(work, "d1"), lo, hi)
    worst = 0.0
    for dim in (2, 3):
        pf = run(cesf, deck, dim, n, steps, os.path.join(work, f"d{dim}"), lo, hi)
        for f in one.names:
            u = one.field(f)
            v = pf.field(f).reshape(n, -1)
            scale = max(np.abs(u).max(), 1e-300)
            d = np.abs(v - u[:, None]).max() / scale
            worst = max(worst, d)
            assert d <= tol, f"{f}: the {dim}D run differs from the 1D one by {d:.3e} of its range (tolerance {tol})"
        print(f"{dim}D: every field equals the 1D run's (largest difference so far {worst:.3e} of a field's range)")


if __name__ == "__main__":
    main()
