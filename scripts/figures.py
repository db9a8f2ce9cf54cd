#!/usr/bin/python3
"""`make figures`: run every paper_figures/*.sh whose inputs changed, reuse the others.

Usage: figures.py BUILD_DIR OUT_DIR [SCRIPT ...]

A script's inputs are the binaries it can call (BUILD_DIR/cesf, BUILD_DIR/cesf-exact),
the script itself and its companions in paper_figures/ (the files whose names start
with the script's stem, e.g. fig10-15-riemann.py beside fig10-15-riemann.sh), every deck
they name (verification/…/*.toml, examples/*.toml), the Python package they import
(convergence/cesfverify/), and the environment variables that set their sizes (FIG*_).
Their SHA-256 is the script's key: OUT_DIR/.stamps/<script>.key holds the key of its
last successful run, written (under a temporary name, then renamed) only once the script
has finished, so an interrupted or failed script is simply run again.
"""
import hashlib
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = re.compile(r"(?:verification|examples)/[A-Za-z0-9_./-]+\.toml")


def inputs(script, build):
    """The files whose bytes decide the figures of `script`, sorted."""
    here = os.path.dirname(script)
    stem = os.path.basename(script).rsplit(".", 1)[0]
    files = {script, os.path.join(build, "cesf"), os.path.join(build, "cesf-exact")}
    files |= {os.path.join(here, f) for f in os.listdir(here) if f.startswith(stem)}
    text = ""
    for f in sorted(files):
        if f.startswith(here):
            with open(f, errors="replace") as fh:
                text += fh.read()
    files |= {os.path.join(ROOT, d) for d in DECK.findall(text) if os.path.isfile(os.path.join(ROOT, d))}
    if "cesfverify" in text:
        pkg = os.path.join(ROOT, "convergence", "cesfverify")
        files |= {os.path.join(pkg, f) for f in os.listdir(pkg) if f.endswith(".py")}
    return sorted(f for f in files if os.path.isfile(f))


def key(script, build):
    h = hashlib.sha256()
    for f in inputs(script, build):
        h.update(os.path.relpath(f, ROOT).encode() + b"\0")
        with open(f, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
        h.update(b"\0")
    for name in sorted(k for k in os.environ if k.startswith("FIG")):
        h.update(f"{name}={os.environ[name]}\0".encode())
    return h.hexdigest()


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    build, out = os.path.abspath(argv[0]), os.path.abspath(argv[1])
    scripts = argv[2:] or sorted(os.path.join(ROOT, "paper_figures", f)
                                 for f in os.listdir(os.path.join(ROOT, "paper_figures")) if f.endswith(".sh"))
    stamps = os.path.join(out, ".stamps")
    os.makedirs(stamps, exist_ok=True)
    for s in scripts:
        name = os.path.basename(s)
        k = key(s, build)
        stamp = os.path.join(stamps, name + ".key")
        if os.path.isfile(stamp) and open(stamp).read().strip() == k:
            print(f"figures: {name}: inputs unchanged, figures reused", flush=True)
            continue
        print(f"figures: {name}", flush=True)
        if subprocess.run([s, build, out]).returncode != 0:
            print(f"figures: {name} failed", file=sys.stderr)
            return 1
        tmp = f"{stamp}.tmp-{os.getpid()}"
        with open(tmp, "w") as f:
            f.write(k + "\n")
        os.replace(tmp, stamp)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
