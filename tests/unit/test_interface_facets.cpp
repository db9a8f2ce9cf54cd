// Unit tests of the PLIC facet output (interface/Facets.hpp): the facet of a plane in
// every cell of 1D, 2D and 3D grids against the exact plane area (PlaneCell's
// planeArea, per cell and over the whole domain), vertices on the plane and in their
// cell, orientation, planes through cell corners, edges and faces, the truncated cell
// outlines of Fig. 5 as closed surfaces enclosing the cell's material volume, and the
// VTK and gnuplot files read back. Every tolerance has its reason beside it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "interface/Facets.hpp"
#include "interface/PlaneCell.hpp"

using namespace cesf;
using namespace cesf::interface;
namespace fs = std::filesystem;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
using P3 = std::array<Real, 3>;

/// A domain of n cells per direction starting at index `first`, physical corner `lo`,
/// cell size `dx` (the first D entries are used).
template <int D>
ProblemDomain<D> makeDomain(const std::array<int, 3>& n, const std::array<int, 3>& first, const P3& lo, const P3& dx) {
  IntVect<D> a, b;
  std::array<bool, D> per{};
  std::array<Real, D> x{}, h{};
  for (int d = 0; d < D; ++d) {
    a[d] = first[d];
    b[d] = first[d] + n[d] - 1;
    x[d] = lo[d];
    h[d] = dx[d];
  }
  return ProblemDomain<D>(Box<D>(a, b), per, x, h);
}

/// The plane n·x <= alpha (physical coordinates) in every cell of `box`, shifted into
/// each cell's local coordinates as reconstructInterfaces writes it, and the cells'
/// exact volume fractions of it.
template <int D>
struct PlaneField {
  FArray<D> planes, frac;
};

template <int D>
std::array<int, 3> padIndex(int i, int j, int k) {
  return {i, D > 1 ? j : 0, D > 2 ? k : 0};
}

/// The cell's plane offset in local coordinates: alpha - n·(lower corner).
template <int D>
Real localAlpha(const ProblemDomain<D>& dom, const RVec<D>& n, Real alpha, const std::array<int, 3>& idx) {
  Real a = alpha;
  for (int d = 0; d < D; ++d) a -= n[d] * dom.faceCoord(d, idx[d]);
  return a;
}

template <int D>
PlaneField<D> planeField(const ProblemDomain<D>& dom, const Box<D>& box, const RVec<D>& n, Real alpha) {
  PlaneField<D> f{FArray<D>(box, D + 1), FArray<D>(box, 1)};
  View pv = f.planes.view(), fv = f.frac.view();
  forEachCell(box, [&](int i, int j, int k) {
    const Real a = localAlpha<D>(dom, n, alpha, padIndex<D>(i, j, k));
    for (int d = 0; d < D; ++d) pv(i, j, k, d) = n[d];
    pv(i, j, k, D) = a;
    fv(i, j, k, 0) = volumeFraction<D>(n, a, dom.dx());
  });
  return f;
}

/// Newell's vector area of polygon p (relative to its first vertex, to limit round-off).
P3 newell(const FacetSet& s, std::size_t p) {
  P3 a{0, 0, 0};
  const P3& o = s.vertex(p, 0);
  for (int q = 1; q + 1 < s.numVertices(p); ++q) {
    const P3 &u = s.vertex(p, q), &v = s.vertex(p, q + 1);
    const P3 e1{u[0] - o[0], u[1] - o[1], u[2] - o[2]}, e2{v[0] - o[0], v[1] - o[1], v[2] - o[2]};
    a[0] += 0.5 * (e1[1] * e2[2] - e1[2] * e2[1]);
    a[1] += 0.5 * (e1[2] * e2[0] - e1[0] * e2[2]);
    a[2] += 0.5 * (e1[0] * e2[1] - e1[1] * e2[0]);
  }
  return a;
}

Real norm3(const P3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Real dist3(const P3& a, const P3& b) { return norm3({a[0] - b[0], a[1] - b[1], a[2] - b[2]}); }

/// Largest |coordinate| of any point of the domain: the scale of the vertices' round-off.
template <int D>
Real coordScale(const ProblemDomain<D>& dom) {
  Real x = 0;
  for (int d = 0; d < D; ++d) x = std::max({x, std::abs(dom.xlo(d)), std::abs(dom.xlo(d) + dom.length(d))});
  return x;
}

template <int D>
RVec<D> randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  RVec<D> n{};
  Real len = 0;
  do {
    len = 0;
    for (int d = 0; d < D; ++d) {
      n[d] = g(rng);
      len += n[d] * n[d];
    }
  } while (len < 1e-6);
  for (int d = 0; d < D; ++d) n[d] /= std::sqrt(len);
  return n;
}

/// A random plane offset through the middle 60% of the domain.
template <int D>
Real randomAlpha(const ProblemDomain<D>& dom, const RVec<D>& n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.2, 0.8);
  Real a = 0;
  for (int d = 0; d < D; ++d) a += n[d] * (dom.xlo(d) + u(rng) * dom.length(d));
  return a;
}

/// The domain's extent and the plane in its local coordinates (for planeArea of the
/// whole domain, treated as one cell).
template <int D>
Real domainPlaneArea(const ProblemDomain<D>& dom, const RVec<D>& n, Real alpha) {
  RVec<D> L{};
  Real a = alpha;
  for (int d = 0; d < D; ++d) {
    L[d] = dom.length(d);
    a -= n[d] * dom.xlo(d);
  }
  return planeArea<D>(n, a, L);
}

/// The error of the corners' signed distances n·x - alpha: 4 eps (|alpha| + X |n|_1)
/// (the shift of alpha into the cell and the evaluation of n·x, done alike here and in
/// planeArea, each lose an ulp or two of those magnitudes).
template <int D>
Real distanceError(Real X, const RVec<D>& n, Real alpha) {
  Real n1 = 0;
  for (int d = 0; d < D; ++d) n1 += std::abs(n[d]);
  return 4 * kEps * (std::abs(alpha) + X * n1);
}

