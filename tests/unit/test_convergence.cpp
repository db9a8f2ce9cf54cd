// Unit tests of the verification numerics: error norms on levels and arrays (with
// volume-fraction weights), their independence of the box decomposition, observed
// orders, Richardson extrapolation and conservative averaging.
#include <catch2/catch.hpp>

#include "grid_test_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "convergence/Norms.hpp"
#include "convergence/NormsImpl.hpp"
#include "convergence/Orders.hpp"
#include "core/Error.hpp"
#include "grid/LevelData.hpp"

using namespace cesf;
using namespace cesf::convergence;
using cesf::testing::makeDomain;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Fills component n of every valid cell with f(cell centre x, y, z).
template <int D>
void fill(LevelData<D>& ld, int n, const std::function<double(double, double, double, int, int, int)>& f) {
  for (int l = 0; l < ld.numLocal(); ++l) {
    View v = ld[l].view();
    forEachCell(ld.validBox(l), [&](int i, int j, int k) {
      const auto x = ld.domain().cellCentre(i, j, k);
      v(i, j, k, n) = f(x[0], x[1], x[2], i, j, k);
    });
  }
}

/// u = ref + e(i, j, k) on a level with two components (0: u, 1: ref); ref is dyadic
/// so u - ref gives back e exactly when e is dyadic and small.
template <int D>
LevelData<D> errorLevel(const BoxLayout<D>& L, const std::function<double(int, int, int)>& e) {
  LevelData<D> ld(L, 2, 0);
  fill<D>(ld, 1, [](double, double, double, int i, int j, int k) { return (i + 3 * j + 5 * k) / 1024.0; });
  fill<D>(ld, 0, [&](double, double, double, int i, int j, int k) { return (i + 3 * j + 5 * k) / 1024.0 + e(i, j, k); });
  return ld;
}

}  // namespace

TEST_CASE("exact accumulator: order-independent, exact under cancellation", "[convergence]") {
  detail::ExactSum a, b;
  const std::vector<double> xs = {1e100, 1.0, -1e100, 3e-310, 0.1, -0.1, 1e-300, 2.0};
  for (double x : xs) a.add(x);
  for (auto it = xs.rbegin(); it != xs.rend(); ++it) b.add(*it);
  // The exact sum is 3 + 1e-300 + 3e-310, whose nearest double is 3.
  CHECK(a.value() == 3.0);
  CHECK(b.value() == a.value());
  detail::ExactSum c;
  c.add(0.1);
  c.add(0.2);
  // 0.1 + 0.2 (as doubles) summed exactly rounds to 0.30000000000000004 (correctly rounded).
  CHECK(c.value() == 0.1 + 0.2);
  detail::ExactSum d;
  d.add(-2.5);
  d.add(0.5);
  CHECK(d.value() == -2.0);
  detail::ExactSum s;
  s.add(3e-310);
  s.add(4e-310);
  CHECK(s.value() == 3e-310 + 4e-310);  // subnormal sum: exact in IEEE arithmetic too
}

