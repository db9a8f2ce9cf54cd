"""Errors, orders and acceptance verdicts of one problem's resolution set."""
import math
import os

import numpy as np

from . import fields as F

NORMS = ("L1", "L2", "Linf")


class Result:
    """Everything the report shows of one problem: per resolution the run's figures and
    the error norms of each field, the orders, the acceptance rows, and the arrays the
    solution figure draws."""

    def __init__(self, problem, set_name):
        self.problem, self.set_name = problem, set_name
        self.rows = []          # per compared resolution: dict(n, cells, h, steps, wall, rate, errors)
        self.reference_note = ""
        self.orders = {}        # (field, norm) -> {"pairs": [...], "ls": p}
        self.successive = {}    # (field, norm) -> {"diffs": [...], "pairs": [...], "ls": p}: from successive runs
        self.checks = []        # dicts: field, norm, criterion, observed, ok, reason
        self.failures = []      # run failures (text)
        self.warnings = []      # what passes but should be looked at (text)
        self.profiles = []      # (label, x, {field: values}) for the solution figure
        self.reference_profile = None

    @property
    def ok(self):
        return not self.failures and all(c["ok"] for c in self.checks)


def _row_profile(pf, name):
    """Values along x through the first cell row (j = k = 0) of a plotfile field."""
    a = pf.field(name)
    return a[(slice(None),) + (0,) * (a.ndim - 1)]