/// The conditioning of a facet's vertices: a crossing on an edge along direction d is
/// where n·x - alpha changes sign, so an error e of the distances moves it by e / |n_d|
/// along the edge. Returns that displacement for the smallest |n_d| among the directions
/// whose edges can be cut (|n_d| h_d above the snapping tolerance; along the others both
/// ends of an edge are never strictly on opposite sides).
template <int D>
Real crossingShift(const RVec<D>& h, const RVec<D>& n, Real err) {
  Real range = 0;
  for (int d = 0; d < D; ++d) range += std::abs(n[d]) * h[d];
  Real nmin = 1e300;
  for (int d = 0; d < D; ++d)
    if (std::abs(n[d]) * h[d] > kFacetTolerance * range) nmin = std::min(nmin, std::abs(n[d]));
  return err / nmin;
}

/// What the checks of one FacetSet of 3D facets found (worst cases).
struct FacetChecks3 {
  std::size_t polygons = 0, expected = 0;
  int minVertices = 100, maxVertices = 0;
  Real worstOffPlane = 0, worstOutside = 0, worstAreaVector = 0, minDot = 1, minSpacing = 1e300;
  Real total = 0;
  bool dataOk = true;
};

/// Checks the facets of the plane (n, alpha) in `s` against the cells' exact data.
FacetChecks3 checkFacets3(const FacetSet& s, const ProblemDomain<3>& dom, const PlaneField<3>& f, const RVec<3>& n,
                          Real alpha, int phase) {
  FacetChecks3 c;
  c.polygons = s.numPolygons();
  const RVec<3> h = dom.dx();
  forEachCell(dom.box(), [&](int i, int j, int k) {
    if (planeArea<3>(n, localAlpha<3>(dom, n, alpha, {i, j, k}), h) > 0) ++c.expected;
  });
  for (std::size_t p = 0; p < s.numPolygons(); ++p) {
    const int nv = s.numVertices(p);
    c.minVertices = std::min(c.minVertices, nv);
    c.maxVertices = std::max(c.maxVertices, nv);
    const std::array<int, 3>& idx = s.cell[p];
    const IntVect<3> iv{idx[0], idx[1], idx[2]};
    c.dataOk = c.dataOk && s.kind[p] == 0 && s.phase[p] == phase && s.fraction[p] == f.frac(iv, 0);
    for (int q = 0; q < nv; ++q) {
      const P3& x = s.vertex(p, q);
      Real off = -alpha;
      for (int d = 0; d < 3; ++d) {
        off += n[d] * x[d];
        const Real lo = dom.faceCoord(d, idx[d]), hi = dom.faceCoord(d, idx[d] + 1);
        c.worstOutside = std::max({c.worstOutside, lo - x[d], x[d] - hi});
      }
      c.worstOffPlane = std::max(c.worstOffPlane, std::abs(off));
      for (int r = 0; r < q; ++r) c.minSpacing = std::min(c.minSpacing, dist3(x, s.vertex(p, r)));
    }
    const P3 a = newell(s, p);
    const Real exact = planeArea<3>(n, localAlpha<3>(dom, n, alpha, idx), h);
    c.minDot = std::min(c.minDot, (a[0] * n[0] + a[1] * n[1] + a[2] * n[2]) / norm3(a));
    c.worstAreaVector =
        std::max(c.worstAreaVector, dist3(a, {exact * n[0], exact * n[1], exact * n[2]}));
    c.total += norm3(a);
  }
  return c;
}

/// The polygons of `s` grouped by cell (the append functions add a cell's polygons
/// consecutively): the first polygon of each group.
std::vector<std::size_t> cellGroups(const FacetSet& s) {
  std::vector<std::size_t> g;
  for (std::size_t p = 0; p < s.numPolygons(); ++p)
    if (p == 0 || s.cell[p] != s.cell[p - 1]) g.push_back(p);
  g.push_back(s.numPolygons());
  return g;
}

/// Closure and enclosed volume of the 3D outline polygons [p0, p1) of one cell with
/// lower corner `lo`: |sum of the area vectors| and (1/3) sum (x_p - lo)·A_p.
std::pair<Real, Real> closureAndVolume3(const FacetSet& s, std::size_t p0, std::size_t p1, const P3& lo) {
  P3 sum{0, 0, 0};
  Real vol = 0;
  for (std::size_t p = p0; p < p1; ++p) {
    const P3 a = newell(s, p);
    const P3& x = s.vertex(p, 0);
    for (int d = 0; d < 3; ++d) {
      sum[d] += a[d];
      vol += (x[d] - lo[d]) * a[d] / 3;
    }
  }
  return {norm3(sum), vol};
}

}  // namespace

// ---------------------------------------------------------------------------------
// 3D facets

