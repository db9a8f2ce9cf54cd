"""Scheme comparison: the same problems run with several values of one deck key, side by
side in one report (compare.md, compare.html) with one error-against-wall-time figure per
problem. Each variant's runs enter the run cache with its override (runs.Job keys), so
they are cached apart and reused when only another variant changes.
"""
import math
import os

from . import report


class CompareError(ValueError):
    """A --compare argument that is not KEY=V1,V2[,...]."""


def parse(spec):
    """'fluid.riemann_solver=hllc,colella-glaz' -> ('fluid.riemann_solver', ['hllc', 'colella-glaz'])."""
    if "=" not in spec:
        raise CompareError(f"--compare {spec!r} must be KEY=V1,V2[,...]")
    key, vals = spec.split("=", 1)
    values = [v.strip() for v in vals.split(",") if v.strip()]
    if not key.strip() or len(values) < 2:
        raise CompareError(f"--compare {spec!r} needs a key and at least two values (KEY=V1,V2[,...])")
    if len(set(values)) != len(values):
        raise CompareError(f"--compare {spec!r} names a value twice")
    return key.strip(), values


def slug(key, value):
    """A folder name for one variant: key and value with anything but [A-Za-z0-9.-] as '_'."""
    raw = f"{key}={value}"
    return "".join(c if c.isalnum() or c in ".-" else "_" for c in raw)


def _total_wall(res):
    return sum(r["wall"] for r in res.rows if isinstance(r["wall"], (int, float)) and math.isfinite(r["wall"]))


def _cost_figure(name, variants, fig_dir):
    """L1 error of the problem's first field against wall time, one curve per variant.
    Returns the PNG's file name, or None when no variant has rows."""
    field = None
    plots = []
    for k, (value, res) in enumerate(variants):
        if res is None or res.failures or not res.rows:
            continue
        field = field or res.problem.fields[0]
        dat = f"{name}-compare-{k}.dat"
        with open(os.path.join(fig_dir, dat), "w") as f:
            f.write(f"# wall L1({field}) N\n")
            for r in res.rows:
                f.write(f"{r['wall']:.6g} {r['errors'][field]['L1']:.10g} {r['n']}\n")
        plots.append(f"'{dat}' using 1:2 with linespoints pt {5 + k} ps 0.9 title '{value}'")
    if not plots:
        return None
    png = f"{name}-compare-cost.png"
    report._gnuplot(f"""set terminal pngcairo size 720,520 font ",10" noenhanced
set output '{png}'
set title '{name}: L1({field}) against wall time, one curve per variant (one core per run)'
set logscale xy
set format y '%.0e'
set xlabel 'wall time of the run [s]'
set ylabel 'L1({field})'
set key top right
set grid
plot {", ".join(plots)}
""", fig_dir)
    return png


def write(key, values, results_by_value, out_dir, set_name, header):
    """results_by_value: {value: [evaluate.Result, ...]} in problem order. Writes
    compare.md, compare.html and the figures into out_dir; returns the two paths."""
    fig_dir = os.path.join(out_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    doc = report.Doc()
    doc.h(1, f"cesf scheme comparison: {key} ({set_name} set)")
    for line in header:
        doc.p(line)
    doc.p(f"Each problem was run with `{key}` set to each of " + ", ".join(f"`{v}`" for v in values)
          + " (the rest of the deck as registered). Errors are against the problem's reference at the finest "
          "compared resolution; orders are least-squares fits over the set; wall time is the sum over the set's "
          "runs (one core each). Every variant's own report is in its folder (linked below).")
    doc.table(["variant", "problems passing", "report"],
              [[v, f"{sum(r.ok for r in results_by_value[v])}/{len(results_by_value[v])}",
                f"{slug(key, v)}/report.md"] for v in values])
    names = [r.problem.name for r in results_by_value[values[0]]]
    for i, name in enumerate(names):
        variants = [(v, results_by_value[v][i]) for v in values]
        p = variants[0][1].problem
        doc.h(2, f"{name}: {p.title}")
        head = ["variant", "verdict", "wall [s]"]
        for f in p.fields:
            head += [f"L1({f})", "order", f"L∞({f})", "order"]
        rows = []
        for v, res in variants:
            if res.failures:
                rows.append([v, "FAIL (run failed)", "—"] + ["—"] * (4 * len(p.fields)))
                continue
            line = [v, "PASS" if res.ok else "FAIL", report.fmt(_total_wall(res), ".2f")]
            for f in p.fields:
                for norm in ("L1", "Linf"):
                    line.append(report.fmt(res.rows[-1]["errors"][f][norm]))
                    line.append(report.fmt(res.orders[(f, norm)]["ls"], ".2f"))
            rows.append(line)
        doc.table(head, rows)
        for v, res in variants:
            for fl in res.failures:
                doc.p(f"`{v}`: run failed: {fl[:400]}")
            for c in res.checks:
                if not c["ok"]:
                    doc.p(f"`{v}`: {c['field']} {c['norm']} fails {c['criterion']} (observed {c['observed']}).")
            for w in res.warnings:
                doc.p(f"`{v}`: warning: {w}")
        png = _cost_figure(name, variants, fig_dir)
        if png:
            doc.img(f"figures/{png}", f"{name}: L1 error of the first field against wall time for each value of {key}")
    md, page = os.path.join(out_dir, "compare.md"), os.path.join(out_dir, "compare.html")
    report._atomic_write(md, doc.markdown())
    report._atomic_write(page, doc.html(f"cesf scheme comparison: {key}"))
    return md, page
