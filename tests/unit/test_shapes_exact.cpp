// Unit tests of the exact cell volume fractions (Shape::exactFraction / fractionEstimate)
// and of their building blocks: the convex-polytope clipper (setup/ConvexPolytope.hpp)
// and the curved leaf rules (setup/CurvedVolume.hpp). Every reference is independent of
// the code under test: interface::volumeFraction (analytic plane–cell volumes), Monte
// Carlo with its standard error, hand computations, closed-form volumes, and for balls a
// separate quadrature of disk–rectangle areas built from quadrant areas.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "interface/PlaneCell.hpp"
#include "setup/ConvexPolytope.hpp"
#include "setup/CurvedVolume.hpp"
#include "setup/Shape.hpp"

using namespace cesf::setup;

namespace {

constexpr double kPi = std::numbers::pi;

// Round-off allowance of an exact volume fraction (reason for every "exact" tolerance
// below): the clipper snaps vertices within 64 ulp × cell size of a plane and forms cut
// points and fan volumes with a few ulps each, and inclusion–exclusion adds a handful of
// O(1) terms, so an exact fraction is good to a few hundred ulps of 1.
constexpr double kExactTol = 1e-13;

/// Sum of fraction × cell volume over n^dim cells of edge h from `origin`, and the sum
/// of the error bounds × cell volume.
struct GridSum {
  double volume = 0, bound = 0;
};
GridSum gridSum(const Shape& s, int dim, int n, double h, const Point& origin, double tol = kDefaultFractionTolerance) {
  GridSum g;
  FractionOptions opt;
  opt.tolerance = tol;
  const int nj = dim >= 2 ? n : 1, nk = dim >= 3 ? n : 1;
  const double cv = std::pow(h, dim);
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < n; ++i) {
        const int idx[3] = {i, j, k};
        Point lo{0, 0, 0}, hi{0, 0, 0};
        for (int d = 0; d < dim; ++d) {
          lo[d] = origin[d] + idx[d] * h;
          hi[d] = origin[d] + (idx[d] + 1) * h;
        }
        const FractionEstimate f = s.fractionEstimate(lo, hi, dim, opt);
        g.volume += f.fraction * cv;
        g.bound += f.errorBound * cv;
      }
  return g;
}

/// The paper's notched block (Fig. 5): the box [o, o + (3, 4, 5)] minus four 1×1×1
/// notches at the corners of its +z face.
std::unique_ptr<Shape> notchedBlock(const Point& o) {
  std::vector<std::unique_ptr<Shape>> p;
  p.push_back(std::make_unique<BoxShape>(o, Point{o[0] + 3, o[1] + 4, o[2] + 5}));
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const Point lo{o[0] + 2 * a, o[1] + 3 * b, o[2] + 4};
      p.push_back(std::make_unique<BoxShape>(lo, Point{lo[0] + 1, lo[1] + 1, lo[2] + 1}));
    }
  return std::make_unique<Csg>(Csg::Op::Difference, std::move(p));
}

/// A rotation matrix (rows are the rotated axes) from Euler-like angles.
std::array<Point, 3> rotation(double a, double b, double c) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
               sc = std::sin(c);
  // Rz(a) Ry(b) Rx(c)
  const double m[3][3] = {{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc},
                          {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc},
                          {-sb, cb * sc, cb * cc}};
  return {Point{m[0][0], m[1][0], m[2][0]}, Point{m[0][1], m[1][1], m[2][1]}, Point{m[0][2], m[1][2], m[2][2]}};
}

Point rotate(const std::array<Point, 3>& ax, const Point& v) {
  Point r{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int d = 0; d < 3; ++d) r[d] += v[i] * ax[i][d];
  return r;
}

// --- Independent reference for balls: quadrant areas and tanh–sinh in z -----------------
// Evaluated in long double (64-bit mantissa): the quadrant inclusion–exclusion cancels
// about log10((rho/h)^2) digits and asin is ill-conditioned near ±1, which would cost the
// reference a few times 1e-13 in double.

using LD = long double;

/// Area of the disk of radius rho centred at the origin inside the quadrant
/// {x >= a, y >= b}: the integral over x of the clipped chord, in closed form with
/// G(x) = ∫ sqrt(rho^2 - x^2) dx.
LD quadrantArea(LD a, LD b, LD rho) {
  if (!(rho > 0)) return 0;
  auto G = [&](LD x) {
    x = std::clamp(x, -rho, rho);
    return 0.5L * (x * std::sqrt(std::max(LD(0), rho * rho - x * x)) + rho * rho * std::asin(x / rho));
  };
  const LD x0 = std::max(a, -rho);
  if (x0 >= rho || b >= rho) return 0;
  if (b <= -rho) return 2 * (G(rho) - G(x0));
  const LD c = std::sqrt(rho * rho - b * b);  // the chord half-width at height |b|
  if (b >= 0) {
    const LD lo = std::max(x0, -c);
    return lo < c ? (G(c) - G(lo)) - b * (c - lo) : LD(0);
  }
  // b < 0: the chord is cut at y = b only where |x| < c.
  LD s = 0;
  if (x0 < -c) s += 2 * (G(-c) - G(x0));
  const LD l = std::max(x0, -c);
  if (l < c) s += (G(c) - G(l)) - b * (c - l);
  const LD r = std::max(x0, c);
  if (r < rho) s += 2 * (G(rho) - G(r));
  return s;
}

