#pragma once
/// \file Shape.hpp
/// \brief Regions of space for initial conditions: primitives (half-space, box,
/// sphere, cylinder) and CSG (union, intersection, difference), with cell volume
/// fractions by adaptive subdivision.
///
/// Every shape has a *bound function* phi(x): negative inside, positive outside, and
/// 1-Lipschitz (|phi(x) - phi(y)| <= |x - y|). For the primitives it is the exact
/// signed distance; CSG combines with min (union), max (intersection) and
/// max(a, -b) (difference), which keeps the Lipschitz bound (the value is then a lower
/// bound of the distance, not the distance). So when |phi(centre)| exceeds a cell's
/// half-diagonal the boundary cannot cross the cell and the cell is classified exactly
/// as fully in (1) or out (0) without subdivision. Cells the boundary may cross are
/// split into 2^dim children, recursively to `depth` levels, and the leaves are sampled
/// at their centres. The error of a cell fraction is thus bounded by the volume of the
/// leaves within one leaf half-diagonal of the boundary.
///
/// Exact volume fractions of polyhedra (planar interfaces) come in a later issue.
///
/// Physical points are always 3-vectors; in 1D/2D the unused coordinates are 0, and a
/// cell's `lo`/`hi` are only read in the first `dim` directions.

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
/// makeShape() makes the unused directions of 1D/2D decks unbounded (±1e300).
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
