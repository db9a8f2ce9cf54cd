"""report.md and report.html (the same blocks rendered twice) and the gnuplot PNGs."""
import html
import math
import os
import subprocess
import tomllib

TABLE_IV_FIELDS = ("rho", "vx", "sigma11")


def fmt(x, spec=".3e"):
    return "—" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def _atomic_write(path, text):
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


# --- figures ----------------------------------------------------------------------

def _gnuplot(script, cwd):
    p = subprocess.run(["gnuplot"], input=script, text=True, cwd=cwd, capture_output=True)
    if p.returncode != 0:
        raise RuntimeError(f"gnuplot failed: {p.stderr.strip()}")


def figures(res, out_dir):
    """Three PNGs per problem: the first field against the reference along x (every
    resolution), error against cell size and error against wall time (every field, L1).
    Returns [(file name, caption)]."""
    p = res.problem
    name = p.name
    os.makedirs(out_dir, exist_ok=True)
    made = []
    field = p.fields[0]
    # Solution against reference.
    series = list(res.profiles) + ([res.reference_profile] if res.reference_profile else [])
    plots = []
    for k, (label, x, vals) in enumerate(series):
        dat = f"{name}-sol-{k}.dat"
        with open(os.path.join(out_dir, dat), "w") as f:
            for xi, vi in zip(x, vals[field]):
                f.write(f"{xi:.10g} {vi:.12g}\n")
        is_ref = res.reference_profile is not None and k == len(series) - 1
        style = "lines lw 2 lc rgb 'black'" if is_ref else "linespoints pt 7 ps 0.4"
        plots.append(f"'{dat}' using 1:2 with {style} title '{label}'")
    row = "" if res.rows and len(res.rows[0]["cells"]) == 1 else " (first cell row, j = k = 0)"
    _gnuplot(f"""set terminal pngcairo size 900,560 font ",10" noenhanced
set output '{name}-solution.png'
set title '{name}: {field} at t_end against the reference{row}'
set xlabel 'x'
set ylabel '{field}'
set key outside right top
set grid
plot {", ".join(plots)}
""", out_dir)
    made.append((f"{name}-solution.png", f"{field} along x at every resolution, with the reference (black)"))
    # Error against resolution and against cost.
    with open(os.path.join(out_dir, f"{name}-err.dat"), "w") as f:
        f.write("# h wall " + " ".join(p.fields) + "\n")
        for r in res.rows:
            f.write(f"{r['h']:.10g} {r['wall']:.6g} " + " ".join(f"{r['errors'][fl]['L1']:.10g}" for fl in p.fields) + "\n")
    h0 = res.rows[0]["h"]
    hs = [r["h"] for r in res.rows]
    xr = f"set xrange [{min(hs) / 1.25:.10g}:{max(hs) * 1.25:.10g}]"
    e0 = min(r["errors"][fl]["L1"] for fl in p.fields for r in res.rows[:1])
    curves = ", ".join(f"'{name}-err.dat' using 1:{3 + i} with linespoints pt 7 title 'L1({fl})'"
                       for i, fl in enumerate(p.fields))
    guides = (f"e0*(x/h0) with lines dt 2 lc rgb 'gray' title 'order 1', "
              f"e0*(x/h0)**2 with lines dt 3 lc rgb 'gray' title 'order 2'")
    _gnuplot(f"""set terminal pngcairo size 700,520 font ",10" noenhanced
set output '{name}-error.png'
set title '{name}: L1 error against cell size'
set logscale xy
set format y '%.0e'
set xlabel 'h'
set ylabel 'L1 error'
{xr}
set key bottom right
set grid
h0 = {h0:.10g}
e0 = {e0:.10g}
plot {curves}, {guides}
""", out_dir)
    made.append((f"{name}-error.png", "L1 error of each field against cell size, with order-1 and order-2 slopes"))
    curves = ", ".join(f"'{name}-err.dat' using 2:{3 + i} with linespoints pt 7 title 'L1({fl})'"
                       for i, fl in enumerate(p.fields))
    _gnuplot(f"""set terminal pngcairo size 700,520 font ",10" noenhanced
set output '{name}-cost.png'
set title '{name}: L1 error against wall time (one core)'
set logscale xy
set format y '%.0e'
set xlabel 'wall time of the run [s]'
set ylabel 'L1 error'
set key top right
set grid
plot {curves}
""", out_dir)
    made.append((f"{name}-cost.png", "L1 error of each field against the run's wall time"))
    return made