TEST_CASE("error norms of a constant and of a step error", "[convergence]") {
  const double e0 = 0.1;  // not dyadic: exercises the exact products
  SECTION("2D constant") {
    const BoxLayout<2> L(makeDomain<2>(IntVect<2>{16, 16}, {false, false}), 8, 1);
    const auto ld = errorLevel<2>(L, [&](int, int, int) { return 0.375; });
    const ErrorNorms n = errorNorms<2>(ld, 0, ld, 1);
    // Dyadic data and exact sums: every norm is 0.375 exactly, the volume exactly 1.
    CHECK(n.L1 == 0.375);
    CHECK(n.L2 == 0.375);
    CHECK(n.Linf == 0.375);
    CHECK(n.volume == 1.0);
  }
  SECTION("3D constant, non-dyadic error") {
    const BoxLayout<3> L(makeDomain<3>(IntVect<3>{8, 4, 16}, {false, false, false}), 4, 1);
    LevelData<3> u(L, 1, 0), ref(L, 1, 0);
    fill<3>(u, 0, [&](double, double, double, int, int, int) { return e0; });
    const ErrorNorms n = errorNorms<3>(u, 0, ref, 0);
    // Σ V e0 is exact and V is dyadic, so L1 = e0 exactly; L2 = sqrt(fl(e0²)) = e0
    // (sqrt of a rounded square is exact in binary IEEE arithmetic).
    CHECK(n.L1 == e0);
    CHECK(n.L2 == e0);
    CHECK(n.Linf == e0);
  }
  SECTION("2D step on half the domain") {
    const BoxLayout<2> L(makeDomain<2>(IntVect<2>{16, 16}, {false, false}), 8, 1);
    const auto ld = errorLevel<2>(L, [&](int i, int, int) { return i < 8 ? 0.375 : 0.0; });
    const ErrorNorms n = errorNorms<2>(ld, 0, ld, 1);
    CHECK(n.L1 == 0.375 / 2);  // dyadic: exact
    // L2 = sqrt(e0²/2): one rounded quotient and one sqrt against e0/sqrt(2): <= 2 ulp.
    CHECK(n.L2 == Approx(0.375 / std::sqrt(2.0)).epsilon(2 * kEps));
    CHECK(n.Linf == 0.375);
  }
}

TEST_CASE("volume-fraction weights select the occupied cells", "[convergence]") {
  const BoxLayout<2> L(makeDomain<2>(IntVect<2>{16, 8}, {false, false}), 4, 1);
  // Huge errors where the phase is absent must not show.
  const auto ld = errorLevel<2>(L, [&](int i, int, int) { return i < 8 ? 0.25 : 1e6; });
  LevelData<2> lam(L, 1, 0);
  fill<2>(lam, 0, [](double, double, double, int i, int, int) { return i < 8 ? 1.0 : 0.0; });
  ErrorNorms n = errorNorms<2>(ld, 0, ld, 1, &lam, 0);
  CHECK(n.L1 == 0.25);
  CHECK(n.L2 == 0.25);
  CHECK(n.Linf == 0.25);
  CHECK(n.volume == 0.5);
  // Fractional weights: L1 = Σ w e / Σ w with w = 0.25 (error 0.5) and 1 (error 0.25)
  // on halves of the occupied cells.
  const auto ld2 = errorLevel<2>(L, [&](int i, int, int) { return i < 4 ? 0.5 : (i < 8 ? 0.25 : 1e6); });
  fill<2>(lam, 0, [](double, double, double, int i, int, int) { return i < 4 ? 0.25 : (i < 8 ? 1.0 : 0.0); });
  n = errorNorms<2>(ld2, 0, ld2, 1, &lam, 0);
  const double wsum = 0.25 + 1.0;
  // Exact sums, then one division (and a sqrt for L2): within 2 ulp of the formula.
  CHECK(n.L1 == Approx((0.25 * 0.5 + 0.25) / wsum).epsilon(2 * kEps));
  CHECK(n.L2 == Approx(std::sqrt((0.25 * 0.25 + 0.0625) / wsum)).epsilon(2 * kEps));
  CHECK(n.Linf == 0.5);
  CHECK(n.volume == 0.25 * (0.25 + 1.0));  // a quarter of the cells each weight; dyadic
  // No occupied cell: the norms are undefined (NaN), the volume 0.
  lam.setVal(0.0);
  n = errorNorms<2>(ld2, 0, ld2, 1, &lam, 0);
  CHECK(std::isnan(n.L1));
  CHECK(std::isnan(n.L2));
  CHECK(std::isnan(n.Linf));
  CHECK(n.volume == 0.0);
  // A negative volume fraction is an input error, as is a component out of range.
  lam.setVal(-0.5);
  CHECK_THROWS_AS(errorNorms<2>(ld2, 0, ld2, 1, &lam, 0), InputError);
  CHECK_THROWS_AS(errorNorms<2>(ld2, 2, ld2, 1), InputError);
  // A different layout is refused.
  const BoxLayout<2> L8(makeDomain<2>(IntVect<2>{16, 8}, {false, false}), 8, 1);
  LevelData<2> other(L8, 1, 0);
  CHECK_THROWS_AS(errorNorms<2>(ld2, 0, other, 0), InputError);
}

