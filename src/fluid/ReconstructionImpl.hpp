#pragma once
/// \file ReconstructionImpl.hpp
/// \brief Definitions of the box kernels declared in Reconstruction.hpp: the flattening
/// coefficient (eqs. 74–78) and the per-direction tracing (Godunov, PLM, PPM), as loops
/// over the unit-stride rows of a box that call the row kernels of
/// ReconstructionKernels.hpp. Scratch rows are per-thread and reused from call to call.

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "core/Error.hpp"
#include "fluid/Reconstruction.hpp"
#include "fluid/ReconstructionKernels.hpp"

namespace cesf::fluid {

namespace recon {

/// Per-thread scratch memory of at least n reals in slot `slot` (grown, never shrunk).
inline Real* scratch(std::size_t n, int slot) {
  thread_local std::vector<Real> buf[2];
  if (buf[slot].size() < n) buf[slot].resize(n);
  return buf[slot].data();
}

/// True when view v holds the 3-padded rectangle [lo, hi] with at least nc components.
template <typename T>
inline bool holds(const ArrayView<T>& v, const int lo[3], const int hi[3], int nc) {
  return v.p != nullptr && v.ncomp >= nc && v.contains(lo[0], lo[1], lo[2]) && v.contains(hi[0], hi[1], hi[2]);
}

/// The 3-padded corners of `cells` grown by g in direction d only.
template <int D>
inline void grownBounds(const Box<D>& cells, int d, int g, int lo[3], int hi[3]) {
  boxBounds3(cells, lo, hi);
  lo[d] -= g;
  hi[d] += g;
}

/// Stride of view v in direction d (i: 1, j: sj, k: sk).
template <typename T>
inline std::ptrdiff_t stride(const ArrayView<T>& v, int d) {
  return d == 0 ? 1 : (d == 1 ? v.sj : v.sk);
}

/// max and min by selGe0 of the difference: exact for finite values and one infinite
/// operand; unlike vmax/vmin (FP comparisons), chains of them vectorize.
inline Real smax(Real a, Real b) { return selGe0(a - b, a, b); }
inline Real smin(Real a, Real b) { return selLe0(a - b, a, b); }

/// χ̃_e of eqs. (74)–(77) on one row of n cells from the rows of P at offsets −2..+2
/// and of u_e at −1, +1 in direction e, and the K_S row; output row x.
inline void chiTildeRowImpl(const Real* __restrict pm2, const Real* __restrict pm1, const Real* __restrict pp1,
                            const Real* __restrict pp2, const Real* __restrict um1, const Real* __restrict up1,
                            const Real* __restrict ks, Real a0, Real a1, Real Z0, Real Z1, Real* __restrict x, int n) {
  constexpr Real tiny = std::numeric_limits<Real>::min();
  for (int i = 0; i < n; ++i) {
    const Real dp1 = std::fabs(pp1[i] - pm1[i]);
    const Real dp2 = std::fabs(pp2[i] - pm2[i]);
    const Real beta = dp1 / vmax(dp2, tiny);                                  // eq. (74), floored denominator
    const Real cmin = smax(Real(0), smin(Real(1), (a1 - beta) / (a1 - a0)));  // eq. (75)
    const Real Z = dp1 / ks[i];                                               // eq. (76)
    const Real ct = smax(cmin, smin(Real(1), (Z1 - Z) / (Z1 - Z0)));
    x[i] = selLt0(up1[i] - um1[i], ct, Real(1));  // eq. (77): convergent flow only
  }
}

/// χ̃_e on a row: P and u_e rows with strides op, ou in direction e, K_S row, output row x.
inline void chiTildeRow(const Real* P, std::ptrdiff_t op, const Real* u, std::ptrdiff_t ou, const Real* ks,
                        const FlatteningParams& f, Real* x, int n) {
  chiTildeRowImpl(P - 2 * op, P - op, P + op, P + 2 * op, u - ou, u + ou, ks, f.a0, f.a1, f.Z0, f.Z1, x, n);
}

}  // namespace recon

template <int D>
void flatteningFrom(const Box<D>& cells, ConstView pv, int pc, ConstView uv, int uc, ConstView kv, int kc, int kcStep,
                    View chi, const FlatteningParams& p) {
  using namespace recon;
  if (cells.empty()) return;
  int lo[3], hi[3];
  boxBounds3(cells, lo, hi);
  CESF_REQUIRE(holds(chi, lo, hi, 1), "flattening: chi must hold the cells");
  const int ni = hi[0] - lo[0] + 1;
  // Step 1. χ = 1 (and nothing more when flattening is off).
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      Real* __restrict c = chi.rowAt(lo[0], j, k, 0);
      for (int i = 0; i < ni; ++i) c[i] = 1;
    }
  if (!p.enabled) return;
  for (int e = 0; e < D; ++e) {
    int ql[3], qh[3], al[3], ah[3];
    grownBounds(cells, e, kFlatteningGhost, ql, qh);
    grownBounds(cells, e, kFlatteningAuxGhost, al, ah);
    CESF_REQUIRE(holds(pv, ql, qh, pc + 1) && holds(uv, ql, qh, uc + e + 1),
                 "flattening: P and u must hold the cells grown by 3");
    CESF_REQUIRE(holds(kv, al, ah, kc + kcStep * e + 1), "flattening: K_S must hold the cells grown by 1");
    // Step 2. χ̃_e (eqs. 74–77) on the cells grown by 1 in e, into scratch laid out on
    // that region (nx × ny × nz, i fastest).
    const int nx = ah[0] - al[0] + 1, ny = ah[1] - al[1] + 1, nz = ah[2] - al[2] + 1;
    const std::ptrdiff_t xj = nx, xk = std::ptrdiff_t(nx) * ny;
    Real* X = scratch(std::size_t(xk) * nz, 0);
    const std::ptrdiff_t op = stride(pv, e), ou = stride(uv, e);
    for (int k = al[2]; k <= ah[2]; ++k)
      for (int j = al[1]; j <= ah[1]; ++j)
        chiTildeRow(pv.rowAt(al[0], j, k, pc), op, uv.rowAt(al[0], j, k, uc + e), ou,
                    kv.rowAt(al[0], j, k, kc + kcStep * e), p, X + (j - al[1]) * xj + (k - al[2]) * xk, nx);
    // Step 3. Eq. (78): χ = min over c − e, c, c + e of χ̃_e (and over e, by repetition).
    const std::ptrdiff_t ox = e == 0 ? 1 : (e == 1 ? xj : xk);
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const Real* __restrict x = X + (lo[0] - al[0]) + (j - al[1]) * xj + (k - al[2]) * xk;
        Real* __restrict c = chi.rowAt(lo[0], j, k, 0);
        for (int i = 0; i < ni; ++i) c[i] = vmin(c[i], vmin(x[i - ox], vmin(x[i], x[i + ox])));
      }
  }
}