/// Area of the rectangle [x0, x1] × [y0, y1] inside the disk of radius rho centred at
/// (cx, cy), by inclusion–exclusion of quadrants.
LD rectDiskAreaLD(LD x0, LD x1, LD y0, LD y1, LD cx, LD cy, LD rho) {
  return quadrantArea(x0 - cx, y0 - cy, rho) - quadrantArea(x1 - cx, y0 - cy, rho) -
         quadrantArea(x0 - cx, y1 - cy, rho) + quadrantArea(x1 - cx, y1 - cy, rho);
}
double rectDiskArea(double x0, double x1, double y0, double y1, double cx, double cy, double rho) {
  return static_cast<double>(rectDiskAreaLD(x0, x1, y0, y1, cx, cy, rho));
}

/// Tanh–sinh quadrature of f over [a, b] with step h (exponentially convergent for
/// integrands analytic inside with algebraic singularities at the ends).
LD tanhSinh(const std::function<LD(LD)>& f, LD a, LD b, double h) {
  LD s = 0;
  const LD half = 0.5L * (b - a);
  const LD pi = std::numbers::pi_v<LD>;
  for (int k = -static_cast<int>(3.5 / h); k <= static_cast<int>(3.5 / h); ++k) {
    const LD t = k * LD(h);
    const LD u = 0.5L * pi * std::sinh(t);
    const LD cu = std::cosh(u);
    const LD w = 0.5L * pi * std::cosh(t) / (cu * cu);
    const LD delta = 2.0L / (std::exp(2 * std::fabs(u)) + 1.0L);  // 1 - |tanh(u)|
    if (!(delta > 0)) continue;
    const LD x = t < 0 ? a + half * delta : b - half * delta;
    s += w * f(x);
  }
  return s * half * LD(h);
}

/// Volume of the box [lo, hi] inside the ball (c, R): the z integral of disk–rectangle
/// areas, split where the slice radius equals the distance to a corner or an edge line
/// of the rectangle (the only non-analytic points) and at the poles.
double ballBoxReference(const Point& lo, const Point& hi, const Point& c, double R, double h) {
  const LD RR = R, cz = c[2];
  const LD z0 = std::max<LD>(lo[2], cz - RR), z1 = std::min<LD>(hi[2], cz + RR);
  if (!(z1 > z0)) return 0;
  std::vector<LD> cuts{z0, z1};
  std::vector<LD> dist;
  for (double x : {lo[0], hi[0]}) dist.push_back(std::fabs(LD(x) - c[0]));
  for (double y : {lo[1], hi[1]}) dist.push_back(std::fabs(LD(y) - c[1]));
  for (double x : {lo[0], hi[0]})
    for (double y : {lo[1], hi[1]}) dist.push_back(std::hypot(LD(x) - c[0], LD(y) - c[1]));
  for (LD d : dist)
    if (d < RR)
      for (LD s : {-1.0L, 1.0L}) {
        const LD z = cz + s * std::sqrt(RR * RR - d * d);
        if (z > z0 && z < z1) cuts.push_back(z);
      }
  std::sort(cuts.begin(), cuts.end());
  auto slice = [&](LD z) {
    const LD rho2 = RR * RR - (z - cz) * (z - cz);
    return rho2 > 0 ? rectDiskAreaLD(lo[0], hi[0], lo[1], hi[1], c[0], c[1], std::sqrt(rho2)) : LD(0);
  };
  LD v = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    if (cuts[i + 1] > cuts[i]) v += tanhSinh(slice, cuts[i], cuts[i + 1], h);
  return static_cast<double>(v);
}

}  // namespace

// ======================================================================================
// The clipper
// ======================================================================================

TEST_CASE("ConvexPolytope: a box clipped by one plane matches volumeFraction in 1D, 2D, 3D",
          "[setup][shapes]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), s(0.2, 2.0);
  double worst[3] = {0, 0, 0}, worstC = 0;
  for (int t = 0; t < 20000; ++t) {
    // Random normal (sometimes axis-aligned: zero components), offset across the cell.
    PVec<3> n{u(rng), u(rng), u(rng)}, h{s(rng), s(rng), s(rng)};
    if (t % 5 == 0) n[t % 3] = 0;
    const double span = std::fabs(n[0]) * h[0] + std::fabs(n[1]) * h[1] + std::fabs(n[2]) * h[2];
    const double d = 1.2 * span * u(rng);
    {
      auto P = ConvexPolytope<3>::box({0, 0, 0}, h);
      P.clip(n, d);
      const double f = P.volume() / (h[0] * h[1] * h[2]);
      worst[2] = std::max(worst[2], std::fabs(f - cesf::interface::volumeFraction<3>(n, d, h)));
      // Centroid against the plane–cell centroid (exact from the Kuhn split).
      const auto ref = cesf::interface::centroidBelow<3>(n, d, h);
      if (f > 1e-3)
        for (int i = 0; i < 3; ++i) worstC = std::max(worstC, std::fabs(P.moments().centroid[i] - ref.centroid[i]));
    }
    {
      auto P = ConvexPolytope<2>::box({0, 0}, {h[0], h[1]});
      P.clip({n[0], n[1]}, d);
      const double f = P.volume() / (h[0] * h[1]);
      worst[1] = std::max(worst[1], std::fabs(f - cesf::interface::volumeFraction<2>({n[0], n[1]}, d, {h[0], h[1]})));
    }
    {
      auto P = ConvexPolytope<1>::box({0}, {h[0]});
      P.clip({n[0]}, d);
      worst[0] = std::max(worst[0], std::fabs(P.volume() / h[0] - cesf::interface::volumeFraction<1>({n[0]}, d, {h[0]})));
    }
  }
  INFO("worst fraction differences 1D " << worst[0] << " 2D " << worst[1] << " 3D " << worst[2]);
  CHECK(worst[0] <= kExactTol);
  CHECK(worst[1] <= kExactTol);
  CHECK(worst[2] <= kExactTol);
  // Centroid coordinates are O(h) <= 2: the same relative round-off allowance.
  CHECK(worstC <= 2 * kExactTol);
}

