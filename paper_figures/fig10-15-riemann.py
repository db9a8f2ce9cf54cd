"""Figs. 10-15 of Miller & Colella (2002): stress, velocity and density of the solid-fluid
(Table II, inert variant: the structure the paper's text describes for Figs. 10-12) and
the solid-vacuum (Table III) Riemann problems at t = 10 us, computed by the coupled solver
at the paper's resolutions (100, 200, 400 and 200, 400, 800 cells, CFL 0.7), with the
exact solution (cesf-exact, 2001 points) drawn in. One PNG per figure, written under a
temporary name and renamed.

Usage: fig10-15-riemann.py BUILD OUT
"""
import os
import shutil
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(here)
sys.path.insert(0, os.path.join(top, "convergence"))
from cesfverify import fields as F  # noqa: E402

PROBLEMS = [
    ("solid-fluid", "verification/solid-fluid/table2-inert-coupled.toml", [100, 200, 400],
     [(10, "sigma_xx", "sigma_xx [GPa]", "Stress"), (11, "velocity_x", "velocity [km/s]", "Velocity"),
      (12, "density", "density [g/cc]", "Density")]),
    ("solid-vacuum", "verification/solid-vacuum/table3-coupled.toml", [200, 400, 800],
     [(13, "sigma_xx", "sigma_xx [GPa]", "Stress"), (14, "velocity_x", "velocity [km/s]", "Velocity"),
      (15, "density", "density [g/cc]", "Density")]),
]


def main():
    build, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    for name, deck, cells, figs in PROBLEMS:
        work = os.path.join(out, f"fig-{name}")
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        # The exact solution, point values.
        subprocess.run([os.path.join(build, "cesf-exact"), os.path.join(top, deck), "--points", "2001", "--out",
                        os.path.join(work, "exact")], check=True, stdout=subprocess.DEVNULL)
        # The runs, one .dat file of cell values each.
        for n in cells:
            run_dir = os.path.join(work, f"run-{n}")
            subprocess.run([os.path.join(build, "cesf"), "run", os.path.join(top, deck), "--set", f"grid.cells=[{n}]",
                            "--set", "output.plot_interval=0", "--out", run_dir, "-q"], check=True)
            plots = sorted(p for p in os.listdir(run_dir) if p.startswith("plt") and p.endswith(".h5"))
            pf = F.Plotfile(os.path.join(run_dir, plots[-1]))
            with open(os.path.join(work, f"run-{n}.dat"), "w") as f:
                f.write("# x density velocity_x sigma_xx fraction\n")
                frac = pf.field(pf.names[0])  # the first phase's fraction
                for i, x in enumerate(pf.centres(0)):
                    # velocity where a material is (the mixture's is 0 in vacuum)
                    vals = [pf.field(c)[i] for c in ("density", "velocity_x", "sigma_xx")]
                    f.write(f"{x:.10g} " + " ".join(f"{v:.10g}" for v in vals) + f" {frac[i]:.6g}\n")
        # The exact point values as a whitespace table (vacuum: nan, not drawn).
        pts = F.read_exact_cells(os.path.join(work, "exact", "exact-points.csv"))
        with open(os.path.join(work, "exact.dat"), "w") as f:
            vals = [pts[c] for c in ("rho", "u", "sigma_xx")]  # point values (not averages)
            for i, x in enumerate(pts["x"]):
                f.write(f"{x:.10g} " + " ".join(f"{v[i]:.10g}" for v in vals) + "\n")
        for fig, field, label, what in figs:
            dcol = {"density": 2, "velocity_x": 3, "sigma_xx": 4}[field]
            curves = [f"'exact.dat' using 1:{dcol} with lines lw 2 lc rgb 'black' title 'exact'"]
            for k, n in enumerate(cells):
                curves.append(f"'run-{n}.dat' using 1:{dcol} with points pt {[7, 5, 9][k]} ps 0.45 title '{n} cells'")
            png = f"fig{fig}-{name}-{field}.png"
            pair = name.replace("-", "–")
            script = f"""set terminal pngcairo size 900,520 font ",10" noenhanced
set output '{png}.tmp'
set title 'Fig. {fig}: {what} for the one-dimensional {pair} Riemann problem, t = 10 us (cesf, coupled)'
set grid
set key bottom left
set xlabel 'x [mm]'
set ylabel '{label}'
set datafile missing 'nan'
plot {", ".join(curves)}
"""
            p = subprocess.run(["gnuplot"], input=script, text=True, cwd=work, capture_output=True)
            if p.returncode != 0:
                raise SystemExit(f"gnuplot failed for Fig. {fig}: {p.stderr.strip()}")
            os.replace(os.path.join(work, png + ".tmp"), os.path.join(out, png))
            print(os.path.join(out, png))


if __name__ == "__main__":
    main()
