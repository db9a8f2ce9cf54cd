/// \file CurvedVolume.cpp
/// \brief Conic ∩ polygon areas (closed form) and ball/cylinder ∩ polyhedron volumes
/// (adaptive Gauss–Kronrod over exact slice areas). See CurvedVolume.hpp.

#include "setup/CurvedVolume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace cesf::setup {

namespace {

constexpr double kPi = std::numbers::pi;

// --- Small helpers -------------------------------------------------------------------

/// Appends the real roots of c2 x^2 + c1 x + c0 = 0 that lie strictly inside (lo, hi).
/// A negative discriminant within round-off of zero counts as a double root (a
/// tangency), so that near-tangent configurations still get their breakpoint.
void addRoots(double c2, double c1, double c0, double lo, double hi, std::vector<double>& out) {
  auto keep = [&](double x) {
    if (x > lo && x < hi) out.push_back(x);
  };
  if (c2 == 0) {
    if (c1 != 0) keep(-c0 / c1);
    return;
  }
  const double disc = c1 * c1 - 4 * c2 * c0;
  if (disc < 0) {
    if (disc > -1e-13 * (c1 * c1 + std::fabs(4 * c2 * c0))) keep(-c1 / (2 * c2));
    return;
  }
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  keep(q / c2);
  if (q != 0) keep(c0 / q);
}

/// Sorts and removes duplicates.
void sortUnique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// theta - sin(theta) without cancellation for small theta >= 0.
double thetaMinusSin(double t) {
  if (t < 0.25) {
    const double t2 = t * t;
    // Taylor series; the first omitted term is t^13 / 13! < 3e-15 t^3 for t < 0.25.
    return t * t2 *
           (1.0 / 6 - t2 * (1.0 / 120 - t2 * (1.0 / 5040 - t2 * (1.0 / 362880 - t2 * (1.0 / 39916800)))));
  }
  return t - std::sin(t);
}

/// ∫ sin^2 over [t1, t2] (t1 <= t2), written without cancellation:
/// (D - cos(t1 + t2) sin D) / 2 = ((D - sin D) + 2 sin^2((t1 + t2)/2) sin D) / 2, D = t2 - t1.
double sin2Integral(double t1, double t2) {
  const double d = t2 - t1;
  if (!(d > 0)) return 0;
  const double h = std::sin(0.5 * (t1 + t2));
  return 0.5 * (thetaMinusSin(d) + 2 * h * h * std::sin(d));
}

double clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }

// --- Gauss–Kronrod (7, 15) -------------------------------------------------------------

// Nodes (non-negative half) and weights of the 15-point Kronrod rule on [-1, 1]; the
// 7-point Gauss rule uses the odd-indexed nodes. Exact for degree 22 and 13.
constexpr std::array<double, 8> kXgk = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                        0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                        0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                        0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kWgk = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                        0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                        0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                        0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                       0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

/// One Gauss–Kronrod step on [a, b]: returns K15 and sets err = |K15 - G7|.
template <class F>
double gk15(const F& f, double a, double b, double& err) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double k = kWgk[7] * fc, g = kWg[3] * fc;
  for (int i = 0; i < 7; ++i) {
    const double s = f(c - h * kXgk[i]) + f(c + h * kXgk[i]);
    k += kWgk[i] * s;
    if (i % 2 == 1) g += kWg[i / 2] * s;
  }
  err = std::fabs((k - g) * h);
  return k * h;
}