TEST_CASE("ConvexPolytope: degenerate planes, several clips, empty and zero-volume results", "[setup][shapes]") {
  // Planes through corners, edges and faces of the unit cube; exact answers.
  auto P = ConvexPolytope<3>::box({0, 0, 0}, {1, 1, 1});
  P.clip({1, 1, 1}, 1);  // through three corners: the corner tetrahedron
  CHECK(P.volume() == Approx(1.0 / 6).epsilon(kExactTol));
  P.clip({1, 1, 1}, 1);  // the same plane again: no change
  CHECK(P.volume() == Approx(1.0 / 6).epsilon(kExactTol));
  P.clip({-1, -1, -1}, -1);  // its reverse: only the triangle, zero volume
  CHECK(P.empty());
  CHECK(P.volume() == 0.0);

  auto Q = ConvexPolytope<3>::box({0, 0, 0}, {1, 1, 1});
  Q.clip({1, 0, 0}, 1);  // a face plane, the cube on its inner side: unchanged
  CHECK(Q.volume() == Approx(1.0).epsilon(kExactTol));
  Q.clip({1, 1, 0}, 1);  // through two opposite vertical edges: half
  CHECK(Q.volume() == Approx(0.5).epsilon(kExactTol));
  // Two planes through the main diagonal: the Kuhn tetrahedron x <= y <= z, 1/6.
  auto K = ConvexPolytope<3>::box({0, 0, 0}, {1, 1, 1});
  K.clip({1, -1, 0}, 0);
  K.clip({0, 1, -1}, 0);
  CHECK(K.volume() == Approx(1.0 / 6).epsilon(kExactTol));
  const auto m = K.moments();
  // Centroid of the simplex (0,0,0), (0,0,1), (0,1,1), (1,1,1): the vertex mean.
  CHECK(m.centroid[0] == Approx(0.25).epsilon(kExactTol));
  CHECK(m.centroid[1] == Approx(0.5).epsilon(kExactTol));
  CHECK(m.centroid[2] == Approx(0.75).epsilon(kExactTol));
  K.clip({-1, 0, 1}, 0);  // z <= x as well: only the diagonal segment is left
  CHECK(K.empty());

  auto E = ConvexPolytope<3>::box({0, 0, 0}, {1, 1, 1});
  E.clip({1, 1, 1}, 0);  // touches the corner (0,0,0) from outside
  CHECK(E.empty());
  auto F = ConvexPolytope<3>::box({0, 0, 0}, {1, 1, 1});
  F.clip({0, 0, 0}, 1);  // zero normal, satisfied: everything
  CHECK(F.volume() == 1.0);
  F.clip({0, 0, 0}, -1);  // zero normal, violated: nothing
  CHECK(F.empty());
  CHECK(ConvexPolytope<3>::box({0, 0, 0}, {1, 0, 1}).empty());  // a flat box

  // 2D: a square cut by the diagonal twice (both triangles) leaves nothing.
  auto S = ConvexPolytope<2>::box({0, 0}, {2, 2});
  S.clip({1, 1}, 2);
  CHECK(S.volume() == Approx(2.0).epsilon(kExactTol));
  S.clip({-1, -1}, -2);
  CHECK(S.empty());
  // 1D: an interval clipped from both sides.
  auto I = ConvexPolytope<1>::box({0}, {1});
  I.clip({2}, 1.5);    // x <= 0.75
  I.clip({-1}, -0.25);  // x >= 0.25
  CHECK(I.volume() == Approx(0.5).epsilon(kExactTol));
  CHECK(I.moments().centroid[0] == Approx(0.5).epsilon(kExactTol));
}

TEST_CASE("ConvexPolytope: repeated random clips match Monte Carlo", "[setup][shapes]") {
  // Up to six random planes through the unit cube; Monte Carlo with N points has the
  // standard error sigma = sqrt(f(1-f)/N); allowed: 5 sigma (a false failure probability
  // of 6e-7 per case under the normal approximation) plus 1/N (one sample).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), v(0, 1);
  const int N = 200000;
  for (int c = 0; c < 10; ++c) {
    std::vector<std::pair<PVec<3>, double>> planes;
    auto P = ConvexPolytope<3>::box({0, 0, 0}, {1, 1, 1});
    for (int k = 0; k < 1 + c % 6; ++k) {
      PVec<3> n{u(rng), u(rng), u(rng)};
      const double d = n[0] * 0.5 + n[1] * 0.5 + n[2] * 0.5 + 0.3 * u(rng);  // near the centre
      planes.push_back({n, d});
      P.clip(n, d);
    }
    int hits = 0;
    for (int s = 0; s < N; ++s) {
      const PVec<3> x{v(rng), v(rng), v(rng)};
      bool in = true;
      for (const auto& [n, d] : planes) in &= n[0] * x[0] + n[1] * x[1] + n[2] * x[2] <= d;
      hits += in;
    }
    const double mc = static_cast<double>(hits) / N;
    const double f = P.volume(), sigma = std::sqrt(f * (1 - f) / N);
    INFO("case " << c << " clipper " << f << " Monte Carlo " << mc << " sigma " << sigma);
    CHECK(std::fabs(f - mc) <= 5 * sigma + 1.0 / N);
  }
}