TEST_CASE("facets of random planes in a 3D grid: area, vertices, orientation", "[interface][facets]") {
  const auto dom = makeDomain<3>({6, 5, 7}, {2, -3, 1}, {-1.3, 0.7, 2.1}, {0.31, 0.23, 0.37});
  const Real X = coordScale(dom);
  const RVec<3> h = dom.dx();
  const Real hdiag = norm3(h), hmin = std::min({h[0], h[1], h[2]});
  // Round-off bounds. A vertex is lo + a local coordinate; the local crossing
  // x0 + t (x1 - x0) is good to ~4 ulps of h and the sum adds an ulp of X: 8 eps X.
  const Real tolPos = 8 * kEps * X;
  // n·x - alpha (|n| = 1, |n|_1 <= sqrt 3) loses ~2 ulps of |n|_1 X + |alpha| in its
  // own evaluation, plus the vertex error 8 eps X: 16 eps (2 X + |alpha|) is ample.
  // Area vector (Newell, <= 4 triangles from the first vertex): each edge vector is
  // good to 2 tolPos, each cross product to 2 hdiag * 2 tolPos, halved, summed over 4:
  // 8 hdiag tolPos; planeArea itself is good to a few ulps of h^2. 16 hdiag tolPos.
  // And the conditioning: each of <= 6 vertices may sit crossingShift away along its
  // edge (here and in planeArea alike), changing the area by <= that times hdiag / 2.
  std::mt19937_64 rng(20240607);
  for (int trial = 0; trial < 60; ++trial) {
    const RVec<3> n = randomUnit<3>(rng);
    const Real alpha = randomAlpha<3>(dom, n, rng);
    const Real tolArea = 16 * hdiag * tolPos + 3 * hdiag * crossingShift<3>(dom.dx(), n, distanceError<3>(X, n, alpha));
    const PlaneField<3> f = planeField<3>(dom, dom.box(), n, alpha);
    FacetSet s;
    appendFacets<3>(dom.box(), f.planes, f.frac, 0, dom, 2, s);
    s.validate();
    REQUIRE(s.dim == 3);
    const FacetChecks3 c = checkFacets3(s, dom, f, n, alpha, 2);
    INFO("trial " << trial << " n = (" << n[0] << ", " << n[1] << ", " << n[2] << "), alpha = " << alpha);
    CHECK(c.polygons == c.expected);  // a facet in exactly the cells the plane cuts
    CHECK(c.expected > 10);
    CHECK(c.minVertices >= 3);
    CHECK(c.maxVertices <= 6);
    CHECK(c.dataOk);
    CHECK(c.worstOffPlane <= 16 * kEps * (2 * X + std::abs(alpha)));
    CHECK(c.worstOutside <= tolPos);
    // Distinct vertices: the construction keeps them kFacetTolerance * hmin apart (a
    // fixed 1e-13 here, see the corner test).
    CHECK(c.minSpacing >= 1e-13 * hmin);
    // Orientation and planarity: the Newell normal is n (the bound is on the vector).
    CHECK(c.minDot > 0);
    CHECK(c.worstAreaVector <= tolArea);
    // The facets tile the plane inside the domain: their total area is the area of the
    // plane in the domain box, to the sum of the facets' round-off bounds.
    const Real domainArea = domainPlaneArea<3>(dom, n, alpha);
    CHECK(std::abs(c.total - domainArea) <= static_cast<Real>(c.polygons) * tolArea);
  }
}

TEST_CASE("facets of planes through 3D cell corners, edges and faces", "[interface][facets]") {
  // Equal cells and corners at multiples of 0.25, shifted by an offset that is not
  // representable, so the cell offsets carry round-off and the corners on the plane come
  // out at distances of a few ulps: they must be snapped, not duplicated.
  const Real hc = 0.25;
  const auto dom = makeDomain<3>({6, 6, 6}, {0, 0, 0}, {0.1, 0.2, 0.3}, {hc, hc, hc});
  const Real X = coordScale(dom);
  const RVec<3> h = dom.dx();
  const Real tolPos = 8 * kEps * X;  // as in the random-plane test
  const Real s3 = std::sqrt(3.0), s2 = std::sqrt(2.0), s5 = std::sqrt(5.0);
  struct Case {
    const char* name;
    RVec<3> n;
    P3 through;  // a point on the plane (a grid node)
  };
  const P3 node{0.1 + 2 * hc, 0.2 + 3 * hc, 0.3 + 3 * hc};
  const std::vector<Case> cases = {
      {"diagonal through nodes", {1 / s3, 1 / s3, 1 / s3}, node},
      {"through edges along z", {1 / s2, -1 / s2, 0}, node},
      {"through edges, slope 2", {1 / s5, 2 / s5, 0}, node},
      {"through nodes, mixed signs", {-1 / s3, 1 / s3, -1 / s3}, node},
      {"tiny components", {1e-6, 1, -1e-300}, {0.1 + 2.5 * hc, 0.2 + 3 * hc, 0.3}},
      {"on cell faces", {0, 0, 1}, node},
  };
  for (const Case& cs : cases) {
    INFO(cs.name);
    Real len = 0;
    for (Real c : cs.n) len += c * c;
    RVec<3> n = cs.n;
    for (Real& c : n) c /= std::sqrt(len);
    const Real alpha = n[0] * cs.through[0] + n[1] * cs.through[1] + n[2] * cs.through[2];
    const Real dErr = distanceError<3>(X, n, alpha);
    // As in the random-plane test (for the tiny components the shift is 1e6 times dErr).
    const Real tolArea = 16 * norm3(h) * tolPos + 3 * norm3(h) * crossingShift<3>(dom.dx(), n, dErr);
    const PlaneField<3> f = planeField<3>(dom, dom.box(), n, alpha);
    FacetSet s;
    appendFacets<3>(dom.box(), f.planes, f.frac, 0, dom, 0, s);
    s.validate();
    const FacetChecks3 c = checkFacets3(s, dom, f, n, alpha, 0);
    // No duplicated snapped corners. The construction keeps vertices kFacetTolerance
    // h apart; the check uses a fixed 1e-13 h, far above the ulp-level spacing that an
    // unsnapped corner would leave, so that it does not follow the constant.
    CHECK(c.minSpacing >= 1e-13 * hc);
    if (s.numPolygons() > 0) {
      CHECK(c.minVertices >= 3);
      CHECK(c.maxVertices <= 6);
      CHECK(c.minDot > 0);
    }
    CHECK(c.worstOutside <= tolPos);
    CHECK(c.worstAreaVector <= tolArea);
    // Per-cell areas sum to the plane's area in the domain, except for the plane on the
    // cell faces, which cuts no cell (every cell is full or empty) and has no facets.
    Real perCell = 0;
    forEachCell(dom.box(), [&](int i, int j, int k) { perCell += planeArea<3>(n, localAlpha<3>(dom, n, alpha, {i, j, k}), h); });
    // (On cell faces planeArea itself jumps: a cell offset a few ulps inside the face
    // gets the whole face's area, so only the absence of facets is checked there.)
    const Real bound = static_cast<Real>(c.polygons + 1) * tolArea;
    if (n[2] == 1) {
      CHECK(s.numPolygons() == 0);
    } else {
      CHECK(s.numPolygons() > 0);
      CHECK(std::abs(c.total - perCell) <= bound);
      CHECK(std::abs(c.total - domainPlaneArea<3>(dom, n, alpha)) <= bound);
    }
    // The truncated outlines of these cells are closed and hold their material volume.
    FacetSet o;
    appendCellOutlines<3>(dom.box(), f.planes, f.frac, 0, dom, 0, o);
    const std::vector<std::size_t> g = cellGroups(o);
    Real worstClosure = 0, worstVolume = 0;
    for (std::size_t q = 0; q + 1 < g.size(); ++q) {
      const std::array<int, 3>& idx = o.cell[g[q]];
      const P3 lo{dom.faceCoord(0, idx[0]), dom.faceCoord(1, idx[1]), dom.faceCoord(2, idx[2])};
      const auto [closure, vol] = closureAndVolume3(o, g[q], g[q + 1], lo);
      worstClosure = std::max(worstClosure, closure);
      worstVolume = std::max(worstVolume, std::abs(vol - o.fraction[g[q]] * dom.cellVolume()));
    }
    CHECK(g.size() - 1 == s.numPolygons());  // one outline per faceted cell
    CHECK(worstClosure <= 7 * tolArea);  // 7 polygons, each within tolArea
    // (1/3) sum (x - lo)·A: |x - lo| <= hdiag, so 7 polygons' area errors give
    // 7 hdiag tolArea / 3, the vertex error tolPos times the areas (<= 6 h^2 + facet),
    // and the facet's vertices off the plane by dErr across the facet (<= 2 h^2).
    CHECK(worstVolume <= 7 * norm3(h) * tolArea / 3 + 8 * hc * hc * tolPos + 2 * hc * hc * dErr);
  }
}