/// Adaptive bisection with Gauss–Kronrod (7, 15) until |K15 - G7| <= max(tol, floor)
/// on every accepted interval (both split in proportion to length; `floor` is the
/// round-off level below which bisection cannot help); accumulates the estimates.
/// `budget` counts the remaining Gauss–Kronrod steps: once it is spent every interval
/// is accepted (a safety net; the recursion never needs it for the integrands here).
template <class F>
double adaptiveGk15(const F& f, double a, double b, double tol, double floor, int depth, double& errSum,
                    int& budget) {
  double err = 0;
  const double k = gk15(f, a, b, err);
  --budget;
  if (err <= std::max(tol, floor) || depth >= 30 || budget <= 0) {
    errSum += err;
    return k;
  }
  const double m = 0.5 * (a + b);
  return adaptiveGk15(f, a, m, 0.5 * tol, 0.5 * floor, depth + 1, errSum, budget) +
         adaptiveGk15(f, m, b, 0.5 * tol, 0.5 * floor, depth + 1, errSum, budget);
}

// --- 2D: conic ∩ polygon ----------------------------------------------------------------

/// Sweep data of the conic alpha t^2 + beta(x) t + gamma(x) <= 0 along x, with
/// beta = beta0 + beta1 x, gamma = g0 + g1 x + g2 x^2 and disc = D2 x^2 + D1 x + D0.
struct Sweep {
  double alpha, beta0, beta1, g0, g1, g2;
  double D2, D1, D0;
  bool curved;   // D2 < 0 (not degenerate): the disc has the roots a < b
  double a = 0, b = 0;

  double beta(double x) const { return beta0 + beta1 * x; }
  double gamma(double x) const { return g0 + x * (g1 + x * g2); }

  /// ∫_u^v sqrt(max(disc, 0)) dx for [u, v] where disc >= 0 (see the file comment).
  double sqrtDiscIntegral(double u, double v) const {
    if (curved) {
      const double r = 0.5 * (b - a);
      if (!(r > 0)) return 0;
      const double m = 0.5 * (u + v);
      double I;
      if (m - a <= b - m) {
        const double tu = 2 * std::asin(std::sqrt(clamp01((u - a) / (2 * r))));
        const double tv = 2 * std::asin(std::sqrt(clamp01((v - a) / (2 * r))));
        I = sin2Integral(tu, tv);
      } else {
        const double tu = 2 * std::asin(std::sqrt(clamp01((b - u) / (2 * r))));
        const double tv = 2 * std::asin(std::sqrt(clamp01((b - v) / (2 * r))));
        I = sin2Integral(tv, tu);
      }
      return std::sqrt(-D2) * r * r * I;
    }
    // Degenerate (zero quadratic coefficient): disc linear or constant in x.
    if (D1 != 0) {
      auto F = [&](double x) {
        const double w = std::max(0.0, D1 * x + D0);
        return w * std::sqrt(w);
      };
      return 2.0 / (3.0 * D1) * (F(v) - F(u));
    }
    return std::sqrt(std::max(0.0, D0)) * (v - u);
  }
};

/// Integral over [u, v] of the length of [t-, t+] ∩ [L, U], where L = l0 + l1 x and
/// U = u0 + u1 x are the polygon's section bounds and no breakpoint lies inside.
double pieceIntegral(const Sweep& s, double u, double v, double l0, double l1, double u0, double u1) {
  const double m = 0.5 * (u + v);
  const double be = s.beta(m), ga = s.gamma(m);
  const double disc = be * be - 4 * s.alpha * ga;
  if (!(disc > 0)) return 0;
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (be + std::copysign(sq, be));
  const double r1 = q / s.alpha, r2 = q != 0 ? ga / q : r1;
  const double tm = std::min(r1, r2), tp = std::max(r1, r2);
  const double lo = l0 + l1 * m, hi = u0 + u1 * m;
  const bool lowRoot = tm > lo, upRoot = tp < hi;
  if (!(std::min(tp, hi) > std::max(tm, lo))) return 0;
  // Length = P(x) + sigma sqrt(disc) / (2 alpha), P linear (midpoint rule exact).
  double P = 0;
  int sigma = 0;
  const double ia = 0.5 / s.alpha;
  if (upRoot && lowRoot) {
    sigma = 2;
  } else if (upRoot) {
    P = -be * ia - lo;
    sigma = 1;
  } else if (lowRoot) {
    P = hi + be * ia;
    sigma = 1;
  } else {
    P = hi - lo;
  }
  double res = (v - u) * P;
  if (sigma != 0) res += sigma * ia * s.sqrtDiscIntegral(u, v);
  return res;
}

}  // namespace

