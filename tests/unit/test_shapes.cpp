// Unit tests of the setup shapes: inside tests, signed distances, CSG, and cell
// volume fractions summed over a grid against analytic volumes.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>

#include "core/Error.hpp"
#include "io/Deck.hpp"
#include "setup/Shape.hpp"

using namespace cesf::setup;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Sum of cellFraction × cell volume over a uniform grid of n^dim cells on [0,1]^dim.
double gridVolume(const Shape& s, int dim, int n, int depth) {
  const double h = 1.0 / n;
  double v = 0.0;
  const int nj = dim >= 2 ? n : 1, nk = dim >= 3 ? n : 1;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < n; ++i) {
        Point lo{i * h, dim >= 2 ? j * h : 0.0, dim >= 3 ? k * h : 0.0};
        Point hi{(i + 1) * h, dim >= 2 ? (j + 1) * h : 0.0, dim >= 3 ? (k + 1) * h : 0.0};
        v += s.cellFraction(lo, hi, dim, depth);
      }
  return v * std::pow(h, dim);
}

// Error bound of a summed volume (the reasoning behind every tolerance below):
// a cell, or a sub-cell at any level above the leaves, is only ever classified exactly
// (|phi(centre)| > half-diagonal and phi 1-Lipschitz => no boundary inside). Only
// leaves (sub-cells of edge h / 2^depth) are sampled at their centre, and a sample can
// only be wrong for a leaf the boundary actually crosses. Such a leaf lies entirely
// within one leaf diagonal  delta = sqrt(dim) h / 2^depth  of the boundary, and leaves
// are disjoint, so
//     |error| <= volume of { x : dist(x, boundary) <= delta },
// the "tube" around the boundary. For CSG the boundary is a subset of the union of the
// parts' boundaries, so the tubes of the parts add up to a bound.
double leafDiagonal(int dim, int n, int depth) { return std::sqrt(double(dim)) / n / std::ldexp(1.0, depth); }

double sphereTube3(double r, double delta) {
  const double in = std::max(r - delta, 0.0);
  return 4.0 / 3.0 * kPi * (std::pow(r + delta, 3) - std::pow(in, 3));
}

}  // namespace

TEST_CASE("Shapes: inside on known points", "[shapes]") {
  Sphere s({0.5, 0.5, 0.5}, 0.25);
  CHECK(s.inside({0.5, 0.5, 0.5}));
  CHECK(s.inside({0.74, 0.5, 0.5}));
  CHECK_FALSE(s.inside({0.76, 0.5, 0.5}));
  CHECK_FALSE(s.inside({0.7, 0.7, 0.5}));

  BoxShape b({0.1, 0.2, 0.3}, {0.4, 0.5, 0.6});
  CHECK(b.inside({0.2, 0.3, 0.4}));
  CHECK(b.inside({0.1, 0.2, 0.3}));  // corners are inside
  CHECK_FALSE(b.inside({0.05, 0.3, 0.4}));
  CHECK_FALSE(b.inside({0.2, 0.3, 0.61}));

  HalfSpace hs({0.0, 2.0, 0.0}, 1.0);  // y <= 0.5
  CHECK(hs.inside({9.0, 0.5, -3.0}));
  CHECK_FALSE(hs.inside({0.0, 0.51, 0.0}));
  CHECK(hs.signedDistance({0.0, 0.75, 0.0}) == Approx(0.25));

  Cylinder c({0.0, 0.0, 0.0}, {0.0, 0.0, 2.0}, 0.5, 1.0);  // axis scaled: only the direction counts
  CHECK(c.inside({0.0, 0.0, 0.5}));
  CHECK(c.inside({0.49, 0.0, 0.99}));
  CHECK_FALSE(c.inside({0.0, 0.0, 1.01}));
  CHECK_FALSE(c.inside({0.0, 0.0, -0.01}));
  CHECK_FALSE(c.inside({0.4, 0.4, 0.5}));

  std::vector<std::unique_ptr<Shape>> parts;
  parts.push_back(std::make_unique<Sphere>(Point{0.0, 0.0, 0.0}, 1.0));
  parts.push_back(std::make_unique<Sphere>(Point{0.0, 0.0, 0.0}, 0.5));
  parts.push_back(std::make_unique<HalfSpace>(Point{1.0, 0.0, 0.0}, -0.9));  // x <= -0.9
  Csg shell(Csg::Op::Difference, std::move(parts));
  CHECK(shell.inside({0.7, 0.0, 0.0}));
  CHECK_FALSE(shell.inside({0.2, 0.0, 0.0}));   // in the hole
  CHECK_FALSE(shell.inside({-0.95, 0.0, 0.0})); // cut away
  CHECK_FALSE(shell.inside({1.1, 0.0, 0.0}));
}