TEST_CASE("facet of one cell equals PlaneCell's planeArea and is counter-clockwise", "[interface][facets]") {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0, 1);
  Real worst = 0;
  int cut = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RVec<3> n = randomUnit<3>(rng);
    const RVec<3> h{0.2 + u(rng), 0.2 + u(rng), 0.2 + u(rng)};
    const Real alpha = planeAlpha<3>(n, u(rng), h);
    const CellPolygon<3> f = cellFacet<3>(n, alpha, h);
    const Real exact = planeArea<3>(n, alpha, h);
    if (exact == 0) {
      CHECK(f.count == 0);
      continue;
    }
    REQUIRE(f.count >= 3);
    REQUIRE(f.count <= 6);
    ++cut;
    // Newell's vector area in local coordinates.
    P3 a{0, 0, 0};
    for (int q = 1; q + 1 < f.count; ++q) {
      const P3 e1{f.vertex[q][0] - f.vertex[0][0], f.vertex[q][1] - f.vertex[0][1], f.vertex[q][2] - f.vertex[0][2]};
      const P3 e2{f.vertex[q + 1][0] - f.vertex[0][0], f.vertex[q + 1][1] - f.vertex[0][1],
                  f.vertex[q + 1][2] - f.vertex[0][2]};
      a[0] += 0.5 * (e1[1] * e2[2] - e1[2] * e2[1]);
      a[1] += 0.5 * (e1[2] * e2[0] - e1[0] * e2[2]);
      a[2] += 0.5 * (e1[0] * e2[1] - e1[1] * e2[0]);
    }
    CHECK(a[0] * n[0] + a[1] * n[1] + a[2] * n[2] > 0);
    // Local vertices are good to ~4 ulps of hmax; the area vector then to ~64 ulps of
    // hmax^2 (see the grid test, with X = hmax); planeArea to a few ulps; plus the
    // conditioning term of the grid test.
    const Real hmax = std::max({h[0], h[1], h[2]});
    const Real bound = 64 * kEps * hmax * hmax + 3 * norm3(h) * crossingShift<3>(h, n, distanceError<3>(hmax, n, alpha));
    worst = std::max(worst, dist3(a, {exact * n[0], exact * n[1], exact * n[2]}) / bound);
  }
  CHECK(cut > 1900);
  CHECK(worst <= 1);
}

TEST_CASE("truncated 3D cell outlines are closed and hold the cell's material volume", "[interface][facets]") {
  const auto dom = makeDomain<3>({5, 6, 4}, {-2, 0, 3}, {0.5, -2.25, 1.0}, {0.29, 0.41, 0.17});
  const Real X = coordScale(dom);
  const RVec<3> h = dom.dx();
  const Real tolPos = 8 * kEps * X;  // as in the random-plane test
  std::mt19937_64 rng(4242);
  for (int trial = 0; trial < 40; ++trial) {
    const RVec<3> n = randomUnit<3>(rng);
    const Real alpha = randomAlpha<3>(dom, n, rng);
    const Real dErr = distanceError<3>(X, n, alpha);
    const Real tolArea = 16 * norm3(h) * tolPos + 3 * norm3(h) * crossingShift<3>(dom.dx(), n, dErr);  // as above
    const PlaneField<3> f = planeField<3>(dom, dom.box(), n, alpha);
    FacetSet facets, o;
    appendFacets<3>(dom.box(), f.planes, f.frac, 0, dom, 1, facets);
    appendCellOutlines<3>(dom.box(), f.planes, f.frac, 0, dom, 1, o);
    o.validate();
    const std::vector<std::size_t> g = cellGroups(o);
    INFO("trial " << trial);
    REQUIRE(g.size() - 1 == facets.numPolygons());
    Real worstClosure = 0, worstVolume = 0, worstFacePlane = 0, minOutward = 1;
    bool kindsOk = true;
    for (std::size_t q = 0; q + 1 < g.size(); ++q) {
      const std::array<int, 3>& idx = o.cell[g[q]];
      const P3 lo{dom.faceCoord(0, idx[0]), dom.faceCoord(1, idx[1]), dom.faceCoord(2, idx[2])};
      // The facet comes first, the cell faces after it.
      kindsOk = kindsOk && o.kind[g[q]] == 0 && o.numVertices(g[q]) == facets.numVertices(q);
      for (std::size_t p = g[q] + 1; p < g[q + 1]; ++p) {
        kindsOk = kindsOk && o.kind[p] == 1 && o.numVertices(p) >= 3 && o.numVertices(p) <= 5;
        // A clipped face lies in a face of the cell and faces outward.
        const P3 a = newell(o, p);
        int dir = 0;
        for (int d = 1; d < 3; ++d)
          if (std::abs(a[d]) > std::abs(a[dir])) dir = d;
        const Real faceX = a[dir] > 0 ? dom.faceCoord(dir, idx[dir] + 1) : dom.faceCoord(dir, idx[dir]);
        for (int v = 0; v < o.numVertices(p); ++v)
          worstFacePlane = std::max(worstFacePlane, std::abs(o.vertex(p, v)[dir] - faceX));
        minOutward = std::min(minOutward, std::abs(a[dir]) / norm3(a));
      }
      const auto [closure, vol] = closureAndVolume3(o, g[q], g[q + 1], lo);
      worstClosure = std::max(worstClosure, closure);
      worstVolume = std::max(worstVolume, std::abs(vol - o.fraction[g[q]] * dom.cellVolume()));
    }
    CHECK(kindsOk);
    CHECK(worstFacePlane <= tolPos);
    // A face's vertices share the bits of their coordinate across the face (lo + 0 or
    // lo + h, computed alike), so its area vector is exactly along the axis.
    CHECK(minOutward == 1);
    CHECK(worstClosure <= 7 * tolArea);  // 7 polygons, each within tolArea
    // As in the corner test: 7 hdiag tolArea / 3 from the areas, tolPos times the
    // total area (<= 8 h_max^2) from the vertices, dErr times the facet's area
    // (<= 2 h_max^2); volumeFraction adds a few ulps of V.
    const Real hmax = std::max({h[0], h[1], h[2]});
    CHECK(worstVolume <= 7 * norm3(h) * tolArea / 3 + 8 * hmax * hmax * tolPos + 2 * hmax * hmax * dErr +
                             8 * kEps * dom.cellVolume());
  }
}