// --- Public: disk ∩ polygon -----------------------------------------------------------------

double diskPolygonArea(std::span<const PVec<2>> poly, double r) {
  const std::size_t n = poly.size();
  if (n < 3 || !(r > 0)) return 0;
  const double r2 = r * r;
  auto cross = [](const PVec<2>& p, const PVec<2>& q) { return p[0] * q[1] - p[1] * q[0]; };
  auto angle = [&](const PVec<2>& p, const PVec<2>& q) {
    return std::atan2(cross(p, q), p[0] * q[0] + p[1] * q[1]);
  };
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const PVec<2>& a = poly[i];
    const PVec<2>& b = poly[(i + 1) % n];
    // Signed area of disk ∩ triangle (0, a, b): the parts of the segment inside the disk
    // contribute triangles, the parts outside contribute circular sectors.
    const PVec<2> d{b[0] - a[0], b[1] - a[1]};
    const double A = d[0] * d[0] + d[1] * d[1];
    if (!(A > 0)) continue;
    const double B = a[0] * d[0] + a[1] * d[1];
    const double C = a[0] * a[0] + a[1] * a[1] - r2;
    const double disc = B * B - A * C;
    if (!(disc > 0)) {
      sum += 0.5 * r2 * angle(a, b);
      continue;
    }
    const double sq = std::sqrt(disc);
    const double t1 = (-B - sq) / A, t2 = (-B + sq) / A;
    if (t2 <= 0 || t1 >= 1) {
      sum += 0.5 * r2 * angle(a, b);
      continue;
    }
    const double s1 = std::max(t1, 0.0), s2 = std::min(t2, 1.0);
    const PVec<2> p1{a[0] + s1 * d[0], a[1] + s1 * d[1]};
    const PVec<2> p2{a[0] + s2 * d[0], a[1] + s2 * d[1]};
    if (t1 > 0) sum += 0.5 * r2 * angle(a, p1);
    sum += 0.5 * cross(p1, p2);
    if (t2 < 1) sum += 0.5 * r2 * angle(p2, b);
  }
  return std::fabs(sum);
}

// --- Public: conic ∩ polygon ------------------------------------------------------------------

