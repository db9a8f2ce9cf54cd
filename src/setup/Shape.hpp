#pragma once
/// \file Shape.hpp
/// \brief Regions of space for initial conditions: primitives (half-space, box, convex
/// polyhedron, sphere, cylinder) and CSG (union, intersection, difference), with cell
/// volume fractions — exact for polyhedral shapes, to a stated tolerance for curved ones
/// (exactFraction, fractionEstimate), and the older sampling by adaptive subdivision
/// (cellFraction).
///
/// Every shape has a *bound function* phi(x): negative inside, positive outside, and
/// 1-Lipschitz (|phi(x) - phi(y)| <= |x - y|). For the primitives it is the exact
/// signed distance (for a convex polyhedron the largest signed distance to its face
/// planes); CSG combines with min (union), max (intersection) and max(a, -b)
/// (difference), which keeps the Lipschitz bound.
///
/// **cellFraction** (sampling): when |phi(centre)| exceeds a cell's half-diagonal the
/// cell is fully in (1) or out (0); otherwise it is split into 2^dim children to `depth`
/// levels and the leaves are sampled at their centres. The error is bounded by the
/// volume of the leaves within one leaf half-diagonal of the boundary.
///
/// **exactFraction / fractionEstimate** (ShapeFraction.cpp). Every shape is also an
/// expression tree over planes and round primitives (balls, infinite cylinders; a
/// Cylinder is an infinite one cut by its two end planes). For a cell:
///  1. Each leaf is classified exactly as in / out / cut for the cell (planes by their
///     extreme values over the corners, balls by the nearest and farthest cell points,
///     cylinders by the distance to the axis at the centre ± the half-diagonal), and the
///     operations by three-valued logic. Parts that are fully in or out become constants.
///  2. If no curved leaf cuts the cell, the indicator of the shape restricted to the cell
///     is expanded by inclusion–exclusion into a signed sum of intersections of the
///     cutting planes, 1_{A∩B} = 1_A 1_B, 1_{A∪B} = 1_A + 1_B - 1_A 1_B,
///     1_{A∖B} = 1_A - 1_A 1_B, and each intersection's volume is the cell clipped by
///     its planes (ConvexPolytope.hpp): exact to round-off.
///  3. If one curved leaf cuts the cell (with any number of planes), the same expansion
///     has terms "curved region ∩ convex polytope", computed by CurvedVolume.hpp: in 2D
///     in closed form (exact to round-off), in 3D by adaptive Gauss–Kronrod quadrature of
///     exact slice areas to the tolerance.
///  4. If two or more curved leaves cut the cell, each is replaced by its tangent plane
///     at the surface point closest to the cell centre; the error of that is at most the
///     volume of the slab of thickness gamma below the tangent plane within the cell
///     (derivation in ShapeFraction.cpp), gamma = rho^2 / (2 (R - rho)), rho the
///     half-diagonal, R the radius, valid for rho < R/2. Such cells are split (largest
///     bound first, into 2^dim children that go through steps 1–4 again) until the sum of
///     the slab bounds is at most half the tolerance.
/// The tolerance is the absolute error of the fraction: half goes to the tangent-plane
/// leaves (a rigorous bound), half to the 3D quadrature (the Gauss–Kronrod estimate).
///
/// Cost on one core (bench/bench_shape_fraction.cpp, 100^3 cells, default tolerance):
/// the notched block of Fig. 5 ~0.2 s, a sphere of radius 30 cells ~0.25 s, a tilted
/// cylinder of radius 15 cells ~0.45 s. Cells where two curved surfaces cross need
/// O(tol^(-1/3)) tangent-plane leaves: two overlapping spheres of radius 20 cells take
/// ~8 s at 1e-10 and ~2 s at 1e-8.
///
/// Physical points are always 3-vectors; in 1D/2D the unused coordinates are 0, and a
/// cell's `lo`/`hi` are only read in the first `dim` directions. In 1D every shape is
/// polyhedral (a ball or a cylinder meets the line in an interval), and in 2D a cylinder
/// whose axis lies in the plane is a strip.

#include <toml++/toml.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace cesf::io {
class Deck;
}