// ======================================================================================
// Polyhedral shapes
// ======================================================================================

TEST_CASE("Exact fractions: half-spaces against volumeFraction in 1D, 2D, 3D", "[setup][shapes]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), s(0.05, 0.5);
  for (int dim = 1; dim <= 3; ++dim) {
    double worst = 0;
    for (int t = 0; t < 5000; ++t) {
      Point n{u(rng), u(rng), u(rng)};
      if (t % 7 == 0) n[t % dim] = 0;  // axis-parallel planes too
      Point lo{u(rng), u(rng), u(rng)}, hi = lo;
      for (int d = 0; d < dim; ++d) hi[d] += s(rng);
      double span = 0;
      for (int d = 0; d < dim; ++d) span += std::fabs(n[d]) * (hi[d] - lo[d]);
      double nlo = 0;
      for (int d = 0; d < dim; ++d) nlo += n[d] * lo[d];
      const double off = nlo + span * (1.4 * u(rng) + 0.5);
      if (std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2]) == 0) continue;
      HalfSpace hs(n, off);
      const double f = hs.exactFraction(lo, hi, dim);
      double ref = 0;
      if (dim == 1) ref = cesf::interface::volumeFraction<1>({n[0]}, off - nlo, {hi[0] - lo[0]});
      if (dim == 2) ref = cesf::interface::volumeFraction<2>({n[0], n[1]}, off - nlo, {hi[0] - lo[0], hi[1] - lo[1]});
      if (dim == 3)
        ref = cesf::interface::volumeFraction<3>({n[0], n[1], n[2]}, off - nlo,
                                                 {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
      worst = std::max(worst, std::fabs(f - ref));
    }
    INFO("dim " << dim << " worst difference " << worst);
    // The offsets relative to the cell are formed from O(1) global coordinates, so a few
    // ulps of 1 in the local offset become a few ulps / 0.05 in the fraction.
    CHECK(worst <= 20 * kExactTol);
  }
}

TEST_CASE("Exact fractions: degenerate cells", "[setup][shapes]") {
  const Point lo{0, 0, 0}, hi{1, 1, 1};
  // A plane through three cell corners.
  HalfSpace diag({1, 1, 1}, 1);
  CHECK(diag.exactFraction(lo, hi, 3) == Approx(1.0 / 6).epsilon(kExactTol));
  CHECK(HalfSpace({1, 1, 0}, 1).exactFraction(lo, hi, 2) == Approx(0.5).epsilon(kExactTol));
  CHECK(HalfSpace({1, 0, 0}, 1).exactFraction(lo, hi, 1) == 1.0);  // through the end point
  // A box face exactly on a cell face: the neighbours are exactly full and empty.
  BoxShape b({0, 0, 0}, {1, 2, 3});
  CHECK(b.exactFraction(lo, hi, 3) == 1.0);
  CHECK(b.exactFraction({1, 0, 0}, {2, 1, 1}, 3) == 0.0);
  CHECK(b.exactFraction({-1, 0, 0}, {0, 1, 1}, 3) == 0.0);
  // The face at y = 2 inside a cell: exactly half.
  CHECK(b.exactFraction({0, 1.5, 0}, {1, 2.5, 1}, 3) == Approx(0.5).epsilon(kExactTol));
  // Empty and full cells carry no error.
  const FractionEstimate full = b.fractionEstimate({0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}, 3);
  CHECK(full.fraction == 1.0);
  CHECK(full.errorBound == 0.0);
  const FractionEstimate empty = b.fractionEstimate({5, 5, 5}, {6, 6, 6}, 3);
  CHECK(empty.fraction == 0.0);
  CHECK(empty.errorBound == 0.0);
  // A box of zero thickness has zero volume.
  CHECK(BoxShape({0, 0, 0.5}, {1, 1, 0.5}).exactFraction(lo, hi, 3) == 0.0);
  // A cell inside a notch of the notched block, and one straddling the block's face.
  auto nb = notchedBlock({0, 0, 0});
  CHECK(nb->exactFraction({0.2, 0.2, 4.2}, {0.4, 0.4, 4.4}, 3) == 0.0);
  CHECK(nb->exactFraction({1.2, 0.2, 4.2}, {1.4, 0.4, 4.4}, 3) == 1.0);
  CHECK(nb->exactFraction({1.2, 0.2, 4.9}, {1.4, 0.4, 5.1}, 3) == Approx(0.5).epsilon(kExactTol));
}

