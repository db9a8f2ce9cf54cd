#!/usr/bin/python3
"""Unit tests of the verification testbed's Python side (convergence/cesfverify) on
manufactured data with known errors, and of its problem-file checks.

Usage: test_cesfverify.py SOURCE_DIR WORK_DIR
"""
import math
import os
import shutil
import sys
import unittest

import numpy as np

SRC, WORK = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(SRC, "convergence"))
from cesfverify import fields as F  # noqa: E402
from cesfverify import registry  # noqa: E402

# Round-off bound of a mean of n doubles: n * eps relative (n <= 1e4 here).
TIGHT = 1e-12


class Norms(unittest.TestCase):
    def test_known_norms(self):
        # e = sin(2πx) sampled at the cell centres of 1000 cells: the sampled means of |e|
        # and e² are 2/π and 1/2 up to the midpoint rule's O(h²) ≈ 1e-6 (|sin| has a kink,
        # so |e| is only O(h²) accurate: bound 1e-5), and max|e| = 1 up to O(h²) too.
        x = (np.arange(1000) + 0.5) / 1000
        n = F.error_norms(np.sin(2 * np.pi * x), volume=1e-3)
        self.assertAlmostEqual(n["L1"], 2 / np.pi, delta=1e-5)
        self.assertAlmostEqual(n["L2"], math.sqrt(0.5), delta=1e-5)
        self.assertAlmostEqual(n["Linf"], 1.0, delta=1e-5)

    def test_weights_exclude_empty_cells(self):
        # Cells of weight 0 do not count; weights 1/2 count half: exact by hand.
        e = np.array([1.0, 2.0, 100.0, 4.0])
        w = np.array([1.0, 0.5, 0.0, 0.5])
        n = F.error_norms(e, w, volume=2.0)
        self.assertAlmostEqual(n["L1"], (1 + 1 + 2) / 2.0, delta=TIGHT)
        self.assertEqual(n["Linf"], 4.0)
        self.assertTrue(math.isnan(F.error_norms(e, np.zeros(4))["L1"]))

    def test_nonfinite_error_cannot_pass(self):
        n = F.error_norms(np.array([0.0, np.nan, 1.0]))
        self.assertFalse(math.isfinite(n["L1"]) or math.isfinite(n["Linf"]))

    def test_average_down_conserves(self):
        rng = np.random.default_rng(1)
        fine = rng.random((8, 12, 4))
        coarse = F.average_down(fine, 4)
        self.assertEqual(coarse.shape, (2, 3, 1))
        self.assertAlmostEqual(coarse.sum() * 64, fine.sum(), delta=TIGHT * fine.sum())
        self.assertAlmostEqual(coarse[1, 2, 0], fine[4:8, 8:12, 0:4].mean(), delta=TIGHT)
        with self.assertRaises(ValueError):
            F.average_down(np.zeros(10), 4)


class Orders(unittest.TestCase):
    def test_power_law_orders(self):
        # e = C h^p exactly: every pairwise order and the fit are p to round-off.
        h = [0.1, 0.05, 0.025, 0.0125]
        for p in (0.5, 1.0, 2.0, 2.7):
            e = [3.0 * x ** p for x in h]
            for o in F.pairwise_orders(h, e):
                self.assertAlmostEqual(o, p, delta=1e-12)
            self.assertAlmostEqual(F.least_squares_order(h, e), p, delta=1e-12)

    def test_least_squares_averages_scatter(self):
        # log e = p log h + (+d, -d, +d, -d): the fit removes the zig-zag only partly;
        # its exact value follows from the normal equations: slope = Σx0 y0 / Σx0².
        h = np.array([1.0, 0.5, 0.25, 0.125])
        d = np.array([0.1, -0.1, 0.1, -0.1])
        e = np.exp(2 * np.log(h) + d)
        x0 = np.log(h) - np.log(h).mean()
        expect = 2 + (x0 * d).sum() / (x0 * x0).sum()
        self.assertAlmostEqual(F.least_squares_order(h, e), expect, delta=1e-12)

    def test_degenerate(self):
        self.assertTrue(math.isnan(F.least_squares_order([0.1], [1.0])))
        self.assertTrue(math.isnan(F.least_squares_order([0.1, 0.05], [1.0, 0.0])))
        self.assertTrue(math.isnan(F.pairwise_orders([0.1, 0.05], [1.0, math.inf])[0]))


