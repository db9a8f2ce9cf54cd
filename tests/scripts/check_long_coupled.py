"""A long coupled run: the deck runs its run.max_steps steps without a failure, its ledger
stays balanced to the given bound, and the interface velocity field never moved a
fraction across more than a cell in a step (summary.json's coupled.vof_courant_max <= 1).

Usage: check_long_coupled.py CESF DECK WORK STEPS LEDGER_BOUND [--set KEY=VALUE ...]
LEDGER_BOUND bounds ledger.residual_max, the largest relative residual of mass, momentum
and energy over the run (accumulated round-off: about an ulp of the totals a step)."""
import json
import os
import shutil
import subprocess
import sys


def main():
    cesf, deck, work, steps, bound = sys.argv[1:6]
    steps, bound = int(steps), float(bound)
    shutil.rmtree(work, ignore_errors=True)
    cmd = [cesf, "run", deck, "--out", work, "-q", "--set", f"run.max_steps={steps}"] + sys.argv[6:]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout[-2000:], r.stderr[-2000:])
    assert r.returncode == 0, f"the run failed (exit {r.returncode})"
    with open(os.path.join(work, "summary.json")) as f:
        s = json.load(f)
    assert s["status"] == "stopped", s["status"]  # t_end is far: run.max_steps ends the run
    assert s["steps"] == steps, f"{s['steps']} steps, expected {steps}"
    m = s["metrics"]
    ledger, courant = m["ledger.residual_max"], m["coupled.vof_courant_max"]
    print(f"ledger.residual_max = {ledger:.3e} (bound {bound:g}); coupled.vof_courant_max = {courant:.3f} (bound 1); "
          f"coupled.smallest_fraction = {m['coupled.smallest_fraction']:.3e}")
    assert ledger == ledger and ledger <= bound, f"ledger residual {ledger} above {bound}"
    assert courant == courant and courant <= 1, f"VOF Courant number {courant} above 1"
    print("check_long_coupled: OK")


if __name__ == "__main__":
    main()