TEST_CASE("Exact fractions: cells cut by notch edges and corners, by hand", "[setup][shapes]") {
  // Block [0,3]x[0,4]x[0,5], notch [0,1]x[0,1]x[4,5] (and three more far away). For a
  // cell across notch planes the removed part is a box: the product of its overlaps.
  auto nb = notchedBlock({0, 0, 0});
  // Across the notch's vertical edge x = 1, y = 1: removed 0.05 × 0.07 of 0.1 × 0.1.
  CHECK(nb->exactFraction({0.95, 0.93, 4.5}, {1.05, 1.03, 4.6}, 3) == Approx(1 - 0.5 * 0.7).epsilon(kExactTol));
  // Across the notch's bottom edge x = 1, z = 4.
  CHECK(nb->exactFraction({0.96, 0.5, 3.97}, {1.06, 0.6, 4.07}, 3) == Approx(1 - 0.4 * 0.7).epsilon(kExactTol));
  // Across the block's face x = 0 and the notch's floor z = 4: only x > 0, z < 4 is left.
  CHECK(nb->exactFraction({-0.05, 0.2, 3.95}, {0.05, 0.3, 4.05}, 3) == Approx(0.25).epsilon(kExactTol));
  // Around the notch's inner corner (1, 1, 4), off-centre.
  CHECK(nb->exactFraction({0.97, 0.91, 3.98}, {1.07, 1.01, 4.08}, 3) ==
        Approx(1 - 0.3 * 0.9 * 0.8).epsilon(kExactTol));
  // Around the block's top corner (3, 4, 5), inside the notch [2,3]x[3,4]x[4,5]: nothing.
  CHECK(nb->exactFraction({2.95, 3.95, 4.95}, {3.05, 4.05, 5.05}, 3) == 0.0);
  // Around the top edge between two notches, x = 1.5, y = 0 .. : the block's corner edge
  // y = 0, z = 5 crossed (notches only for x < 1 and x > 2).
  CHECK(nb->exactFraction({1.45, -0.03, 4.96}, {1.55, 0.07, 5.06}, 3) == Approx(0.7 * 0.4).epsilon(kExactTol));
}

TEST_CASE("Exact fractions: the notched block sums to 56 on aligned and unaligned grids", "[setup][shapes]") {
  // The paper's grid: 100^3 cells of 0.1 on [0, 10]^3.
  const double exact = 3 * 4 * 5 - 4;
  SECTION("block faces on cell faces") {
    auto nb = notchedBlock({3, 3, 2});
    const GridSum g = gridSum(*nb, 3, 100, 0.1, {0, 0, 0});
    INFO("volume " << g.volume);
    // 1e6 fractions summed: round-off of the sum ~ 1e6 ulps of the cell volume at most.
    CHECK(std::fabs(g.volume - exact) <= 1e-10 * exact);
    CHECK(g.bound == 0.0);
  }
  SECTION("block corners off the grid") {
    auto nb = notchedBlock({2.0317, 3.1234, 1.7777});
    const GridSum g = gridSum(*nb, 3, 100, 0.1, {0, 0, 0});
    INFO("volume " << g.volume);
    CHECK(std::fabs(g.volume - exact) <= 1e-10 * exact);
    CHECK(g.bound == 0.0);
  }
  SECTION("a rotated notched block (block and notches as oriented boxes)") {
    const auto ax = rotation(0.3, 0.7, -0.4);
    const Point o{5.03, 4.97, 5.011};  // the block's centre
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(makeOrientedBox(o, ax, {1.5, 2, 2.5}));
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const Point local{a ? 1.0 : -1.0, b ? 1.5 : -1.5, 2.0};  // notch centres relative to o
        const Point r = rotate(ax, local);
        p.push_back(makeOrientedBox({o[0] + r[0], o[1] + r[1], o[2] + r[2]}, ax, {0.5, 0.5, 0.5}));
      }
    Csg nb(Csg::Op::Difference, std::move(p));
    const GridSum g = gridSum(nb, 3, 100, 0.1, {0, 0, 0});
    INFO("volume " << g.volume);
    CHECK(std::fabs(g.volume - exact) <= 1e-10 * exact);
  }
}

TEST_CASE("Exact fractions: rotated boxes against Monte Carlo, and their total volume", "[setup][shapes]") {
  const auto ax = rotation(0.4, -0.25, 0.9);
  auto box = makeOrientedBox({0.52, 0.47, 0.5}, ax, {0.31, 0.22, 0.17});
  const double exact = 8 * 0.31 * 0.22 * 0.17;
  const GridSum g = gridSum(*box, 3, 16, 1.0 / 16, {0, 0, 0});
  CHECK(std::fabs(g.volume - exact) <= kExactTol * exact);
  // Per cell, against Monte Carlo: standard error sigma = sqrt(f(1-f)/N); allowed 5 sigma
  // + 1/N (false failure probability 6e-7 per cell, 1e-5 over the cells checked).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> v(0, 1);
  const int N = 100000;
  int checked = 0;
  for (int k = 0; k < 16 && checked < 16; k += 3)
    for (int j = 0; j < 16 && checked < 16; j += 2)
      for (int i = 0; i < 16 && checked < 16; ++i) {
        const Point lo{i / 16.0, j / 16.0, k / 16.0}, hi{(i + 1) / 16.0, (j + 1) / 16.0, (k + 1) / 16.0};
        const double f = box->exactFraction(lo, hi, 3);
        if (f <= 0 || f >= 1) continue;
        int hits = 0;
        for (int s = 0; s < N; ++s)
          hits += box->inside({lo[0] + v(rng) / 16, lo[1] + v(rng) / 16, lo[2] + v(rng) / 16});
        const double mc = static_cast<double>(hits) / N;
        const double sigma = std::sqrt(f * (1 - f) / N);
        INFO("cell " << i << " " << j << " " << k << " exact " << f << " Monte Carlo " << mc << " sigma " << sigma);
        CHECK(std::fabs(f - mc) <= 5 * sigma + 1.0 / N);
        ++checked;
      }
  CHECK(checked == 16);
}