def evaluate(problem, set_name, run_jobs, exact_jobs):
    """run_jobs / exact_jobs: dicts n -> runs.Job (exact_jobs only for the oracle)."""
    res = Result(problem, set_name)
    ns = problem.resolutions[set_name]
    bad = [j for j in list(run_jobs.values()) + list(exact_jobs.values()) if j.error]
    if bad:
        res.failures = [f"{j.label()}: {j.error}" for j in bad]
        return res
    compared = ns[:-1] if problem.reference == "self" else ns
    fine = None
    if problem.reference == "self":
        fine = F.Plotfile(run_jobs[ns[-1]].plotfile())
        res.reference_note = f"self-convergence: the finest run (N = {ns[-1]}, cells {run_jobs[ns[-1]].cells}) averaged down"
        res.reference_profile = (f"N={ns[-1]} (reference)", fine.centres(0),
                                 {f: _row_profile(fine, f) for f in problem.fields})
    elif problem.reference == "oracle":
        res.reference_note = "the exact Riemann solution (cesf-exact), averaged over each cell exactly"
    else:
        res.reference_note = "analytic: the exact solution at t_end is the initial state (whole periods)"
    finals = {}  # n -> {field: values} for the orders from successive resolutions
    for n in compared:
        job = run_jobs[n]
        pf = F.Plotfile(job.plotfile())
        finals[n] = {f: pf.field(f) for f in problem.fields}
        weight = pf.field(problem.weight) if problem.weight else None
        errors = {}
        for f in problem.fields:
            u = pf.field(f)
            if problem.reference == "self":
                ref = F.average_down(fine.field(f), ns[-1] // n)
            elif problem.reference == "oracle":
                if pf.dim != 1:
                    raise ValueError(f"{problem.name}: the oracle reference needs a 1D run")
                ref = F.exact_field(F.read_exact_cells(os.path.join(exact_jobs[n].dir, "exact-cells.csv")), f)
            else:
                ref = F.Plotfile(job.plotfile("initial")).field(f)
            if ref.shape != u.shape:
                raise ValueError(f"{problem.name} N={n}: reference shape {ref.shape} != run shape {u.shape}")
            errors[f] = F.error_norms(u - ref, weight, pf.cell_volume())
        s = job.summary
        metrics = {}
        for m in problem.metrics:
            v = s.get("metrics", {}).get(m)
            if v is None:
                raise KeyError(f"summary.json of {job.label()} has no metric '{m}'")
            metrics[m] = float(v)
        res.rows.append({"n": n, "cells": job.cells, "h": float(pf.dx[0]), "steps": s.get("steps"),
                         "wall": s.get("wall_seconds", math.nan), "rate": s.get("cell_updates_per_second", math.nan),
                         "cached": job.cached, "errors": errors, "metrics": metrics})
        res.profiles.append((f"N={n}", pf.centres(0), {f: _row_profile(pf, f) for f in problem.fields}))
        if problem.reference == "oracle" and n == compared[-1]:
            cols = F.read_exact_cells(os.path.join(exact_jobs[n].dir, "exact-cells.csv"))
            res.reference_profile = (f"exact (N={n})", cols["x"], {f: F.exact_field(cols, f) for f in problem.fields})
        if problem.reference == "analytic" and n == compared[-1]:
            ini = F.Plotfile(job.plotfile("initial"))
            res.reference_profile = (f"exact (N={n})", ini.centres(0), {f: _row_profile(ini, f) for f in problem.fields})
    h = [r["h"] for r in res.rows]
    for f in problem.fields:
        for norm in NORMS:
            e = [r["errors"][f][norm] for r in res.rows]
            res.orders[(f, norm)] = {"pairs": F.pairwise_orders(h, e), "ls": F.least_squares_order(h, e)}
    for m in problem.metrics:
        e = [abs(r["metrics"][m]) for r in res.rows]
        res.orders[("metric", m)] = {"pairs": F.pairwise_orders(h, e), "ls": F.least_squares_order(h, e)}
    _successive_orders(res, problem, compared, finals)
    for a in problem.accept:
        if set_name not in a.sets:
            continue
        if a.metric is not None:
            _metric_checks(res, a)
            continue
        o = res.orders[(a.field, a.norm)]
        if a.min_order is not None and a.fit == "least-squares":
            w = last_pair_warning(o["pairs"], o["ls"], a.min_order, [r["n"] for r in res.rows])
            if w:
                res.warnings.append(f"{a.field} {a.norm}: {w}")
        if a.min_order is not None:
            order = o["ls"] if a.fit == "least-squares" else o["pairs"][-1]
            ok = math.isfinite(order) and order >= a.min_order
            label = "least-squares order" if a.fit == "least-squares" else f"order {res.rows[-2]['n']}→{res.rows[-1]['n']}"
            res.checks.append({"field": a.field, "norm": a.norm, "criterion": f"{label} ≥ {a.min_order:g}",
                               "observed": f"{order:.3f}", "ok": ok, "reason": a.reason})
        if a.max_error is not None:
            err = res.rows[-1]["errors"][a.field][a.norm]
            ok = math.isfinite(err) and err <= a.max_error
            res.checks.append({"field": a.field, "norm": a.norm,
                               "criterion": f"error at N={res.rows[-1]['n']} ≤ {a.max_error:.3g}",
                               "observed": f"{err:.3e}", "ok": ok, "reason": a.reason})
    for w in problem.waves:
        if set_name in w.sets:
            _wave_checks(res, w, run_jobs[compared[-1]], exact_jobs[compared[-1]])
    return res


def _successive_orders(res, problem, ns, finals):
    """Orders from successive resolutions, without a reference: for consecutive runs N,
    2N the difference d_N = ||u_N − A(u_2N)|| (A the conservative average of the 2N run
    onto the N grid, in the N run's norm); the orders are log2(d_N / d_2N) and the least
    squares fit of log d against log h. Needs resolutions that double; skipped otherwise
    or with fewer than three runs. A problem's convergence rate by this measure matches
    the error's when the error behaves as C h^p (Roache's observed order)."""
    if len(ns) < 3 or any(b != 2 * a for a, b in zip(ns, ns[1:])):
        return
    h = [r["h"] for r in res.rows]
    for f in problem.fields:
        diffs = {norm: [] for norm in NORMS}
        for a, b in zip(ns, ns[1:]):
            ua, ub = finals[a][f], F.average_down(finals[b][f], 2)
            d = F.error_norms(ua - ub)
            for norm in NORMS:
                diffs[norm].append(d[norm])
        for norm in NORMS:
            dd = diffs[norm]
            res.successive[(f, norm)] = {"diffs": dd, "pairs": F.pairwise_orders(h[:-1], dd),
                                         "ls": F.least_squares_order(h[:-1], dd)}


# waves.json state keys of the plotfile fields a wave check may measure.
_WAVE_KEYS = {"density": "rho", "velocity_x": "u", "velocity_y": "v", "velocity_z": "w", "pressure": "p",
              "sigma_xx": "sigma_xx", "sigma_yy": "sigma_yy", "sigma_zz": "sigma_zz"}


def measure_wave(x, u, x0, t, family, ahead, behind, plateau):
    """Where a profile u(x) first reaches half the jump from `ahead` to `behind`, scanning
    from the undisturbed side (from the right for family +1), as a speed (x − x0)/t; and
    its mean over the middle third of `plateau` (x range of the state behind the wave)."""
    order = np.arange(len(x))[::-1] if family > 0 else np.arange(len(x))
    half = 0.5 * (behind - ahead)
    dev = (u[order] - ahead) * np.sign(half) - abs(half)
    hit = np.nonzero(dev >= 0)[0]
    if len(hit) == 0 or hit[0] == 0:
        return math.nan, math.nan
    i1, i0 = order[hit[0]], order[hit[0] - 1]
    d1, d0 = dev[hit[0]], dev[hit[0] - 1]
    xf = x[i0] + (x[i1] - x[i0]) * (-d0) / (d1 - d0)  # linear interpolation to the crossing
    a, b = plateau
    third = (b - a) / 3
    sel = (x >= a + third) & (x <= b - third)
    amp = float(np.mean(u[sel])) if sel.any() else math.nan
    return (xf - x0) / t, amp


def _wave_checks(res, w, job, exact_job):
    """The rows of one wave check: the speed and plateau value of the oracle's first wave of
    `w.kind` in family `w.family`, measured alike on the run and on the exact averages."""
    import json
    with open(os.path.join(exact_job.dir, "waves.json")) as f:
        sol = json.load(f)
    fam = [v for v in sol["waves"] if v["family"] == w.family]
    fam.sort(key=lambda v: -abs(v["head"]))  # outermost first
    idx = [k for k, v in enumerate(fam) if v["kind"].startswith(w.kind)]
    label = f"{w.kind} wave, family {w.family:+d}"
    if not idx:
        res.failures.append(f"{res.problem.name}: the exact solution has no {label}")
        return
    k = idx[0]
    wave = fam[k]
    key = _WAVE_KEYS.get(w.field, w.field)
    ahead, behind = float(wave["ahead"][key]), float(wave["behind"][key])
    t, x0 = float(sol["t"]), float(sol["x0"])
    inner = abs(fam[k + 1]["head"]) if k + 1 < len(fam) else 0.0
    lo, hi = sorted((x0 + w.family * abs(wave["tail"]) * t, x0 + w.family * inner * t))
    pf = F.Plotfile(job.plotfile())
    xr, ur = pf.centres(0), _row_profile(pf, w.field)
    cols = F.read_exact_cells(os.path.join(exact_job.dir, "exact-cells.csv"))
    xe, ue = cols["x"], F.exact_field(cols, w.field)
    s_run, a_run = measure_wave(xr, ur, x0, t, w.family, ahead, behind, (lo, hi))
    s_ex, a_ex = measure_wave(xe, ue, x0, t, w.family, ahead, behind, (lo, hi))
    n = res.rows[-1]["n"] if res.rows else "?"
    es = abs(s_run - s_ex) / abs(s_ex) if s_ex else math.nan
    ea = abs(a_run - a_ex) / abs(behind - ahead) if behind != ahead else math.nan
    res.checks.append({"field": w.field, "norm": "wave", "criterion":
                       f"{label}: speed within {w.max_speed_error:g} of exact at N={n}",
                       "observed": f"{s_run:.5g} vs {s_ex:.5g} km/s ({es:.2e})",
                       "ok": math.isfinite(es) and es <= w.max_speed_error, "reason": w.reason})
    res.checks.append({"field": w.field, "norm": "wave", "criterion":
                       f"{label}: plateau within {w.max_amplitude_error:g} of the jump at N={n}",
                       "observed": f"{a_run:.5g} vs {a_ex:.5g} ({ea:.2e})",
                       "ok": math.isfinite(ea) and ea <= w.max_amplitude_error, "reason": w.reason})


def last_pair_warning(pairs, ls, min_order, ns):
    """The warning text when a least-squares order passes `min_order` but the order of the
    finest pair is below it (the finest runs may have left the asymptotic range, which the
    fit over the whole set hides); None otherwise, and with fewer than three runs."""
    if len(pairs) < 2 or not (math.isfinite(ls) and ls >= min_order):
        return None
    last = pairs[-1]
    if math.isfinite(last) and last >= min_order:
        return None
    return (f"the order of the finest pair ({ns[-2]} → {ns[-1]}) is {last:.2f}, below {min_order:g}, "
            f"while the least-squares order {ls:.2f} passes")


def _metric_checks(res, a):
    """The acceptance rows of a summary.json metric: its order (of |value|), its value
    at the finest compared resolution, and |value| at every resolution."""
    o = res.orders[("metric", a.metric)]
    if a.min_order is not None:
        order = o["ls"] if a.fit == "least-squares" else o["pairs"][-1]
        label = "least-squares order" if a.fit == "least-squares" else f"order {res.rows[-2]['n']}→{res.rows[-1]['n']}"
        res.checks.append({"field": a.metric, "norm": "metric", "criterion": f"{label} ≥ {a.min_order:g}",
                           "observed": f"{order:.3f}", "ok": math.isfinite(order) and order >= a.min_order,
                           "reason": a.reason})
    if a.max_error is not None:
        v = abs(res.rows[-1]["metrics"][a.metric])
        res.checks.append({"field": a.metric, "norm": "metric",
                           "criterion": f"|value| at N={res.rows[-1]['n']} ≤ {a.max_error:.3g}",
                           "observed": f"{v:.3e}", "ok": math.isfinite(v) and v <= a.max_error, "reason": a.reason})
    if a.max_abs is not None:
        v = max(abs(r["metrics"][a.metric]) for r in res.rows)
        res.checks.append({"field": a.metric, "norm": "metric", "criterion": f"|value| ≤ {a.max_abs:.3g} at every N",
                           "observed": f"{v:.3e}", "ok": math.isfinite(v) and v <= a.max_abs, "reason": a.reason})