TEST_CASE("outlines with full cells draw a grid-aligned block's surface", "[interface][facets]") {
  // A 3 x 2 x 4 block of full cells in an empty 7 x 6 x 8 grid, no planes anywhere:
  // the outline is the block's surface, closed, enclosing the block.
  const auto dom = makeDomain<3>({7, 6, 8}, {0, 0, 0}, {0, 0, 0}, {0.5, 0.25, 0.125});
  const Box<3> block(IntVect<3>{2, 1, 3}, IntVect<3>{4, 2, 6});
  const Box<3> cells = dom.box();
  FArray<3> planes(cells, 4, 0.0), frac(grow(cells, 1), 1, 0.0);
  frac.setVal(1.0, block, 0, 1);
  FacetSet plain, full;
  appendCellOutlines<3>(cells, planes, frac, 0, dom, 0, plain);
  OutlineOptions opt;
  opt.fullCells = true;
  appendCellOutlines<3>(cells, planes, frac, 0, dom, 0, full, opt);
  CHECK(plain.numPolygons() == 0);  // no cut cell
  REQUIRE(full.numPolygons() == 2 * (3 * 2 + 2 * 4 + 3 * 4));
  P3 sum{0, 0, 0};
  Real area = 0, vol3 = 0;
  for (std::size_t p = 0; p < full.numPolygons(); ++p) {
    CHECK(full.kind[p] == 1);
    const P3 a = newell(full, p);
    for (int d = 0; d < 3; ++d) {
      sum[d] += a[d];
      vol3 += full.vertex(p, 0)[d] * a[d];  // 3 x the enclosed volume
    }
    area += norm3(a);
  }
  // All coordinates are multiples of 1/8 below 4: every sum and product is exact.
  CHECK(norm3(sum) == 0);
  CHECK(area == 2 * (1.5 * 0.5 + 0.5 * 0.5 + 1.5 * 0.5));
  CHECK(vol3 == 3 * (1.5 * 0.5 * 0.5));

  // With a plane: the same as the plain outline minus the faces against full cells,
  // plus the exposed faces of the full cells.
  const RVec<3> n{0.48, 0.6, 0.64};
  const Real alpha = 1.3;
  const PlaneField<3> f = planeField<3>(dom, grow(cells, 1), n, alpha);
  FacetSet p2, f2;
  appendCellOutlines<3>(cells, f.planes, f.frac, 0, dom, 0, p2);
  appendCellOutlines<3>(cells, f.planes, f.frac, 0, dom, 0, f2, opt);
  // Count what the rule predicts, face by face.
  std::size_t expected = 0;
  const ConstView fv = f.frac.view();
  auto isFull = [&](int i, int j, int k) { return fv(i, j, k, 0) >= 1 - opt.fullTolerance; };
  forEachCell(cells, [&](int i, int j, int k) {
    const CellOutline<3> o = cellOutline<3>(n, localAlpha<3>(dom, n, alpha, {i, j, k}), dom.dx());
    const bool cutCell = o.count > 0;
    const bool fullCell = !cutCell && isFull(i, j, k);
    if (cutCell) ++expected;  // the facet
    for (int face = 0; face < 6; ++face) {
      int idx[3] = {i, j, k};
      idx[face / 2] += face % 2 ? 1 : -1;
      if (isFull(idx[0], idx[1], idx[2])) continue;
      if (fullCell) ++expected;
      if (cutCell)
        for (int p = 1; p < o.count; ++p) expected += o.face[p] == face;
    }
  });
  CHECK(p2.numPolygons() > 0);
  CHECK(f2.numPolygons() == expected);
}

// ---------------------------------------------------------------------------------
// 2D and 1D