namespace cesf::setup {

/// A physical point (x, y, z).
using Point = std::array<double, 3>;

namespace detail {
struct ShapeProgram;
}

/// The default absolute tolerance of a cell fraction (exactFraction, fractionEstimate).
inline constexpr double kDefaultFractionTolerance = 1e-10;

/// Options of Shape::fractionEstimate.
struct FractionOptions {
  /// Absolute error allowed in the fraction (curved shapes; polyhedral ones are exact).
  /// Values below about 1e-13 are limited by round-off.
  double tolerance = kDefaultFractionTolerance;
  /// Use the tangent-plane leaves (step 4) for every curved leaf, even where one curved
  /// surface cuts it: an independent (slower) path, for checking.
  bool tangentPlanesOnly = false;
  /// Most cells split per fraction (a safety limit; the bound is then not met and the
  /// returned errorBound says so).
  int maxSplits = 1 << 16;
};

/// A cell fraction and its error bound.
struct FractionEstimate {
  double fraction = 0;    ///< in [0, 1]
  double errorBound = 0;  ///< tangent-plane bounds plus the quadrature estimates (0 when exact)
};

/// A plane constraint normal·x <= offset.
struct Plane {
  Point normal;   ///< non-zero (need not be unit); points out of the region
  double offset;  ///< the offset
};

/// A region of space.
class Shape {
 public:
  virtual ~Shape();
  /// True when x is inside (points on the boundary count as inside for primitives).
  virtual bool inside(const Point& x) const = 0;
  /// A 1-Lipschitz bound function: < 0 inside, > 0 outside; |value| is at most the
  /// distance to the boundary (exact for the primitives).
  virtual double signedDistance(const Point& x) const = 0;
  /// Fraction of the axis-aligned cell [lo, hi] (first `dim` directions) inside, by
  /// adaptive subdivision to `depth` levels; exactly 0 or 1 when the bound function
  /// proves the cell is fully out or in.
  double cellFraction(const Point& lo, const Point& hi, int dim, int depth = 4) const;
  /// Fraction of the cell [lo, hi] (first `dim` directions) inside: exact to round-off
  /// for polyhedral shapes, within `tol` (absolute) for curved ones; see the file comment.
  double exactFraction(const Point& lo, const Point& hi, int dim, double tol = kDefaultFractionTolerance) const;
  /// The same with its error bound and options.
  FractionEstimate fractionEstimate(const Point& lo, const Point& hi, int dim,
                                    const FractionOptions& opt = FractionOptions{}) const;
  /// The exact description used by exactFraction (internal to setup/).
  const detail::ShapeProgram& program() const;

 protected:
  /// Set by every derived constructor.
  std::shared_ptr<const detail::ShapeProgram> program_;
};

/// The half-space n·x <= offset.
class HalfSpace final : public Shape {
 public:
  /// `normal` must be non-zero (need not be unit).
  HalfSpace(const Point& normal, double offset);
  /// See Shape::inside.
  bool inside(const Point& x) const override;
  /// See Shape::signedDistance.
  double signedDistance(const Point& x) const override;

 private:
  Point n_;  // unit normal
  double d_; // offset / |normal|
};

/// The axis-aligned box lo <= x <= hi (empty when hi < lo in some direction).
/// makeShape() makes the unused directions of 1D/2D decks unbounded (±1e300); faces at
/// |coordinate| >= 1e299 are left out of the exact description.
class BoxShape final : public Shape {
 public:
  /// The box [lo, hi].
  BoxShape(const Point& lo, const Point& hi);
  /// See Shape::inside.
  bool inside(const Point& x) const override;
  /// See Shape::signedDistance.
  double signedDistance(const Point& x) const override;

 private:
  Point c_, h_;  // centre, half-widths
};

/// The convex polyhedron {x : n_i·x <= d_i for every face i} (e.g. a rotated box).
class ConvexPolyhedron final : public Shape {
 public:
  /// At least one face; every normal non-zero.
  explicit ConvexPolyhedron(const std::vector<Plane>& faces);
  /// See Shape::inside.
  bool inside(const Point& x) const override;
  /// The largest signed distance to the face planes: exact inside, a lower bound of
  /// the distance outside; 1-Lipschitz.
  double signedDistance(const Point& x) const override;
  /// The faces with unit normals.
  const std::vector<Plane>& faces() const { return f_; }

 private:
  std::vector<Plane> f_;
};

/// The box centre + sum_i s_i a_i, |s_i| <= half_i, for orthonormal axes a_i (a rotated
/// box); the axes are normalized here.
std::unique_ptr<ConvexPolyhedron> makeOrientedBox(const Point& centre, const std::array<Point, 3>& axes,
                                                  const Point& half);

/// The ball |x - center| <= radius.
class Sphere final : public Shape {
 public:
  /// radius > 0.
  Sphere(const Point& center, double radius);
  /// See Shape::inside.
  bool inside(const Point& x) const override;
  /// See Shape::signedDistance.
  double signedDistance(const Point& x) const override;

 private:
  Point c_;
  double r_;
};

/// The finite cylinder of the given radius from `base` along `axis` for `length`.
class Cylinder final : public Shape {
 public:
  /// `axis` non-zero (need not be unit), radius > 0, length > 0.
  Cylinder(const Point& base, const Point& axis, double radius, double length);
  /// See Shape::inside.
  bool inside(const Point& x) const override;
  /// See Shape::signedDistance.
  double signedDistance(const Point& x) const override;

 private:
  Point b_, a_;  // base, unit axis
  double r_, l_;
};

/// CSG combination of shapes.
class Csg final : public Shape {
 public:
  /// The three operations; Difference = first minus all the others.
  enum class Op { Union, Intersection, Difference };
  /// Combines `parts` (at least one).
  Csg(Op op, std::vector<std::unique_ptr<Shape>> parts);
  /// See Shape::inside.
  bool inside(const Point& x) const override;
  /// See Shape::signedDistance.
  double signedDistance(const Point& x) const override;

 private:
  Op op_;
  std::vector<std::unique_ptr<Shape>> parts_;
};

/// The shape of a deck table at `path`, e.g. "region[0].shape". Directions >= deck.dim()
/// of boxes are unbounded (points there are 0).
std::unique_ptr<Shape> makeShape(const io::Deck& deck, const std::string& path);

/// The shape of a validated shape table (see the schema's shape kinds). Vectors shorter
/// than 3 are padded with zeros. `dim` < 3: box directions >= dim are unbounded.
/// Throws cesf::InputError on a missing or wrong key.
std::unique_ptr<Shape> makeShape(const toml::table& t, int dim = 3);

}  // namespace cesf::setup