TEST_CASE("Shapes: signed distances are exact for primitives and bounds for CSG", "[shapes]") {
  Sphere s({0.0, 0.0, 0.0}, 1.0);
  CHECK(s.signedDistance({2.0, 0.0, 0.0}) == Approx(1.0));
  CHECK(s.signedDistance({0.0, 0.25, 0.0}) == Approx(-0.75));
  BoxShape b({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  CHECK(b.signedDistance({0.5, 0.5, 0.5}) == Approx(-0.5));
  CHECK(b.signedDistance({2.0, 2.0, 0.5}) == Approx(std::sqrt(2.0)));
  CHECK(b.signedDistance({0.5, 0.9, 0.5}) == Approx(-0.1));
  Cylinder c({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1.0, 2.0);
  CHECK(c.signedDistance({1.0, 0.0, 0.0}) == Approx(-1.0));
  CHECK(c.signedDistance({1.0, 3.0, 0.0}) == Approx(2.0));
  CHECK(c.signedDistance({3.0, 0.0, 0.0}) == Approx(1.0));
  CHECK(c.signedDistance({-3.0, 0.0, 4.0}) == Approx(std::hypot(3.0, 3.0)));  // corner: 3 below, 3 out

  // 1-Lipschitz on random pairs, for a nested CSG shape.
  std::vector<std::unique_ptr<Shape>> inner;
  inner.push_back(std::make_unique<Sphere>(Point{0.3, 0.3, 0.3}, 0.2));
  inner.push_back(std::make_unique<Cylinder>(Point{0.5, 0.1, 0.1}, Point{0.0, 1.0, 1.0}, 0.1, 0.8));
  std::vector<std::unique_ptr<Shape>> outer;
  outer.push_back(std::make_unique<Csg>(Csg::Op::Union, std::move(inner)));
  outer.push_back(std::make_unique<BoxShape>(Point{0.25, 0.0, 0.0}, Point{0.35, 1.0, 1.0}));
  Csg shape(Csg::Op::Difference, std::move(outer));
  unsigned seed = 12345;
  auto rnd = [&] {
    seed = seed * 1103515245u + 12345u;
    return (seed >> 8) / double(1u << 24);
  };
  for (int t = 0; t < 2000; ++t) {
    Point x{rnd(), rnd(), rnd()}, y{rnd(), rnd(), rnd()};
    const double dist = std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                                  (x[2] - y[2]) * (x[2] - y[2]));
    REQUIRE(std::fabs(shape.signedDistance(x) - shape.signedDistance(y)) <= dist * (1 + 1e-12) + 1e-15);
    // The sign agrees with inside() away from the boundary.
    const double p = shape.signedDistance(x);
    if (std::fabs(p) > 1e-12) REQUIRE(shape.inside(x) == (p < 0));
  }
}

TEST_CASE("Shapes: cell fractions are exact away from the boundary", "[shapes]") {
  Sphere s({0.5, 0.5, 0.5}, 0.3);
  CHECK(s.cellFraction({0.45, 0.45, 0.45}, {0.55, 0.55, 0.55}, 3, 6) == 1.0);
  CHECK(s.cellFraction({0.0, 0.0, 0.0}, {0.1, 0.1, 0.1}, 3, 6) == 0.0);
  const double f = s.cellFraction({0.75, 0.45, 0.45}, {0.85, 0.55, 0.55}, 3, 6);
  CHECK(f > 0.0);
  CHECK(f < 1.0);
  // A half-space through the middle of a cell (grid-aligned): exactly one half.
  HalfSpace hs({1.0, 0.0, 0.0}, 0.5);
  CHECK(hs.cellFraction({0.4, 0.0, 0.0}, {0.6, 0.2, 0.2}, 3, 3) == 0.5);
  // depth 0: one sample at the centre.
  CHECK(s.cellFraction({0.65, 0.4, 0.4}, {0.85, 0.6, 0.6}, 3, 0) == 1.0);
}

TEST_CASE("Shapes: summed cell fractions reproduce analytic volumes", "[shapes]") {
  const int n = 20, depth = 4;
  SECTION("sphere, 3D") {
    const double r = 0.3;
    Sphere s({0.51, 0.48, 0.5}, r);
    const double exact = 4.0 / 3.0 * kPi * r * r * r;
    const double bound = sphereTube3(r, leafDiagonal(3, n, depth));
    const double v = gridVolume(s, 3, n, depth);
    INFO("volume " << v << " exact " << exact << " bound " << bound);
    CHECK(std::fabs(v - exact) <= bound);
    // In practice the midpoint samples cancel and the error is far below the bound.
    CHECK(std::fabs(v - exact) <= 0.05 * bound);
  }
  SECTION("box, 3D, not aligned with the grid") {
    const Point lo{0.213, 0.301, 0.127}, hi{0.777, 0.655, 0.909};
    BoxShape b(lo, hi);
    const double a = hi[0] - lo[0], bb = hi[1] - lo[1], c = hi[2] - lo[2];
    const double exact = a * bb * c;
    const double d = leafDiagonal(3, n, depth);
    const double bound = (a + 2 * d) * (bb + 2 * d) * (c + 2 * d) - (a - 2 * d) * (bb - 2 * d) * (c - 2 * d);
    const double v = gridVolume(b, 3, n, depth);
    INFO("volume " << v << " exact " << exact << " bound " << bound);
    CHECK(std::fabs(v - exact) <= bound);
  }
  SECTION("tilted cylinder, 3D") {
    const double r = 0.12, len = 0.6;
    const Point base{0.25, 0.25, 0.25};
    Cylinder cyl(base, {1.0, 1.0, 1.0}, r, len);
    const double exact = kPi * r * r * len;
    const double d = leafDiagonal(3, n, depth);
    // tube <= (cylinder grown by d) - (cylinder shrunk by d)
    const double bound = kPi * (r + d) * (r + d) * (len + 2 * d) - kPi * (r - d) * (r - d) * (len - 2 * d);
    const double v = gridVolume(cyl, 3, n, depth);
    INFO("volume " << v << " exact " << exact << " bound " << bound);
    CHECK(std::fabs(v - exact) <= bound);
  }
  SECTION("union of two overlapping spheres, 3D") {
    const double r = 0.2, sep = 0.2;
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(std::make_unique<Sphere>(Point{0.5 - sep / 2, 0.5, 0.5}, r));
    p.push_back(std::make_unique<Sphere>(Point{0.5 + sep / 2, 0.5, 0.5}, r));
    Csg u(Csg::Op::Union, std::move(p));
    const double lens = kPi * (4 * r + sep) * (2 * r - sep) * (2 * r - sep) / 12.0;
    const double exact = 2 * (4.0 / 3.0 * kPi * r * r * r) - lens;
    const double bound = 2 * sphereTube3(r, leafDiagonal(3, n, depth));
    const double v = gridVolume(u, 3, n, depth);
    INFO("volume " << v << " exact " << exact << " bound " << bound);
    CHECK(std::fabs(v - exact) <= bound);
  }
  SECTION("intersection with a half-space: half ball, 3D") {
    const double r = 0.35;
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(std::make_unique<Sphere>(Point{0.5, 0.5, 0.5}, r));
    p.push_back(std::make_unique<HalfSpace>(Point{0.0, 0.0, 1.0}, 0.5));
    Csg half(Csg::Op::Intersection, std::move(p));
    const double exact = 2.0 / 3.0 * kPi * r * r * r;
    const double d = leafDiagonal(3, n, depth);
    const double bound = sphereTube3(r, d) + 2 * d * 1.0;  // + the slab |z - 0.5| <= d of the unit cube
    const double v = gridVolume(half, 3, n, depth);
    INFO("volume " << v << " exact " << exact << " bound " << bound);
    CHECK(std::fabs(v - exact) <= bound);
  }
  SECTION("difference: spherical shell, 3D") {
    const double r1 = 0.4, r2 = 0.25;
    std::vector<std::unique_ptr<Shape>> p;
    p.push_back(std::make_unique<Sphere>(Point{0.5, 0.5, 0.5}, r1));
    p.push_back(std::make_unique<Sphere>(Point{0.5, 0.5, 0.5}, r2));
    Csg shell(Csg::Op::Difference, std::move(p));
    const double exact = 4.0 / 3.0 * kPi * (r1 * r1 * r1 - r2 * r2 * r2);
    const double d = leafDiagonal(3, n, depth);
    const double bound = sphereTube3(r1, d) + sphereTube3(r2, d);
    const double v = gridVolume(shell, 3, n, depth);
    INFO("volume " << v << " exact " << exact << " bound " << bound);
    CHECK(std::fabs(v - exact) <= bound);
  }
}

TEST_CASE("Shapes: 2D and 1D fractions, and convergence with depth", "[shapes]") {
  const int n = 32;
  const double r = 0.3;
  Sphere disk({0.5, 0.47, 0.0}, r);  // the disk in the z = 0 plane
  // The error is not monotone in depth (midpoint samples cancel by luck at some
  // depths), but it always stays below the tube bound, which halves per level.
  for (int depth : {1, 3, 5, 7}) {
    const double d = leafDiagonal(2, n, depth);
    const double bound = kPi * ((r + d) * (r + d) - (r - d) * (r - d));
    const double err = std::fabs(gridVolume(disk, 2, n, depth) - kPi * r * r);
    INFO("depth " << depth << " error " << err << " bound " << bound);
    CHECK(err <= bound);
  }
  // 1D: an interval is a box whose unused directions are unbounded (as makeShape makes it).
  toml::table t = toml::parse("type = 'box'\nlo = [0.233]\nhi = [0.617]\n");
  auto seg = makeShape(t, 1);
  const int depth = 6;
  const double d = leafDiagonal(1, n, depth);
  CHECK(std::fabs(gridVolume(*seg, 1, n, depth) - (0.617 - 0.233)) <= 2 * 2 * d);
}

TEST_CASE("Shapes: built from deck tables", "[shapes]") {
  namespace fs = std::filesystem;
  const auto deckPath = fs::path(CESF_SOURCE_DIR) / "tests" / "decks" / "good" / "rotation_2d.toml";
  cesf::io::Deck deck = cesf::io::Deck::fromFile(deckPath.string());
  auto slotted = makeShape(deck, "region[0].shape");  // disk of radius 0.3 at (0, 0.5) minus a slot
  CHECK(slotted->inside({0.2, 0.5, 0.0}));
  CHECK_FALSE(slotted->inside({0.0, 0.5, 0.0}));  // in the slot
  CHECK_FALSE(slotted->inside({0.0, -0.5, 0.0}));
  CHECK(slotted->inside({0.0, 0.25, 0.0}));        // below the slot

  cesf::io::Deck d3 = cesf::io::Deck::fromFile(
      (fs::path(CESF_SOURCE_DIR) / "tests" / "decks" / "good" / "cylinder_3d.toml").string());
  auto u = makeShape(d3, "region[0].shape");
  CHECK(u->inside({0.3, 0.3, 0.5}));   // in the cylinder
  CHECK_FALSE(u->inside({0.3, 0.3, 0.8}));
  CHECK(u->inside({0.7, 0.7, 0.4}));   // lower half ball
  CHECK_FALSE(u->inside({0.7, 0.7, 0.6}));  // upper half cut off
  auto b = makeShape(d3, "region[1].shape");
  CHECK(b->inside({0.05, 0.05, 0.05}));

  toml::table bad = toml::parse("type = 'blob'\n");
  CHECK_THROWS_AS(makeShape(bad), cesf::InputError);
  toml::table noR = toml::parse("type = 'sphere'\ncenter = [0, 0, 0]\n");
  CHECK_THROWS_AS(makeShape(noR), cesf::InputError);
}