TEST_CASE("non-finite errors give non-finite norms", "[convergence]") {
  const BoxLayout<1> L(makeDomain<1>(IntVect<1>{8}, {false}), 4, 1);
  LevelData<1> u(L, 1, 0), ref(L, 1, 0);
  fill<1>(u, 0, [](double, double, double, int i, int, int) { return i == 3 ? std::nan("") : 1.0; });
  ErrorNorms n = errorNorms<1>(u, 0, ref, 0);
  CHECK(std::isnan(n.L1));
  CHECK(std::isnan(n.L2));
  CHECK(std::isnan(n.Linf));
  fill<1>(u, 0, [](double, double, double, int i, int, int) { return i == 3 ? HUGE_VAL : 1.0; });
  n = errorNorms<1>(u, 0, ref, 0);
  CHECK(std::isinf(n.L1));
  CHECK(std::isinf(n.L2));
  CHECK(std::isinf(n.Linf));
}

TEST_CASE("norms do not depend on the box size, bitwise", "[convergence]") {
  const ProblemDomain<2> dom = makeDomain<2>(IntVect<2>{48, 40}, {false, false});
  auto u = [](double x, double y, double, int, int, int) { return std::sin(7.1 * x) * std::exp(y) + 0.3 * x * y; };
  auto r = [](double x, double y, double, int, int, int) { return std::sin(7.0 * x) * std::exp(1.01 * y); };
  auto w = [](double x, double y, double, int, int, int) { return std::clamp(4.0 * (x + 0.3 * y) - 1.5, 0.0, 1.0); };
  ErrorNorms n[2];
  const int sizes[2] = {8, 32};
  for (int t = 0; t < 2; ++t) {
    const BoxLayout<2> L(dom, sizes[t], 1);
    LevelData<2> ld(L, 3, 0);
    fill<2>(ld, 0, u);
    fill<2>(ld, 1, r);
    fill<2>(ld, 2, w);
    n[t] = errorNorms<2>(ld, 0, ld, 1, &ld, 2);
  }
  CHECK(n[0].L1 == n[1].L1);
  CHECK(n[0].L2 == n[1].L2);
  CHECK(n[0].Linf == n[1].Linf);
  CHECK(n[0].volume == n[1].volume);
  // The plain-array version over the same cells in reverse order agrees bitwise too
  // (the sums are exact, so the order is irrelevant), and with a naive sum as an
  // independent check of the value (to the naive sum's own round-off, N ulp).
  std::vector<double> uu, rr, vv, ww;
  double s0 = 0, s1 = 0;
  for (int j = 39; j >= 0; --j)
    for (int i = 47; i >= 0; --i) {
      const auto x = dom.cellCentre(i, j, 0);
      uu.push_back(u(x[0], x[1], 0, i, j, 0));
      rr.push_back(r(x[0], x[1], 0, i, j, 0));
      ww.push_back(w(x[0], x[1], 0, i, j, 0));
      vv.push_back(dom.cellVolume());
      s0 += ww.back() * vv.back();
      s1 += ww.back() * vv.back() * std::fabs(uu.back() - rr.back());
    }
  const ErrorNorms p = errorNorms(uu, rr, vv, &ww);
  CHECK(p.L1 == n[0].L1);
  CHECK(p.L2 == n[0].L2);
  CHECK(p.Linf == n[0].Linf);
  CHECK(p.volume == n[0].volume);
  CHECK(p.L1 == Approx(s1 / s0).epsilon(1920 * kEps));  // 1920 cells: naive sum error <= N ulp
  CHECK(p.volume > 0.2);  // the weight is not trivially zero
  CHECK(p.volume < 0.9);  // ... nor trivially one
}

