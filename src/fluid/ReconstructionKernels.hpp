#pragma once
/// \file ReconstructionKernels.hpp
/// \brief The row kernels of the fluid reconstruction (§4.2.2–4.2.3): van Leer slopes,
/// PPM face values and limited parabolas, the domain-of-dependence averages, and the
/// PLM and PPM characteristic tracing of one row of cells. Plain loops over unit-stride
/// rows (i innermost), branch-free selects so that they vectorize.
///
/// Row convention: every pointer points at the first cell (or face) of the row; the
/// neighbours of a cell in the traced direction are other rows (directions 1, 2) or
/// shifted pointers (direction 0).

#include <cmath>
#include <cstdint>
#include <cstring>
#include <experimental/simd>

#include "core/Real.hpp"
#include "fluid/FluidVars.hpp"

namespace cesf::fluid::recon {

namespace stdx = std::experimental;

/// Branch-free max and min (plain selects; std::min/max return references and block
/// the if-conversion).
inline Real vmax(Real a, Real b) { return a > b ? a : b; }
inline Real vmin(Real a, Real b) { return a < b ? a : b; }
/// m ? a : b, vmax and vmin lane by lane (SIMD lanes of Real).
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> choose(const typename stdx::simd<Real, Abi>::mask_type& m,
                                                           const stdx::simd<Real, Abi>& a,
                                                           const stdx::simd<Real, Abi>& b) {
  stdx::simd<Real, Abi> r = b;
  stdx::where(m, r) = a;
  return r;
}
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> vmax(const stdx::simd<Real, Abi>& a, const stdx::simd<Real, Abi>& b) {
  return choose(a > b, a, b);
}
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> vmin(const stdx::simd<Real, Abi>& a, const stdx::simd<Real, Abi>& b) {
  return choose(a < b, a, b);
}

/// x >= 0 ? a : b, by the sign bit of x + 0 (so −0 counts as 0) and integer masks: no
/// floating-point comparison, which GCC will not if-convert under the default
/// -ftrapping-math, so the loops that use it vectorize. Exact for every x but NaN
/// (a NaN x selects either; the results are NaN then and the safeguard catches them).
inline Real selGe0(Real x, Real a, Real b) {
  std::uint64_t bx, ba, bb;
  const Real xz = x + Real(0);
  std::memcpy(&bx, &xz, sizeof bx);
  std::memcpy(&ba, &a, sizeof ba);
  std::memcpy(&bb, &b, sizeof bb);
  const std::uint64_t m = std::uint64_t(0) - (bx >> 63);  // all ones when x < 0
  const std::uint64_t r = (bb & m) | (ba & ~m);
  Real y;
  std::memcpy(&y, &r, sizeof y);
  return y;
}
/// x <= 0 ? a : b (as selGe0).
inline Real selLe0(Real x, Real a, Real b) { return selGe0(-x, a, b); }
/// x > 0 ? a : b (as selGe0).
inline Real selGt0(Real x, Real a, Real b) { return selLe0(x, b, a); }
/// x < 0 ? a : b (as selGe0).
inline Real selLt0(Real x, Real a, Real b) { return selGe0(x, b, a); }

/// The van Leer limited slope of eq. (65) from the one-sided differences dl, dr:
/// sgn(δq) min(|δq|, 2|dl|, 2|dr|) with δq = (dl + dr)/2 (eq. 64), and 0 where dl dr <= 0
/// (an extremum: the condition of van Leer's limiter that the printed (65) leaves out).
/// Written s max(0, min(|δq|, 2 min(s dl, s dr))), s = sgn(δq).
inline Real vanLeer(Real dl, Real dr) {
  const Real dc = Real(0.5) * (dl + dr);
  const Real s = std::copysign(Real(1), dc);
  return s * vmax(Real(0), vmin(std::fabs(dc), 2 * vmin(s * dl, s * dr)));
}
/// vanLeer lane by lane (SIMD lanes of Real: the same operations in each lane).
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> vanLeer(const stdx::simd<Real, Abi>& dl, const stdx::simd<Real, Abi>& dr) {
  using V = stdx::simd<Real, Abi>;
  const V dc = Real(0.5) * (dl + dr);
  const V s = stdx::copysign(V(Real(1)), dc);
  return s * vmax(V(Real(0)), vmin(stdx::abs(dc), 2 * vmin(s * dl, s * dr)));
}

/// The minmod slope of the one-sided differences: the one of smaller magnitude, and 0
/// where dl dr <= 0. The least compressive of the TVD slopes (half of vanLeer's bound).
inline Real minmod(Real dl, Real dr) {
  const Real s = std::copysign(Real(1), dl);
  return s * vmax(Real(0), vmin(s * dl, s * dr));
}
/// minmod lane by lane.
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> minmod(const stdx::simd<Real, Abi>& dl, const stdx::simd<Real, Abi>& dr) {
  using V = stdx::simd<Real, Abi>;
  const V s = stdx::copysign(V(Real(1)), dl);
  return s * vmax(V(Real(0)), vmin(s * dl, s * dr));
}

/// s[i] = chi[i] * vanLeer(q0[i] − ql[i], qh[i] − q0[i]) for i in [0, n): the limited
/// slopes of a row from the rows of its low and high neighbours (chi = nullptr: 1).
inline void slopeRow(const Real* __restrict ql, const Real* __restrict q0, const Real* __restrict qh,
                     const Real* __restrict chi, Real* __restrict s, int n) {
  if (chi) {
    for (int i = 0; i < n; ++i) s[i] = chi[i] * vanLeer(q0[i] - ql[i], qh[i] - q0[i]);
  } else {
    for (int i = 0; i < n; ++i) s[i] = vanLeer(q0[i] - ql[i], qh[i] - q0[i]);
  }
}

/// The face values of eq. (66) between cells a (low side) and b (high side) with
/// limited slopes sa, sb: f = q_a + ½(q_b − q_a) − ⅙(δq_b − δq_a). Unlimited, this
/// is the fourth-order interpolant (67).
inline Real faceValue(Real qa, Real qb, Real sa, Real sb) {
  constexpr Real sixth = Real(1) / 6;
  return qa + Real(0.5) * (qb - qa) - sixth * (sb - sa);
}
/// faceValue over a row.
inline void faceRow(const Real* __restrict qa, const Real* __restrict qb, const Real* __restrict sa,
                    const Real* __restrict sb, Real* __restrict f, int n) {
  for (int i = 0; i < n; ++i) f[i] = faceValue(qa[i], qb[i], sa[i], sb[i]);
}

/// The limited parabola edges of one cell from its face values fa = q_{i−½},
/// fb = q_{i+½} and average q: the quadratic limiter (69a–c) then the flattening (70).
/// Returns a = q_{R,i−½}, b = q_{L,i+½}.
inline void parabolaEdges(Real q, Real fa, Real fb, Real chi, Real& a, Real& b) {
  // Step 1. Eqs. (69b), (69c): move the far edge so the parabola is monotone
  // (a > b is tested as a − b > 0, the same for finite values).
  const Real dq = fb - fa, m = q - Real(0.5) * (fa + fb);
  const Real dm = dq * m, d26 = dq * dq / 6;
  Real lo = selGt0(dm - d26, 3 * q - 2 * fb, fa);
  Real hi = selGt0(-d26 - dm, 3 * q - 2 * fa, fb);
  // Step 2. Eq. (69a): at an extremum the parabola is flat.
  const Real ext = (fb - q) * (q - fa);
  lo = selLe0(ext, q, lo);
  hi = selLe0(ext, q, hi);
  // Step 3. Eq. (70): flatten toward the cell average.
  a = chi * lo + (1 - chi) * q;
  b = chi * hi + (1 - chi) * q;
}

/// The extremum-preserving limiter of Colella & Sekora (J. Comput. Phys. 227 (2008)
/// 7069–7076), an alternative to eqs. (66)–(69) for smooth data: at a smooth extremum
/// the paper's limiter (69a) flattens the parabola and the scheme drops to first order
/// on a few cells per wavelength; this one keeps the parabola where the second
/// differences around it agree in sign and size. C = 1.25 is their constant (the ratio
/// of second differences across a smooth extremum that still counts as smooth).
inline constexpr Real kCSRatio = 1.25;

/// The limited second difference s·min(|d|, C|l|, C|r|) when d, l, r share the sign s,
/// else 0 (Colella & Sekora eq. 18, at a face).
inline Real limitedSecond(Real d, Real l, Real r) {
  if (!((d > 0 && l > 0 && r > 0) || (d < 0 && l < 0 && r < 0))) return 0;
  return std::copysign(vmin(std::fabs(d), kCSRatio * vmin(std::fabs(l), std::fabs(r))), d);
}
/// The limited second difference s·min(|d|, C|c|, C|l|, C|r|) when d, c, l, r share the
/// sign s, else 0 (Colella & Sekora eq. 22, in a cell).
inline Real limitedSecond(Real d, Real c, Real l, Real r) {
  const bool pos = d > 0 && c > 0 && l > 0 && r > 0, neg = d < 0 && c < 0 && l < 0 && r < 0;
  if (!pos && !neg) return 0;
  return std::copysign(vmin(std::fabs(d), kCSRatio * vmin(std::fabs(c), vmin(std::fabs(l), std::fabs(r)))), d);
}

/// The face value between cells b and c of q_a, q_b, q_c, q_d (consecutive cells):
/// the fourth-order interpolant (67) 7/12 (q_b + q_c) − 1/12 (q_a + q_d) where it lies
/// between q_b and q_c; otherwise ½(q_b + q_c) − D²/6 with the second difference
/// D² = 3(q_b − 2f + q_c) limited by the cells' own (Colella & Sekora eqs. 16–19).
inline Real faceValueCS(Real qa, Real qb, Real qc, Real qd) {
  const Real f = Real(7.0 / 12.0) * (qb + qc) - Real(1.0 / 12.0) * (qa + qd);
  if ((f - qb) * (qc - f) >= 0) return f;
  const Real d2 = limitedSecond(3 * (qb - 2 * f + qc), qa - 2 * qb + qc, qb - 2 * qc + qd);
  return Real(0.5) * (qb + qc) - d2 / 6;
}

/// The Colella–Sekora parabola of cell i from q5 = q_{i−2 .. i+2} and its face values
/// fa = q_{i−½}, fb = q_{i+½}, then the flattening (70). At an extremum (of the face
/// values or of the cells) the parabola's curvature 6(fa + fb) − 12 q_i is limited by
/// the three second differences of the cells (their eq. 22) and the edges scaled toward
/// q_i by the ratio; elsewhere the far edge is pulled in so that the parabola is
/// monotone (the condition of eq. 69b–c, symmetric form). Returns a = q_{R,i−½},
/// b = q_{L,i+½}.
inline void parabolaEdgesCS(const Real* q5, Real fa, Real fb, Real chi, Real& a, Real& b) {
  const Real q = q5[2];
  Real lo = fa, hi = fb;
  const Real dm = q - fa, dp = fb - q;
  if (dm * dp <= 0 || (q5[3] - q) * (q - q5[1]) <= 0) {
    // Step 1. An extremum: limit the curvature, keep the parabola's shape.
    const Real d2 = 6 * (fa + fb) - 12 * q;
    const Real lim = limitedSecond(d2, q5[1] - 2 * q + q5[3], q5[0] - 2 * q5[1] + q, q - 2 * q5[3] + q5[4]);
    const Real r = d2 != 0 ? lim / d2 : 0;
    lo = q - r * dm;
    hi = q + r * dp;
  } else {
    // Step 2. Monotone data: no edge farther from q_i than twice the other.
    if (std::fabs(dp) >= 2 * std::fabs(dm)) hi = q + 2 * dm;
    if (std::fabs(dm) >= 2 * std::fabs(dp)) lo = q - 2 * dp;
  }
  // Step 3. Eq. (70): flatten toward the cell average.
  a = chi * lo + (1 - chi) * q;
  b = chi * hi + (1 - chi) * q;
}

/// Edges of a row of cells (averages q, low faces fa, high faces fb, chi = nullptr: 1).
inline void edgesRow(const Real* __restrict q, const Real* __restrict fa, const Real* __restrict fb,
                     const Real* __restrict chi, Real* __restrict a, Real* __restrict b, int n) {
  if (chi) {
    for (int i = 0; i < n; ++i) parabolaEdges(q[i], fa[i], fb[i], chi[i], a[i], b[i]);
  } else {
    for (int i = 0; i < n; ++i) parabolaEdges(q[i], fa[i], fb[i], Real(1), a[i], b[i]);
  }
}

/// Eq. (90b) with the parabola (71)–(72): the average of q(x) over the last fraction
/// σ = λΔt/Δx of the cell, [x_{i+½} − λΔt, x_{i+½}]: b − σ/2 (Δq − q6 (1 − 2σ/3)).
inline Real averageHigh(Real a, Real b, Real q6, Real s) {
  return b - Real(0.5) * s * ((b - a) - q6 * (1 - Real(2.0 / 3.0) * s));
}
/// Eq. (90a): the average over the first fraction σ = −λΔt/Δx, [x_{i−½}, x_{i−½} − λΔt]:
/// a + σ/2 (Δq + q6 (1 − 2σ/3)).
inline Real averageLow(Real a, Real b, Real q6, Real s) {
  return a + Real(0.5) * s * ((b - a) + q6 * (1 - Real(2.0 / 3.0) * s));
}
/// Eq. (72c): q6 = 6 (q − (a + b)/2).
inline Real q6of(Real q, Real a, Real b) { return 6 * (q - Real(0.5) * (a + b)); }

/// The lane forms of faceValue, parabolaEdges, limitedSecond, faceValueCS,
/// parabolaEdgesCS, averageHigh, averageLow and q6of (SIMD lanes of Real, for the
/// solid's PPM tracing in lanes): lane by lane the operations of the function of the same
/// name on the same values, its branches as masks (both sides computed, one kept), so a
/// lane's result is bit for bit the double function's (unit test of the solid's tracing).
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> faceValue(const stdx::simd<Real, Abi>& qa, const stdx::simd<Real, Abi>& qb,
                                const stdx::simd<Real, Abi>& sa, const stdx::simd<Real, Abi>& sb) {
  constexpr Real sixth = Real(1) / 6;
  return qa + Real(0.5) * (qb - qa) - sixth * (sb - sa);
}

template <class Abi>
[[gnu::always_inline]] inline void parabolaEdges(const stdx::simd<Real, Abi>& q, const stdx::simd<Real, Abi>& fa, const stdx::simd<Real, Abi>& fb,
                   const stdx::simd<Real, Abi>& chi, stdx::simd<Real, Abi>& a, stdx::simd<Real, Abi>& b) {
  using V = stdx::simd<Real, Abi>;
  const V dq = fb - fa, m = q - Real(0.5) * (fa + fb);
  const V dm = dq * m, d26 = dq * dq / 6;
  V lo = choose(dm - d26 > 0, 3 * q - 2 * fb, fa);   // selGt0: x > 0 (−0 is not)
  V hi = choose(-d26 - dm > 0, 3 * q - 2 * fa, fb);
  const V ext = (fb - q) * (q - fa);
  lo = choose(ext <= 0, q, lo);                       // selLe0: x <= 0 (−0 is)
  hi = choose(ext <= 0, q, hi);
  a = chi * lo + (1 - chi) * q;
  b = chi * hi + (1 - chi) * q;
}

template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> limitedSecond(const stdx::simd<Real, Abi>& d, const stdx::simd<Real, Abi>& l,
                                    const stdx::simd<Real, Abi>& r) {
  using V = stdx::simd<Real, Abi>;
  const auto same = (d > 0 && l > 0 && r > 0) || (d < 0 && l < 0 && r < 0);
  return choose(same, stdx::copysign(vmin(stdx::abs(d), kCSRatio * vmin(stdx::abs(l), stdx::abs(r))), d),
                       V(Real(0)));
}
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> limitedSecond(const stdx::simd<Real, Abi>& d, const stdx::simd<Real, Abi>& c,
                                    const stdx::simd<Real, Abi>& l, const stdx::simd<Real, Abi>& r) {
  using V = stdx::simd<Real, Abi>;
  const auto pos = d > 0 && c > 0 && l > 0 && r > 0, neg = d < 0 && c < 0 && l < 0 && r < 0;
  return choose(
      pos || neg,
      stdx::copysign(vmin(stdx::abs(d), kCSRatio * vmin(stdx::abs(c), vmin(stdx::abs(l), stdx::abs(r)))), d),
      V(Real(0)));
}

template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> faceValueCS(const stdx::simd<Real, Abi>& qa, const stdx::simd<Real, Abi>& qb,
                                  const stdx::simd<Real, Abi>& qc, const stdx::simd<Real, Abi>& qd) {
  using V = stdx::simd<Real, Abi>;
  const V f = Real(7.0 / 12.0) * (qb + qc) - Real(1.0 / 12.0) * (qa + qd);
  const V d2 = limitedSecond(V(3 * (qb - 2 * f + qc)), V(qa - 2 * qb + qc), V(qb - 2 * qc + qd));
  return choose((f - qb) * (qc - f) >= 0, f, V(Real(0.5) * (qb + qc) - d2 / 6));
}

template <class Abi>
[[gnu::always_inline]] inline void parabolaEdgesCS(const stdx::simd<Real, Abi>* q5, const stdx::simd<Real, Abi>& fa,
                     const stdx::simd<Real, Abi>& fb, const stdx::simd<Real, Abi>& chi, stdx::simd<Real, Abi>& a,
                     stdx::simd<Real, Abi>& b) {
  using V = stdx::simd<Real, Abi>;
  const V q = q5[2];
  const V dm = q - fa, dp = fb - q;
  const auto extremum = dm * dp <= 0 || (q5[3] - q) * (q - q5[1]) <= 0;
  // Step 1 (extremum lanes). The curvature limited, the parabola's shape kept.
  const V d2 = 6 * (fa + fb) - 12 * q;
  const V lim = limitedSecond(d2, V(q5[1] - 2 * q + q5[3]), V(q5[0] - 2 * q5[1] + q), V(q - 2 * q5[3] + q5[4]));
  const V r = choose(d2 != 0, V(lim / d2), V(Real(0)));
  // Step 2 (monotone lanes). No edge farther from q_i than twice the other.
  const V hiM = choose(stdx::abs(dp) >= 2 * stdx::abs(dm), V(q + 2 * dm), fb);
  const V loM = choose(stdx::abs(dm) >= 2 * stdx::abs(dp), V(q - 2 * dp), fa);
  const V lo = choose(extremum, V(q - r * dm), loM), hi = choose(extremum, V(q + r * dp), hiM);
  // Step 3. Eq. (70).
  a = chi * lo + (1 - chi) * q;
  b = chi * hi + (1 - chi) * q;
}

template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> averageHigh(const stdx::simd<Real, Abi>& a, const stdx::simd<Real, Abi>& b,
                                  const stdx::simd<Real, Abi>& q6, const stdx::simd<Real, Abi>& s) {
  return b - Real(0.5) * s * ((b - a) - q6 * (1 - Real(2.0 / 3.0) * s));
}
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> averageLow(const stdx::simd<Real, Abi>& a, const stdx::simd<Real, Abi>& b,
                                 const stdx::simd<Real, Abi>& q6, const stdx::simd<Real, Abi>& s) {
  return a + Real(0.5) * s * ((b - a) + q6 * (1 - Real(2.0 / 3.0) * s));
}
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> q6of(const stdx::simd<Real, Abi>& q, const stdx::simd<Real, Abi>& a,
                           const stdx::simd<Real, Abi>& b) {
  return 6 * (q - Real(0.5) * (a + b));
}

/// Rows of one traced row of cells: for each component n the cell values q[n], and
/// the (limited) edges a[n] (low face) and b[n] (high face) for PPM or the slopes
/// a[n] for PLM; the sound speed; the outputs qm[n] (low face) and qp[n] (high face).
struct TraceRow {
  const Real* q[kNumPrim];
  const Real* a[kNumPrim];
  const Real* b[kNumPrim];
  const Real* c;
  Real* qm[kNumPrim];
  Real* qp[kNumPrim];
  int n;           ///< cells in the row
  int normal;      ///< component of the normal velocity, QU + d
  int passive[3];  ///< components that only the u wave carries: the tangential velocities and Q
};

/// The acoustic block (ρ, u, ρ𝓔, P) of tracePPMRow: rows of cell values (r0, u0, e0,
/// p0), edges (ra, rb, ...), sound speed, outputs at the low (rm, ...) and high (rp, ...)
/// faces. Plain restrict parameters, so that the loop vectorizes.
inline void ppmAcousticRow(const Real* __restrict r0, const Real* __restrict u0, const Real* __restrict e0,
                           const Real* __restrict p0, const Real* __restrict ra, const Real* __restrict rb,
                           const Real* __restrict ua, const Real* __restrict ub, const Real* __restrict ea,
                           const Real* __restrict eb, const Real* __restrict pa, const Real* __restrict pb,
                           const Real* __restrict cs, Real* __restrict rm, Real* __restrict um, Real* __restrict em,
                           Real* __restrict pm, Real* __restrict rp, Real* __restrict up, Real* __restrict ep,
                           Real* __restrict pp, int n, Real dtdx) {
  // Step 1. The acoustic block: ρ, u, ρ𝓔, P.
  for (int i = 0; i < n; ++i) {
    const Real rho = r0[i], u = u0[i], re = e0[i], P = p0[i], c = cs[i];
    const Real ic = 1 / c, irho = 1 / rho;  // two divisions per cell
    const Real rc = rho * c, irc = ic * irho, ic2 = ic * ic, h = (re + P) * ic2 * irho;
    // Wave speeds (83) and their Courant numbers |λ| Δt/Δx.
    const Real lm = u - c, lp = u + c;
    const Real sm = std::fabs(lm) * dtdx, s0 = std::fabs(u) * dtdx, sp = std::fabs(lp) * dtdx;
    const Real r6 = q6of(rho, ra[i], rb[i]), u6 = q6of(u, ua[i], ub[i]);
    const Real e6 = q6of(re, ea[i], eb[i]), p6 = q6of(P, pa[i], pb[i]);
    // High face, eq. (89b): reference R = q⁺ (90b for λ = u + c, else q_i).
    {
      // (Every candidate is computed and then selected, so that the loop vectorizes.)
      const Real Ir = averageHigh(ra[i], rb[i], r6, sp), Iu = averageHigh(ua[i], ub[i], u6, sp);
      const Real Ie = averageHigh(ea[i], eb[i], e6, sp), Ip = averageHigh(pa[i], pb[i], p6, sp);
      const Real Rr = selGe0(lp, Ir, rho), Ru = selGe0(lp, Iu, u), Re = selGe0(lp, Ie, re), Rp = selGe0(lp, Ip, P);
      // u waves: l·(R − q⁰) for the entropy rows of L (82), q⁰ the u average (90b).
      const Real Zr = averageHigh(ra[i], rb[i], r6, s0), Ze = averageHigh(ea[i], eb[i], e6, s0);
      const Real Zp = averageHigh(pa[i], pb[i], p6, s0);
      const Real dP0 = Rp - Zp;
      const Real Br = Zr + dP0 * ic2, Be = Ze + h * dP0;
      const Real br = selGe0(u, Br, Rr);  // R − α₅ r₅ = q⁰_ρ + (R_P − q⁰_P)/c²
      const Real be = selGe0(u, Be, Re);  // R − α₂ r₂
      // u − c wave: α₆ = l₆·(R − q⁻), q⁻ the u−c average (90b).
      const Real Mu = averageHigh(ua[i], ub[i], u6, sm), Mp = averageHigh(pa[i], pb[i], p6, sm);
      const Real A6 = Real(0.5) * (Rp - Mp - rc * (Ru - Mu));
      const Real a6 = selGe0(lm, A6, Real(0));
      rp[i] = br - a6 * ic2;  // r₆ = (1/c², −1/(ρc), 0, 0, h, 1, 0)
      up[i] = Ru + a6 * irc;
      ep[i] = be - a6 * h;
      pp[i] = Rp - a6;
    }
    // Low face, eq. (89a): reference R = q⁻ (90a for λ = u − c, else q_i).
    {
      const Real Ir = averageLow(ra[i], rb[i], r6, sm), Iu = averageLow(ua[i], ub[i], u6, sm);
      const Real Ie = averageLow(ea[i], eb[i], e6, sm), Ip = averageLow(pa[i], pb[i], p6, sm);
      const Real Rr = selLe0(lm, Ir, rho), Ru = selLe0(lm, Iu, u), Re = selLe0(lm, Ie, re), Rp = selLe0(lm, Ip, P);
      const Real Zr = averageLow(ra[i], rb[i], r6, s0), Ze = averageLow(ea[i], eb[i], e6, s0);
      const Real Zp = averageLow(pa[i], pb[i], p6, s0);
      const Real dP0 = Rp - Zp;
      const Real Br = Zr + dP0 * ic2, Be = Ze + h * dP0;
      const Real br = selLe0(u, Br, Rr);
      const Real be = selLe0(u, Be, Re);
      // u + c wave: α₇ = l₇·(R − q⁺), q⁺ the u+c average (90a).
      const Real Pu = averageLow(ua[i], ub[i], u6, sp), Pp = averageLow(pa[i], pb[i], p6, sp);
      const Real A7 = Real(0.5) * (Rp - Pp + rc * (Ru - Pu));
      const Real a7 = selLe0(lp, A7, Real(0));
      rm[i] = br - a7 * ic2;  // r₇ = (1/c², 1/(ρc), 0, 0, h, 1, 0)
      um[i] = Ru - a7 * irc;
      em[i] = be - a7 * h;
      pm[i] = Rp - a7;
    }
  }
}

/// The components that only the u wave carries (r₁, r₃, r₄ of eq. 81) for tracePPMRow:
/// the u average where the wave reaches the face, else the reference state.
inline void ppmPassiveRow(const Real* __restrict u0, const Real* __restrict cs, const Real* __restrict q0,
                          const Real* __restrict qa, const Real* __restrict qb, Real* __restrict qm,
                          Real* __restrict qp, int n, Real dtdx) {
  for (int i = 0; i < n; ++i) {
    const Real u = u0[i], c = cs[i], q = q0[i], a = qa[i], b = qb[i];
    const Real s0 = std::fabs(u) * dtdx, q6 = q6of(q, a, b);
    const Real Hp = averageHigh(a, b, q6, std::fabs(u + c) * dtdx), H0 = averageHigh(a, b, q6, s0);
    const Real Lm = averageLow(a, b, q6, std::fabs(u - c) * dtdx), L0 = averageLow(a, b, q6, s0);
    const Real Rp = selGe0(u + c, Hp, q), Rm = selLe0(u - c, Lm, q);
    qp[i] = selGe0(u, H0, Rp);
    qm[i] = selLe0(u, L0, Rm);
  }
}

/// PPM tracing of a row, eqs. (89)–(90). For the high face the reference state is
/// R = q⁺ (the u+c average if u+c >= 0, else q); the u waves (entropy ρ − P/c²,
/// ρ𝓔 − hP with h = (ρ𝓔 + P)/(ρc²), tangential velocities, Q) enter when u >= 0 and
/// the u−c wave when u−c >= 0; the u+c term vanishes by the choice of R. The low face
/// is the mirror image with q⁻ and λ <= 0. The eigenvectors (81)–(82) are the cell's.
inline void tracePPMRow(const TraceRow& t, Real dtdx) {
  const int u = t.normal;
  // Step 1. The acoustic block: ρ, u, ρ𝓔, P.
  ppmAcousticRow(t.q[QRHO], t.q[u], t.q[QREINT], t.q[QPRES], t.a[QRHO], t.b[QRHO], t.a[u], t.b[u], t.a[QREINT],
                 t.b[QREINT], t.a[QPRES], t.b[QPRES], t.c, t.qm[QRHO], t.qm[u], t.qm[QREINT], t.qm[QPRES], t.qp[QRHO],
                 t.qp[u], t.qp[QREINT], t.qp[QPRES], t.n, dtdx);
  // Step 2. The components carried by the u wave only.
  for (int m = 0; m < 3; ++m) {
    const int k = t.passive[m];
    ppmPassiveRow(t.q[u], t.c, t.q[k], t.a[k], t.b[k], t.qm[k], t.qp[k], t.n, dtdx);
  }
}

/// The acoustic block (ρ, u, ρ𝓔, P) of tracePLMRow: rows of cell values, of limited
/// slopes (dr, du, de, dp), sound speed, and the outputs at the low and high faces.
inline void plmAcousticRow(const Real* __restrict r0, const Real* __restrict u0, const Real* __restrict e0,
                           const Real* __restrict p0, const Real* __restrict dr, const Real* __restrict du,
                           const Real* __restrict de, const Real* __restrict dp, const Real* __restrict cs,
                           Real* __restrict rm, Real* __restrict um, Real* __restrict em, Real* __restrict pm,
                           Real* __restrict rp, Real* __restrict up, Real* __restrict ep, Real* __restrict pp, int n,
                           Real dtdx) {
  // Step 1. The acoustic block: ρ, u, ρ𝓔, P.
  for (int i = 0; i < n; ++i) {
    const Real rho = r0[i], u = u0[i], re = e0[i], P = p0[i], c = cs[i];
    const Real ic = 1 / c, irho = 1 / rho;  // two divisions per cell
    const Real rc = rho * c, irc = ic * irho, ic2 = ic * ic, h = (re + P) * ic2 * irho;
    const Real lm = (u - c) * dtdx, l0 = u * dtdx, lp = (u + c) * dtdx;  // λΔt/Δx
    // Projections on the left eigenvectors (82).
    const Real a6 = Real(0.5) * (dp[i] - rc * du[i]);  // u − c
    const Real a7 = Real(0.5) * (dp[i] + rc * du[i]);  // u + c
    const Real a5 = dr[i] - dp[i] * ic2;               // entropy (ρ row)
    const Real a2 = de[i] - h * dp[i];                 // ρ𝓔 row
    // High face: waves with λ >= 0, weight ½(1 − λΔt/Δx).
    {
      const Real G0 = Real(0.5) * (1 - l0), Gm = Real(0.5) * (1 - lm) * a6, Gp = Real(0.5) * (1 - lp) * a7;
      const Real g0 = selGe0(u, G0, Real(0));
      const Real gm = selGe0(u - c, Gm, Real(0));
      const Real gp = selGe0(u + c, Gp, Real(0));
      rp[i] = rho + g0 * a5 + (gm + gp) * ic2;
      up[i] = u + (gp - gm) * irc;
      ep[i] = re + g0 * a2 + h * (gm + gp);
      pp[i] = P + gm + gp;
    }
    // Low face: waves with λ <= 0, weight ½(1 + λΔt/Δx).
    {
      const Real G0 = Real(0.5) * (1 + l0), Gm = Real(0.5) * (1 + lm) * a6, Gp = Real(0.5) * (1 + lp) * a7;
      const Real g0 = selLe0(u, G0, Real(0));
      const Real gm = selLe0(u - c, Gm, Real(0));
      const Real gp = selLe0(u + c, Gp, Real(0));
      rm[i] = rho - g0 * a5 - (gm + gp) * ic2;
      um[i] = u - (gp - gm) * irc;
      em[i] = re - g0 * a2 - h * (gm + gp);
      pm[i] = P - gm - gp;
    }
  }
}

/// The components that only the u wave carries, for tracePLMRow.
inline void plmPassiveRow(const Real* __restrict u0, const Real* __restrict q0, const Real* __restrict dq,
                          Real* __restrict qm, Real* __restrict qp, int n, Real dtdx) {
  for (int i = 0; i < n; ++i) {
    const Real u = u0[i], l0 = u * dtdx, G0p = Real(0.5) * (1 - l0), G0m = Real(0.5) * (1 + l0);
    qp[i] = q0[i] + selGe0(u, G0p, Real(0)) * dq[i];
    qm[i] = q0[i] - selLe0(u, G0m, Real(0)) * dq[i];
  }
}

/// PLM tracing of a row, eq. (86): with the limited slopes δq (t.a), the high face gets
/// q + Σ_{λ>=0} ½(1 − λΔt/Δx)(l·δq) r and the low face q − Σ_{λ<=0} ½(1 + λΔt/Δx)(l·δq) r,
/// with the eigenvectors (81)–(82) of the cell.
inline void tracePLMRow(const TraceRow& t, Real dtdx) {
  const int u = t.normal;
  // Step 1. The acoustic block: ρ, u, ρ𝓔, P.
  plmAcousticRow(t.q[QRHO], t.q[u], t.q[QREINT], t.q[QPRES], t.a[QRHO], t.a[u], t.a[QREINT], t.a[QPRES], t.c,
                 t.qm[QRHO], t.qm[u], t.qm[QREINT], t.qm[QPRES], t.qp[QRHO], t.qp[u], t.qp[QREINT], t.qp[QPRES], t.n,
                 dtdx);
  // Step 2. The components carried by the u wave only.
  for (int m = 0; m < 3; ++m) {
    const int k = t.passive[m];
    plmPassiveRow(t.q[u], t.q[k], t.a[k], t.qm[k], t.qp[k], t.n, dtdx);
  }
}

/// The positivity safeguard: a traced state of the row with ρ not > 0 or P not > pMin
/// (NaN included) is replaced by the cell value, all components (first order there).
inline void positivityRow(const TraceRow& t, Real pMin) {
  for (int i = 0; i < t.n; ++i) {
    if (!(t.qm[QRHO][i] > 0 && t.qm[QPRES][i] > pMin))
      for (int k = 0; k < kNumPrim; ++k) t.qm[k][i] = t.q[k][i];
    if (!(t.qp[QRHO][i] > 0 && t.qp[QPRES][i] > pMin))
      for (int k = 0; k < kNumPrim; ++k) t.qp[k][i] = t.q[k][i];
  }
}

}  // namespace cesf::fluid::recon
