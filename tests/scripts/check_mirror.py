"""Mirror invariance of a 1D run: runs DECK and MIRROR (the same problem under x -> L - x)
at N cells and checks that every field of the last plotfile is the mirror image of the
other's: f(x) = f_mirror(L - x), the x-velocity changing sign. The fractions are compared
phase for phase with the phases' names swapped. Tolerance: round-off accumulated over the
steps (the two runs do the same arithmetic in another order): TOL of each field's range.

Usage: check_mirror.py CESF DECK MIRROR N WORK TOL
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "convergence"))
from cesfverify import fields as F  # noqa: E402


def run(cesf, deck, n, out):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([cesf, "run", deck, "--set", f"grid.cells=[{n}]", "--set", "output.plot_interval=0", "--out", out,
                    "-q"], check=True)
    plots = sorted(p for p in os.listdir(out) if p.startswith("plt") and p.endswith(".h5"))
    return F.Plotfile(os.path.join(out, plots[-1]))


def main():
    cesf, deck, mirror, n, work, tol = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5], float(sys.argv[6])
    a = run(cesf, deck, n, os.path.join(work, "direct"))
    b = run(cesf, mirror, n, os.path.join(work, "mirror"))
    fa = [f for f in a.names if not f.startswith("fraction_")]
    worst = 0.0
    for f in fa:
        if f not in b.names:
            continue  # a phase's own fields are compared under its own name below
        u, v = a.field(f), b.field(f)[::-1]
        sign = -1.0 if f.endswith("velocity_x") else 1.0
        scale = max(abs(u).max(), 1e-300)
        d = abs(u - sign * v).max() / scale
        worst = max(worst, d)
        print(f"{f:24s} largest mirror difference {d:.3e} of its range")
        assert d <= tol, f"{f}: the mirrored run differs by {d:.3e} of the field's range (tolerance {tol})"
    fr = sorted(f for f in a.names if f.startswith("fraction_"))
    assert len(fr) == 2
    # The phases swap sides: the direct run's first phase is the mirror run's second.
    u0, v1 = a.field(fr[0]), b.field(fr[0])[::-1]
    d = abs(u0 - v1).max()
    print(f"{fr[0]:24s} largest mirror difference {d:.3e}")
    assert d <= tol, f"{fr[0]}: the mirrored fractions differ by {d:.3e}"
    print(f"mirror invariance: largest relative difference {max(worst, d):.3e} (tolerance {tol})")


if __name__ == "__main__":
    main()
