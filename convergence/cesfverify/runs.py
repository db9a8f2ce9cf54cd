"""Cached, parallel runs of cesf (the numerical solutions) and cesf-exact (the oracle).

A run is keyed by the SHA-256 of the binary, the deck's text, the deck overrides and the
cell counts: its folder is <out>/runs/<problem>/<kind>-<N>-<key>/. A folder exists only
once the run has succeeded (it is written under a temporary name, then renamed), so
rerunning with nothing changed reuses every run and a failed or interrupted run is
simply redone.
"""
import concurrent.futures as cf
import hashlib
import json
import os
import shutil
import subprocess
import sys
import threading
import time
import tomllib

_hash_cache = {}


def run_deck(cesf, deck, out, sets=()):
    """One uncached run of `deck` into `out` (`sets`: "key=value" overrides); the run's
    summary.json and the path of its last plotfile. A failed run raises."""
    cmd = [cesf, "run", deck, "--out", out, "-q"]
    for kv in sets:
        cmd += ["--set", kv]
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    last = sorted(p for p in os.listdir(out) if p.startswith("plt") and p.endswith(".h5"))[-1]
    return summary, os.path.join(out, last)


def file_hash(path):
    """SHA-256 of a file's bytes (cached per process: the binaries are hashed once)."""
    if path not in _hash_cache:
        h = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        _hash_cache[path] = h.hexdigest()
    return _hash_cache[path]


def cells_for(problem, n):
    """Cell counts of resolution n: n along x, the other directions scaled by the deck's
    own aspect (grid.cells of the deck), which must give whole numbers."""
    with open(problem.deck, "rb") as f:
        deck = tomllib.load(f)
    base = deck.get("grid", {}).get("cells")
    if not base:
        raise ValueError(f"{problem.deck}: no grid.cells to scale")
    out = []
    for c in base:
        m = n * c
        if m % base[0]:
            raise ValueError(f"{problem.name}: resolution {n} does not scale the deck's grid.cells {base} to whole cells")
        out.append(m // base[0])
    return out


class Job:
    """One run: kind 'run' (cesf run) or 'exact' (cesf-exact --cells)."""

    def __init__(self, problem, kind, n, build, out, extra_sets):
        self.problem, self.kind, self.n = problem, kind, n
        self.cells = cells_for(problem, n)
        self.binary = os.path.join(build, "cesf" if kind == "run" else "cesf-exact")
        self.sets = list(problem.overrides) + list(extra_sets)
        with open(problem.deck, "rb") as f:
            deck_text = f.read()
        h = hashlib.sha256()
        for part in (file_hash(self.binary).encode(), deck_text, json.dumps(self.sets).encode(),
                     json.dumps(self.cells).encode(), kind.encode()):
            h.update(part)
            h.update(b"\0")
        self.key = h.hexdigest()[:16]
        self.dir = os.path.join(out, "runs", problem.name, f"{kind}-{n}-{self.key}")
        self.cached = False
        self.error = None
        self.summary = {}

    def label(self):
        return f"{self.problem.name} {self.kind} N={self.n}"

    def command(self, target):
        sets = []
        for s in self.sets:
            sets += ["--set", s]
        if self.kind == "run":
            cells = "[" + ",".join(str(c) for c in self.cells) + "]"
            return [self.binary, "run", self.problem.deck, "--set", f"grid.cells={cells}", *sets,
                    "--out", target, "-q"]
        return [self.binary, self.problem.deck, *sets, "--cells", str(self.cells[0]), "--points", "2",
                "--out", target]

    def execute(self):
        """Runs the job unless its folder exists (a finished run); fills summary/error."""
        if os.path.isdir(self.dir):
            self.cached = True
        else:
            tmp = f"{self.dir}.tmp-{os.getpid()}-{threading.get_ident()}"
            shutil.rmtree(tmp, ignore_errors=True)
            os.makedirs(os.path.dirname(tmp), exist_ok=True)
            t0 = time.perf_counter()
            p = subprocess.run(self.command(tmp), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            wall = time.perf_counter() - t0
            if p.returncode != 0:
                self.error = f"exit status {p.returncode}: " + p.stdout.strip()[-2000:]
                shutil.rmtree(tmp, ignore_errors=True)
                return self
            with open(os.path.join(tmp, "verify-job.json"), "w") as f:
                json.dump({"command": self.command("<dir>"), "process_seconds": wall}, f)
            os.rename(tmp, self.dir)
        if self.kind == "run":
            with open(os.path.join(self.dir, "summary.json")) as f:
                self.summary = json.load(f)
        return self

    def plotfile(self, which="final"):
        files = sorted(f for f in os.listdir(self.dir) if f.startswith("plt") and f.endswith(".h5"))
        return os.path.join(self.dir, files[-1] if which == "final" else files[0])


def execute_all(jobs, workers, progress=sys.stderr):
    """Runs the jobs on `workers` threads (each a cesf process on one core), printing one
    progress line per finished job."""
    done, total = 0, len(jobs)
    t0 = time.perf_counter()
    with cf.ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        futures = [pool.submit(j.execute) for j in jobs]
        for fut in cf.as_completed(futures):
            j = fut.result()
            done += 1
            if j.error:
                state = "FAILED"
            elif j.cached:
                state = "cached"
            else:
                state = f"{j.summary.get('wall_seconds', 0.0):.2f} s" if j.kind == "run" else "done"
            print(f"[{done:3d}/{total}] {time.perf_counter() - t0:7.1f} s  {j.label():40s} {state}",
                  file=progress, flush=True)
    return jobs
