/// \file ShapeFraction.cpp
/// \brief Shape::fractionEstimate and Shape::exactFraction: cell volume fractions from
/// the shapes' exact descriptions (ShapeProgram.hpp), following the algorithm in the
/// comment of Shape.hpp. This file holds the per-cell classification, the
/// inclusion–exclusion expansion, the leaf rules and the refinement of the cells that
/// two curved surfaces cut.
///
/// Error bound of a tangent-plane leaf (step 4 of Shape.hpp). Let the leaf have centre
/// x_c and half-diagonal rho, and let a round primitive of radius R (ball centre c, or
/// cylinder axis through c) cut it, so that |phi(x_c)| <= rho for its signed distance
/// phi. Put n the unit vector from c (from the axis, perpendicular to it) towards x_c and
/// psi(x) = n·(x - c) - R, the signed distance to the tangent plane at the surface point
/// closest to x_c. Write x - c = a n + w + (axial part, cylinder only) with w ⊥ n; then
/// phi(x) - psi(x) = |a n + w| - a = |w|^2 / (|a n + w| + a) >= 0, so the region is inside
/// its tangent half-space, and they differ on {psi <= 0 < phi}. There |a n + w| > R, and
/// since x_c - c is parallel to n, |w| <= |x - x_c| <= rho, while a >= |x_c - c| - rho >=
/// R - 2 rho > 0 for rho < R/2. Hence phi - psi < rho^2 / (2 (R - rho)) =: gamma, and the
/// region where the leaf's indicator changes lies in the slab {-gamma < psi <= 0} ∩ leaf,
/// whose volume (computed exactly with interface::volumeFraction) bounds the volume
/// error. For any Boolean combination the indicator can only change where one of the
/// replaced primitives changes, so the bounds of the replaced primitives add up. The
/// same argument holds in the plane z = 0 of 1D/2D decks (x and x_c lie in it).

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <vector>

#include "core/Error.hpp"
#include "interface/PlaneCell.hpp"
#include "setup/ConvexPolytope.hpp"
#include "setup/CurvedVolume.hpp"
#include "setup/Shape.hpp"
#include "setup/ShapeProgram.hpp"

