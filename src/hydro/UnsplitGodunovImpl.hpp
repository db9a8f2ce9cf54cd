#pragma once
/// \file UnsplitGodunovImpl.hpp
/// \brief Definitions of UnsplitGodunov<D, Physics> (eqs. 53–58, 63).
///
/// Index conventions: the face with index c in direction d is the low d-face of cell c.
/// Face arrays are stored on cell-type boxes whose high end is extended by one in d.
/// qm[d](c) is the state at the low d-face of cell c (the right state of face c), qp[d](c)
/// the state at its high d-face (the left state of face c + e_d).

#include <algorithm>

#include "core/Error.hpp"
#include "hydro/UnsplitGodunov.hpp"

namespace cesf::hydro {

namespace detail {

/// Index of the ordered pair (d | e), d ≠ e, among the six of 3D.
constexpr int pairIndex(int d, int e) { return 2 * d + (e > d ? e - 1 : e); }

/// The d-faces of the cells of b, as a cell-type index box.
template <int D>
Box<D> faceBox(Box<D> b, int d) {
  b.growHi(d, 1);
  return b;
}

/// b grown by one in every direction of D except those listed.
template <int D>
Box<D> growExcept(Box<D> b, int skip0, int skip1 = -1) {
  for (int d = 0; d < D; ++d)
    if (d != skip0 && d != skip1) b.grow(d, 1);
  return b;
}

}  // namespace detail

template <int D, class Physics>
void CTUWorkspace<D, Physics>::define(const Box<D>& v) {
  if (v == valid && q.nComp() == Physics::kNumPrim) return;
  if (q.nComp() == Physics::kNumPrim && v.size() == valid.size()) {
    // Same shape: shift every array to the new box (all of them are written before they
    // are read in a step, so their old values do not matter).
    const IntVect<D> s = v.lo() - valid.lo();
    valid = v;
    for (FArray<D>* f : {&q, &a, &chi, &U0}) f->rebox(shift(f->box(), s));
    for (int d = 0; d < D; ++d)
      for (FArray<D>* f : {&qm[d], &qp[d], &fPred[d], &fFinal[d]}) f->rebox(shift(f->box(), s));
    if (D == 3)
      for (auto& f : fSec) f.rebox(shift(f.box(), s));
    return;
  }
  valid = v;
  const Box<D> g = grow(v, Physics::kGhost);
  const Box<D> c1 = grow(v, 1);
  q.define(g, Physics::kNumPrim);
  a.define(g, Physics::kNumAux);
  chi.define(c1, 1, 1.0);
  U0.define(v, Physics::kNumCons);
  for (int d = 0; d < D; ++d) {
    qm[d].define(c1, Physics::kNumPrim);
    qp[d].define(c1, Physics::kNumPrim);
    fPred[d].define(detail::faceBox(c1, d), Physics::kNumCons);
    fFinal[d].define(detail::faceBox(v, d), Physics::kNumCons);
  }
  if (D == 3)
    for (int d = 0; d < 3; ++d)
      for (int e = 0; e < 3; ++e)
        if (e != d) fSec[detail::pairIndex(d, e)].define(detail::faceBox(c1, d), Physics::kNumCons);
}

template <int D, class Physics>
void UnsplitGodunov<D, Physics>::correctedFluxes(int d, const Box<D>& faces, int e, int f, Real ce, Real cf,
                                                 const FArray<D>* Fe, const FArray<D>* Ff, FArray<D>& out) {
  constexpr int NP = Physics::kNumPrim, NA = Physics::kNumAux, NC = Physics::kNumCons;
  const auto qm = ws_.qm[d].view(), qp = ws_.qp[d].view(), a = ws_.a.view();
  const auto fe = Fe ? Fe->view() : ConstView{}, ff = Ff ? Ff->view() : ConstView{};
  const auto F = out.view();
  const int sd[3] = {d == 0, d == 1, d == 2};
  const int se[3] = {e == 0, e == 1, e == 2};
  const int sf[3] = {f == 0, f == 1, f == 2};
  // The traced state of cell (i, j, k) from `qs`, corrected by the transverse flux
  // differences of that cell (eqs. 56, 58), back in primitives (eqs. 59–62).
  auto state = [&](const ConstView& qs, int i, int j, int k, Real* qo, Real* ao) {
    Real qi[NP], dU[NC];
    for (int n = 0; n < NP; ++n) qi[n] = qs(i, j, k, n);
    for (int n = 0; n < NA; ++n) ao[n] = a(i, j, k, n);
    if (!Fe) {
      for (int n = 0; n < NP; ++n) qo[n] = qi[n];
      return;
    }
    for (int n = 0; n < NC; ++n) {
      dU[n] = -ce * (fe(i + se[0], j + se[1], k + se[2], n) - fe(i, j, k, n));
      if (Ff) dU[n] -= cf * (ff(i + sf[0], j + sf[1], k + sf[2], n) - ff(i, j, k, n));
    }
    phys_.correct(qi, ao, dU, qo);
  };
  forEachCell(faces, [&](int i, int j, int k) {
    Real qL[NP], qR[NP], aL[NA], aR[NA], Fl[NC];
    state(qp, i - sd[0], j - sd[1], k - sd[2], qL, aL);
    state(qm, i, j, k, qR, aR);
    phys_.flux(d, qL, aL, qR, aR, Fl);
    for (int n = 0; n < NC; ++n) F(i, j, k, n) = Fl[n];
  });
}

template <int D, class Physics>
void UnsplitGodunov<D, Physics>::saveAndUpdate(const Box<D>& valid, View U, int d0, int d1,
                                               const std::array<Real, D>& dx, Real dt) {
  constexpr int NC = Physics::kNumCons;
  const auto u0 = ws_.U0.view();
  forEachCell(valid, [&](int i, int j, int k) {
    for (int n = 0; n < NC; ++n) u0(i, j, k, n) = U(i, j, k, n);
  });
  // Eq. (53): U -= Δt/Δx_d (F_{hi} − F_{lo}) for the directions [d0, d1).
  for (int d = d0; d < d1; ++d) {
    const auto F = ws_.fFinal[d].constView();
    const Real c = dt / dx[d];
    const int s[3] = {d == 0, d == 1, d == 2};
    for (int n = 0; n < NC; ++n)
      forEachCell(valid, [&](int i, int j, int k) {
        U(i, j, k, n) -= c * (F(i + s[0], j + s[1], k + s[2], n) - F(i, j, k, n));
      });
  }
}

template <int D, class Physics>
void UnsplitGodunov<D, Physics>::advanceBox(const Box<D>& valid, View U, const std::array<Real, D>& dx, Real dt) {
  using detail::faceBox;
  using detail::growExcept;
  using detail::pairIndex;
  ws_.define(valid);
  dx_ = dx;
  dt_ = dt;
  const Box<D> c1 = grow(valid, 1);
  // Step 1. Primitives and EOS auxiliaries on the ghosted box; flattening (eqs. 74–78).
  phys_.template primitives<D>(grow(valid, Physics::kGhost), U, ws_.q.view(), ws_.a.view());
  phys_.template flattening<D>(c1, ws_.q.view(), ws_.a.view(), ws_.chi.view());
  // Step 2. Traced face states of every direction on the cells of valid grown by one
  // (eqs. 64–90): the q_L, q_R of eq. (54).
  for (int d = 0; d < D; ++d)
    phys_.template trace<D>(d, c1, dt, dx[d], ws_.q.view(), ws_.a.view(), ws_.chi.view(), ws_.qm[d].view(),
                            ws_.qp[d].view());
  if (D == 1) {
    // One direction: the predictor flux is the flux of eq. (53).
    correctedFluxes(0, faceBox(valid, 0), 0, 0, 0, 0, nullptr, nullptr, ws_.fFinal[0]);
  } else {
    // Step 3. Predictor fluxes F̃^d (eq. 54) on the d-faces of valid grown by one in
    // the transverse directions.
    for (int d = 0; d < D; ++d)
      correctedFluxes(d, faceBox(growExcept(valid, d), d), d, d, 0, 0, nullptr, nullptr, ws_.fPred[d]);
    if (D == 2) {
      // Step 4 (2D). Final fluxes: states corrected by the other direction's predictor
      // flux with Δt/(2Δ) (eq. 58 with one transverse direction).
      for (int d = 0; d < 2; ++d) {
        const int e = 1 - d;
        correctedFluxes(d, faceBox(valid, d), e, e, dt / (2 * dx[e]), 0, &ws_.fPred[e], nullptr, ws_.fFinal[d]);
      }
    } else {
      // Step 4 (3D). Six secondary fluxes F̃^{d|e} (eqs. 55–56): d-states corrected by the
      // e predictor with Δt/(3Δe), on d-faces of valid grown by one in the third direction.
      for (int d = 0; d < D; ++d)
        for (int e = 0; e < D; ++e) {
          if (e == d) continue;
          const int f = 3 - d - e;
          Box<D> b = valid;
          b.grow(f, 1);
          correctedFluxes(d, faceBox(b, d), e, e, dt / (3 * dx[e]), 0, &ws_.fPred[e], nullptr,
                          ws_.fSec[pairIndex(d, e)]);
        }
      // Step 5 (3D). Corner-coupled final fluxes (eqs. 57–58): d-states corrected by
      // F̃^{e|f} and F̃^{f|e} with Δt/(2Δ).
      for (int d = 0; d < D; ++d) {
        const int e = (d + 1) % 3, f = (d + 2) % 3;
        correctedFluxes(d, faceBox(valid, d), e, f, dt / (2 * dx[e]), dt / (2 * dx[f]), &ws_.fSec[pairIndex(e, f)],
                        &ws_.fSec[pairIndex(f, e)], ws_.fFinal[d]);
      }
    }
  }
  // Step 6. The conservative update of eq. (63a) (no sources yet), keeping Uⁿ for eq. (63c).
  saveAndUpdate(valid, U, 0, D, dx, dt);
  // Step 7. Time-centred sources, eqs. (63b)–(63d).
  phys_.template sources<D>(valid, ws_.U0.constView(), U, dt);
}

template <int D, class Physics>
void UnsplitGodunov<D, Physics>::sweepBox(int d, const Box<D>& valid, View U, const std::array<Real, D>& dx, Real dt,
                                          bool sources) {
  ws_.define(valid);
  const Box<D> c1 = grow(valid, 1);
  // Step 1. Primitives, flattening and the tracing of direction d only.
  phys_.template primitives<D>(grow(valid, Physics::kGhost), U, ws_.q.view(), ws_.a.view());
  phys_.template flattening<D>(c1, ws_.q.view(), ws_.a.view(), ws_.chi.view());
  phys_.template trace<D>(d, c1, dt, dx[d], ws_.q.view(), ws_.a.view(), ws_.chi.view(), ws_.qm[d].view(),
                          ws_.qp[d].view());
  // Step 2. The d-fluxes of valid and the one-direction update.
  correctedFluxes(d, detail::faceBox(valid, d), d, d, 0, 0, nullptr, nullptr, ws_.fFinal[d]);
  saveAndUpdate(valid, U, d, d + 1, dx, dt);
  if (sources) phys_.template sources<D>(valid, ws_.U0.constView(), U, dt);
}

}  // namespace cesf::hydro
