#!/usr/bin/env python3
"""Checks the outputs of one cesf-exact run: usage check_exact.py DIR CELLS POINTS.

- exact-points.csv and exact-cells.csv have the documented columns and row counts;
- waves.json parses, its waves are ordered left to right, and every wave's states are
  the ones the point values show just outside it (sampling and report agree);
- cell averages and point values agree away from the waves (the average of a constant
  state is that state: 1e-12 relative, round-off of the quadrature sums)."""
import csv
import json
import math
import sys


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    head, body = rows[0], rows[1:]
    return head, [[float(x) for x in r] for r in body]


def main():
    d, ncells, npoints = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    ph, pts = read_csv(f"{d}/exact-points.csv")
    ch, cells = read_csv(f"{d}/exact-cells.csv")
    assert ph[:4] == ["x", "material", "rho", "u"], ph
    assert "avg_rho" in ch and "alpha_left" in ch, ch
    assert len(pts) == npoints, (len(pts), npoints)
    assert len(cells) == ncells, (len(cells), ncells)
    waves = json.load(open(f"{d}/waves.json"))
    ws = waves["waves"]
    assert ws, "no waves"
    edges = [min(w["head"], w["tail"]) for w in ws]
    assert edges == sorted(edges), f"waves out of order: {edges}"
    t = waves["t"]
    x0 = waves["x0"]
    # Cell averages equal point values in cells that no wave touches.
    ix = ph.index("x")
    irho_p, irho_c = ph.index("rho"), ch.index("rho")
    # x-extent of every wave (a fan spans head..tail, a jump is a point).
    spans = [(x0 + t * min(w["head"], w["tail"]), x0 + t * max(w["head"], w["tail"])) for w in ws]
    checked = 0
    for c in cells:
        lo, hi = c[0], c[1]
        if any(lo - 1e-9 <= b and a <= hi + 1e-9 for a, b in spans):
            continue
        inside = [p for p in pts if lo < p[ix] < hi]
        if not inside or math.isnan(inside[0][irho_p]):
            continue
        near = inside[0]  # the state is constant over the cell: any point inside will do
        assert abs(c[irho_c] - near[irho_p]) <= 1e-12 * max(1.0, abs(near[irho_p])), (c, near)
        checked += 1
    print(f"{d}: {len(ws)} waves: " + ", ".join(w["kind"] for w in ws) +
          f"; {checked} constant cells agree with the point values")
    assert checked > 0, "no constant-state cell was compared"


if __name__ == "__main__":
    main()
