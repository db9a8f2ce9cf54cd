#!/usr/bin/python3
"""`make verify`: run every registered verification problem, judge it, write the report.

Usage: verify.py [--build DIR] [--out DIR] [--quick] [--only NAME ...] [--jobs N]
                 [--set KEY=VALUE ...] [--compare KEY=V1,V2[,...]] [--problems DIR] [--list]

Problems are discovered from verification/*/verify.toml (docs/verification.md). Each
problem's full set (or its quick set with --quick) is run with cesf, in parallel on
--jobs cores, reusing cached runs; the errors against the problem's reference, the
observed orders and the acceptance verdicts go into OUT/report.md and OUT/report.html
with gnuplot PNGs in OUT/figures/. --set adds a deck override to every run (it enters
the cache key), e.g. to check that a degraded scheme is caught. --compare runs the
problems once per value of one deck key (each variant cached apart) and writes
OUT/compare.md and OUT/compare.html beside each variant's report in OUT/<key>=<value>/.

Exit status: 0 when every acceptance passes, 1 when one fails or a run fails, 2 on a
bad problem file or command line (or a --compare value that is no valid input). With
--compare: 0 unless a run failed (the verdicts of each variant are in the report).
"""
import argparse
import datetime
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from cesfverify import compare as cmp  # noqa: E402
from cesfverify import evaluate, registry, report, runs  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"), help="build folder with cesf and cesf-exact")
    ap.add_argument("--out", help="report folder (default BUILD/verify, BUILD/verify-quick with --quick)")
    ap.add_argument("--quick", action="store_true", help="the quick resolution sets (those of make test)")
    ap.add_argument("--only", action="append", default=[], help="a problem or folder name (repeatable)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs at once (default: all cores)")
    ap.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                    help="a deck override for every run (repeatable)")
    ap.add_argument("--problems", default=os.path.join(ROOT, "verification"),
                    help="the folder whose */verify.toml are the problems (default: verification/)")
    ap.add_argument("--list", action="store_true", help="list the registered problems and exit")
    ap.add_argument("--compare", metavar="KEY=V1,V2[,...]",
                    help="run every chosen problem once per value of a deck key and write compare.md beside "
                         "each variant's report (e.g. fluid.riemann_solver=hllc,colella-glaz,rusanov)")
    a = ap.parse_args(argv)
    set_name = "quick" if a.quick else "full"
    out = os.path.abspath(a.out or os.path.join(a.build, "verify-quick" if a.quick else "verify"))
    for s in a.sets:
        if "=" not in s:
            print(f"verify: --set {s!r} must be KEY=VALUE", file=sys.stderr)
            return 2
    try:
        problems = registry.discover(a.problems, a.only)
    except registry.RegistryError as e:
        print(f"verify: {e}", file=sys.stderr)
        return 2
    if a.list:
        for p in problems:
            print(f"{p.name:16s} {p.folder_name():16s} {p.reference:9s} quick {p.resolutions['quick']} "
                  f"full {p.resolutions['full']}")
        return 0
    for b in ("cesf", "cesf-exact"):
        if not os.access(os.path.join(a.build, b), os.X_OK):
            print(f"verify: {os.path.join(a.build, b)} is missing: build first (make build)", file=sys.stderr)
            return 2
    if not problems:
        print("verify: no problems registered", file=sys.stderr)
        return 2

    compare = None
    if a.compare:
        try:
            compare = cmp.parse(a.compare)
        except cmp.CompareError as e:
            print(f"verify: {e}", file=sys.stderr)
            return 2
        # Every value must be valid input for every chosen problem, before any run starts.
        key, values = compare
        for p in problems:
            for v in values:
                chk = subprocess.run([os.path.join(a.build, "cesf"), "check", p.deck, *sum((["--set", s] for s in
                                      list(p.overrides) + a.sets), []), "--set", f"{key}={v}"],
                                     capture_output=True, text=True)
                if chk.returncode != 0:
                    print(f"verify: --compare {key}={v} is not valid for {p.name}:\n{chk.stderr.strip()}",
                          file=sys.stderr)
                    return 2

    # Step 1. The jobs: one cesf run per resolution, one cesf-exact per resolution of an
    # oracle problem; with --compare, those of every variant (one pool for all).
    t0 = time.perf_counter()
    variants = [(None, a.sets)] if compare is None else [(v, a.sets + [f"{compare[0]}={v}"]) for v in compare[1]]
    plans = []
    try:
        for value, sets in variants:
            plan = []
            for p in problems:
                ns = p.resolutions[set_name]
                rj = {n: runs.Job(p, "run", n, a.build, out, sets) for n in ns}
                ej = {n: runs.Job(p, "exact", n, a.build, out, sets) for n in ns} if p.reference == "oracle" else {}
                plan.append((p, rj, ej))
            plans.append((value, sets, plan))
    except ValueError as e:
        print(f"verify: {e}", file=sys.stderr)
        return 2
    jobs = [j for _, _, plan in plans for _, rj, ej in plan for j in list(rj.values()) + list(ej.values())]
    # The most expensive first, so the parallel pool is not left waiting on one long run.
    jobs.sort(key=lambda j: -_cost(j))
    print(f"verify: {len(problems)} problems, {len(jobs)} runs ({set_name} set"
          + (f", {len(variants)} variants of {compare[0]}" if compare else "") + f") on {a.jobs} cores -> {out}",
          file=sys.stderr)
    runs.execute_all(jobs, a.jobs)
    version = subprocess.run([os.path.join(a.build, "cesf"), "--version"], capture_output=True, text=True).stdout.strip()

    # Steps 2–3 for every variant: errors, orders and verdicts; its report.
    all_results = {}
    any_failed = False
    for value, sets, plan in plans:
        results = []
        for p, rj, ej in plan:
            try:
                results.append(evaluate.evaluate(p, set_name, rj, ej))
            except (ValueError, KeyError) as e:
                r = evaluate.Result(p, set_name)
                r.failures = [f"evaluation: {e}"]
                results.append(r)
        vout = out if value is None else os.path.join(out, cmp.slug(compare[0], value))
        os.makedirs(vout, exist_ok=True)
        header = [f"Binary: {version}. Set: {set_name}. Runs: {len(jobs)} on {a.jobs} cores in "
                  f"{time.perf_counter() - t0:.1f} s. Written {datetime.datetime.now().isoformat(timespec='seconds')}."]
        if sets:
            header.append("Deck overrides for every run: " + ", ".join(f"`{s}`" for s in sets) + ".")
        md, page = report.write(results, vout, set_name, header, os.path.join(ROOT, "verification", "paper-tables.toml"))
        failed = [r for r in results if not r.ok]
        tag = "" if value is None else f"[{compare[0]}={value}] "
        for r in results:
            bad = [c for c in r.checks if not c["ok"]]
            state = "PASS" if r.ok else "FAIL"
            print(f"verify: {tag}{state} {r.problem.name}" + "".join(
                f"\n    {c['field']} {c['norm']}: {c['criterion']}, observed {c['observed']}" for c in bad)
                + "".join(f"\n    {f[:300]}" for f in r.failures)
                + "".join(f"\n    warning: {w}" for w in r.warnings), file=sys.stderr)
        print(f"verify: {tag}{len(results) - len(failed)}/{len(results)} problems pass; report {md} and {page}",
              file=sys.stderr)
        any_failed = any_failed or bool(failed)
        all_results[value] = results
    if compare is not None:
        header = [f"Binary: {version}. Set: {set_name}. Runs: {len(jobs)} on {a.jobs} cores in "
                  f"{time.perf_counter() - t0:.1f} s. Written {datetime.datetime.now().isoformat(timespec='seconds')}."]
        if a.sets:
            header.append("Deck overrides for every run: " + ", ".join(f"`{s}`" for s in a.sets) + ".")
        md, page = cmp.write(compare[0], compare[1], all_results, out, set_name, header)
        print(f"verify: comparison of {compare[0]} = {', '.join(compare[1])}: {md} and {page}", file=sys.stderr)
        # A comparison reports each variant's verdicts; it fails only when a run failed.
        return 1 if any(fl for rs in all_results.values() for r in rs for fl in r.failures) else 0
    return 1 if any_failed else 0


def _cost(job):
    c = 1
    for n in job.cells:
        c *= n
    return c * max(job.cells) if job.kind == "run" else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
