#pragma once
/// \file ConvexPolytope.hpp
/// \brief A small convex-polytope clipper in D = 1, 2, 3 dimensions: an axis-aligned box
/// (an interval, a rectangle, a cuboid) clipped successively by half-spaces n·x <= d,
/// with the volume (length, area) and the centroid of the result. It gives the exact
/// volume of a cell inside a polyhedral shape (setup/Shape.hpp).
///
/// Representation: in 1D the two end points; in 2D the vertex loop of the polygon; in
/// 3D the vertex loop of every face (vertices are stored per face, so a vertex shared by
/// several faces is stored several times, always with bitwise identical coordinates).
///
/// Robustness. The signed distance s = n·v - d of every vertex is classified as *in*
/// (s < -eps), *on* (|s| <= eps) or *out* (s > eps), with eps = 64 ulp × the size of
/// the starting box × |n|. Vertices on the plane are kept and are not duplicated by cut
/// points; a new vertex is only ever made on an edge from an *in* to an *out* vertex, at
/// s_in / (s_in - s_out) in (0, 1), computed from the in end so that the two faces that
/// share the edge make the same point. A plane that leaves no vertex out changes
/// nothing (this covers a plane through a vertex, an edge or a face that does not cut
/// the polytope); one that leaves no vertex in empties it (the intersection has zero
/// volume). In 3D the new face (the cap) is the convex hull, in the cutting plane, of
/// the on-plane and cut points, so its vertex order never depends on the topology of
/// the faces. Snapping a vertex to the plane moves the boundary by at most eps: the
/// volume is exact up to a relative error of a few hundred ulps.
///
/// Volume: 2D by the shoelace formula, 3D as the sum over faces of the fan of
/// tetrahedra from the vertex mean (an interior point of a convex polytope), each
/// face's contribution taken in absolute value, so the faces need no common
/// orientation. Use coordinates local to the box (e.g. centred on it) for the best
/// round-off.

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace cesf::setup {

/// A point or vector in D dimensions.
template <int D>
using PVec = std::array<double, D>;

/// Volume (length in 1D, area in 2D) and centroid of a polytope.
template <int D>
struct PolytopeMoments {
  double volume = 0;   ///< non-negative
  PVec<D> centroid{};  ///< the centroid; the starting box's centre when the volume is 0
};

/// A convex polytope in D dimensions (1 <= D <= 3), made from a box and clipped by
/// half-spaces. Default-constructed it is empty.
template <int D>
class ConvexPolytope {
  static_assert(D >= 1 && D <= 3, "ConvexPolytope: D must be 1, 2 or 3");

 public:
  /// The empty polytope.
  ConvexPolytope() = default;

  /// The box [lo, hi] (empty when hi_i <= lo_i in some direction).
  static ConvexPolytope box(const PVec<D>& lo, const PVec<D>& hi) {
    ConvexPolytope p;
    p.assignBox(lo, hi);
    return p;
  }

  /// Makes this polytope the box [lo, hi], keeping the allocated storage.
  void assignBox(const PVec<D>& lo, const PVec<D>& hi);

  /// Keeps the part with n·x <= d. A zero n keeps everything when d >= 0 and empties
  /// the polytope otherwise.
  void clip(const PVec<D>& n, double d);

  /// True when nothing (or only a set of zero volume) is left.
  bool empty() const { return empty_; }

  /// The volume (length, area).
  double volume() const { return moments().volume; }

  /// Volume and centroid.
  PolytopeMoments<D> moments() const;

  /// Number of faces in 3D (in 1D and 2D: 1 when not empty, the whole vertex list).
  int faceCount() const {
    if (empty_) return 0;
    if constexpr (D == 3) return static_cast<int>(start_.size()) - 1;
    else return 1;
  }

  /// The vertex loop of face f in 3D; in 2D the polygon (counter-clockwise); in 1D the
  /// two end points.
  std::span<const PVec<D>> face(int f) const {
    if constexpr (D == 3) return {pts_.data() + start_[f], static_cast<std::size_t>(start_[f + 1] - start_[f])};
    else return {pts_.data(), pts_.size()};
  }

 private:
  void setEmpty() {
    empty_ = true;
    pts_.clear();
    start_.assign(1, 0);
  }
  void clip1(const PVec<1>& n, double d, double eps);
  /// Signed distances s_ and classes cls_ (−1 in, 0 on, +1 out) of the vertices against
  /// n·x = d; false when the clip is already decided (nothing out: unchanged; nothing
  /// in: emptied), true when the plane cuts.
  bool classify(const PVec<D>& n, double d, double eps);
  void clip2(const PVec<2>& n, double d, double eps);
  void clip3(const PVec<3>& n, double d, double eps);
  void appendCap(const PVec<3>& n);

  std::vector<PVec<D>> pts_;   // see the file comment
  std::vector<int> start_{0};  // 3D: face f is pts_[start_[f], start_[f+1])
  bool empty_ = true;
  double eps_ = 0;             // 64 ulp × box size; times |n| per clip
  PVec<D> fallback_{};         // the box centre
  // Scratch, kept between clips to avoid reallocation.
  std::vector<double> s_;
  std::vector<signed char> cls_;
  std::vector<PVec<D>> newPts_, cap_;
  std::vector<int> newStart_, order_, hull_;
};

// --- Implementation ------------------------------------------------------------------

namespace detail {

template <int D>
inline double dotD(const PVec<D>& a, const PVec<D>& b) {
  double s = 0;
  for (int i = 0; i < D; ++i) s += a[i] * b[i];
  return s;
}

/// The point on the edge from an in vertex (s_in < 0) to an out vertex (s_out > 0).
template <int D>
inline PVec<D> cutPoint(const PVec<D>& pin, double sin, const PVec<D>& pout, double sout) {
  const double t = sin / (sin - sout);
  PVec<D> x{};
  for (int i = 0; i < D; ++i) x[i] = pin[i] + t * (pout[i] - pin[i]);
  return x;
}

/// Orientation of (a, b, c) in 2D: twice the signed area of the triangle.
inline double cross2(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

}  // namespace detail

template <int D>
void ConvexPolytope<D>::assignBox(const PVec<D>& lo, const PVec<D>& hi) {
  empty_ = false;
  double size = 0;
  for (int i = 0; i < D; ++i) {
    if (!(hi[i] > lo[i])) {
      setEmpty();
      return;
    }
    size = std::max({size, std::fabs(lo[i]), std::fabs(hi[i]), hi[i] - lo[i]});
    fallback_[i] = 0.5 * (lo[i] + hi[i]);
  }
  eps_ = 64 * DBL_EPSILON * size;
  pts_.clear();
  start_.assign(1, 0);
  if constexpr (D == 1) {
    pts_ = {PVec<1>{lo[0]}, PVec<1>{hi[0]}};
  } else if constexpr (D == 2) {
    pts_ = {PVec<2>{lo[0], lo[1]}, PVec<2>{hi[0], lo[1]}, PVec<2>{hi[0], hi[1]}, PVec<2>{lo[0], hi[1]}};
  } else {
    // Corner k has coordinate i at hi when bit i of k is set. Faces as loops of corners.
    auto c = [&](int k) { return PVec<3>{k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]}; };
    constexpr int loops[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                 {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    for (const auto& f : loops) {
      for (int k : f) pts_.push_back(c(k));
      start_.push_back(static_cast<int>(pts_.size()));
    }
  }
}

template <int D>
void ConvexPolytope<D>::clip(const PVec<D>& n, double d) {
  if (empty_) return;
  const double len = std::sqrt(detail::dotD<D>(n, n));
  if (!(len > 0)) {
    if (d < 0) setEmpty();
    return;
  }
  const double eps = eps_ * len;
  if constexpr (D == 1) clip1(n, d, eps);
  else if constexpr (D == 2) clip2(n, d, eps);
  else clip3(n, d, eps);
}

template <int D>
void ConvexPolytope<D>::clip1(const PVec<1>& n, double d, double eps) {
  const double sa = n[0] * pts_[0][0] - d, sb = n[0] * pts_[1][0] - d;
  if (sa <= eps && sb <= eps) return;    // nothing out
  if (sa >= -eps && sb >= -eps) {        // nothing in
    setEmpty();
    return;
  }
  // One end in, the other out: move the out end to the cut point.
  if (sa > eps) pts_[0] = detail::cutPoint<1>(pts_[1], sb, pts_[0], sa);
  else pts_[1] = detail::cutPoint<1>(pts_[0], sa, pts_[1], sb);
}

template <int D>
bool ConvexPolytope<D>::classify(const PVec<D>& n, double d, double eps) {
  const int m = static_cast<int>(pts_.size());
  s_.resize(m);
  cls_.resize(m);
  bool anyIn = false, anyOut = false;
  for (int i = 0; i < m; ++i) {
    s_[i] = detail::dotD<D>(n, pts_[i]) - d;
    cls_[i] = s_[i] > eps ? 1 : (s_[i] < -eps ? -1 : 0);
    anyIn |= cls_[i] < 0;
    anyOut |= cls_[i] > 0;
  }
  if (!anyOut) return false;  // nothing beyond the plane: unchanged
  if (!anyIn) {
    setEmpty();  // nothing strictly inside: empty
    return false;
  }
  return true;
}

template <int D>
void ConvexPolytope<D>::clip2(const PVec<2>& n, double d, double eps) {
  if (!classify(n, d, eps)) return;
  const int m = static_cast<int>(pts_.size());
  // Sutherland–Hodgman on the loop.
  newPts_.clear();
  for (int i = 0; i < m; ++i) {
    const int j = (i + 1) % m;
    if (cls_[i] <= 0) newPts_.push_back(pts_[i]);
    if (cls_[i] < 0 && cls_[j] > 0) newPts_.push_back(detail::cutPoint<2>(pts_[i], s_[i], pts_[j], s_[j]));
    if (cls_[i] > 0 && cls_[j] < 0) newPts_.push_back(detail::cutPoint<2>(pts_[j], s_[j], pts_[i], s_[i]));
  }
  if (newPts_.size() < 3) {
    setEmpty();
    return;
  }
  pts_.swap(newPts_);
}

template <int D>
void ConvexPolytope<D>::clip3(const PVec<3>& n, double d, double eps) {
  if (!classify(n, d, eps)) return;
  const int m = static_cast<int>(pts_.size());
  // Step 1. Clip every face loop (Sutherland–Hodgman); collect the points on the plane.
  newPts_.clear();
  newStart_.assign(1, 0);
  cap_.clear();
  const int nf = static_cast<int>(start_.size()) - 1;
  for (int f = 0; f < nf; ++f) {
    const int b = start_[f], e = start_[f + 1];
    const std::size_t before = newPts_.size();
    for (int i = b; i < e; ++i) {
      const int j = i + 1 < e ? i + 1 : b;
      if (cls_[i] <= 0) {
        newPts_.push_back(pts_[i]);
        if (cls_[i] == 0) cap_.push_back(pts_[i]);
      }
      if (cls_[i] < 0 && cls_[j] > 0) {
        newPts_.push_back(detail::cutPoint<3>(pts_[i], s_[i], pts_[j], s_[j]));
        cap_.push_back(newPts_.back());
      } else if (cls_[i] > 0 && cls_[j] < 0) {
        newPts_.push_back(detail::cutPoint<3>(pts_[j], s_[j], pts_[i], s_[i]));
        cap_.push_back(newPts_.back());
      }
    }
    if (newPts_.size() - before >= 3) newStart_.push_back(static_cast<int>(newPts_.size()));
    else newPts_.resize(before);
  }
  // Step 2. The cap: the convex hull of the on-plane points, in the cutting plane.
  appendCap(n);
  if (newStart_.size() < 2) {
    setEmpty();
    return;
  }
  pts_.swap(newPts_);
  start_.swap(newStart_);
}

template <int D>
void ConvexPolytope<D>::appendCap(const PVec<3>& n) {
  if (cap_.size() < 3) return;
  // Project along the largest normal component; Andrew's monotone chain (drops duplicate
  // and collinear points).
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(n[i]) > std::fabs(n[k])) k = i;
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  const int np = static_cast<int>(cap_.size());
  order_.resize(np);
  for (int i = 0; i < np; ++i) order_[i] = i;
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    return cap_[a][u] < cap_[b][u] || (cap_[a][u] == cap_[b][u] && cap_[a][v] < cap_[b][v]);
  });
  std::vector<int>& hull = hull_;
  hull.clear();
  auto turn = [&](int a, int b, int c) {
    return detail::cross2(cap_[a][u], cap_[a][v], cap_[b][u], cap_[b][v], cap_[c][u], cap_[c][v]);
  };
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t floor = hull.size();
    for (int t = 0; t < np; ++t) {
      const int i = pass == 0 ? order_[t] : order_[np - 1 - t];
      while (hull.size() >= floor + 2 && turn(hull[hull.size() - 2], hull.back(), i) <= 0) hull.pop_back();
      hull.push_back(i);
    }
    hull.pop_back();  // the last point starts the other chain
  }
  if (hull.size() >= 3) {
    for (int i : hull) newPts_.push_back(cap_[i]);
    newStart_.push_back(static_cast<int>(newPts_.size()));
  }
}

