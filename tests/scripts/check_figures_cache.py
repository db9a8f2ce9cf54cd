#!/usr/bin/python3
"""`make figures` reuses a figure whose inputs did not change (scripts/figures.py).

paper_figures/exact-riemann.sh: its inputs are the binaries, the script, its companion
exact-riemann.gp and the three decks it names; a first call runs it, a second reuses
its figures without running it (the PNG untouched), and a changed key (an input that
changed) runs it again.

Usage: check_figures_cache.py SOURCE_DIR BUILD_DIR WORK_DIR
"""
import os
import shutil
import subprocess
import sys

src, build, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
sys.path.insert(0, os.path.join(src, "scripts"))
import figures  # noqa: E402

script = os.path.join(src, "paper_figures", "exact-riemann.sh")
rel = sorted(os.path.relpath(f, src) for f in figures.inputs(script, build))
want = ["paper_figures/exact-riemann.gp", "paper_figures/exact-riemann.sh", "verification/solid-fluid/table2-inert.toml",
        "verification/solid-fluid/table2.toml", "verification/solid-vacuum/table3.toml"]
for w in want:
    assert w in rel, f"{w} is not among the inputs {rel}"
assert any(r.endswith("cesf-exact") for r in rel), f"the binary is not an input: {rel}"

cmd = ["/usr/bin/python3", os.path.join(src, "scripts", "figures.py"), build, work, script]
first = subprocess.run(cmd, capture_output=True, text=True)
assert first.returncode == 0 and "figures: exact-riemann.sh\n" in first.stdout, first.stdout + first.stderr
png = os.path.join(work, "table3-exact.png")
stamp = os.path.getmtime(png)
second = subprocess.run(cmd, capture_output=True, text=True)
assert second.returncode == 0 and "inputs unchanged, figures reused" in second.stdout, second.stdout
assert os.path.getmtime(png) == stamp, "a reused figure was written again"
with open(os.path.join(work, ".stamps", "exact-riemann.sh.key"), "w") as f:
    f.write("0" * 64 + "\n")  # as if an input had changed
third = subprocess.run(cmd, capture_output=True, text=True)
assert third.returncode == 0 and "reused" not in third.stdout, third.stdout
print("figures: run once, reused while the inputs stay, run again when they change")