double conicPolygonArea(const ConvexPolytope<2>& K, const Conic2& q) {
  if (K.empty()) return 0;
  // Step 1. The inner variable t is the coordinate with the larger quadratic coefficient.
  const int it = q.a11 >= q.a00 ? 1 : 0, ix = 1 - it;
  const double alpha = it == 1 ? q.a11 : q.a00, axx = it == 1 ? q.a00 : q.a11, axt = q.a01;
  const double bx = it == 1 ? q.b0 : q.b1, bt = it == 1 ? q.b1 : q.b0;
  if (!(alpha > 0)) {
    // No quadratic part (PSD with a zero diagonal): the half-plane b·x <= -c.
    ConvexPolytope<2> H = K;
    H.clip({q.b0, q.b1}, -q.c);
    return H.volume();
  }
  Sweep s{alpha, bt, 2 * axt, q.c, bx, axx, 0, 0, 0, false};
  s.D2 = 4 * axt * axt - 4 * alpha * axx;
  s.D1 = 4 * axt * bt - 4 * alpha * bx;
  s.D0 = bt * bt - 4 * alpha * q.c;
  const double scale2 = 4 * axt * axt + 4 * alpha * std::fabs(axx);
  s.curved = s.D2 < -1e-12 * scale2;
  if (!s.curved) {
    s.D2 = 0;
    if (std::fabs(s.D1) <= 1e-12 * (std::fabs(4 * axt * bt) + std::fabs(4 * alpha * bx))) s.D1 = 0;
  }
  // Step 2. The polygon in (x, t); its vertex abscissae are the first breakpoints.
  auto poly = K.face(0);
  const int n = static_cast<int>(poly.size());
  std::vector<std::array<double, 2>> p(n);
  std::vector<double> xs(n);
  for (int i = 0; i < n; ++i) {
    p[i] = {poly[i][ix], poly[i][it]};
    xs[i] = p[i][0];
  }
  sortUnique(xs);
  if (s.curved) {
    std::vector<double> ab;
    addRoots(s.D2, s.D1, s.D0, -HUGE_VAL, HUGE_VAL, ab);
    if (ab.size() < 2) return 0;  // disc < 0 everywhere: the conic is empty
    s.a = std::min(ab[0], ab[1]);
    s.b = std::max(ab[0], ab[1]);
  }
  // Step 3. Per vertical strip between vertices: the lower and upper edges, breakpoints
  // where the chord ends cross them or the discriminant vanishes, then closed forms.
  double area = 0;
  std::vector<double> bp;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double x0 = xs[k], x1 = xs[k + 1];
    const double m = 0.5 * (x0 + x1);
    // The two edges that straddle x = m; the lower and the upper one.
    double la = 0, lb = 0, ua = 0, ub = 0;  // t = a + b x
    double tLo = HUGE_VAL, tHi = -HUGE_VAL;
    for (int i = 0; i < n; ++i) {
      const auto& P = p[i];
      const auto& Q = p[(i + 1) % n];
      if (!((P[0] - m) * (Q[0] - m) < 0)) continue;
      const double slope = (Q[1] - P[1]) / (Q[0] - P[0]);
      const double at = P[1] - slope * P[0];
      const double tm = P[1] + slope * (m - P[0]);
      if (tm < tLo) {
        tLo = tm;
        la = at;
        lb = slope;
      }
      if (tm > tHi) {
        tHi = tm;
        ua = at;
        ub = slope;
      }
    }
    if (!(tHi > tLo)) continue;
    bp.assign({x0, x1});
    for (const auto& [e0, e1] : {std::pair{la, lb}, std::pair{ua, ub}}) {
      // q(x, e0 + e1 x) as a quadratic in x.
      const double c2 = alpha * e1 * e1 + 2 * axt * e1 + axx;
      const double c1 = 2 * alpha * e0 * e1 + 2 * axt * e0 + bt * e1 + bx;
      const double c0 = alpha * e0 * e0 + bt * e0 + q.c;
      addRoots(c2, c1, c0, x0, x1, bp);
    }
    if (s.curved) {
      if (s.a > x0 && s.a < x1) bp.push_back(s.a);
      if (s.b > x0 && s.b < x1) bp.push_back(s.b);
    } else if (s.D1 != 0) {
      addRoots(0, s.D1, s.D0, x0, x1, bp);
    }
    sortUnique(bp);
    for (std::size_t j = 0; j + 1 < bp.size(); ++j) area += pieceIntegral(s, bp[j], bp[j + 1], la, lb, ua, ub);
  }
  return area;
}

// --- Public: ball / cylinder ∩ polyhedron ------------------------------------------------

namespace {

/// One slice structure: between two consecutive vertex heights the slice polygon's
/// vertices are u0[i] + z w[i] (in the frame's first two coordinates), in order.
struct SliceStructure {
  std::vector<PVec<2>> u0, w;
};

}  // namespace