TEST_CASE("2D facets are segments along the line, outlines are closed", "[interface][facets]") {
  const auto dom = makeDomain<2>({9, 7, 1}, {-4, 2, 0}, {1.7, -0.4, 0}, {0.21, 0.33, 0});
  const Real X = coordScale(dom);
  const RVec<2> h = dom.dx();
  const Real hdiag = std::hypot(h[0], h[1]);
  const Real tolPos = 8 * kEps * X;  // as in 3D
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 60; ++trial) {
    const RVec<2> n = randomUnit<2>(rng);
    const Real alpha = randomAlpha<2>(dom, n, rng);
    // A segment's vector is good to 2 tolPos; its length and the per-cell planeArea
    // (a few ulps of h) then agree to 2 tolPos + 4 eps hdiag, plus the conditioning:
    // each end may sit crossingShift away along its edge (see the 3D test).
    const Real tolLen = 2 * tolPos + 4 * kEps * hdiag + 2 * crossingShift<2>(dom.dx(), n, distanceError<2>(X, n, alpha));
    const PlaneField<2> f = planeField<2>(dom, dom.box(), n, alpha);
    FacetSet s, o;
    appendFacets<2>(dom.box(), f.planes, f.frac, 0, dom, 0, s);
    appendCellOutlines<2>(dom.box(), f.planes, f.frac, 0, dom, 0, o);
    s.validate();
    o.validate();
    REQUIRE(s.dim == 2);
    Real total = 0, worstLen = 0, worstOff = 0, minAlong = 1, worstAcross = 0;
    std::size_t expected = 0;
    forEachCell(dom.box(), [&](int i, int j, int) { expected += planeArea<2>(n, localAlpha<2>(dom, n, alpha, {i, j, 0}), h) > 0; });
    for (std::size_t p = 0; p < s.numPolygons(); ++p) {
      const P3 &a = s.vertex(p, 0), &b = s.vertex(p, 1);
      const Real tx = b[0] - a[0], ty = b[1] - a[1], len = std::hypot(tx, ty);
      total += len;
      const Real exact = planeArea<2>(n, localAlpha<2>(dom, n, alpha, s.cell[p]), h);
      worstLen = std::max(worstLen, std::abs(len - exact));
      // Along (-n_y, n_x) (the material on the left), nothing across but round-off.
      minAlong = std::min(minAlong, -n[1] * tx + n[0] * ty);
      worstAcross = std::max(worstAcross, std::abs(n[0] * tx + n[1] * ty));
      for (const P3* x : {&a, &b}) worstOff = std::max(worstOff, std::abs(n[0] * (*x)[0] + n[1] * (*x)[1] - alpha));
      CHECK((a[2] == 0 && b[2] == 0));
    }
    INFO("trial " << trial);
    CHECK(s.numPolygons() == expected);
    CHECK(worstLen <= tolLen);
    CHECK(minAlong > 0);
    CHECK(worstAcross <= 2 * tolPos);  // the two ends' position errors
    CHECK(worstOff <= 16 * kEps * (2 * X + std::abs(alpha)));  // as in 3D
    CHECK(std::abs(total - domainPlaneArea<2>(dom, n, alpha)) <= static_cast<Real>(expected) * tolLen);
    // Outlines: closed (sum of outward normals (dy, -dx) = 0) and holding the
    // material area (1/2) sum (x - lo)·N.
    const std::vector<std::size_t> g = cellGroups(o);
    REQUIRE(g.size() - 1 == s.numPolygons());
    Real worstClosure = 0, worstArea = 0;
    for (std::size_t q = 0; q + 1 < g.size(); ++q) {
      const std::array<int, 3>& idx = o.cell[g[q]];
      const Real lo[2] = {dom.faceCoord(0, idx[0]), dom.faceCoord(1, idx[1])};
      Real sx = 0, sy = 0, area = 0;
      for (std::size_t p = g[q]; p < g[q + 1]; ++p) {
        const P3 &a = o.vertex(p, 0), &b = o.vertex(p, 1);
        const Real nx = b[1] - a[1], ny = -(b[0] - a[0]);
        sx += nx;
        sy += ny;
        area += 0.5 * ((a[0] - lo[0]) * nx + (a[1] - lo[1]) * ny);
      }
      worstClosure = std::max(worstClosure, std::hypot(sx, sy));
      worstArea = std::max(worstArea, std::abs(area - o.fraction[g[q]] * dom.cellVolume()));
    }
    CHECK(worstClosure <= 5 * 2 * tolPos);  // 5 segments, each vector within 2 tolPos
    // (1/2) sum over 5 segments of |x - lo| |N| error: hdiag 2 tolPos + tolPos |N|.
    CHECK(worstArea <= 5 * 2 * hdiag * tolPos + 4 * kEps * dom.cellVolume());
  }
}

TEST_CASE("1D facets are points, outlines are the facet and the material end", "[interface][facets]") {
  const auto dom = makeDomain<1>({10, 1, 1}, {3, 0, 0}, {-0.6, 0, 0}, {0.15, 0, 0});
  for (const Real sign : {1.0, -1.0}) {
    const RVec<1> n{sign * 2.0};
    const Real xi = 0.337;  // the interface point
    const Real alpha = n[0] * xi;
    const PlaneField<1> f = planeField<1>(dom, dom.box(), n, alpha);
    FacetSet s, o;
    appendFacets<1>(dom.box(), f.planes, f.frac, 0, dom, 3, s);
    appendCellOutlines<1>(dom.box(), f.planes, f.frac, 0, dom, 3, o);
    REQUIRE(s.numPolygons() == 1);
    CHECK(s.dim == 1);
    CHECK(s.cell[0][0] == 3 + 6);  // x = 0.337 lies in cell 6 of [-0.6, 0.9]
    // The point is lo + alpha_local / n: good to a few ulps of the coordinates.
    CHECK(std::abs(s.vertex(0, 0)[0] - xi) <= 8 * kEps);
    REQUIRE(o.numPolygons() == 2);
    CHECK(o.kind[0] == 0);
    CHECK(o.kind[1] == 1);
    // The material (n x <= alpha) is on the low side for n > 0, the high side for n < 0.
    // (lo + h, against the next cell's lo: an ulp or two of the coordinates apart)
    CHECK(std::abs(o.vertex(1, 0)[0] - (sign > 0 ? dom.faceCoord(0, 9) : dom.faceCoord(0, 10))) <= 2 * kEps);
  }
}