namespace cesf::setup {

namespace {

using detail::ProgramNode;
using detail::ProgramPlane;
using detail::ProgramRound;
using detail::ShapeProgram;
using Kind = ProgramNode::Kind;

/// Classes of a node for a cell.
enum : unsigned char { kIn = 0, kOut = 1, kCut = 2 };

/// Most inclusion–exclusion terms per cell before the cell is split instead.
constexpr std::size_t kMaxTerms = 256;

double dot3(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// A cell: centre and half-widths.
template <int D>
struct Cell {
  PVec<D> c{}, h{};
  double volume() const {
    double v = 1;
    for (int i = 0; i < D; ++i) v *= 2 * h[i];
    return v;
  }
  double halfDiagonal() const {
    double s = 0;
    for (int i = 0; i < D; ++i) s += h[i] * h[i];
    return std::sqrt(s);
  }
  /// The centre as a physical point (unused coordinates 0).
  Point point() const {
    Point x{0.0, 0.0, 0.0};
    for (int i = 0; i < D; ++i) x[i] = c[i];
    return x;
  }
};

/// A round primitive restricted to D dimensions: curved, or (1D: an interval; 2D: a
/// cylinder whose axis lies in the plane, a strip) the intersection of two planes, or
/// nothing, or everything.
template <int D>
struct RoundView {
  enum Kind { Curved, Planes, Nothing, Everything } kind = Curved;
  std::array<PVec<D>, 2> n{};   ///< the planes n·x <= d (kind Planes)
  std::array<double, 2> d{};
};

/// Distance from the axis of a cylinder, as the vector P(x - c) with P = I - a a^T.
Point offAxis(const ProgramRound& r, const Point& x) {
  const Point v{x[0] - r.c[0], x[1] - r.c[1], x[2] - r.c[2]};
  const double t = dot3(v, r.axis);
  return {v[0] - t * r.axis[0], v[1] - t * r.axis[1], v[2] - t * r.axis[2]};
}

template <int D>
RoundView<D> viewOf(const ProgramRound& r) {
  RoundView<D> v;
  if constexpr (D == 3) {
    return v;
  } else if constexpr (D == 1) {
    // The line y = z = 0 meets the region in an interval [x1, x2] (or nothing/everything).
    double x1 = 0, x2 = 0;
    if (!r.cylinder) {
      const double w2 = r.r * r.r - r.c[1] * r.c[1] - r.c[2] * r.c[2];
      if (!(w2 > 0)) {
        v.kind = RoundView<D>::Nothing;
        return v;
      }
      const double w = std::sqrt(w2);
      x1 = r.c[0] - w;
      x2 = r.c[0] + w;
    } else {
      // |P(x e0 - c)|^2 - R^2 = alpha x^2 + beta x + gamma.
      const Point pc = offAxis(r, {0.0, 0.0, 0.0});  // = -P c
      const double alpha = 1 - r.axis[0] * r.axis[0];
      const Point pe{1 - r.axis[0] * r.axis[0], -r.axis[0] * r.axis[1], -r.axis[0] * r.axis[2]};  // P e0
      const double beta = 2 * dot3(pe, pc);
      const double len = std::sqrt(dot3(pc, pc));
      const double gamma = (len - r.r) * (len + r.r);
      if (!(alpha > 1e-14)) {
        v.kind = gamma <= 0 ? RoundView<D>::Everything : RoundView<D>::Nothing;
        return v;
      }
      const double disc = beta * beta - 4 * alpha * gamma;
      if (!(disc > 0)) {
        v.kind = RoundView<D>::Nothing;
        return v;
      }
      const double q = -0.5 * (beta + std::copysign(std::sqrt(disc), beta));
      const double ra = q / alpha, rb = gamma / q;
      x1 = std::min(ra, rb);
      x2 = std::max(ra, rb);
    }
    v.kind = RoundView<D>::Planes;
    v.n = {PVec<1>{1.0}, PVec<1>{-1.0}};
    v.d = {x2, -x1};
    return v;
  } else {
    if (!r.cylinder) {
      if (!(r.r * r.r - r.c[2] * r.c[2] > 0)) v.kind = RoundView<D>::Nothing;
      return v;
    }
    if (r.axis[2] != 0) return v;  // an ellipse (curved)
    // Axis in the plane: the strip |u·(x - c)| <= sqrt(R^2 - c_z^2), u ⊥ axis.
    const double w2 = r.r * r.r - r.c[2] * r.c[2];
    if (!(w2 > 0)) {
      v.kind = RoundView<D>::Nothing;
      return v;
    }
    const double l = std::hypot(r.axis[0], r.axis[1]);
    const PVec<2> u{-r.axis[1] / l, r.axis[0] / l};
    const double s = u[0] * r.c[0] + u[1] * r.c[1], w = std::sqrt(w2);
    v.kind = RoundView<D>::Planes;
    v.n = {u, PVec<2>{-u[0], -u[1]}};
    v.d = {s + w, -(s - w)};
    return v;
  }
}

/// The extreme classes of a linear function s + sum n_i y_i over |y_i| <= h_i.
inline unsigned char classOfRange(double s, double r) {
  if (s + r <= 0) return kIn;
  if (s - r >= 0) return kOut;
  return kCut;
}

/// One inclusion–exclusion term: coef × volume(cell ∩ planes [∩ curved round]).
struct Term {
  int coef = 1;
  int round = -1;         ///< a curved round leaf, or -1
  std::vector<int> ids;   ///< plane ids, sorted
};
using Terms = std::vector<Term>;

/// Sorts, merges equal terms, drops zero coefficients.
void normalize(Terms& t) {
  for (auto& x : t) {
    std::sort(x.ids.begin(), x.ids.end());
    x.ids.erase(std::unique(x.ids.begin(), x.ids.end()), x.ids.end());
  }
  std::sort(t.begin(), t.end(), [](const Term& a, const Term& b) {
    return a.round != b.round ? a.round < b.round : a.ids < b.ids;
  });
  Terms out;
  for (auto& x : t) {
    if (!out.empty() && out.back().round == x.round && out.back().ids == x.ids) out.back().coef += x.coef;
    else out.push_back(std::move(x));
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const Term& x) { return x.coef == 0; }), out.end());
  t.swap(out);
}

/// The product of two expansions (intersection of their regions).
Terms product(const Terms& a, const Terms& b) {
  Terms r;
  r.reserve(a.size() * b.size());
  for (const Term& x : a)
    for (const Term& y : b) {
      CESF_REQUIRE(x.round < 0 || y.round < 0 || x.round == y.round,
                   "fraction expansion: two curved leaves in one exact term");
      Term t{x.coef * y.coef, x.round >= 0 ? x.round : y.round, x.ids};
      t.ids.insert(t.ids.end(), y.ids.begin(), y.ids.end());
      r.push_back(std::move(t));
    }
  return r;
}

/// a + s b.
void addScaled(Terms& a, const Terms& b, int s) {
  for (const Term& y : b) {
    a.push_back(y);
    a.back().coef *= s;
  }
}

/// The cell-fraction evaluator for one shape program in D dimensions.
template <int D>
class Evaluator {
 public:
  Evaluator(const ShapeProgram& p, const FractionOptions& o) : p_(p), opt_(o) {
    for (const auto& r : p_.rounds) views_.push_back(viewOf<D>(r));
    np_ = static_cast<int>(p_.planes.size());
    nr_ = static_cast<int>(p_.rounds.size());
    tangent_.resize(nr_);
  }