TEST_CASE("Exact fractions: polyhedral CSG and 1D/2D polyhedra", "[setup][shapes]") {
  // Two overlapping boxes: union, intersection, differences, nested.
  auto two = [](Csg::Op op) {
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(std::make_unique<BoxShape>(Point{0.113, 0.207, 0.301}, Point{0.611, 0.703, 0.799}));
    p.push_back(makeOrientedBox({0.6, 0.61, 0.58}, rotation(0.5, 0.2, 0.1), {0.2, 0.25, 0.15}));
    return std::make_unique<Csg>(op, std::move(p));
  };
  const double a = 0.498 * 0.496 * 0.498, b = 8 * 0.2 * 0.25 * 0.15;
  const double vu = gridSum(*two(Csg::Op::Union), 3, 20, 0.05, {0, 0, 0}).volume;
  const double vi = gridSum(*two(Csg::Op::Intersection), 3, 20, 0.05, {0, 0, 0}).volume;
  const double vd = gridSum(*two(Csg::Op::Difference), 3, 20, 0.05, {0, 0, 0}).volume;
  // vol(A ∪ B) = vol(A) + vol(B) - vol(A ∩ B), vol(A ∖ B) = vol(A) - vol(A ∩ B).
  CHECK(vu == Approx(a + b - vi).epsilon(kExactTol));
  CHECK(vd == Approx(a - vi).epsilon(kExactTol));
  CHECK(vi > 0.1 * b);  // they do overlap
  // 2D: the notched rectangle 3 x 4 minus two unit notches off the +y side: area 10.
  {
    std::vector<std::unique_ptr<Shape>> p;
    const double inf = 1e300;
    p.push_back(std::make_unique<BoxShape>(Point{0.37, 0.41, -inf}, Point{3.37, 4.41, inf}));
    p.push_back(std::make_unique<BoxShape>(Point{0.37, 3.41, -inf}, Point{1.37, 4.41, inf}));
    p.push_back(std::make_unique<BoxShape>(Point{2.37, 3.41, -inf}, Point{3.37, 4.41, inf}));
    Csg nr(Csg::Op::Difference, std::move(p));
    CHECK(gridSum(nr, 2, 50, 0.1, {0, 0, 0}).volume == Approx(10.0).epsilon(kExactTol));
    // A rotated square (a ConvexPolyhedron with z-normal-free planes): area exact.
    auto sq = makeOrientedBox({2.5, 2.5, 0}, rotation(0.7, 0, 0), {1.1, 0.6, 1e300});
    CHECK(gridSum(*sq, 2, 50, 0.1, {0, 0, 0}).volume == Approx(4 * 1.1 * 0.6).epsilon(kExactTol));
  }
  // 1D: intervals.
  {
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(std::make_unique<BoxShape>(Point{0.213, -1e300, -1e300}, Point{0.777, 1e300, 1e300}));
    p.push_back(std::make_unique<HalfSpace>(Point{-1, 0, 0}, -0.5));  // x >= 0.5
    Csg u(Csg::Op::Union, std::move(p));
    // Over [0, 1]: [0.213, 1].
    CHECK(gridSum(u, 1, 37, 1.0 / 37, {0, 0, 0}).volume == Approx(1 - 0.213).epsilon(kExactTol));
    CHECK(u.exactFraction({0.2, 0, 0}, {0.3, 0, 0}, 1) == Approx(0.87).epsilon(1e-12));  // offsets of O(1) coordinates
  }
}

// ======================================================================================
// Curved shapes
// ======================================================================================

TEST_CASE("CurvedVolume: the independent ball reference is itself converged", "[setup][shapes]") {
  // tanh–sinh at two step sizes agree: the reference's own error is far below 1e-13.
  const Point c{0.13, -0.21, 0.07};
  for (const auto& [lo, hi] : {std::pair{Point{0.5, 0.1, 0.2}, Point{0.6, 0.2, 0.3}},
                               std::pair{Point{-0.2, -0.9, -0.05}, Point{-0.1, -0.8, 0.05}}}) {
    const double a = ballBoxReference(lo, hi, c, 1.0, 1.0 / 32), b = ballBoxReference(lo, hi, c, 1.0, 1.0 / 64);
    CHECK(std::fabs(a - b) <= 1e-16);
  }
  // The whole ball: 4/3 pi.
  CHECK(ballBoxReference({-2, -2, -2}, {2, 2, 2}, {0, 0, 0}, 1.0, 1.0 / 64) == Approx(4 * kPi / 3).epsilon(1e-14));
}

