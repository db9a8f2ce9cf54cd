/// \file Shape.cpp
/// \brief Shape primitives, CSG, cell fractions and construction from deck tables.

#include "setup/Shape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "io/Deck.hpp"

namespace cesf::setup {

namespace {

double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Point& a) { return std::sqrt(dot(a, a)); }

/// Half-extent used for the unused directions of 1D/2D boxes: unbounded in practice.
constexpr double kUnbounded = 1e300;

}  // namespace

Shape::~Shape() = default;

double Shape::cellFraction(const Point& lo, const Point& hi, int dim, int depth) const {
  CESF_REQUIRE(dim >= 1 && dim <= 3, "cellFraction: dim must be 1, 2 or 3");
  Point c{0.0, 0.0, 0.0};
  double r2 = 0.0;
  for (int d = 0; d < dim; ++d) {
    c[d] = 0.5 * (lo[d] + hi[d]);
    const double h = 0.5 * (hi[d] - lo[d]);
    r2 += h * h;
  }
  const double r = std::sqrt(r2);
  const double phi = signedDistance(c);
  // phi is 1-Lipschitz: no sign change within distance |phi| of the centre.
  if (phi > r) return 0.0;
  if (phi < -r) return 1.0;
  if (depth <= 0) return inside(c) ? 1.0 : 0.0;
  const int nchild = 1 << dim;
  double sum = 0.0;
  for (int k = 0; k < nchild; ++k) {
    Point clo = lo, chi = hi;
    for (int d = 0; d < dim; ++d) {
      if (k & (1 << d)) clo[d] = c[d];
      else chi[d] = c[d];
    }
    sum += cellFraction(clo, chi, dim, depth - 1);
  }
  return sum / nchild;
}

// --- HalfSpace -----------------------------------------------------------------

HalfSpace::HalfSpace(const Point& normal, double offset) {
  const double len = norm(normal);
  CESF_REQUIRE(len > 0.0, "HalfSpace: the normal must be non-zero");
  for (int d = 0; d < 3; ++d) n_[d] = normal[d] / len;
  d_ = offset / len;
}

bool HalfSpace::inside(const Point& x) const { return dot(n_, x) <= d_; }
double HalfSpace::signedDistance(const Point& x) const { return dot(n_, x) - d_; }

// --- BoxShape ------------------------------------------------------------------

BoxShape::BoxShape(const Point& lo, const Point& hi) {
  for (int d = 0; d < 3; ++d) {
    c_[d] = 0.5 * lo[d] + 0.5 * hi[d];
    h_[d] = 0.5 * hi[d] - 0.5 * lo[d];
  }
}

bool BoxShape::inside(const Point& x) const {
  for (int d = 0; d < 3; ++d)
    if (!(std::fabs(x[d] - c_[d]) <= h_[d])) return false;
  return true;
}

double BoxShape::signedDistance(const Point& x) const {
  double out2 = 0.0, qmax = -std::numeric_limits<double>::infinity();
  for (int d = 0; d < 3; ++d) {
    const double q = std::fabs(x[d] - c_[d]) - h_[d];
    if (q > 0) out2 += q * q;
    qmax = std::max(qmax, q);
  }
  return std::sqrt(out2) + std::min(qmax, 0.0);
}

// --- Sphere ----------------------------------------------------------------------

Sphere::Sphere(const Point& center, double radius) : c_(center), r_(radius) {
  CESF_REQUIRE(radius > 0.0, "Sphere: the radius must be positive");
}

bool Sphere::inside(const Point& x) const {
  Point v{x[0] - c_[0], x[1] - c_[1], x[2] - c_[2]};
  return dot(v, v) <= r_ * r_;
}

double Sphere::signedDistance(const Point& x) const {
  Point v{x[0] - c_[0], x[1] - c_[1], x[2] - c_[2]};
  return norm(v) - r_;
}

// --- Cylinder ----------------------------------------------------------------------

Cylinder::Cylinder(const Point& base, const Point& axis, double radius, double length)
    : b_(base), r_(radius), l_(length) {
  const double len = norm(axis);
  CESF_REQUIRE(len > 0.0, "Cylinder: the axis must be non-zero");
  CESF_REQUIRE(radius > 0.0 && length > 0.0, "Cylinder: radius and length must be positive");
  for (int d = 0; d < 3; ++d) a_[d] = axis[d] / len;
}

bool Cylinder::inside(const Point& x) const {
  Point v{x[0] - b_[0], x[1] - b_[1], x[2] - b_[2]};
  const double h = dot(v, a_);
  if (h < 0.0 || h > l_) return false;
  Point p{v[0] - h * a_[0], v[1] - h * a_[1], v[2] - h * a_[2]};
  return dot(p, p) <= r_ * r_;
}