  /// Steps 1–4 of Shape.hpp for one cell.
  FractionEstimate run(const Cell<D>& root);

 private:
  /// Result of one leaf: final (exact or quadrature) or pending (tangent planes, or an
  /// expansion too large), with its bound.
  struct Leaf {
    double value = 0, bound = 0, estimate = 0;
    bool pending = false;
  };
  struct Item {
    double bound, value;
    Cell<D> cell;
    std::vector<unsigned char> cls;
    bool operator<(const Item& o) const { return bound < o.bound; }
  };

  unsigned char classifyPlane(const PVec<D>& n, double d, const Cell<D>& q) const {
    double s = -d, r = 0;
    for (int i = 0; i < D; ++i) {
      s += n[i] * q.c[i];
      r += std::fabs(n[i]) * q.h[i];
    }
    return classOfRange(s, r);
  }
  unsigned char classifyPlane(const ProgramPlane& pl, const Cell<D>& q) const {
    PVec<D> n;
    for (int i = 0; i < D; ++i) n[i] = pl.n[i];
    return classifyPlane(n, pl.d, q);
  }
  unsigned char classifyRound(int ri, const Cell<D>& q) const;
  unsigned char classifyLeaf(const ProgramNode& nd, const Cell<D>& q) const {
    return nd.kind == Kind::Plane ? classifyPlane(p_.planes[nd.index], q) : classifyRound(nd.index, q);
  }
  /// Classifies every node; where `parent` is given, leaves that were not cut keep its class.
  void classify(const Cell<D>& q, const std::vector<unsigned char>* parent, std::vector<unsigned char>& cls) const;

  Leaf evaluate(const Cell<D>& q, const std::vector<unsigned char>& cls, double rootVolume, double tau);
  bool tangentPlane(int ri, const Cell<D>& q, double& bound);
  Terms expand(int node, const std::vector<unsigned char>& cls, bool exactCurved, bool& overflow) const;
  /// The plane with id `id` in the cell's local coordinates (origin at its centre).
  void localPlane(int id, const Cell<D>& q, PVec<D>& n, double& d) const;
  double termVolume(const Term& t, const Cell<D>& q, double tol, double& estimate);