TEST_CASE("Exact fractions: spheres, per cell against the reference and in total", "[setup][shapes]") {
  const Point c{0.51, 0.48, 0.503};
  const double R = 0.3;
  Sphere s(c, R);
  const int n = 20;
  const double h = 1.0 / n, cv = h * h * h;
  // The cells the sphere cuts (nearest point inside, farthest outside) and their reference
  // fractions (tanh–sinh, converged to < 1e-13); the others must be exactly 0 or 1.
  std::vector<std::array<Point, 2>> cells;
  std::vector<double> ref;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Point lo{i * h, j * h, k * h}, hi{(i + 1) * h, (j + 1) * h, (k + 1) * h};
        double near2 = 0, far2 = 0;
        for (int d = 0; d < 3; ++d) {
          const double a = std::fabs(lo[d] + 0.5 * h - c[d]);
          near2 += std::pow(std::max(a - 0.5 * h, 0.0), 2);
          far2 += std::pow(a + 0.5 * h, 2);
        }
        if (near2 >= R * R || far2 <= R * R) {
          // (A cell that touches the sphere within round-off may get a fraction of ~1e-16.)
          CHECK(std::fabs(s.exactFraction(lo, hi, 3) - (far2 <= R * R ? 1.0 : 0.0)) <= kExactTol);
          continue;
        }
        cells.push_back({lo, hi});
        ref.push_back(ballBoxReference(lo, hi, c, R, 1.0 / 64) / cv);
      }
  CHECK(cells.size() > 500);
  for (double tol : {1e-8, kDefaultFractionTolerance}) {
    FractionOptions opt;
    opt.tolerance = tol;
    double worst = 0, worstBound = 0;
    for (std::size_t m = 0; m < cells.size(); ++m) {
      const FractionEstimate f = s.fractionEstimate(cells[m][0], cells[m][1], 3, opt);
      worst = std::max(worst, std::fabs(f.fraction - ref[m]));
      worstBound = std::max(worstBound, f.errorBound);
    }
    INFO("tol " << tol << ": " << cells.size() << " cut cells, worst error " << worst << ", worst estimate "
                << worstBound);
    // Each cell within its tolerance (the reference is good to < 1e-13, see above; the
    // slice areas carry a relative round-off of ~1e-15 R/h).
    CHECK(worst <= tol + 1e-13);
    CHECK(worstBound <= tol);
    // The total over the grid: within the summed estimates plus the round-off of the sum.
    const GridSum g = gridSum(s, 3, n, h, {0, 0, 0}, tol);
    CHECK(std::fabs(g.volume - 4.0 / 3.0 * kPi * R * R * R) <= g.bound + 1e-14);
  }
}

TEST_CASE("Exact fractions: disks and curved 2D/1D shapes", "[setup][shapes]") {
  // 2D: the closed form is exact; per cell against the quadrant reference.
  const double r = 0.3;
  Sphere disk({0.51, 0.47, 0.0}, r);
  const int n = 32;
  const double h = 1.0 / n;
  double worst = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Point lo{i * h, j * h, 0}, hi{(i + 1) * h, (j + 1) * h, 0};
      const FractionEstimate f = disk.fractionEstimate(lo, hi, 2);
      CHECK(f.errorBound == 0.0);
      const double ref = rectDiskArea(lo[0], hi[0], lo[1], hi[1], 0.51, 0.47, r) / (h * h);
      worst = std::max(worst, std::fabs(f.fraction - ref));
    }
  INFO("worst disk difference " << worst);
  // Our closed form loses ~log10(r/h) digits to cancellation (the reference, in long
  // double, is far more accurate): 1e-13 is 100x the resulting round-off.
  CHECK(worst <= kExactTol);
  CHECK(gridSum(disk, 2, n, h, {0, 0, 0}).volume == Approx(kPi * r * r).epsilon(kExactTol));
  // A sphere off the plane z = 0 meets it in a disk of radius sqrt(r^2 - z^2).
  Sphere off({0.5, 0.5, 0.18}, r);
  CHECK(gridSum(off, 2, n, h, {0, 0, 0}).volume == Approx(kPi * (r * r - 0.18 * 0.18)).epsilon(kExactTol));
  // Zalesak's slotted disk: disk minus a slot; area = disk - (slot ∩ disk).
  {
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(std::make_unique<Sphere>(Point{0.5, 0.75, 0}, 0.15));
    p.push_back(std::make_unique<BoxShape>(Point{0.475, 0.5, -1e300}, Point{0.525, 0.85, 1e300}));
    Csg slotted(Csg::Op::Difference, std::move(p));
    const double slot = rectDiskArea(0.475, 0.525, 0.5, 0.85, 0.5, 0.75, 0.15);
    const GridSum g = gridSum(slotted, 2, 100, 0.01, {0, 0, 0});
    CHECK(g.volume == Approx(kPi * 0.15 * 0.15 - slot).epsilon(kExactTol));
    CHECK(g.bound == 0.0);
  }
  // A cylinder in a 2D deck: axis out of the plane gives an ellipse of area
  // pi R^2 / |a_z|; an axis in the plane gives a strip.
  {
    const Point axis{0.3, 0.4, std::sqrt(1 - 0.25)};
    const double t = 3 / axis[2];  // the axis crosses z = 0 at (0.5, 0.5) from the base at z = -3
    Cylinder cyl({0.5 - t * axis[0], 0.5 - t * axis[1], -3}, axis, 0.2, 10);
    CHECK(gridSum(cyl, 2, n, h, {0, 0, 0}).volume == Approx(kPi * 0.04 / axis[2]).epsilon(kExactTol));
    Cylinder strip({-1, 0.5, 0}, {1, 0, 0}, 0.2, 3);
    CHECK(gridSum(strip, 2, n, h, {0, 0, 0}).volume == Approx(0.4).epsilon(kExactTol));
  }
  // 1D: balls and cylinders meet the line in intervals; exact.
  {
    Sphere seg({0.51, 0.1, 0.0}, 0.3);
    CHECK(gridSum(seg, 1, 64, 1.0 / 64, {0, 0, 0}).volume == Approx(2 * std::sqrt(0.09 - 0.01)).epsilon(kExactTol));
    // Cylinder across the line at 45 degrees in the xz plane: chord 2 R / sin 45.
    Cylinder c1({1.5, 0, -1}, {-1, 0, 1}, 0.1, 10);  // crosses the x axis at x = 0.5
    CHECK(c1.exactFraction({0.3, 0, 0}, {0.7, 0, 0}, 1) ==
          Approx(2 * 0.1 * std::sqrt(2.0) / 0.4).epsilon(kExactTol));
  }
}