GOOD = """
[[problem]]
name = "p"
deck = "d.toml"
reference = "self"
fields = ["density"]
quick = [8, 16, 32]
full = [8, 16, 32, 64]
[[problem.accept]]
field = "density"
min_order = 1.5
reason = "because"
"""


class WaveMeasure(unittest.TestCase):
    def test_a_smeared_front_and_its_plateau(self):
        # A right-going front at x = x0 + s t, smeared linearly over 4 cells, ahead value 0,
        # behind 1: the half-jump crossing is the front; the plateau mean is the behind value.
        from cesfverify import evaluate
        x = (np.arange(400) + 0.5) / 40.0
        x0, t, s = 2.0, 1.5, 4.0
        xf = x0 + s * t
        u = np.clip(0.5 - (x - xf) / (4 / 40.0), 0.0, 1.0)
        speed, amp = evaluate.measure_wave(x, u, x0, t, 1, 0.0, 1.0, (x0 + 0.2 * t, x0 + 3.5 * t))
        self.assertAlmostEqual(speed, s, delta=1e-12)  # linear profile: interpolation exact
        self.assertAlmostEqual(amp, 1.0, delta=1e-15)
        # Mirror image: a left-going front at x0 − s t.
        speed, amp = evaluate.measure_wave(x[::-1] * -1 + 2 * x0, u[::-1], x0, t, -1, 0.0, 1.0,
                                           (x0 - 3.5 * t, x0 - 0.2 * t))
        self.assertAlmostEqual(speed, -s, delta=1e-12)
        # A profile that never reaches half the jump has no front.
        speed, _ = evaluate.measure_wave(x, 0.3 * u, x0, t, 1, 0.0, 1.0, (2.3, 7.0))
        self.assertTrue(math.isnan(speed))


class LastPairWarning(unittest.TestCase):
    def test_flags_a_finest_pair_below_the_figure(self):
        from cesfverify import evaluate
        # The Sod case of the issue: least squares 0.83 passes 0.6, the finest pair 0.48 does not.
        w = evaluate.last_pair_warning([0.9, 1.0, 0.95, 0.48], 0.83, 0.6, [100, 200, 400, 800, 1600])
        self.assertIsNotNone(w)
        self.assertIn("800 → 1600", w)
        self.assertIn("0.48", w)
        # Nothing to flag: the finest pair passes, the fit fails (a FAIL already), or two runs only.
        self.assertIsNone(evaluate.last_pair_warning([0.5, 0.7], 0.65, 0.6, [1, 2, 4]))
        self.assertIsNone(evaluate.last_pair_warning([0.9, 0.3], 0.5, 0.6, [1, 2, 4]))
        self.assertIsNone(evaluate.last_pair_warning([0.3], 0.3, 0.6, [1, 2]))
        self.assertIsNotNone(evaluate.last_pair_warning([0.9, float("nan")], 0.9, 0.6, [1, 2, 4]))


class SuccessiveOrders(unittest.TestCase):
    def test_the_order_of_a_known_error(self):
        # u_N = cell averages of sin(2πx) + C h^p g(x): the differences of successive runs
        # shrink as h^p, so the orders from successive resolutions are p (to the O(h) of
        # the next term: here none, the averaged-down sine is exact).
        from cesfverify import evaluate

        class P:
            fields = ["f"]

        def averages(n, p):
            x = (np.arange(n) + 0.5) / n
            h = 1.0 / n
            base = (np.cos(2 * np.pi * (x - h / 2)) - np.cos(2 * np.pi * (x + h / 2))) / (2 * np.pi * h)
            return base + 3.0 * h ** p * np.sign(np.sin(2 * np.pi * x)), h

        for p in (1.0, 2.0):
            ns = [50, 100, 200, 400]
            res = evaluate.Result(P(), "full")
            finals = {}
            for n in ns:
                u, h = averages(n, p)
                finals[n] = {"f": u}
                res.rows.append({"n": n, "h": h})
            evaluate._successive_orders(res, P(), ns, finals)
            o = res.successive[("f", "L1")]
            self.assertEqual(len(o["diffs"]), 3)
            for q in o["pairs"]:
                self.assertAlmostEqual(q, p, places=6)
        # Resolutions that do not double: nothing is measured.
        res = evaluate.Result(P(), "full")
        res.rows = [{"n": n, "h": 1.0 / n} for n in (50, 75, 100)]
        evaluate._successive_orders(res, P(), [50, 75, 100], {n: {"f": np.zeros(n)} for n in (50, 75, 100)})
        self.assertEqual(res.successive, {})