TEST_CASE("facet sets: dimensions, gathering order, append", "[interface][facets]") {
  FacetSet s;
  s.requireDim(3);
  CHECK_THROWS_AS(s.requireDim(2), LogicError);
  const P3 tri[3] = {P3{0, 0, 0}, P3{1, 0, 0}, P3{0, 1, 0}};
  CHECK_THROWS_AS(s.addPolygon(tri, 2, 0, 0.5, {0, 0, 0}, FacetKind::Interface), LogicError);
  // Appended out of order: gathered (one rank) they come out by cell (k, j, i), then
  // phase, keeping the order of appending within a cell.
  s.addPolygon(tri, 3, 0, 0.1, {1, 0, 1}, FacetKind::Interface);
  s.addPolygon(tri, 3, 0, 0.2, {0, 1, 0}, FacetKind::Interface);
  s.addPolygon(tri, 3, 0, 0.3, {0, 1, 0}, FacetKind::CellFace);
  s.addPolygon(tri, 3, 1, 0.4, {0, 0, 0}, FacetKind::Interface);
  s.addPolygon(tri, 3, 0, 0.5, {0, 0, 0}, FacetKind::Interface);
  const FacetSet g = gatherFacets(s);
  REQUIRE(g.numPolygons() == 5);
  CHECK(g.fraction == std::vector<Real>{0.5, 0.4, 0.2, 0.3, 0.1});
  CHECK(g.kind == std::vector<int>{0, 0, 0, 1, 0});
  FacetSet t;
  t.append(s);
  t.append(g);
  t.validate();
  CHECK(t.numPolygons() == 10);
  CHECK(t.vertex(9, 2) == tri[2]);
}

// ---------------------------------------------------------------------------------
// Files

namespace {

fs::path outDir() {
  const fs::path d = fs::path(CESF_BINARY_DIR) / "test_output" / "facets";
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A small reader of the legacy VTK polydata we write: checks the structure and returns
/// what it read as a FacetSet.
FacetSet readVtk(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "# vtk DataFile Version 3.0");
  std::getline(in, line);  // title
  REQUIRE(!line.empty());
  REQUIRE(line.size() < 256);  // the legacy format's limit
  std::getline(in, line);
  REQUIRE(line == "ASCII");
  std::getline(in, line);
  REQUIRE(line == "DATASET POLYDATA");
  FacetSet s;
  std::string word, type;
  std::size_t np = 0;
  REQUIRE((in >> word >> np >> type));
  REQUIRE(word == "POINTS");
  REQUIRE(type == "double");
  s.points.resize(np);
  for (P3& x : s.points) REQUIRE((in >> x[0] >> x[1] >> x[2]));
  if (!(in >> word)) return s;  // no cells
  std::size_t nc = 0, size = 0;
  REQUIRE((in >> nc >> size));
  s.dim = word == "POLYGONS" ? 3 : (word == "LINES" ? 2 : (word == "VERTICES" ? 1 : 0));
  REQUIRE(s.dim != 0);
  std::size_t read = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    int nv = 0;
    REQUIRE((in >> nv));
    read += 1 + static_cast<std::size_t>(nv);
    for (int v = 0; v < nv; ++v) {
      std::int64_t i = 0;
      REQUIRE((in >> i));
      s.indices.push_back(i);
    }
    s.offsets.push_back(static_cast<std::int64_t>(s.indices.size()));
  }
  REQUIRE(read == size);
  REQUIRE((in >> word >> np));
  REQUIRE(word == "CELL_DATA");
  REQUIRE(np == nc);
  for (const char* name : {"phase", "fraction", "kind"}) {
    std::string lut, def, got;
    int ncomp = 0;
    REQUIRE((in >> word >> got >> type >> ncomp >> lut >> def));
    REQUIRE(word == "SCALARS");
    REQUIRE(got == name);
    REQUIRE(type == (got == "fraction" ? "double" : "int"));
    REQUIRE(ncomp == 1);
    REQUIRE(lut == "LOOKUP_TABLE");
    for (std::size_t c = 0; c < nc; ++c) {
      double v = 0;
      REQUIRE((in >> v));
      if (std::string(name) == "phase") s.phase.push_back(static_cast<int>(v));
      if (std::string(name) == "fraction") s.fraction.push_back(v);
      if (std::string(name) == "kind") s.kind.push_back(static_cast<int>(v));
    }
  }
  int narrays = 0, ncomp = 0;
  std::size_t ntuples = 0;
  REQUIRE((in >> word >> type >> narrays));
  REQUIRE(word == "FIELD");
  REQUIRE(narrays == 1);
  REQUIRE((in >> word >> ncomp >> ntuples >> type));
  REQUIRE(word == "cell");
  REQUIRE(ncomp == 3);
  REQUIRE(ntuples == nc);
  REQUIRE(type == "int");
  s.cell.resize(nc);
  for (auto& c : s.cell) REQUIRE((in >> c[0] >> c[1] >> c[2]));
  REQUIRE(!(in >> word));  // nothing after
  return s;
}

/// The set's polygons as lists of vertex positions with their data, for comparing sets
/// that number their points differently.
bool samePolygons(const FacetSet& a, const FacetSet& b) {
  if (a.numPolygons() != b.numPolygons() || a.dim != b.dim) return false;
  for (std::size_t p = 0; p < a.numPolygons(); ++p) {
    if (a.numVertices(p) != b.numVertices(p) || a.phase[p] != b.phase[p] || a.fraction[p] != b.fraction[p] ||
        a.kind[p] != b.kind[p] || a.cell[p] != b.cell[p])
      return false;
    for (int q = 0; q < a.numVertices(p); ++q)
      if (a.vertex(p, q) != b.vertex(p, q)) return false;
  }
  return true;
}

/// The blocks of a gnuplot file: the numbers of each vertex line, grouped by blank lines.
std::vector<std::vector<std::vector<double>>> gnuplotBlocks(const std::string& text, bool& commentsOnlyAtTop) {
  std::vector<std::vector<std::vector<double>>> blocks(1);
  std::istringstream in(text);
  std::string line;
  bool seenData = false;
  commentsOnlyAtTop = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') {
      commentsOnlyAtTop = commentsOnlyAtTop && !seenData;
      continue;
    }
    if (line.empty()) {
      blocks.emplace_back();
      continue;
    }
    seenData = true;
    std::istringstream ls(line);
    std::vector<double> v;
    double x = 0;
    while (ls >> x) v.push_back(x);
    blocks.back().push_back(v);
  }
  if (blocks.back().empty()) blocks.pop_back();
  return blocks;
}

}  // namespace

