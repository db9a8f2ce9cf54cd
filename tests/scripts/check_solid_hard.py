"""A hard case of the solid phase: the deck runs its 10^4 steps without a failure, and
the constraints of summary.json stay below the given bound.

Usage: check_solid_hard.py CESF DECK WORK BOUND
BOUND bounds every constraint.*_max metric (1D: round-off, 1e-13; see
verification/solid-hard/README.md)."""
import json
import os
import shutil
import subprocess
import sys


def main():
    cesf, deck, work, bound = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    shutil.rmtree(work, ignore_errors=True)
    r = subprocess.run([cesf, "run", deck, "--out", work, "-q"], capture_output=True, text=True)
    print(r.stdout[-2000:], r.stderr[-2000:])
    assert r.returncode == 0, f"the run failed (exit {r.returncode})"
    with open(os.path.join(work, "summary.json")) as f:
        s = json.load(f)
    assert s["status"] == "stopped", s["status"]  # t_end is far: run.max_steps ends these runs
    assert s["steps"] == 10000, f"{s['steps']} steps, expected 10^4"
    m = {k: v for k, v in s["metrics"].items() if k.startswith("constraint.") and k.endswith("_max")}
    assert len(m) == 3, m
    for k, v in m.items():
        print(f"{k} = {v:.3e} (bound {bound:g})")
        assert v is not None and abs(v) <= bound, f"{k} = {v} above {bound}"
    for name in ("density", "energy_density"):
        c = s["conservation"][name]
        assert all(x == x for x in (c["initial"], c["final"])), f"{name} not finite"
    print("check_solid_hard: OK")


if __name__ == "__main__":
    main()