class ProblemFiles(unittest.TestCase):
    def make(self, text, name="case"):
        root = os.path.join(WORK, name)
        shutil.rmtree(root, ignore_errors=True)
        os.makedirs(os.path.join(root, "prob"))
        with open(os.path.join(root, "prob", "d.toml"), "w") as f:
            f.write("[grid]\ncells = [8]\n")
        with open(os.path.join(root, "prob", "verify.toml"), "w") as f:
            f.write(text)
        return root

    def test_good(self):
        (p,) = registry.discover(self.make(GOOD))
        self.assertEqual(p.resolutions["full"], [8, 16, 32, 64])
        self.assertEqual(p.accept[0].norm, "L1")

    def bad(self, text, words):
        with self.assertRaises(registry.RegistryError) as c:
            registry.discover(self.make(text))
        for w in words:
            self.assertIn(w, str(c.exception))

    def test_bad_files_are_named(self):
        self.bad(GOOD.replace('reference = "self"', 'reference = "guess"'), ["problem 'p'", "reference", "guess"])
        self.bad(GOOD.replace('reason = "because"', ''), ["accept[0]", "reason"])
        self.bad(GOOD.replace("quick = [8, 16, 32]", "quick = [8, 12, 32]"), ["quick", "divide"])
        self.bad(GOOD.replace("quick = [8, 16, 32]", "quick = [16, 8, 32]"), ["quick", "increasing"])
        self.bad(GOOD.replace('deck = "d.toml"', 'deck = "none.toml"'), ["deck", "none.toml"])
        self.bad(GOOD.replace('field = "density"', 'field = "pressure"'), ["accept[0]", "pressure"])
        self.bad(GOOD.replace("min_order = 1.5", ""), ["min_order, max_error or max_abs"])
        self.bad(GOOD.replace('field = "density"', 'metric = "volume"'), ["metric 'volume'", "not in metrics"])
        self.bad(GOOD.replace('field = "density"', 'field = "density"\nmetric = "v"'), ["exactly one of field"])
        self.bad(GOOD.replace("min_order = 1.5", "max_abs = 1e-12"), ["max_abs applies to a metric"])
        self.bad(GOOD + "typo = 1\n", ["unknown key 'typo'"])
        self.bad(GOOD + GOOD, ["name 'p'"])

    def test_wave_checks_need_the_oracle(self):
        wave = '\n[[problem.wave]]\nfamily = 1\nkind = "elastic"\nfield = "density"\n' \
               'max_speed_error = 0.01\nmax_amplitude_error = 0.01\nreason = "r"\n'
        self.bad(GOOD + wave, ["wave[0]", "oracle"])
        self.bad(GOOD.replace('reference = "self"', 'reference = "oracle"') + wave.replace("family = 1", "family = 2"),
                 ["wave[0]", "family"])

    def test_only_must_match(self):
        with self.assertRaises(registry.RegistryError):
            registry.discover(self.make(GOOD), only=["nothing"])


class Registered(unittest.TestCase):
    def test_project_registry_is_valid(self):
        # Every verification/*/verify.toml of the project reads without error, and each
        # problem's resolutions scale its deck's grid to whole cells.
        from cesfverify import runs
        problems = registry.discover(os.path.join(SRC, "verification"))
        self.assertGreater(len(problems), 0)
        for p in problems:
            for s in ("quick", "full"):
                for n in p.resolutions[s]:
                    self.assertEqual(runs.cells_for(p, n)[0], n)


if __name__ == "__main__":
    os.makedirs(WORK, exist_ok=True)
    unittest.main(argv=[sys.argv[0], "-v"])