TEST_CASE("VTK polydata files read back exactly, in 1D, 2D and 3D", "[interface][facets]") {
  const fs::path dir = outDir();
  std::mt19937_64 rng(5);
  // 3D: outlines (facets and cell faces), so both kinds and varying vertex counts.
  {
    const auto dom = makeDomain<3>({4, 3, 5}, {1, 2, 3}, {0.1, -0.7, 0.35}, {0.3, 0.2, 0.1});
    const RVec<3> n = randomUnit<3>(rng);
    const PlaneField<3> f = planeField<3>(dom, dom.box(), n, randomAlpha<3>(dom, n, rng));
    FacetSet s;
    appendCellOutlines<3>(dom.box(), f.planes, f.frac, 0, dom, 4, s);
    REQUIRE(s.numPolygons() > 20);
    const fs::path p = dir / "outline3.vtk";
    writeVtkPolyData(p.string(), s);
    const std::string text = slurp(p);
    const FacetSet back = readVtk(text);
    back.validate();
    CHECK(samePolygons(back, gatherFacets(s)));
    CHECK(text.find("POLYGONS") != std::string::npos);
  }
  // 2D: LINES.
  {
    const auto dom = makeDomain<2>({5, 4, 1}, {0, 0, 0}, {0, 0, 0}, {0.1, 0.1, 0});
    const RVec<2> n = randomUnit<2>(rng);
    const PlaneField<2> f = planeField<2>(dom, dom.box(), n, randomAlpha<2>(dom, n, rng));
    FacetSet s;
    appendFacets<2>(dom.box(), f.planes, f.frac, 0, dom, 0, s);
    const fs::path p = dir / "facets2.vtk";
    writeVtkPolyData(p.string(), s);
    const FacetSet back = readVtk(slurp(p));
    CHECK(back.dim == 2);
    CHECK(samePolygons(back, gatherFacets(s)));
  }
  // 1D: VERTICES; and an empty set.
  {
    const auto dom = makeDomain<1>({6, 1, 1}, {0, 0, 0}, {0, 0, 0}, {0.5, 0, 0});
    const PlaneField<1> f = planeField<1>(dom, dom.box(), RVec<1>{1.0}, 1.2);
    FacetSet s;
    appendCellOutlines<1>(dom.box(), f.planes, f.frac, 0, dom, 0, s);
    const fs::path p = dir / "outline1.vtk";
    writeVtkPolyData(p.string(), s);
    const FacetSet back = readVtk(slurp(p));
    CHECK(back.dim == 1);
    CHECK(samePolygons(back, gatherFacets(s)));
    const fs::path e = dir / "empty.vtk";
    writeVtkPolyData(e.string(), FacetSet{});
    const FacetSet none = readVtk(slurp(e));
    CHECK(none.numPolygons() == 0);
    CHECK(none.points.empty());
  }
  // Atomic writes leave no temporary behind.
  for (const auto& entry : fs::directory_iterator(dir))
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("gnuplot polygon files have one closed block per polygon", "[interface][facets]") {
  const fs::path dir = outDir();
  std::mt19937_64 rng(6);
  const auto dom = makeDomain<3>({4, 4, 4}, {0, 0, 0}, {0, 0, 0}, {0.25, 0.25, 0.25});
  const RVec<3> n = randomUnit<3>(rng);
  const PlaneField<3> f = planeField<3>(dom, dom.box(), n, randomAlpha<3>(dom, n, rng));
  FacetSet s;
  appendCellOutlines<3>(dom.box(), f.planes, f.frac, 0, dom, 2, s);
  const fs::path p = dir / "outline3.gnuplot";
  writeGnuplotPolygons(p.string(), s);
  const std::string text = slurp(p);
  CHECK(text.find("\n\n\n") == std::string::npos);  // single blank lines only: one data set
  bool commentsOnlyAtTop = false;
  const auto blocks = gnuplotBlocks(text, commentsOnlyAtTop);
  CHECK(commentsOnlyAtTop);
  const FacetSet g = gatherFacets(s);
  REQUIRE(blocks.size() == g.numPolygons());
  bool ok = true;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const auto& blk = blocks[b];
    ok = ok && static_cast<int>(blk.size()) == g.numVertices(b) + 1;  // closed: first repeated
    ok = ok && blk.front() == blk.back();
    for (std::size_t v = 0; v < blk.size() && ok; ++v) {
      const P3& x = g.vertex(b, static_cast<int>(v % static_cast<std::size_t>(g.numVertices(b))));
      ok = ok && blk[v].size() == 9 && blk[v][0] == x[0] && blk[v][1] == x[1] && blk[v][2] == x[2] &&
           blk[v][3] == g.phase[b] && blk[v][4] == g.fraction[b] && blk[v][5] == g.kind[b] &&
           blk[v][6] == g.cell[b][0] && blk[v][7] == g.cell[b][1] && blk[v][8] == g.cell[b][2];
    }
  }
  CHECK(ok);

  // 2D: two-point blocks, not closed.
  const auto dom2 = makeDomain<2>({5, 5, 1}, {0, 0, 0}, {0, 0, 0}, {0.2, 0.2, 0});
  const RVec<2> n2 = randomUnit<2>(rng);
  const PlaneField<2> f2 = planeField<2>(dom2, dom2.box(), n2, randomAlpha<2>(dom2, n2, rng));
  FacetSet s2;
  appendFacets<2>(dom2.box(), f2.planes, f2.frac, 0, dom2, 0, s2);
  const fs::path p2 = dir / "facets2.gnuplot";
  writeGnuplotPolygons(p2.string(), s2);
  const auto blocks2 = gnuplotBlocks(slurp(p2), commentsOnlyAtTop);
  REQUIRE(blocks2.size() == s2.numPolygons());
  for (const auto& blk : blocks2) CHECK(blk.size() == 2);
}
