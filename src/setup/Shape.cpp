/// \file Shape.cpp
/// \brief Shape primitives, CSG, their exact descriptions (ShapeProgram), sampled cell
/// fractions and construction from deck tables. The exact fractions are in
/// ShapeFraction.cpp.

#include "setup/Shape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "io/Deck.hpp"
#include "setup/ShapeProgram.hpp"

namespace cesf::setup {

namespace {

double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Point& a) { return std::sqrt(dot(a, a)); }

/// Half-extent used for the unused directions of 1D/2D boxes: unbounded in practice.
constexpr double kUnbounded = 1e300;
/// Box faces at or beyond this coordinate are left out of the exact description.
constexpr double kUnboundedFace = 1e299;

}  // namespace

// --- ShapeProgram ------------------------------------------------------------------

namespace detail {

ShapeProgram ShapeProgram::plane(const Point& n, double d) {
  const double len = norm(n);
  CESF_REQUIRE(len > 0.0, "ShapeProgram: a plane needs a non-zero normal");
  ShapeProgram p;
  p.planes.push_back({{n[0] / len, n[1] / len, n[2] / len}, d / len});
  p.nodes.push_back({ProgramNode::Kind::Plane, 0, 0});
  return p;
}

ShapeProgram ShapeProgram::round(const ProgramRound& r) {
  ShapeProgram p;
  p.rounds.push_back(r);
  p.nodes.push_back({ProgramNode::Kind::Round, 0, 0});
  return p;
}

ShapeProgram ShapeProgram::intersectionOfPlanes(const std::vector<ProgramPlane>& planes) {
  std::vector<ShapeProgram> leaves;
  for (const auto& q : planes) leaves.push_back(plane(q.n, q.d));
  std::vector<const ShapeProgram*> ptr;
  for (const auto& l : leaves) ptr.push_back(&l);
  return combine(ProgramNode::Kind::Intersection, ptr);
}

ShapeProgram ShapeProgram::combine(ProgramNode::Kind op, const std::vector<const ShapeProgram*>& parts) {
  ShapeProgram p;
  std::vector<int> roots;
  for (const ShapeProgram* q : parts) {
    const int nodeBase = static_cast<int>(p.nodes.size()), kidBase = static_cast<int>(p.kids.size());
    const int planeBase = static_cast<int>(p.planes.size()), roundBase = static_cast<int>(p.rounds.size());
    for (ProgramNode n : q->nodes) {
      if (n.kind == ProgramNode::Kind::Plane) n.index += planeBase;
      else if (n.kind == ProgramNode::Kind::Round) n.index += roundBase;
      else n.index += kidBase;
      p.nodes.push_back(n);
    }
    for (int k : q->kids) p.kids.push_back(k + nodeBase);
    p.planes.insert(p.planes.end(), q->planes.begin(), q->planes.end());
    p.rounds.insert(p.rounds.end(), q->rounds.begin(), q->rounds.end());
    roots.push_back(nodeBase + q->root());
  }
  const int first = static_cast<int>(p.kids.size());
  p.kids.insert(p.kids.end(), roots.begin(), roots.end());
  p.nodes.push_back({op, first, static_cast<int>(roots.size())});
  return p;
}

}  // namespace detail

// --- Shape ------------------------------------------------------------------------

Shape::~Shape() = default;

const detail::ShapeProgram& Shape::program() const {
  CESF_REQUIRE(program_ != nullptr, "Shape: this shape has no exact description");
  return *program_;
}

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
  program_ = std::make_shared<detail::ShapeProgram>(detail::ShapeProgram::plane(normal, offset));
}

bool HalfSpace::inside(const Point& x) const { return dot(n_, x) <= d_; }
double HalfSpace::signedDistance(const Point& x) const { return dot(n_, x) - d_; }

// --- BoxShape ------------------------------------------------------------------