  const ShapeProgram& p_;
  const FractionOptions& opt_;
  std::vector<RoundView<D>> views_;
  int np_ = 0, nr_ = 0;
  std::vector<std::pair<PVec<D>, double>> tangent_;  // per round: tangent plane (global)
  ConvexPolytope<D> poly_;
  std::vector<int> active_, stack_;
};

template <int D>
unsigned char Evaluator<D>::classifyRound(int ri, const Cell<D>& q) const {
  const RoundView<D>& v = views_[ri];
  switch (v.kind) {
    case RoundView<D>::Nothing: return kOut;
    case RoundView<D>::Everything: return kIn;
    case RoundView<D>::Planes: {
      const unsigned char a = classifyPlane(v.n[0], v.d[0], q), b = classifyPlane(v.n[1], v.d[1], q);
      if (a == kOut || b == kOut) return kOut;
      return a == kIn && b == kIn ? kIn : kCut;
    }
    case RoundView<D>::Curved: break;
  }
  const ProgramRound& r = p_.rounds[ri];
  if (!r.cylinder) {
    // Exact: the nearest and the farthest point of the cell from the centre.
    double near2 = 0, far2 = 0;
    for (int i = 0; i < 3; ++i) {
      if (i < D) {
        const double t = std::fabs(q.c[i] - r.c[i]);
        const double n = std::max(t - q.h[i], 0.0), f = t + q.h[i];
        near2 += n * n;
        far2 += f * f;
      } else {
        near2 += r.c[i] * r.c[i];
        far2 += r.c[i] * r.c[i];
      }
    }
    const double r2 = r.r * r.r;
    if (near2 >= r2) return kOut;
    if (far2 <= r2) return kIn;
    return kCut;
  }
  const Point w = offAxis(r, q.point());
  const double phi = std::sqrt(dot3(w, w)) - r.r, rho = q.halfDiagonal();
  if (phi >= rho) return kOut;
  if (phi <= -rho) return kIn;
  return kCut;
}

template <int D>
void Evaluator<D>::classify(const Cell<D>& q, const std::vector<unsigned char>* parent,
                            std::vector<unsigned char>& cls) const {
  const int nn = static_cast<int>(p_.nodes.size());
  cls.resize(nn);
  for (int i = 0; i < nn; ++i) {
    const ProgramNode& nd = p_.nodes[i];
    if (nd.kind == Kind::Plane || nd.kind == Kind::Round) {
      cls[i] = parent && (*parent)[i] != kCut ? (*parent)[i] : classifyLeaf(nd, q);
      continue;
    }
    const int* k = p_.kids.data() + nd.index;
    unsigned char c = kCut;
    if (nd.kind == Kind::Intersection) {
      bool allIn = true, anyOut = false;
      for (int j = 0; j < nd.count; ++j) {
        allIn &= cls[k[j]] == kIn;
        anyOut |= cls[k[j]] == kOut;
      }
      c = anyOut ? kOut : (allIn ? kIn : kCut);
    } else if (nd.kind == Kind::Union) {
      bool allOut = true, anyIn = false;
      for (int j = 0; j < nd.count; ++j) {
        allOut &= cls[k[j]] == kOut;
        anyIn |= cls[k[j]] == kIn;
      }
      c = anyIn ? kIn : (allOut ? kOut : kCut);
    } else {  // Difference: first minus the rest
      bool restAllOut = true, restAnyIn = false;
      for (int j = 1; j < nd.count; ++j) {
        restAllOut &= cls[k[j]] == kOut;
        restAnyIn |= cls[k[j]] == kIn;
      }
      const unsigned char f = cls[k[0]];
      c = (f == kOut || restAnyIn) ? kOut : (f == kIn && restAllOut ? kIn : kCut);
    }
    cls[i] = c;
  }
}

template <int D>
void Evaluator<D>::localPlane(int id, const Cell<D>& q, PVec<D>& n, double& d) const {
  if (id < np_) {
    const ProgramPlane& pl = p_.planes[id];
    for (int i = 0; i < D; ++i) n[i] = pl.n[i];
    d = pl.d;
  } else if (id < np_ + 2 * nr_) {
    const RoundView<D>& v = views_[(id - np_) / 2];
    n = v.n[(id - np_) % 2];
    d = v.d[(id - np_) % 2];
  } else {
    n = tangent_[id - np_ - 2 * nr_].first;
    d = tangent_[id - np_ - 2 * nr_].second;
  }
  for (int i = 0; i < D; ++i) d -= n[i] * q.c[i];
}

template <int D>
Terms Evaluator<D>::expand(int node, const std::vector<unsigned char>& cls, bool exactCurved, bool& overflow) const {
  if (overflow) return {};
  if (cls[node] == kIn) return {Term{}};
  if (cls[node] == kOut) return {};
  const ProgramNode& nd = p_.nodes[node];
  Terms acc;
  switch (nd.kind) {
    case Kind::Plane: return {Term{1, -1, {nd.index}}};
    case Kind::Round: {
      const int ri = nd.index;
      if (views_[ri].kind == RoundView<D>::Planes) return {Term{1, -1, {np_ + 2 * ri, np_ + 2 * ri + 1}}};
      if (exactCurved) return {Term{1, ri, {}}};
      return {Term{1, -1, {np_ + 2 * nr_ + ri}}};
    }
    case Kind::Intersection: {
      acc = {Term{}};
      for (int j = 0; j < nd.count; ++j) {
        const int k = p_.kids[nd.index + j];
        if (cls[k] == kIn) continue;
        acc = product(acc, expand(k, cls, exactCurved, overflow));
        normalize(acc);
        if (acc.size() > kMaxTerms) overflow = true;
      }
      break;
    }
    case Kind::Union: {
      for (int j = 0; j < nd.count; ++j) {
        const int k = p_.kids[nd.index + j];
        if (cls[k] == kOut) continue;
        const Terms e = expand(k, cls, exactCurved, overflow);
        const Terms both = product(acc, e);
        addScaled(acc, e, 1);
        addScaled(acc, both, -1);  // 1_{A∪B} = 1_A + 1_B - 1_A 1_B
        normalize(acc);
        if (acc.size() > kMaxTerms) overflow = true;
      }
      break;
    }
    case Kind::Difference: {
      acc = expand(p_.kids[nd.index], cls, exactCurved, overflow);
      for (int j = 1; j < nd.count; ++j) {
        const int k = p_.kids[nd.index + j];
        if (cls[k] == kOut) continue;
        addScaled(acc, product(acc, expand(k, cls, exactCurved, overflow)), -1);  // 1_{A∖B} = 1_A - 1_A 1_B
        normalize(acc);
        if (acc.size() > kMaxTerms) overflow = true;
      }
      break;
    }
  }
  return overflow ? Terms{} : acc;
}

template <int D>
double Evaluator<D>::termVolume(const Term& t, const Cell<D>& q, double tol, double& estimate) {
  PVec<D> lo, hi;
  for (int i = 0; i < D; ++i) {
    lo[i] = -q.h[i];
    hi[i] = q.h[i];
  }
  poly_.assignBox(lo, hi);
  for (int id : t.ids) {
    PVec<D> n;
    double d;
    localPlane(id, q, n, d);
    poly_.clip(n, d);
    if (poly_.empty()) return 0;
  }
  if (t.round < 0) return poly_.volume();
  const ProgramRound& r = p_.rounds[t.round];
  const Point xc = q.point();
  if constexpr (D == 2) {
    // The conic in local coordinates y = x - x_c (z = 0).
    Conic2 k;
    Point v;
    if (!r.cylinder) {
      v = {xc[0] - r.c[0], xc[1] - r.c[1], xc[2] - r.c[2]};
      k.a00 = k.a11 = 1;
    } else {
      v = offAxis(r, xc);
      k.a00 = 1 - r.axis[0] * r.axis[0];
      k.a11 = 1 - r.axis[1] * r.axis[1];
      k.a01 = -r.axis[0] * r.axis[1];
    }
    const double len = std::sqrt(dot3(v, v));
    k.b0 = 2 * v[0];
    k.b1 = 2 * v[1];
    k.c = (len - r.r) * (len + r.r);
    return conicPolygonArea(poly_, k);
  } else if constexpr (D == 3) {
    Round3 b{r.cylinder, {r.c[0] - xc[0], r.c[1] - xc[1], r.c[2] - xc[2]}, {r.axis[0], r.axis[1], r.axis[2]}, r.r};
    const VolumeEstimate e = roundPolyhedronVolume(poly_, b, tol);
    estimate += e.error;
    return e.volume;
  } else {
    CESF_REQUIRE(false, "fraction: no curved leaves in 1D");
    return 0;
  }
}

template <int D>
bool Evaluator<D>::tangentPlane(int ri, const Cell<D>& q, double& bound) {
  const ProgramRound& r = p_.rounds[ri];
  const Point xc = q.point();
  const Point v = r.cylinder ? offAxis(r, xc) : Point{xc[0] - r.c[0], xc[1] - r.c[1], xc[2] - r.c[2]};
  const double len = std::sqrt(dot3(v, v));
  const double vol = q.volume();
  bound = vol;
  if (!(len > 0)) {
    tangent_[ri] = {PVec<D>{}, 1.0};  // no tangent plane: keep everything, bound = volume
    return false;
  }
  const Point n{v[0] / len, v[1] / len, v[2] / len};
  PVec<D> nd;
  for (int i = 0; i < D; ++i) nd[i] = n[i];
  const double d = dot3(n, r.c) + r.r;
  tangent_[ri] = {nd, d};
  const double rho = q.halfDiagonal();
  if (!(rho < 0.5 * r.r)) return true;
  // Slab {d - gamma < n·x <= d} within the cell (see the file comment).
  const double gamma = rho * rho / (2 * (r.r - rho));
  PVec<D> size;
  double alpha = d;
  for (int i = 0; i < D; ++i) {
    size[i] = 2 * q.h[i];
    alpha -= nd[i] * (q.c[i] - q.h[i]);
  }
  const double slab = interface::volumeFraction<D>(nd, alpha, size) - interface::volumeFraction<D>(nd, alpha - gamma, size);
  bound = std::min(vol, std::max(0.0, slab) * vol);
  return true;
}

template <int D>
typename Evaluator<D>::Leaf Evaluator<D>::evaluate(const Cell<D>& q, const std::vector<unsigned char>& cls,
                                                   double rootVolume, double tau) {
  Leaf res;
  const int root = p_.root();
  const double vol = q.volume();
  if (cls[root] == kIn) {
    res.value = vol;
    return res;
  }
  if (cls[root] == kOut) return res;
  // Step 1. The curved leaves that cut the cell (reached through cut operations).
  active_.clear();
  stack_.assign(1, root);
  while (!stack_.empty()) {
    const int i = stack_.back();
    stack_.pop_back();
    const ProgramNode& nd = p_.nodes[i];
    if (nd.kind == Kind::Round) {
      if (views_[nd.index].kind == RoundView<D>::Curved) active_.push_back(nd.index);
    } else if (nd.kind != Kind::Plane) {
      for (int j = 0; j < nd.count; ++j) {
        const int k = p_.kids[nd.index + j];
        if (cls[k] == kCut) stack_.push_back(k);
      }
    }
  }
  const bool exactCurved = active_.size() <= 1 && !opt_.tangentPlanesOnly;
  // Step 2. Tangent planes where needed (step 4 of Shape.hpp).
  if (!exactCurved && !active_.empty()) {
    res.pending = true;
    res.bound = 0;
    for (int ri : active_) {
      double b = 0;
      tangentPlane(ri, q, b);
      res.bound += b;
    }
    res.bound = std::min(res.bound, vol);
  }
  // Step 3. Inclusion–exclusion and the volumes of the terms.
  bool overflow = false;
  const Terms terms = expand(root, cls, exactCurved, overflow);
  if (overflow) {
    res.pending = true;
    res.bound = vol;
    res.value = 0.5 * vol;
    return res;
  }
  int curvedWeight = 0;
  for (const Term& t : terms)
    if (t.round >= 0) curvedWeight += std::abs(t.coef);
  const double tolTerm = curvedWeight > 0 ? 0.5 * tau * (vol / rootVolume) / curvedWeight : 0.0;
  double v = 0;
  for (const Term& t : terms) v += t.coef * termVolume(t, q, tolTerm, res.estimate);
  res.value = std::clamp(v, 0.0, vol);
  return res;
}

template <int D>
FractionEstimate Evaluator<D>::run(const Cell<D>& root) {
  const double V = root.volume();
  if (!(V > 0)) return {};
  const double tau = std::max(opt_.tolerance, 0.0) * V;
  std::vector<unsigned char> cls;
  classify(root, nullptr, cls);
  if (cls[p_.root()] == kIn) return {1.0, 0.0};
  if (cls[p_.root()] == kOut) return {0.0, 0.0};
  double done = 0, estimate = 0, pendingBound = 0;
  std::priority_queue<Item> queue;
  auto handle = [&](const Cell<D>& q, std::vector<unsigned char>&& c) {
    const Leaf l = evaluate(q, c, V, tau);
    if (!l.pending) {
      done += l.value;
      estimate += l.estimate;
      return;
    }
    estimate += l.estimate;
    pendingBound += l.bound;
    queue.push({l.bound, l.value, q, std::move(c)});
  };
  handle(root, std::move(cls));
  // Step 4 of Shape.hpp: split the leaf with the largest bound until the bounds fit.
  int splits = 0;
  while (!queue.empty() && pendingBound > 0.5 * tau && splits < opt_.maxSplits) {
    Item it = queue.top();
    queue.pop();
    pendingBound -= it.bound;
    ++splits;
    for (int k = 0; k < (1 << D); ++k) {
      Cell<D> child;
      for (int i = 0; i < D; ++i) {
        child.h[i] = 0.5 * it.cell.h[i];
        child.c[i] = it.cell.c[i] + ((k >> i) & 1 ? child.h[i] : -child.h[i]);
      }
      std::vector<unsigned char> cc;
      classify(child, &it.cls, cc);
      handle(child, std::move(cc));
    }
  }
  double pendingValue = 0;
  pendingBound = 0;
  while (!queue.empty()) {
    pendingValue += queue.top().value;
    pendingBound += queue.top().bound;
    queue.pop();
  }
  return {std::clamp((done + pendingValue) / V, 0.0, 1.0), (pendingBound + estimate) / V};
}

template <int D>
FractionEstimate runDim(const ShapeProgram& p, const Point& lo, const Point& hi, const FractionOptions& opt) {
  Cell<D> c;
  for (int i = 0; i < D; ++i) {
    c.c[i] = 0.5 * (lo[i] + hi[i]);
    c.h[i] = 0.5 * (hi[i] - lo[i]);
  }
  Evaluator<D> e(p, opt);
  return e.run(c);
}

}  // namespace

FractionEstimate Shape::fractionEstimate(const Point& lo, const Point& hi, int dim, const FractionOptions& opt) const {
  CESF_REQUIRE(dim >= 1 && dim <= 3, "fractionEstimate: dim must be 1, 2 or 3");
  const ShapeProgram& p = program();
  if (dim == 1) return runDim<1>(p, lo, hi, opt);
  if (dim == 2) return runDim<2>(p, lo, hi, opt);
  return runDim<3>(p, lo, hi, opt);
}

double Shape::exactFraction(const Point& lo, const Point& hi, int dim, double tol) const {
  FractionOptions opt;
  opt.tolerance = tol;
  return fractionEstimate(lo, hi, dim, opt).fraction;
}

}  // namespace cesf::setup