template <int D>
PolytopeMoments<D> ConvexPolytope<D>::moments() const {
  PolytopeMoments<D> r;
  r.centroid = fallback_;
  if (empty_) return r;
  if constexpr (D == 1) {
    r.volume = std::max(0.0, pts_[1][0] - pts_[0][0]);
    if (r.volume > 0) r.centroid[0] = 0.5 * (pts_[0][0] + pts_[1][0]);
  } else if constexpr (D == 2) {
    // Shoelace relative to the first vertex.
    const PVec<2>& o = pts_[0];
    double a = 0, mx = 0, my = 0;
    for (std::size_t i = 1; i + 1 < pts_.size(); ++i) {
      const double ax = pts_[i][0] - o[0], ay = pts_[i][1] - o[1];
      const double bx = pts_[i + 1][0] - o[0], by = pts_[i + 1][1] - o[1];
      const double t = 0.5 * (ax * by - ay * bx);
      a += t;
      mx += t * (ax + bx) / 3;
      my += t * (ay + by) / 3;
    }
    r.volume = std::fabs(a);
    if (a != 0) r.centroid = {o[0] + mx / a, o[1] + my / a};
  } else {
    PVec<3> ref{};
    for (const auto& p : pts_)
      for (int i = 0; i < 3; ++i) ref[i] += p[i];
    for (int i = 0; i < 3; ++i) ref[i] /= static_cast<double>(pts_.size());
    double vol = 0;
    PVec<3> mom{};
    const int nf = static_cast<int>(start_.size()) - 1;
    for (int f = 0; f < nf; ++f) {
      const int b = start_[f], e = start_[f + 1];
      PVec<3> a0;
      for (int i = 0; i < 3; ++i) a0[i] = pts_[b][i] - ref[i];
      double fv = 0;
      PVec<3> fm{};
      for (int k = b + 1; k + 1 < e; ++k) {
        PVec<3> p, q;
        for (int i = 0; i < 3; ++i) {
          p[i] = pts_[k][i] - ref[i];
          q[i] = pts_[k + 1][i] - ref[i];
        }
        const double det = a0[0] * (p[1] * q[2] - p[2] * q[1]) - a0[1] * (p[0] * q[2] - p[2] * q[0]) +
                           a0[2] * (p[0] * q[1] - p[1] * q[0]);
        fv += det;
        for (int i = 0; i < 3; ++i) fm[i] += det * (a0[i] + p[i] + q[i]) * 0.25;
      }
      const double sign = fv < 0 ? -1.0 : 1.0;
      vol += sign * fv;
      for (int i = 0; i < 3; ++i) mom[i] += sign * fm[i];
    }
    r.volume = vol / 6;
    if (vol > 0)
      for (int i = 0; i < 3; ++i) r.centroid[i] = ref[i] + mom[i] / vol;
  }
  return r;
}

}  // namespace cesf::setup
