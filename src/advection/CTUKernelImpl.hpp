#pragma once
/// \file CTUKernelImpl.hpp
/// \brief The second-order unsplit corner-transport upwind kernel (Colella 1990) for
/// a passive scalar with prescribed face velocities, in the form of the paper's
/// eqs. (53)-(58) with the scalar flux F = u phi.
///
/// Notation: for a cell c and direction d, sm[d](c) and sp[d](c) are the states at
/// its low and high d-faces; the face with index c in direction d is the low face of
/// cell c, so its left state comes from cell c - e_d (sp) and its right state from
/// cell c (sm). u[d](c) is the velocity of that face at t^{n+1/2}; a_d = dt/dx_d.
#include "advection/KernelCommon.hpp"

namespace cesf::advection {

namespace detail {

/// Index of the ordered direction pair (e, f), e != f, among the six of 3D.
constexpr int pairIndex(int e, int f) { return 2 * e + (f > e ? f - 1 : f); }

/// Steps 1-2: limited (or central) slopes and the normal predictor states at
/// t^{n+1/2} on `r`, extrapolated in space and time along direction d with the
/// conservative normal derivative: q +- dq/2 - (a/2) (ubar dq + q (u_hi - u_lo)),
/// i.e. phi + (dx/2) phi_x - (dt/2) (u phi)_x.
template <bool Limit>
inline void normalPredictor(AdvectionWorkspace& ws, const Region& r, int d, Real a) {
  const std::ptrdiff_t o = ws.off[d];
  const Real* __restrict q = ws.phi.data();
  const Real* __restrict ud = ws.u[d].data();
  Real* __restrict sm = ws.sm[d].data();
  Real* __restrict sp = ws.sp[d].data();
  const Real ha = Real(0.5) * a;
  forRows(ws, r, [=](std::ptrdiff_t b, int ni, int, int) {
    // Row pointers: the cell, its low and high neighbours, its high face.
    const Real* __restrict q0 = q + b;
    const Real* __restrict qm = q + b - o;
    const Real* __restrict qp = q + b + o;
    const Real* __restrict ul = ud + b;
    const Real* __restrict uh = ud + b + o;
    Real* __restrict pp = sp + b;
    Real* __restrict pm = sm + b;
    for (int i = 0; i < ni; ++i) {
      const Real dl = q0[i] - qm[i], dr = qp[i] - q0[i];
      const Real dq = Limit ? vanLeerSlope(dl, dr) : Real(0.5) * (dl + dr);
      const Real ulo = ul[i], uhi = uh[i];
      const Real tt = ha * (Real(0.5) * (ulo + uhi) * dq + q0[i] * (uhi - ulo));
      pp[i] = q0[i] + Real(0.5) * dq - tt;
      pm[i] = q0[i] - Real(0.5) * dq - tt;
    }
  });
}

/// The upwind flux on the d-faces of `r` from the states of direction d, each
/// corrected by a per-cell transverse term corr(c) (corr = 0 when no correction):
/// F(c) = upwind(u, sp[d](c - e_d) - corr(c - e_d), sm[d](c) - corr(c)).
template <typename Corr>
inline void correctedFlux(AdvectionWorkspace& ws, const Region& r, int d, Real* __restrict f, Corr&& corr) {
  const std::ptrdiff_t o = ws.off[d];
  const Real* __restrict ud = ws.u[d].data();
  const Real* __restrict sm = ws.sm[d].data();
  const Real* __restrict sp = ws.sp[d].data();
  forRows(ws, r, [&](std::ptrdiff_t b, int ni, int, int) {
    for (int i = 0; i < ni; ++i) {
      const std::ptrdiff_t c = b + i;
      const Real qL = sp[c - o] - corr(c - o);
      const Real qR = sm[c] - corr(c);
      f[c] = upwindFlux(ud[c], qL, qR);
    }
  });
}

template <int D, bool Limit>
void ctuComponent(const Box<D>& valid, const std::array<Real, D>& a, AdvectionWorkspace& ws) {
  constexpr unsigned all = (1u << D) - 1;
  // Step 1-2. Slopes and normal predictor states on the valid box grown by 1, every
  // direction (the q_L, q_R of eq. 54).
  const Region c1 = region(valid, all);
  for (int d = 0; d < D; ++d) normalPredictor<Limit>(ws, c1, d, a[d]);
  // Step 3. Predictor fluxes F~^d, eq. (54), on the d-faces of the valid box grown
  // by 1 in the other directions.
  // In 1D the predictor flux is the final flux (no transverse direction).
  for (int d = 0; d < D; ++d)
    correctedFlux(ws, region(valid, all & ~(1u << d), 1, d), d, D == 1 ? ws.fl[d].data() : ws.ft[d].data(),
                  [](std::ptrdiff_t) { return Real(0); });
  if constexpr (D == 2) {
    // Step 4 (2D). One transverse correction with dt/(2 dx_e), the 2D form of
    // eq. (58): q'' = q - a_e/2 (F~^e(c + e_e) - F~^e(c)); then the final fluxes
    // F^d = upwind(q''_L, q''_R), eq. (57), on the d-faces of the valid box.
    for (int d = 0; d < 2; ++d) {
      const int e = 1 - d;
      const std::ptrdiff_t oe = ws.off[e];
      const Real* __restrict fe = ws.ft[e].data();
      const Real he = Real(0.5) * a[e];
      correctedFlux(ws, region(valid, 0u, 1, d), d, ws.fl[d].data(),
                    [=](std::ptrdiff_t c) { return he * (fe[c + oe] - fe[c]); });
    }
  } else if constexpr (D == 3) {
    // Step 4 (3D). The six secondary predictors: the states of direction e corrected
    // with dt/(3 dx_f) by the predictor flux difference of one other direction f,
    // eq. (56), then F~^{e|f} = upwind(q'_L, q'_R), eq. (55), on the e-faces of the
    // valid box grown by 1 in the third direction g.
    for (int e = 0; e < 3; ++e)
      for (int f = 0; f < 3; ++f) {
        if (f == e) continue;
        const int g = 3 - e - f;
        const std::ptrdiff_t of = ws.off[f];
        const Real* __restrict ff = ws.ft[f].data();
        const Real tf = a[f] / 3;
        correctedFlux(ws, region(valid, 1u << g, 1, e), e, ws.ft2[pairIndex(e, f)].data(),
                      [=](std::ptrdiff_t c) { return tf * (ff[c + of] - ff[c]); });
      }
    // Step 5 (3D). The final, fully corner-coupled states: the states of direction d
    // corrected with dt/(2 dx) by the secondary fluxes F~^{e|f} and F~^{f|e} of both
    // other directions, eq. (58); then F^d = upwind(q''_L, q''_R), eq. (57), on the
    // d-faces of the valid box.
    for (int d = 0; d < 3; ++d) {
      const int e = (d + 1) % 3, f = (d + 2) % 3;
      const std::ptrdiff_t oe = ws.off[e], of = ws.off[f];
      const Real* __restrict fef = ws.ft2[pairIndex(e, f)].data();
      const Real* __restrict ffe = ws.ft2[pairIndex(f, e)].data();
      const Real he = Real(0.5) * a[e], hf = Real(0.5) * a[f];
      correctedFlux(ws, region(valid, 0u, 1, d), d, ws.fl[d].data(), [=](std::ptrdiff_t c) {
        return he * (fef[c + oe] - fef[c]) + hf * (ffe[c + of] - ffe[c]);
      });
    }
  }
}

}  // namespace detail

template <int D>
void ctuAdvanceBox(const Box<D>& valid, View phi, int nComp, const std::array<ConstView, D>& u,
                   const std::array<Real, D>& dx, Real dt, Limiter limiter, AdvectionWorkspace& ws,
                   const std::array<View, D>* flux) {
  using namespace detail;
  constexpr unsigned all = (1u << D) - 1;
  int vlo[3], vhi[3];
  boxBounds3(valid, vlo, vhi);
  ws.define(vlo, vhi, D, true);
  const Region cells2 = region(valid, all, 2);
  CESF_REQUIRE(holds(ConstView(phi), cells2), "ctuAdvanceBox: phi must hold the valid box grown by 2");
  std::array<Real, D> a;
  for (int d = 0; d < D; ++d) {
    a[d] = dt / dx[d];
    const Region f = region(valid, all, 1, d);
    CESF_REQUIRE(holds(u[d], f), "ctuAdvanceBox: face velocities must cover the faces of the valid box grown by 1");
    copyIn(ws, u[d], 0, f, ws.u[d].data());
  }
  for (int n = 0; n < nComp; ++n) {
    copyIn(ws, phi, n, cells2, ws.phi.data());
    if (limiter == Limiter::VanLeer)
      ctuComponent<D, true>(valid, a, ws);
    else
      ctuComponent<D, false>(valid, a, ws);
    // Step 6. The conservative update, eq. (53) (no source term G here).
    conservativeUpdate<D>(valid, phi, n, a, ws, ws.fl, flux);
  }
}

}  // namespace cesf::advection
