"""A run that fails leaves a full record, on one rank and on two.

Usage: check_failed_run.py CESF MPIEXEC FAILING_DECK GOOD_DECK WORK

1. FAILING_DECK must fail (exit status 1) on one rank and on two, and each run must
   leave: summary.json with "status": "failed" and a failure record (step, time, the
   message, the phase, the cell, its centre computed from the deck's grid, the state,
   the plotfile of the failing state), the same record on both rank counts (the failing
   cell is on rank 1 of two); run.log ending with the record; the plotfile of the
   failing state readable, and every output listed in summary.json present; on the
   terminal (stderr) the step, the time, the site and its position, once.
2. GOOD_DECK stopped by run.max_steps = 3 before its t_end: "status": "stopped",
   steps = 3, and the terminal and run.log say so.
"""
import json
import os
import shutil
import subprocess
import sys

import h5py

cesf, mpiexec, failing, good, work = sys.argv[1:6]
shutil.rmtree(work, ignore_errors=True)
errors = []


def check(cond, what):
    if not cond:
        errors.append(what)


def run(deck, out, np, *extra):
    cmd = [cesf, "run", deck, "--out", out, "-q", *extra]
    if np > 1:
        cmd = [mpiexec, "-n", str(np), "--oversubscribe", "--allow-run-as-root"] + cmd
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def grid(deck_dir):
    # The resolved deck holds every default: the grid of the record's position.
    import tomllib
    with open(os.path.join(deck_dir, "deck.resolved.toml"), "rb") as f:
        g = tomllib.load(f)["grid"]
    return g["lo"], g["hi"], g["cells"]


records = {}
for np in (1, 2):
    out = os.path.join(work, f"failed-np{np}")
    p = run(failing, out, np)
    tag = f"np={np}"
    check(p.returncode == 1, f"{tag}: exit status {p.returncode}, expected 1 (a failed run)")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    check(s["status"] == "failed", f"{tag}: status {s['status']}")
    r = s.get("failure") or {}
    records[np] = r
    for key in ("step", "t", "dt", "message", "phase", "cell", "position", "state", "plotfile"):
        check(key in r, f"{tag}: the failure record has no {key}")
    if errors:
        break
    check(r["step"] >= 1 and s["steps"] == r["step"] - 1, f"{tag}: step {r['step']}, steps {s['steps']}")
    check(r["phase"] == "fluid", f"{tag}: phase {r['phase']}")
    check(r["cell"] is not None and r["state"], f"{tag}: no cell or state in {r}")
    lo, hi, cells = grid(out)
    for d in range(len(cells)):
        x = lo[d] + (r["cell"][d] + 0.5) * (hi[d] - lo[d]) / cells[d]
        check(abs(r["position"][d] - x) <= 1e-12 * max(1.0, abs(x)), f"{tag}: position {r['position']} is not cell {r['cell']}'s centre")
    check(f"step {r['step']}" in r["message"], f"{tag}: the message does not name step {r['step']}: {r['message']}")
    # The failing state's plotfile, readable, with the conserved fields; every output listed is there.
    plt = os.path.join(out, r["plotfile"] or "")
    check(r["plotfile"] and r["plotfile"].endswith("_failed.h5") and os.path.isfile(plt), f"{tag}: plotfile {r['plotfile']}")
    if os.path.isfile(plt):
        # The failing state: the cell whose internal energy went negative has no
        # pressure (NaN in the plot); the last good plotfile has none.
        import numpy
        with h5py.File(plt, "r") as h:
            names = [h.attrs[f"component_{c}"].decode() for c in range(int(h.attrs["num_components"]))]
            check(names[:1] == ["density"] and "pressure" in names, f"{tag}: plotfile components {names}")
            check(numpy.isnan(h["level_0/data:datatype=0"][:]).any(), f"{tag}: the failing state has no NaN pressure")
        last_good = os.path.join(out, s["files"][-2])
        with h5py.File(last_good, "r") as h:
            check(not numpy.isnan(h["level_0/data:datatype=0"][:]).any(), f"{tag}: {s['files'][-2]} is not a good state")
    for name in s["files"]:
        check(os.path.isfile(os.path.join(out, name)), f"{tag}: {name} is listed but missing")
    with open(os.path.join(out, "run.log")) as f:
        log = f.read()
    check("# failed: " in log and "# failure site: phase fluid, cell" in log and r["plotfile"] in log,
          f"{tag}: run.log does not end with the record:\n{log[-600:]}")
    # The terminal: once, with the step, the time, the site and its position.
    err = p.stderr
    check(err.count("cesf: run failed") == 1, f"{tag}: the failure is reported {err.count('cesf: run failed')} times:\n{err}")
    check(f"step {r['step']}" in err and "(t = " in err and "failure site: phase fluid" in err and "at x = (" in err,
          f"{tag}: the terminal lacks step, time or site:\n{err}")

if not errors:
    a, b = records[1], records[2]
    for key in ("step", "t", "dt", "phase", "cell", "position", "state", "plotfile"):
        check(a[key] == b[key], f"the record differs between 1 and 2 ranks in {key}: {a[key]} vs {b[key]}")
    check("(on rank 1)" in b["message"], f"np=2: the message does not name the failing rank 1: {b['message']}")

# A run that run.max_steps stops before t_end.
out = os.path.join(work, "stopped")
p = run(good, out, 1, "--set", "run.max_steps=3")
check(p.returncode == 0, f"max_steps: exit status {p.returncode}: {p.stderr}")
with open(os.path.join(out, "summary.json")) as f:
    s = json.load(f)
check(s["status"] == "stopped" and s["steps"] == 3 and s["failure"] is None, f"max_steps: status {s['status']}, steps {s['steps']}")
with open(os.path.join(out, "run.log")) as f:
    log = f.read()
p2 = subprocess.run([cesf, "run", good, "--out", out + "-loud", "--set", "run.max_steps=3"], capture_output=True, text=True, timeout=120)
check("stopped by run.max_steps" in p2.stdout, f"max_steps: the terminal does not say so:\n{p2.stdout[-400:]}")
check("stopped by run.max_steps = 3" in log, "max_steps: run.log does not say so")

if errors:
    print("\n".join(errors))
    sys.exit(1)
print("failure records complete on 1 and 2 ranks; run.max_steps reported as stopped")