TEST_CASE("plain-array norms with non-uniform volumes", "[convergence]") {
  const std::vector<double> u = {1.0, 2.0, 3.0, 4.0}, ref = {1.5, 2.0, 2.0, 4.0}, vol = {0.5, 1.0, 0.25, 2.0};
  const ErrorNorms n = errorNorms(u, ref, vol);
  // Σ V|e| = 0.25 + 0.25 = 0.5, Σ V = 3.75; Σ V e² = 0.125 + 0.25 = 0.375.
  CHECK(n.L1 == Approx(0.5 / 3.75).epsilon(kEps));      // exact sums, one division
  CHECK(n.L2 == Approx(std::sqrt(0.1)).epsilon(2 * kEps));  // one division, one sqrt
  CHECK(n.Linf == 1.0);
  CHECK(n.volume == 3.75);
  CHECK_THROWS_AS(errorNorms(u, ref, std::vector<double>{1.0, 1.0, 0.0, 1.0}), InputError);
  CHECK_THROWS_AS(errorNorms(u, std::vector<double>{1.0}, vol), InputError);
}

TEST_CASE("observed orders of C h^p", "[convergence]") {
  const std::vector<double> h = {0.1, 0.05, 0.025, 0.0125, 0.00625};
  for (double p : {1.0, 2.0}) {
    std::vector<double> e, ep;
    const double eps = 1e-3;  // relative perturbation of the perturbed data
    for (std::size_t k = 0; k < h.size(); ++k) {
      e.push_back(0.7 * std::pow(h[k], p));
      ep.push_back(e.back() * (1.0 + (k % 2 ? eps : -eps)));
    }
    // Exact data: each order is a quotient of logs of ratios with a few roundings
    // (<= 8 ulp in the numerator's argument), divided by log 2: well below 1e-14.
    for (double q : pairwiseOrders(h, e)) CHECK(q == Approx(p).margin(1e-14));
    const OrderFit f = leastSquaresOrder(h, e);
    // The fit's sums of logs (|log e| < 25) carry ~25 ulp: margin 1e-13 for p, r2.
    CHECK(f.order == Approx(p).margin(1e-13));
    CHECK(f.constant == Approx(0.7).epsilon(1e-12));  // C = exp(ȳ - p x̄): 1e-13 in p times |x̄| < 4
    CHECK(f.r2 == Approx(1.0).margin(1e-13));
    // Perturbed data: |Δp_k| <= log((1+ε)/(1-ε)) / log 2 for each pair; the
    // alternating signs attain the bound, so the exact-data round-off (1e-14) is added.
    const double pairBound = std::log((1 + eps) / (1 - eps)) / std::log(2.0);
    for (double q : pairwiseOrders(h, ep)) {
      CHECK(std::fabs(q - p) <= pairBound + 1e-14);
      CHECK(std::fabs(q - p) > 0.5 * pairBound);  // the alternating perturbation does show
    }
    // Least squares: |Δp| <= Σ|x_k - x̄| |δy_k| / Sxx with |δy_k| <= -log(1-ε).
    double xm = 0, sxx = 0, sabs = 0;
    for (double hk : h) xm += std::log(hk) / h.size();
    for (double hk : h) {
      sxx += (std::log(hk) - xm) * (std::log(hk) - xm);
      sabs += std::fabs(std::log(hk) - xm);
    }
    const OrderFit fp = leastSquaresOrder(h, ep);
    CHECK(std::fabs(fp.order - p) <= sabs * -std::log(1 - eps) / sxx);
    CHECK(fp.r2 < 1.0);
    CHECK(fp.r2 > 0.999);  // the perturbation is 0.1 %: the fit stays near perfect
  }
}