BoxShape::BoxShape(const Point& lo, const Point& hi) {
  std::vector<detail::ProgramPlane> faces;
  for (int d = 0; d < 3; ++d) {
    c_[d] = 0.5 * lo[d] + 0.5 * hi[d];
    h_[d] = 0.5 * hi[d] - 0.5 * lo[d];
    Point e{0.0, 0.0, 0.0};
    e[d] = 1.0;
    if (std::fabs(hi[d]) < kUnboundedFace) faces.push_back({e, hi[d]});
    e[d] = -1.0;
    if (std::fabs(lo[d]) < kUnboundedFace) faces.push_back({e, -lo[d]});
  }
  program_ = std::make_shared<detail::ShapeProgram>(detail::ShapeProgram::intersectionOfPlanes(faces));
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

// --- ConvexPolyhedron ----------------------------------------------------------------

ConvexPolyhedron::ConvexPolyhedron(const std::vector<Plane>& faces) {
  CESF_REQUIRE(!faces.empty(), "ConvexPolyhedron: needs at least one face");
  std::vector<detail::ProgramPlane> planes;
  for (const Plane& f : faces) {
    const double len = norm(f.normal);
    CESF_REQUIRE(len > 0.0, "ConvexPolyhedron: a face normal must be non-zero");
    f_.push_back({{f.normal[0] / len, f.normal[1] / len, f.normal[2] / len}, f.offset / len});
    planes.push_back({f_.back().normal, f_.back().offset});
  }
  program_ = std::make_shared<detail::ShapeProgram>(detail::ShapeProgram::intersectionOfPlanes(planes));
}

bool ConvexPolyhedron::inside(const Point& x) const {
  return std::all_of(f_.begin(), f_.end(), [&](const Plane& f) { return dot(f.normal, x) <= f.offset; });
}

double ConvexPolyhedron::signedDistance(const Point& x) const {
  double r = -std::numeric_limits<double>::infinity();
  for (const Plane& f : f_) r = std::max(r, dot(f.normal, x) - f.offset);
  return r;
}

std::unique_ptr<ConvexPolyhedron> makeOrientedBox(const Point& centre, const std::array<Point, 3>& axes,
                                                  const Point& half) {
  std::vector<Plane> faces;
  for (int i = 0; i < 3; ++i) {
    const double len = norm(axes[i]);
    CESF_REQUIRE(len > 0.0, "makeOrientedBox: an axis must be non-zero");
    const Point a{axes[i][0] / len, axes[i][1] / len, axes[i][2] / len};
    const double c = dot(a, centre);
    faces.push_back({a, c + half[i]});
    faces.push_back({{-a[0], -a[1], -a[2]}, -(c - half[i])});
  }
  return std::make_unique<ConvexPolyhedron>(faces);
}

// --- Sphere ----------------------------------------------------------------------

Sphere::Sphere(const Point& center, double radius) : c_(center), r_(radius) {
  CESF_REQUIRE(radius > 0.0, "Sphere: the radius must be positive");
  program_ = std::make_shared<detail::ShapeProgram>(
      detail::ShapeProgram::round({false, center, {0.0, 0.0, 1.0}, radius}));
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
  // The infinite cylinder cut by its end planes -a·x <= -a·b and a·x <= a·b + l.
  const detail::ShapeProgram tube = detail::ShapeProgram::round({true, b_, a_, r_});
  const double ab = dot(a_, b_);
  const detail::ShapeProgram ends =
      detail::ShapeProgram::intersectionOfPlanes({{{-a_[0], -a_[1], -a_[2]}, -ab}, {a_, ab + l_}});
  program_ = std::make_shared<detail::ShapeProgram>(
      detail::ShapeProgram::combine(detail::ProgramNode::Kind::Intersection, {&tube, &ends}));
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
  std::vector<const detail::ShapeProgram*> progs;
  for (const auto& p : parts_) progs.push_back(&p->program());
  const auto kind = op == Op::Union          ? detail::ProgramNode::Kind::Union
                    : op == Op::Intersection ? detail::ProgramNode::Kind::Intersection
                                             : detail::ProgramNode::Kind::Difference;
  program_ = std::make_shared<detail::ShapeProgram>(detail::ShapeProgram::combine(kind, progs));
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
