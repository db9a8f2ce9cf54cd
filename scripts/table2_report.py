"""make run's report of the Table II run: the profiles of density, velocity and normal
stress at t_end against the exact solution (cesf-exact, cell averages), as a PNG, and the
L1 errors printed.

Usage: table2_report.py BUILD RUN_DIR DECK
"""
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "convergence"))
from cesfverify import fields as F  # noqa: E402


def main():
    build, run_dir, deck = sys.argv[1:4]
    plots = sorted(p for p in os.listdir(run_dir) if p.startswith("plt") and p.endswith(".h5"))
    pf = F.Plotfile(os.path.join(run_dir, plots[-1]))
    n = pf.field("density").shape[0]
    exact_dir = os.path.join(run_dir, "exact")
    subprocess.run([os.path.join(build, "cesf-exact"), deck, "--cells", str(n), "--points", "2", "--out", exact_dir],
                   check=True, stdout=subprocess.DEVNULL)
    cols = F.read_exact_cells(os.path.join(exact_dir, "exact-cells.csv"))
    x = pf.centres(0)
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    print(f"Table II at {n} cells, t = {pf.time:g} us: L1 errors against the exact solution (Chapman-Jouguet limit)")
    for ax, (name, label) in zip(axes, [("density", "density [g/cc]"), ("velocity_x", "velocity [km/s]"),
                                        ("sigma_xx", "sigma_xx [GPa]")]):
        u, ref = pf.field(name), F.exact_field(cols, name)
        ax.plot(cols["x"], ref, "k-", lw=1, label="exact")
        ax.plot(x, u, "o", ms=2.5, label=f"cesf, {n} cells")
        ax.set_ylabel(label)
        e = F.error_norms(u - ref)
        print(f"  {name:11s} L1 {e['L1']:.4e}   Linf {e['Linf']:.4e}")
    axes[0].legend()
    axes[-1].set_xlabel("x [mm]")
    fig.suptitle(f"Table II (Miller & Colella 2002), t = {pf.time:g} us")
    fig.tight_layout()
    png = os.path.join(run_dir, "table2-profiles.png")
    tmp = png + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, png)  # never half-written
    print(f"profiles: {png}")


if __name__ == "__main__":
    main()