double Cylinder::signedDistance(const Point& x) const {
  // (radial distance, axial coordinate) is a 1-Lipschitz map; then the exact signed
  // distance of the rectangle [0, r] x [0, l] in that half-plane.
  Point v{x[0] - b_[0], x[1] - b_[1], x[2] - b_[2]};
  const double h = dot(v, a_);
  Point p{v[0] - h * a_[0], v[1] - h * a_[1], v[2] - h * a_[2]};
  const double qr = norm(p) - r_;
  const double qh = std::fabs(h - 0.5 * l_) - 0.5 * l_;
  const double outside = std::hypot(std::max(qr, 0.0), std::max(qh, 0.0));
  return outside + std::min(std::max(qr, qh), 0.0);
}

// --- Csg -----------------------------------------------------------------------------

Csg::Csg(Op op, std::vector<std::unique_ptr<Shape>> parts) : op_(op), parts_(std::move(parts)) {
  CESF_REQUIRE(!parts_.empty(), "Csg: needs at least one shape");
  for (const auto& p : parts_) CESF_REQUIRE(p != nullptr, "Csg: null shape");
}

bool Csg::inside(const Point& x) const {
  switch (op_) {
    case Op::Union:
      return std::any_of(parts_.begin(), parts_.end(), [&](const auto& p) { return p->inside(x); });
    case Op::Intersection:
      return std::all_of(parts_.begin(), parts_.end(), [&](const auto& p) { return p->inside(x); });
    case Op::Difference:
      if (!parts_.front()->inside(x)) return false;
      return std::none_of(parts_.begin() + 1, parts_.end(), [&](const auto& p) { return p->inside(x); });
  }
  return false;
}

double Csg::signedDistance(const Point& x) const {
  double r = parts_.front()->signedDistance(x);
  for (std::size_t i = 1; i < parts_.size(); ++i) {
    const double s = parts_[i]->signedDistance(x);
    switch (op_) {
      case Op::Union: r = std::min(r, s); break;
      case Op::Intersection: r = std::max(r, s); break;
      case Op::Difference: r = std::max(r, -s); break;
    }
  }
  return r;
}

// --- Construction from tables ---------------------------------------------------------

namespace {

[[noreturn]] void bad(const std::string& what) { throw InputError("shape table: " + what); }

Point vec3(const toml::table& t, const char* key) {
  const toml::array* a = t[key].as_array();
  if (!a || a->empty() || a->size() > 3) bad(fmt::format("'{}' must be an array of 1 to 3 numbers", key));
  Point p{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < a->size(); ++i) {
    auto v = a->get(i)->value<double>();  // integers convert
    if (!v) bad(fmt::format("'{}' must contain numbers", key));
    p[i] = *v;
  }
  return p;
}

double num(const toml::table& t, const char* key) {
  auto v = t[key].value<double>();
  if (!v) bad(fmt::format("'{}' must be a number", key));
  return *v;
}

}  // namespace

std::unique_ptr<Shape> makeShape(const toml::table& t, int dim) {
  auto type = t["type"].value<std::string>();
  if (!type) bad("missing 'type'");
  if (*type == "half-space") {
    Point n = vec3(t, "normal");
    if (norm(n) == 0.0) bad("half-space normal must be non-zero");
    return std::make_unique<HalfSpace>(n, t["offset"].value_or(0.0));
  }
  if (*type == "box") {
    Point lo = vec3(t, "lo"), hi = vec3(t, "hi");
    for (int d = std::max(dim, 0); d < 3; ++d) {
      lo[d] = -kUnbounded;
      hi[d] = kUnbounded;
    }
    return std::make_unique<BoxShape>(lo, hi);
  }
  if (*type == "sphere") {
    const double r = num(t, "radius");
    if (!(r > 0.0)) bad("sphere radius must be positive");
    return std::make_unique<Sphere>(vec3(t, "center"), r);
  }
  if (*type == "cylinder") {
    Point axis = vec3(t, "axis");
    const double r = num(t, "radius"), l = num(t, "length");
    if (norm(axis) == 0.0 || !(r > 0.0) || !(l > 0.0))
      bad("cylinder needs a non-zero axis and positive radius and length");
    return std::make_unique<Cylinder>(vec3(t, "base"), axis, r, l);
  }
  Csg::Op op;
  if (*type == "union") op = Csg::Op::Union;
  else if (*type == "intersection") op = Csg::Op::Intersection;
  else if (*type == "difference") op = Csg::Op::Difference;
  else bad(fmt::format("unknown type \"{}\"", *type));
  const toml::array* of = t["of"].as_array();
  if (!of || of->empty()) bad(fmt::format("{} needs a non-empty 'of' array of shapes", *type));
  std::vector<std::unique_ptr<Shape>> parts;
  for (const auto& e : *of) {
    const toml::table* et = e.as_table();
    if (!et) bad("'of' elements must be shape tables");
    parts.push_back(makeShape(*et, dim));
  }
  return std::make_unique<Csg>(op, std::move(parts));
}

std::unique_ptr<Shape> makeShape(const io::Deck& deck, const std::string& path) {
  return makeShape(deck.table(path), deck.dim());
}

}  // namespace cesf::setup
