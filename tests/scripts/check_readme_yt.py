#!/usr/bin/python3
"""The README's yt snippet runs as printed on a plotfile of the default scene.

Usage: check_readme_yt.py SOURCE_DIR CESF WORK_DIR

Runs examples/advection-2d.toml on a 32² grid, takes the README's ```python block under
"**yt**", points its plotfile path at the run's last plotfile, runs it in WORK_DIR and
requires the PNG it saves.
"""
import glob
import os
import re
import shutil
import subprocess
import sys

src, cesf, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
run = os.path.join(work, "run")
subprocess.run([cesf, "run", os.path.join(src, "examples", "advection-2d.toml"), "--set", "grid.cells=[32,32]",
                "--out", run, "-q"], check=True)
last = sorted(glob.glob(os.path.join(run, "plt*.h5")))[-1]
readme = open(os.path.join(src, "README.md")).read()
m = re.search(r"\*\*yt\*\*.*?```python\n(.*?)```", readme, re.S)
assert m, "the README has no yt snippet"
code = re.sub(r"^  ", "", m.group(1), flags=re.M)
code, n = re.subn(r'"out/advection-2d/plt\d+\.h5"', repr(last), code)
assert n == 1, "the snippet's plotfile path is not the default scene's"
p = subprocess.run(["/usr/bin/python3", "-c", "import yt; yt.set_log_level(50)\n" + code], cwd=work,
                   capture_output=True, text=True)
assert p.returncode == 0, p.stderr[-2000:]
pngs = glob.glob(os.path.join(work, "*.png"))
assert pngs, "the snippet saved no PNG"
print("README yt snippet: " + ", ".join(os.path.basename(x) for x in pngs))
