#!/usr/bin/python3
"""`make verify VERIFY_ARGS="--compare KEY=V1,V2,..."` compares schemes side by side.

The quick set of Sod with the three face solvers hllc, colella-glaz and rusanov must
give: exit status 0; compare.md and compare.html with one row per solver in Sod's table
and the error-against-wall-time figure (a PNG); each variant's own report in its folder;
the runs of each variant cached apart (distinct run folders) and reused on a second
call; Rusanov's L1 density error above HLLC's at the finest resolution (one wave speed
smears the contact and the shock: the comparison sees the diffusive solver). A value
that is no valid input stops before any run with exit status 2 naming it.

Usage: check_verify_compare.py SOURCE_DIR BUILD_DIR WORK_DIR
"""
import os
import re
import shutil
import subprocess
import sys

src, build, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
solvers = ["hllc", "colella-glaz", "rusanov"]
cmd = ["/usr/bin/python3", os.path.join(src, "convergence", "verify.py"), "--quick", "--jobs", "2", "--only", "sod",
       "--build", build, "--out", work, "--compare", "fluid.riemann_solver=" + ",".join(solvers)]
p = subprocess.run(cmd, capture_output=True, text=True)
print(p.stderr[-3000:])
assert p.returncode == 0, f"verify.py --compare exit status {p.returncode}"
md = open(os.path.join(work, "compare.md")).read()
assert os.path.isfile(os.path.join(work, "compare.html")), "no compare.html"
assert "## sod:" in md, "compare.md has no section for sod"
section = md.split("## sod:")[1]
err = {}
for s in solvers:
    m = re.search(r"^\| " + re.escape(s) + r" \| (PASS|FAIL) \| ([0-9.]+) \| ([0-9.e+-]+) \|", section, re.M)
    assert m, f"compare.md: no row for {s} in sod's table"
    err[s] = float(m.group(3))
    assert os.path.isfile(os.path.join(work, f"fluid.riemann_solver_{s}", "report.md")), f"no report of variant {s}"
png = os.path.join(work, "figures", "sod-compare-cost.png")
assert os.path.isfile(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", "no error-against-cost PNG"
assert err["rusanov"] > err["hllc"], f"Rusanov's L1(density) {err['rusanov']} is not above HLLC's {err['hllc']}"
# Cached apart: one run folder per variant and resolution; all reused the second time.
runs = [d for d in os.listdir(os.path.join(work, "runs", "sod")) if d.startswith("run-")]
n_res = len({d.split("-")[1] for d in runs})
assert len(runs) == 3 * n_res, f"{len(runs)} run folders for {n_res} resolutions and 3 variants"
p2 = subprocess.run(cmd, capture_output=True, text=True)
assert p2.returncode == 0 and p2.stderr.count(" cached") == len(runs) + n_res * 3, \
    f"the second call did not reuse every run:\n{p2.stderr[-2000:]}"
# A bad value: exit 2 before any run.
bad = subprocess.run(cmd[:-1] + ["fluid.riemann_solver=hllc,roe"], capture_output=True, text=True)
assert bad.returncode == 2 and "fluid.riemann_solver=roe" in bad.stderr and "[" not in bad.stderr.split("\n")[0], \
    f"a bad --compare value: exit {bad.returncode}\n{bad.stderr}"
print("compare: " + ", ".join(f"{s} L1(density) {err[s]:.3e}" for s in solvers))