TEST_CASE("degenerate order inputs", "[convergence]") {
  // A vanished error has no order (NaN); growth under refinement is a negative order.
  const auto p = pairwiseOrders({0.2, 0.1, 0.05}, {1e-3, 0.0, 1e-3});
  REQUIRE(p.size() == 2);
  CHECK(std::isnan(p[0]));
  CHECK(std::isnan(p[1]));
  const auto g = pairwiseOrders({0.2, 0.1}, {1e-3, 4e-3});
  CHECK(g[0] == Approx(-2.0).margin(1e-14));  // log 4 / log 2 with two roundings
  CHECK_THROWS_AS(pairwiseOrders({0.1}, {1.0}), InputError);
  CHECK_THROWS_AS(pairwiseOrders({0.1, 0.2}, {1.0, 0.5}), InputError);  // h must decrease
  CHECK_THROWS_AS(pairwiseOrders({0.1, 0.05}, {1.0, -0.5}), InputError);
  CHECK_THROWS_AS(leastSquaresOrder({0.1, 0.05}, {1.0, 0.0}), InputError);
  CHECK_THROWS_AS(leastSquaresOrder({0.1, 0.1}, {1.0, 0.5}), InputError);
  CHECK_THROWS_AS(leastSquaresOrder({0.1, 0.05}, {1.0}), InputError);
  const OrderFit flat = leastSquaresOrder({0.1, 0.05, 0.025}, {0.3, 0.3, 0.3});
  CHECK(flat.order == 0.0);
  CHECK(flat.r2 == 1.0);
}

TEST_CASE("Richardson extrapolation of f0 + C h^p", "[convergence]") {
  for (double p : {1.0, 2.0}) {
    for (double r : {2.0, 3.0}) {
      const double f0 = 1.5, C = 0.7, h = 0.1;
      auto f = [&](double hh) { return f0 + C * std::pow(hh, p); };
      const double fc = f(h), fm = f(h / r), ff = f(h / (r * r));
      const Richardson R = richardson(fc, fm, ff, r);
      // Round-off: each f carries <= 2 ulp of 1.5 (4.5e-16), so each difference d
      // carries <= 2 of those (relative relD of d2, less for d1); the order errs by
      // rel(d1)+rel(d2) over log r; the correction d2²/(d1-d2) by 2 relD (square) +
      // 2 relD (denominator, worst case r = 2, p = 1) + roundings: 5 relD; f0 and
      // ff - f0 also carry the error of ff itself.
      const double d2 = fm - ff;
      const double relD = 2 * 4.5e-16 / std::fabs(d2);
      CHECK(R.order == Approx(p).margin(2 * relD / std::log(r)));
      CHECK(R.extrapolated == Approx(f0).margin(4.5e-16 + 5 * relD * R.errorEstimate));
      CHECK(R.errorEstimate == Approx(ff - f0).margin(4.5e-16 + 5 * relD * R.errorEstimate));
      CHECK(R.errorEstimate > 0.0);
    }
  }
  // Degenerate sequences.
  Richardson R = richardson(1.0, 1.0, 1.0, 2.0);
  CHECK(std::isnan(R.order));
  CHECK(R.extrapolated == 1.0);
  CHECK(R.errorEstimate == 0.0);
  R = richardson(1.0, 1.1, 1.05, 2.0);  // oscillating
  CHECK(std::isnan(R.order));
  CHECK(std::isnan(R.extrapolated));
  R = richardson(1.0, 1.1, 1.5, 2.0);  // diverging: d1/d2 = 0.25
  CHECK(R.order == Approx(-2.0).margin(1e-14));  // d1, d2 rounded (~1e-15 relative): order ~2e-15 off
  CHECK(std::isnan(R.extrapolated));
  CHECK_THROWS_AS(richardson(1.0, 2.0, 3.0, 1.0), InputError);
  CHECK(selfConvergenceOrder(4e-3, 1e-3, 2.0) == Approx(2.0).margin(1e-15));  // two roundings of logs
  CHECK(selfConvergenceOrder(1e-3, 1e-3 / 3, 3.0) == Approx(1.0).margin(1e-15));
  CHECK(std::isnan(selfConvergenceOrder(0.0, 1e-3, 2.0)));
  CHECK_THROWS_AS(selfConvergenceOrder(-1.0, 1e-3, 2.0), InputError);
}