VolumeEstimate roundPolyhedronVolume(const ConvexPolytope<3>& K, const Round3& b, double tol) {
  VolumeEstimate res;
  if (K.empty() || !(b.radius > 0)) return res;
  const double R = b.radius;
  const bool ball = !b.cylinder;
  // Step 1. The frame: origin at the ball's centre or at the foot of the coordinate
  // origin on the cylinder's axis; third axis along the cylinder's axis (z for a ball).
  PVec<3> o = b.centre, e1{1, 0, 0}, e2{0, 1, 0}, e3{0, 0, 1};
  if (b.cylinder) {
    e3 = b.axis;
    const double t = -(b.centre[0] * e3[0] + b.centre[1] * e3[1] + b.centre[2] * e3[2]);
    for (int i = 0; i < 3; ++i) o[i] = b.centre[i] + t * e3[i];
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (std::fabs(e3[i]) < std::fabs(e3[k])) k = i;
    PVec<3> ek{0, 0, 0};
    ek[k] = 1;
    e1 = {e3[1] * ek[2] - e3[2] * ek[1], e3[2] * ek[0] - e3[0] * ek[2], e3[0] * ek[1] - e3[1] * ek[0]};
    const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (double& c : e1) c /= l;
    e2 = {e3[1] * e1[2] - e3[2] * e1[1], e3[2] * e1[0] - e3[0] * e1[2], e3[0] * e1[1] - e3[1] * e1[0]};
  }
  // Step 2. Unique vertices (shared vertices are bitwise equal) in frame coordinates,
  // and unique edges from the face loops.
  std::vector<PVec<3>> raw, y;
  std::vector<std::array<int, 2>> edges;
  auto vertexId = [&](const PVec<3>& v) {
    for (std::size_t i = 0; i < raw.size(); ++i)
      if (raw[i] == v) return static_cast<int>(i);
    raw.push_back(v);
    const PVec<3> d{v[0] - o[0], v[1] - o[1], v[2] - o[2]};
    y.push_back({d[0] * e1[0] + d[1] * e1[1] + d[2] * e1[2], d[0] * e2[0] + d[1] * e2[1] + d[2] * e2[2],
                 d[0] * e3[0] + d[1] * e3[1] + d[2] * e3[2]});
    return static_cast<int>(raw.size()) - 1;
  };
  for (int f = 0; f < K.faceCount(); ++f) {
    const auto loop = K.face(f);
    const int m = static_cast<int>(loop.size());
    int first = -1, prev = -1;
    for (int i = 0; i < m; ++i) {
      const int id = vertexId(loop[i]);
      if (i == 0) first = id;
      else edges.push_back({std::min(prev, id), std::max(prev, id)});
      prev = id;
    }
    edges.push_back({std::min(prev, first), std::max(prev, first)});
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  // Step 3. Heights and the integration range.
  std::vector<double> hs;
  for (const auto& v : y) hs.push_back(v[2]);
  sortUnique(hs);
  double zlo = hs.front(), zhi = hs.back();
  if (ball) {
    zlo = std::max(zlo, -R);
    zhi = std::min(zhi, R);
  }
  if (!(zhi > zlo)) return res;
  // Heights closer than 1e-13 of the range are one level: vertices that are at one height
  // up to round-off (e.g. a face perpendicular to the axis) would otherwise make slivers
  // of garbage structure. The slice structure is then wrong within 1e-13 of the range
  // near such a level, a relative volume error below 1e-13.
  const double snap = 1e-13 * (zhi - zlo);
  std::vector<double> levels{zlo};
  for (double h : hs)
    if (h > levels.back() + snap && h < zhi - snap) levels.push_back(h);
  levels.push_back(zhi);
  // Step 4. Per structure interval: the ordered slice polygon, its events, the quadrature.
  // Round-off floor of the quadrature: the slice areas carry a relative round-off of
  // about 1e-16 R / h, so error estimates below 1e-13 of the polytope's volume cannot be
  // reached by bisection (noise and tolerance would both halve with the interval).
  const double floor = 1e-13 * K.volume();
  int budget = 4000;
  SliceStructure st;
  std::vector<double> ev;
  std::vector<std::pair<double, int>> ang;
  std::vector<PVec<2>> poly;
  for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
    const double za = levels[k], zb = levels[k + 1];
    const double zm = 0.5 * (za + zb);
    st.u0.clear();
    st.w.clear();
    for (const auto& [i, j] : edges) {
      const PVec<3>& P = y[i];
      const PVec<3>& Q = y[j];
      if (!((P[2] - zm) * (Q[2] - zm) < 0)) continue;
      const double iz = 1.0 / (Q[2] - P[2]);
      const PVec<2> w{(Q[0] - P[0]) * iz, (Q[1] - P[1]) * iz};
      st.w.push_back(w);
      st.u0.push_back({P[0] - P[2] * w[0], P[1] - P[2] * w[1]});
    }
    const int nv = static_cast<int>(st.u0.size());
    if (nv < 3) continue;
    // Order the vertices by angle around their mean at z = zm (a convex polygon).
    double cx = 0, cy = 0;
    for (int i = 0; i < nv; ++i) {
      cx += st.u0[i][0] + zm * st.w[i][0];
      cy += st.u0[i][1] + zm * st.w[i][1];
    }
    cx /= nv;
    cy /= nv;
    ang.clear();
    for (int i = 0; i < nv; ++i)
      ang.push_back({std::atan2(st.u0[i][1] + zm * st.w[i][1] - cy, st.u0[i][0] + zm * st.w[i][0] - cx), i});
    std::sort(ang.begin(), ang.end());
    SliceStructure ordered;
    for (const auto& [a, i] : ang) {
      ordered.u0.push_back(st.u0[i]);
      ordered.w.push_back(st.w[i]);
    }
    // Events: vertices on the circle, edges tangent to it, the ball's poles.
    const double kb = ball ? 1.0 : 0.0;  // rho^2 = R^2 - kb z^2
    ev.assign({za, zb});
    for (int i = 0; i < nv; ++i) {
      const PVec<2>& u = ordered.u0[i];
      const PVec<2>& w = ordered.w[i];
      addRoots(w[0] * w[0] + w[1] * w[1] + kb, 2 * (u[0] * w[0] + u[1] * w[1]), u[0] * u[0] + u[1] * u[1] - R * R,
               za, zb, ev);
      const int j = (i + 1) % nv;
      const double ex = ordered.u0[j][0] + zm * ordered.w[j][0] - u[0] - zm * w[0];
      const double ey = ordered.u0[j][1] + zm * ordered.w[j][1] - u[1] - zm * w[1];
      const double el = std::hypot(ex, ey);
      if (!(el > 0)) continue;
      const double mx = ey / el, my = -ex / el;  // unit normal of the edge's line
      const double d0 = mx * u[0] + my * u[1], d1 = mx * w[0] + my * w[1];
      addRoots(d1 * d1 + kb, 2 * d0 * d1, d0 * d0 - R * R, za, zb, ev);
    }
    sortUnique(ev);
    const double R2 = R * R;
    auto area = [&](double z) {
      const double rho2 = R2 - kb * z * z;
      if (!(rho2 > 0)) return 0.0;
      poly.resize(nv);
      for (int i = 0; i < nv; ++i)
        poly[i] = {ordered.u0[i][0] + z * ordered.w[i][0], ordered.u0[i][1] + z * ordered.w[i][1]};
      return diskPolygonArea(poly, std::sqrt(rho2));
    };
    for (std::size_t j = 0; j + 1 < ev.size(); ++j) {
      const double p = ev[j], r = ev[j + 1], len = r - p;
      if (!(len > snap)) continue;  // a sliver between events: below 1e-13 of the volume
      // z = p + len sin^2(phi/2), phi in [0, pi]; dz = len/2 sin(phi) dphi.
      auto g = [&](double phi) {
        const double sh = std::sin(0.5 * phi), ch = std::cos(0.5 * phi);
        const double z = phi <= 0.5 * kPi ? p + len * sh * sh : r - len * ch * ch;
        return area(z) * len * sh * ch;  // len/2 sin(phi) = len sin(phi/2) cos(phi/2)
      };
      const double share = len / (zhi - zlo);
      res.volume += adaptiveGk15(g, 0.0, kPi, tol * share, floor * share, 0, res.error, budget);
    }
  }
  return res;
}

}  // namespace cesf::setup
