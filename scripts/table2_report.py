"""make run's report of the Table II run: the profiles of density, velocity and normal
stress at t_end against the exact solution (cesf-exact, cell averages), as a PNG drawn by
gnuplot, and the L1 errors printed.

Usage: table2_report.py BUILD RUN_DIR DECK
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "convergence"))
from cesfverify import fields as F  # noqa: E402

PANELS = [("density", "density [g/cc]"), ("velocity_x", "velocity [km/s]"), ("sigma_xx", "sigma_xx [GPa]")]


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
    print(f"Table II at {n} cells, t = {pf.time:g} us: errors against the exact solution (Chapman-Jouguet limit)")
    with open(os.path.join(run_dir, "table2-profiles.dat"), "w") as f:
        f.write("# x " + " ".join(f"{name} exact_{name}" for name, _ in PANELS) + "\n")
        values = [(pf.field(name), F.exact_field(cols, name)) for name, _ in PANELS]
        for i, xi in enumerate(x):
            f.write(f"{xi:.10g} " + " ".join(f"{u[i]:.10g} {r[i]:.10g}" for u, r in values) + "\n")
    for (name, _), (u, ref) in zip(PANELS, values):
        e = F.error_norms(u - ref)
        print(f"  {name:11s} L1 {e['L1']:.4e}   Linf {e['Linf']:.4e}")
    # Three panels, written to a temporary name and renamed (never half-written).
    panels = []
    for k, (name, label) in enumerate(PANELS):
        c = 2 + 2 * k
        xlabel = "set xlabel 'x [mm]'" if k == len(PANELS) - 1 else "unset xlabel"
        panels.append(f"""{xlabel}
set ylabel '{label}'
plot 'table2-profiles.dat' using 1:{c + 1} with lines lw 2 lc rgb 'black' title 'exact', \\
     'table2-profiles.dat' using 1:{c} with points pt 7 ps 0.5 title 'cesf, {n} cells'""")
    script = f"""set terminal pngcairo size 800,900 font ",10" noenhanced
set output 'table2-profiles.tmp.png'
set multiplot layout 3,1 title 'Table II (Miller & Colella 2002), t = {pf.time:g} us'
set grid
set key top right
""" + "\n".join(panels) + "\nunset multiplot\n"
    p = subprocess.run(["gnuplot"], input=script, text=True, cwd=run_dir, capture_output=True)
    if p.returncode != 0:
        raise SystemExit(f"gnuplot failed: {p.stderr.strip()}")
    os.replace(os.path.join(run_dir, "table2-profiles.tmp.png"), os.path.join(run_dir, "table2-profiles.png"))
    print(f"profiles: {os.path.join(run_dir, 'table2-profiles.png')}")


if __name__ == "__main__":
    main()