TEST_CASE("averageDown: linear fields and refined coarse solutions", "[convergence]") {
  SECTION("2D, ratio 2, linear field is exact") {
    const ProblemDomain<2> cd = makeDomain<2>(IntVect<2>{12, 8}, {false, false});
    const BoxLayout<2> CL(cd, 4, 1), FL(cd.refined(2), 8, 1);
    LevelData<2> fine(FL, 1, 0), coarse(CL, 1, 1), expect(CL, 1, 0);
    auto lin = [](double x, double y, double, int, int, int) { return 0.3 + 1.7 * x - 2.2 * y; };
    fill<2>(fine, 0, lin);
    fill<2>(expect, 0, lin);
    averageDown<2>(fine, coarse, 2);
    // The mean of 4 linear values equals the value at the centre up to round-off of
    // the fine values and the centre (|f| < 4: a few ulp, 1e-14).
    for (int l = 0; l < coarse.numLocal(); ++l)
      forEachCell(coarse.validBox(l), [&](int i, int j, int k) {
        CHECK(coarse[l].view()(i, j, k) == Approx(expect[l].view()(i, j, k)).margin(1e-14));
      });
  }
  SECTION("3D, ratio 2, linear field is exact") {
    const ProblemDomain<3> cd = makeDomain<3>(IntVect<3>{4, 6, 4}, {false, false, false});
    const BoxLayout<3> CL(cd, 4, 1), FL(cd.refined(2), 4, 1);
    LevelData<3> fine(FL, 1, 0), coarse(CL, 1, 0), expect(CL, 1, 0);
    auto lin = [](double x, double y, double z, int, int, int) { return -1.0 + 0.5 * x + 0.25 * y + 3.0 * z; };
    fill<3>(fine, 0, lin);
    fill<3>(expect, 0, lin);
    averageDown<3>(fine, coarse, 2);
    for (int l = 0; l < coarse.numLocal(); ++l)
      forEachCell(coarse.validBox(l), [&](int i, int j, int k) {
        CHECK(coarse[l].view()(i, j, k) == Approx(expect[l].view()(i, j, k)).margin(1e-14));  // as above
      });
  }
  SECTION("2D, ratio 3: the refinement of a coarse field comes back bitwise") {
    const ProblemDomain<2> cd = makeDomain<2>(IntVect<2>{7, 5}, {false, false});
    const BoxLayout<2> CL(cd, 3, 1), FL(cd.refined(3), 8, 1);
    LevelData<2> fine(FL, 2, 0), coarse(CL, 2, 0), orig(CL, 2, 0);
    auto cval = [](int i, int j, int n) { return std::sin(1.0 + i + 10.0 * j + 100.0 * n); };
    for (int n = 0; n < 2; ++n) {
      fill<2>(orig, n, [&](double, double, double, int i, int j, int) { return cval(i, j, n); });
      fill<2>(fine, n, [&](double, double, double, int i, int j, int) { return cval(i / 3, j / 3, n); });
    }
    averageDown<2>(fine, coarse, 3);
    for (int l = 0; l < coarse.numLocal(); ++l)
      for (int n = 0; n < 2; ++n)
        forEachCell(coarse.validBox(l), [&](int i, int j, int k) {
          CHECK(coarse[l].view()(i, j, k, n) == orig[l].view()(i, j, k, n));
        });
  }
  SECTION("mismatched levels are refused") {
    const ProblemDomain<2> cd = makeDomain<2>(IntVect<2>{4, 4}, {false, false});
    const BoxLayout<2> CL(cd, 4, 1), FL(cd.refined(2), 4, 1);
    LevelData<2> fine(FL, 1, 0), coarse(CL, 1, 0), coarse2(CL, 2, 0);
    CHECK_THROWS_AS(averageDown<2>(fine, coarse, 3), InputError);
    CHECK_THROWS_AS(averageDown<2>(fine, coarse2, 2), InputError);
  }
}