TEST_CASE("Exact fractions: cylinders and cylinder rims", "[setup][shapes]") {
  SECTION("axis along z: per cell against disk-rectangle areas times the overlap in z") {
    Cylinder cyl({0.53, 0.46, 0.213}, {0, 0, 1}, 0.27, 0.55);
    const int n = 16;
    const double h = 1.0 / n;
    double worst = 0;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const Point lo{i * h, j * h, k * h}, hi{(i + 1) * h, (j + 1) * h, (k + 1) * h};
          const double f = cyl.exactFraction(lo, hi, 3);
          const double dz = std::max(0.0, std::min(hi[2], 0.763) - std::max(lo[2], 0.213));
          const double ref = rectDiskArea(lo[0], hi[0], lo[1], hi[1], 0.53, 0.46, 0.27) * dz / (h * h * h);
          worst = std::max(worst, std::fabs(f - ref));
        }
    INFO("worst " << worst);
    CHECK(worst <= kDefaultFractionTolerance + kExactTol);
  }
  SECTION("tilted: total volume and the tangent-plane path on rim cells") {
    const double R = 0.12, L = 0.6;
    Cylinder cyl({0.25, 0.27, 0.23}, {1, 1.1, 0.9}, R, L);
    const GridSum g = gridSum(cyl, 3, 32, 1.0 / 32, {0, 0, 0});
    INFO("volume " << g.volume << " bound " << g.bound);
    CHECK(std::fabs(g.volume - kPi * R * R * L) <= g.bound + 1e-14);
    CHECK(g.bound <= kDefaultFractionTolerance * 1.0);  // each cell <= tol, over the unit cube
    // Rim cells (cut by the curved surface and an end plane) against the tangent-plane
    // path, whose bound is rigorous: |difference| <= its bound + our tolerance.
    FractionOptions tp;
    tp.tangentPlanesOnly = true;
    tp.tolerance = 1e-4;
    const Point a{1 / std::sqrt(3.02), 1.1 / std::sqrt(3.02), 0.9 / std::sqrt(3.02)};
    int checked = 0;
    const double h = 1.0 / 32;
    for (int k = 0; k < 32 && checked < 4; ++k)
      for (int j = 0; j < 32 && checked < 4; ++j)
        for (int i = 0; i < 32 && checked < 4; ++i) {
          const Point lo{i * h, j * h, k * h}, hi{(i + 1) * h, (j + 1) * h, (k + 1) * h};
          const Point xc{lo[0] + h / 2, lo[1] + h / 2, lo[2] + h / 2};
          const Point v{xc[0] - 0.25, xc[1] - 0.27, xc[2] - 0.23};
          const double t = v[0] * a[0] + v[1] * a[1] + v[2] * a[2];
          const double rr = std::sqrt(std::max(0.0, v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - t * t));
          if (std::fabs(t - L) > 0.5 * h || std::fabs(rr - R) > 0.5 * h) continue;  // near the top rim
          const double f = cyl.exactFraction(lo, hi, 3);
          if (f <= 0 || f >= 1) continue;
          const FractionEstimate e = cyl.fractionEstimate(lo, hi, 3, tp);
          INFO("cell " << i << " " << j << " " << k << " exact " << f << " tangent planes " << e.fraction
                       << " bound " << e.errorBound);
          CHECK(e.errorBound <= tp.tolerance);
          CHECK(std::fabs(f - e.fraction) <= e.errorBound + kDefaultFractionTolerance);
          ++checked;
        }
    CHECK(checked == 4);
  }
}

TEST_CASE("Exact fractions: spheres cut by planes, and two curved surfaces in a cell", "[setup][shapes]") {
  const Point c{0.503, 0.497, 0.51};
  const double R = 0.35;
  SECTION("spherical cap (sphere ∩ half-space)") {
    const double hgt = 0.2;  // cap height: z >= c_z + R - hgt
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(std::make_unique<Sphere>(c, R));
    p.push_back(std::make_unique<HalfSpace>(Point{0, 0, -1}, -(c[2] + R - hgt)));
    Csg cap(Csg::Op::Intersection, std::move(p));
    const GridSum g = gridSum(cap, 3, 20, 0.05, {0, 0, 0});
    const double exact = kPi * hgt * hgt * (3 * R - hgt) / 3;
    INFO("volume " << g.volume << " exact " << exact << " bound " << g.bound);
    CHECK(std::fabs(g.volume - exact) <= g.bound + 1e-14);
  }
  SECTION("union of two overlapping spheres (cells on the intersection circle)") {
    const double r = 0.2, sep = 0.2;
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(std::make_unique<Sphere>(Point{0.5 - sep / 2, 0.5, 0.5}, r));
    p.push_back(std::make_unique<Sphere>(Point{0.5 + sep / 2, 0.5, 0.5}, r));
    Csg u(Csg::Op::Union, std::move(p));
    const double lens = kPi * (4 * r + sep) * (2 * r - sep) * (2 * r - sep) / 12.0;
    const double exact = 2 * (4.0 / 3.0 * kPi * r * r * r) - lens;
    const double tol = 1e-8;  // the tangent-plane cells converge at second order: kept cheap
    const GridSum g = gridSum(u, 3, 20, 0.05, {0, 0, 0}, tol);
    INFO("volume " << g.volume << " exact " << exact << " bound " << g.bound);
    CHECK(std::fabs(g.volume - exact) <= g.bound + 1e-14);
    CHECK(g.bound <= 20 * 20 * 20 * tol * 0.05 * 0.05 * 0.05);
    CHECK(g.bound > 0);  // the tangent-plane path was taken
  }
}
