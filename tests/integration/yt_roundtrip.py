#!/usr/bin/python3
"""Round trip of cesf plotfiles through yt's Chombo frontend.

Usage: yt_roundtrip.py OUTDIR [-- WRITER_COMMAND...]

Runs the writer command (if given), which must create OUTDIR/samples.json and the
plotfiles it lists, then loads each plotfile with yt (one process for all: importing
yt is the slow part) and checks: dimensionality, domain dimensions and edges, the
field names, the number of grids, the time, that the level-0 covering grid holds
exactly (bitwise) the values written, and that yt's cell centres are where cesf put
them. Exits non-zero on any mismatch.
"""
import json
import os
import subprocess
import sys
import time

t_start = time.monotonic()
argv = sys.argv[1:]
if not argv:
    sys.exit(__doc__)
outdir = argv[0]
if len(argv) > 1:
    if argv[1] != "--" or len(argv) < 3:
        sys.exit(__doc__)
    subprocess.run(argv[2:], check=True)
t_written = time.monotonic()

import numpy as np  # noqa: E402
import yt  # noqa: E402

yt.set_log_level(40)  # errors only: the unit warnings of Chombo data are expected
t_imported = time.monotonic()

with open(os.path.join(outdir, "samples.json")) as f:
    samples = json.load(f)["samples"]

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


for s in samples:
    name, dim = s["file"], s["dim"]
    ds = yt.load(os.path.join(outdir, name))
    check(ds.dimensionality == dim, f"{name}: dimensionality {ds.dimensionality} != {dim}")
    dims3 = list(s["domain_dimensions"]) + [1] * (3 - dim)
    check(list(ds.domain_dimensions) == dims3, f"{name}: domain dimensions {list(ds.domain_dimensions)} != {dims3}")
    dx = s["dx"]
    left = np.array(s["left_edge"], dtype="float64")
    right = left + dx * np.array(s["domain_dimensions"])
    # yt computes edges as index * dx: within a few ulps of cesf's xlo + n * dx.
    tol = 1e-12 * max(1.0, float(np.abs(right).max()))
    check(np.allclose(ds.domain_left_edge.d[:dim], left, rtol=0, atol=tol),
          f"{name}: left edge {ds.domain_left_edge.d[:dim]} != {left}")
    check(np.allclose(ds.domain_right_edge.d[:dim], right, rtol=0, atol=tol),
          f"{name}: right edge {ds.domain_right_edge.d[:dim]} != {right}")
    fields = [("chombo", f) for f in s["fields"]]
    check(sorted(ds.field_list) == sorted(fields), f"{name}: fields {ds.field_list} != {fields}")
    check(ds.index.num_grids == s["num_boxes"], f"{name}: {ds.index.num_grids} grids != {s['num_boxes']}")
    check(float(ds.current_time.d) == s["time"], f"{name}: time {ds.current_time} != {s['time']}")

    cg = ds.covering_grid(0, left_edge=ds.domain_left_edge, dims=ds.domain_dimensions)
    for fld in s["fields"]:
        got = np.ascontiguousarray(cg["chombo", fld].d, dtype="float64")
        want = np.array(s["values"][fld], dtype="float64").reshape(dims3, order="F")
        check(got.shape == want.shape, f"{name}/{fld}: shape {got.shape} != {want.shape}")
        if got.shape == want.shape:
            same = np.array_equal(got.view(np.uint64), want.view(np.uint64))  # bitwise
            if not same:
                bad = np.argwhere(got.view(np.uint64) != want.view(np.uint64))
                i = tuple(bad[0])
                print(f"  {len(bad)} values differ, first at {i}: yt {got[i]!r} written {want[i]!r}")
            check(same, f"{name}/{fld}: values differ from what was written")
    for d, ax in enumerate("xyz"[:dim]):
        got = cg["index", ax].d
        idx = np.indices(dims3)[d]
        want = left[d] + (idx + 0.5) * dx  # cesf's cell centres
        # yt's centres: (index + 0.5) * dx from a shifted index: round-off only.
        check(np.allclose(got, want, rtol=0, atol=tol), f"{name}: cell centres along {ax} differ")
    print(f"{name}: dim {dim}, {ds.index.num_grids} grids, {dims3} cells, fields {s['fields']}: checked")

t_end = time.monotonic()
print(f"timing: write {t_written - t_start:.2f} s, import yt {t_imported - t_written:.2f} s, "
      f"load and check {t_end - t_imported:.2f} s, total {t_end - t_start:.2f} s")
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("yt round trip: all checks passed")