# --- blocks, rendered as Markdown and HTML ----------------------------------------

class Doc:
    def __init__(self):
        self.blocks = []

    def h(self, level, text):
        self.blocks.append(("h", level, text))

    def p(self, text):
        self.blocks.append(("p", text))

    def table(self, head, rows):
        self.blocks.append(("table", head, rows))

    def img(self, src, caption):
        self.blocks.append(("img", src, caption))

    def markdown(self):
        out = []
        for b in self.blocks:
            if b[0] == "h":
                out.append("#" * b[1] + " " + b[2])
            elif b[0] == "p":
                out.append(b[1])
            elif b[0] == "table":
                out.append("| " + " | ".join(b[1]) + " |")
                out.append("|" + "---|" * len(b[1]))
                out += ["| " + " | ".join(str(c) for c in r) + " |" for r in b[2]]
            else:
                out.append(f"![{b[2]}]({b[1]})")
            out.append("")
        return "\n".join(out)

    def html(self, title):
        e = html.escape
        out = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
               f"<title>{e(title)}</title>",
               "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
               "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;"
               "text-align:right}th{background:#eee}td:last-child{text-align:left}"
               ".PASS{color:#060;font-weight:bold}.FAIL{color:#b00;font-weight:bold}"
               "figure{display:inline-block;margin:0.5em}img{max-width:100%}</style></head><body>"]
        for b in self.blocks:
            if b[0] == "h":
                out.append(f"<h{b[1]}>{e(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                out.append(f"<p>{e(b[1]).replace('`', '')}</p>")
            elif b[0] == "table":
                out.append("<table><tr>" + "".join(f"<th>{e(c)}</th>" for c in b[1]) + "</tr>")
                for r in b[2]:
                    cells = []
                    for c in r:
                        c = str(c).replace("**", "")
                        cls = f" class=\"{c}\"" if c in ("PASS", "FAIL") else ""
                        cells.append(f"<td{cls}>{e(c)}</td>")
                    out.append("<tr>" + "".join(cells) + "</tr>")
                out.append("</table>")
            else:
                out.append(f"<figure><img src=\"{e(b[1])}\" alt=\"{e(b[2])}\"><figcaption>{e(b[2])}</figcaption></figure>")
        out.append("</body></html>")
        return "\n".join(out) + "\n"


def table_iv(doc, results, paper_tables):
    """Our least-squares orders beside the paper's Table IV (L1 and Linf of rho, vx,
    sigma11), for the problems that declare paper_table_iv."""
    with open(paper_tables, "rb") as f:
        paper = tomllib.load(f)["table_IV"]
    doc.h(2, "Orders beside the paper's Table IV")
    doc.p("Miller & Colella (2002), Table IV: observed orders of convergence of the solid–fluid "
          "(Table II) and solid–vacuum (Table III) Riemann problems. Ours are least-squares fits "
          "over this report's resolutions, measured two ways: against the exact solution, and from "
          "successive resolutions (the differences of consecutive runs, no reference; the paper does "
          "not say which it used). A dash means the problem is not registered or the set has fewer "
          "than three doubling resolutions.")
    rows = []
    for key in ("solid_fluid", "solid_vacuum"):
        ours = next((r for r in results if r.problem.table_iv and r.problem.table_iv.get("key") == key), None)
        for q in TABLE_IV_FIELDS:
            pl1, plinf = paper[key][q]
            o1 = oinf = s1 = sinf = "—"
            if ours is not None and q in ours.problem.table_iv and ours.rows:
                fld = ours.problem.table_iv[q]
                o1 = fmt(ours.orders[(fld, "L1")]["ls"], ".2f")
                oinf = fmt(ours.orders[(fld, "Linf")]["ls"], ".2f")
                if (fld, "L1") in ours.successive:
                    s1 = fmt(ours.successive[(fld, "L1")]["ls"], ".2f")
                    sinf = fmt(ours.successive[(fld, "Linf")]["ls"], ".2f")
            rows.append([key.replace("_", "–"), q, f"{pl1:.2f}", o1, s1, f"{plinf:.2f}", oinf, sinf])
    doc.table(["problem", "field", "paper L1", "cesf L1 (exact)", "cesf L1 (successive)", "paper L∞",
               "cesf L∞ (exact)", "cesf L∞ (successive)"], rows)


def write(results, out_dir, set_name, header, paper_tables):
    """Writes report.md, report.html and the figures into out_dir; returns the paths."""
    fig_dir = os.path.join(out_dir, "figures")
    doc = Doc()
    doc.h(1, f"cesf verification report ({set_name} set)")
    for line in header:
        doc.p(line)
    n_fail = sum(not r.ok for r in results)
    doc.p(f"Verdict: **{'PASS' if n_fail == 0 else 'FAIL'}** — {len(results) - n_fail} of {len(results)} problems pass.")
    doc.table(["problem", "folder", "reference", "runs", "verdict"],
              [[r.problem.name, r.problem.folder_name(), r.problem.reference, len(r.problem.resolutions[set_name]),
                ("PASS" if r.ok else "FAIL") + (" (warning)" if r.ok and r.warnings else "")] for r in results])
    for r in results:
        p = r.problem
        doc.h(2, f"{p.name}: {p.title}")
        doc.p(f"Deck `{os.path.relpath(p.deck, os.path.dirname(p.folder))}`"
              + (f" with {', '.join('`' + s + '`' for s in p.overrides)}" if p.overrides else "")
              + f". Reference: {r.reference_note or p.reference}. Verdict: **{'PASS' if r.ok else 'FAIL'}**.")
        for fl in r.failures:
            doc.p("Run failed: " + fl)
        for w in r.warnings:
            doc.p("**Warning**: " + w)
        if r.failures:
            continue
        head = ["N", "cells", "steps", "wall [s]", "cell-updates/s"]
        for f in p.fields:
            head += [f"L1({f})", "order", f"L∞({f})", "order"]
        rows = []
        for k, row in enumerate(r.rows):
            cells = "×".join(str(c) for c in row["cells"])
            line = [row["n"], cells, row["steps"], fmt(row["wall"], ".3f") + (" (cached)" if row["cached"] else ""),
                    fmt(row["rate"], ".3g")]
            for f in p.fields:
                for norm in ("L1", "Linf"):
                    line.append(fmt(row["errors"][f][norm]))
                    line.append("" if k == 0 else fmt(r.orders[(f, norm)]["pairs"][k - 1], ".2f"))
            rows.append(line)
        ls = ["least squares", "", "", "", ""]
        for f in p.fields:
            for norm in ("L1", "Linf"):
                ls += ["", fmt(r.orders[(f, norm)]["ls"], ".2f")]
        rows.append(ls)
        doc.table(head, rows)
        if p.metrics:
            mh = ["N"]
            for m in p.metrics:
                mh += [m, "order"]
            mrows = []
            for k, row in enumerate(r.rows):
                line = [row["n"]]
                for m in p.metrics:
                    line.append(fmt(row["metrics"][m]))
                    line.append("" if k == 0 else fmt(r.orders[("metric", m)]["pairs"][k - 1], ".2f"))
                mrows.append(line)
            doc.p("Metrics of the runs (summary.json), with the orders of their magnitudes:")
            doc.table(mh, mrows)
        doc.table(["field", "norm", "criterion", "observed", "verdict", "reason"],
                  [[c["field"], c["norm"], c["criterion"], c["observed"], "PASS" if c["ok"] else "FAIL", c["reason"]]
                   for c in r.checks])
        for src, cap in figures(r, fig_dir):
            doc.img(f"figures/{src}", cap)
    table_iv(doc, results, paper_tables)
    md, page = os.path.join(out_dir, "report.md"), os.path.join(out_dir, "report.html")
    _atomic_write(md, doc.markdown())
    _atomic_write(page, doc.html(f"cesf verification report ({set_name})"))
    return md, page