template <int D>
void flattening(const Box<D>& cells, ConstView q, ConstView aux, View chi, const FlatteningParams& p) {
  flatteningFrom<D>(cells, q, QPRES, q, QU, aux, AKS, 0, chi, p);
}

template <int D>
void traceDirection(int d, const Box<D>& cells, Real dt, Real dx, Reconstruction kind, ConstView q, ConstView aux,
                    ConstView chi, View qm, View qp, Real pMin) {
  using namespace recon;
  CESF_REQUIRE(d >= 0 && d < D, "traceDirection: direction out of range");
  CESF_REQUIRE(dx > 0 && dt >= 0 && std::isfinite(dt / dx), "traceDirection: needs dx > 0 and dt >= 0");
  if (cells.empty()) return;
  int lo[3], hi[3], gl[3], gh[3];
  boxBounds3(cells, lo, hi);
  grownBounds(cells, d, traceGhost(kind), gl, gh);
  CESF_REQUIRE(holds(q, gl, gh, kNumPrim), "traceDirection: q must hold the cells grown by traceGhost in d");
  CESF_REQUIRE(holds(qm, lo, hi, kNumPrim) && holds(qp, lo, hi, kNumPrim),
               "traceDirection: qm and qp must hold the cells");
  const int ni = hi[0] - lo[0] + 1;
  if (kind == Reconstruction::Godunov) {
    // Step 1 (Godunov). Piecewise constant: both face states are the cell value.
    for (int n = 0; n < kNumPrim; ++n)
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j) {
          const Real* __restrict s = q.rowAt(lo[0], j, k, n);
          Real* __restrict a = qm.rowAt(lo[0], j, k, n);
          Real* __restrict b = qp.rowAt(lo[0], j, k, n);
          for (int i = 0; i < ni; ++i) a[i] = b[i] = s[i];
        }
    return;
  }
  CESF_REQUIRE(holds(aux, lo, hi, ACS + 1), "traceDirection: aux must hold the cells");
  const bool hasChi = chi.p != nullptr;
  CESF_REQUIRE(!hasChi || holds(chi, lo, hi, 1), "traceDirection: chi must hold the cells");
  const Real dtdx = dt / dx;
  const std::ptrdiff_t o = stride(q, d);

  // The roles of the components: the normal velocity and the three carried by u only.
  TraceRow t;
  t.n = ni;
  t.normal = QU + d;
  for (int m = 0, v = 0; v < 3; ++v)
    if (v != d) t.passive[m++] = QU + v;
  t.passive[2] = QQ;
  auto bindRow = [&](int j, int k) {
    for (int n = 0; n < kNumPrim; ++n) {
      t.q[n] = q.rowAt(lo[0], j, k, n);
      t.qm[n] = qm.rowAt(lo[0], j, k, n);
      t.qp[n] = qp.rowAt(lo[0], j, k, n);
    }
    t.c = aux.rowAt(lo[0], j, k, ACS);
  };
  auto chiRow = [&](int j, int k) { return hasChi ? chi.rowAt(lo[0], j, k, 0) : nullptr; };

  const std::size_t w = std::size_t(ni) + 2;  // scratch row length
  if (kind == Reconstruction::PLM) {
    // Step 1 (PLM). Limited, flattened slopes (eqs. 64–65), then the tracing (86).
    Real* S = scratch(w * kNumPrim, 1);
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        bindRow(j, k);
        const Real* c = chiRow(j, k);
        for (int n = 0; n < kNumPrim; ++n) {
          const Real* qr = t.q[n];
          slopeRow(qr - o, qr, qr + o, c, S + n * w, ni);
          t.a[n] = S + n * w;
        }
        tracePLMRow(t, dtdx);
        positivityRow(t, pMin);
      }
    return;
  }

  // PPM. Scratch: per component the edges A, B and (directions 1, 2) the rolling slope
  // rows Sc, Sn and face rows Fl, Fh; for direction 0 one slope and one face row.
  Real* buf = scratch(w * (6 * kNumPrim + 2), 1);
  Real *A[kNumPrim], *B[kNumPrim], *Sc[kNumPrim], *Sn[kNumPrim], *Fl[kNumPrim], *Fh[kNumPrim];
  for (int n = 0; n < kNumPrim; ++n) {
    Real* r = buf + 6 * n * w;
    A[n] = r;
    B[n] = r + w;
    Sc[n] = r + 2 * w;
    Sn[n] = r + 3 * w;
    Fl[n] = r + 4 * w;
    Fh[n] = r + 5 * w;
    t.a[n] = A[n];
    t.b[n] = B[n];
  }
  auto traceRow = [&]() {
    // Step 4 (PPM). Averages (90) and tracing (89); the safeguard.
    tracePPMRow(t, dtdx);
    positivityRow(t, pMin);
  };
  if (d == 0) {
    Real* S = buf + 6 * kNumPrim * w;
    Real* F = S + w;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        bindRow(j, k);
        const Real* c = chiRow(j, k);
        for (int n = 0; n < kNumPrim; ++n) {
          const Real* qr = t.q[n];
          // Step 1. Slopes (64–65) of the cells lo−1 .. hi+1: S[m] belongs to cell lo−1+m.
          slopeRow(qr - 2, qr - 1, qr, nullptr, S, ni + 2);
          // Step 2. Face values (66), each face once: F[m] is the face lo−½+m.
          faceRow(qr - 1, qr, S, S + 1, F, ni + 1);
          // Step 3. Limited, flattened parabolas (69)–(70).
          edgesRow(qr, F, F + 1, c, A[n], B[n], ni);
        }
        traceRow();
      }
    return;
  }
  // Directions 1, 2: march along d so that each slope row and face row is computed
  // once and reused by the next row of cells; `it` runs over the third direction.
  const int td = d == 1 ? 2 : 1;
  for (int it = lo[td]; it <= hi[td]; ++it) {
    auto jOf = [&](int r) { return d == 1 ? r : it; };
    auto kOf = [&](int r) { return d == 1 ? it : r; };
    // Step 1–2 (start). Slopes of the rows lo−1 and lo, and the face lo−½.
    for (int n = 0; n < kNumPrim; ++n) {
      const Real* qr = q.rowAt(lo[0], jOf(lo[d]), kOf(lo[d]), n);
      slopeRow(qr - 2 * o, qr - o, qr, nullptr, Sn[n], ni);
      slopeRow(qr - o, qr, qr + o, nullptr, Sc[n], ni);
      faceRow(qr - o, qr, Sn[n], Sc[n], Fl[n], ni);
    }
    for (int r = lo[d]; r <= hi[d]; ++r) {
      const int j = jOf(r), k = kOf(r);
      bindRow(j, k);
      const Real* c = chiRow(j, k);
      for (int n = 0; n < kNumPrim; ++n) {
        const Real* qr = t.q[n];
        // Step 1. Slopes (64–65) of the row r+1.
        slopeRow(qr, qr + o, qr + 2 * o, nullptr, Sn[n], ni);
        // Step 2. Face values (66) of the face r+½.
        faceRow(qr, qr + o, Sc[n], Sn[n], Fh[n], ni);
        // Step 3. Limited, flattened parabolas (69)–(70).
        edgesRow(qr, Fl[n], Fh[n], c, A[n], B[n], ni);
        std::swap(Sc[n], Sn[n]);
        std::swap(Fl[n], Fh[n]);
      }
      traceRow();
    }
  }
}

}  // namespace cesf::fluid
