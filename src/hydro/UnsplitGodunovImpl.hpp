#pragma once
/// \file UnsplitGodunovImpl.hpp
/// \brief Definitions of UnsplitGodunov<D, Physics> (eqs. 53–58, 63).
///
/// Index conventions: the face with index c in direction d is the low d-face of cell c;
/// face arrays live on node boxes (`surroundingNodes`). qm[d](c) is the state at the low
/// d-face of cell c (the right state of face c), qp[d](c) the state at its high d-face
/// (the left state of face c + e_d). A row of faces normal to d at (j, k) thus takes its
/// left states from the qp row of the cells shifted by −e_d and its right states from the
/// qm row at (j, k): pointers, no gather.

#include <algorithm>
#include <array>
#include <limits>

#include <fmt/format.h>

#include "core/Error.hpp"
#include "hydro/UnsplitGodunov.hpp"

namespace cesf::hydro {

namespace detail {

/// After `fluxRow` failed on a row of n faces (the first face's right cell `first`,
/// normal d): solves face by face to find the failing one and throws the solver's error
/// again with that face named (its right cell as the site; the left is first − e_d).
/// Throws `e` itself if every face alone succeeds.
template <class Physics, class RowsP, class RowsA, class RowsF>
[[noreturn]] void locateFailedFace(const Physics& phys, int d, int n, const RowsP& qL, const RowsA& aL,
                                   const RowsP& qR, const RowsA& aR, const RowsF& F, const RunError& e,
                                   std::array<int, 3> first) {
  for (int i = 0; i < n; ++i) {
    RowsP ql, qr;
    RowsA al, ar;
    RowsF f;
    for (std::size_t m = 0; m < ql.size(); ++m) {
      ql[m] = qL[m] + i;
      qr[m] = qR[m] + i;
    }
    for (std::size_t m = 0; m < al.size(); ++m) {
      al[m] = aL[m] + i;
      ar[m] = aR[m] + i;
    }
    for (std::size_t m = 0; m < f.size(); ++m) f[m] = F[m] + i;
    try {
      phys.fluxRow(d, 1, ql, al, qr, ar, f);
    } catch (const RunError& one) {
      std::array<int, 3> c = first;
      c[0] += i;
      const char* axis = "xyz";
      throw RunError(fmt::format("the Riemann problem on the {}-face between cells ({}, {}, {}) and ({}, {}, {}): {}",
                                 axis[d], c[0] - (d == 0), c[1] - (d == 1), c[2] - (d == 2), c[0], c[1], c[2],
                                 one.what()),
                     FailureSite{one.site().phase, true, c, one.site().state});
    }
  }
  throw e;
}

/// Index of the ordered pair (d | e), d ≠ e, among the six of 3D.
constexpr int pairIndex(int d, int e) { return 2 * d + (e > d ? e - 1 : e); }

/// b grown by one in every direction of D except those listed.
template <int D>
Box<D> growExcept(Box<D> b, int skip0, int skip1 = -1) {
  for (int d = 0; d < D; ++d)
    if (d != skip0 && d != skip1) b.grow(d, 1);
  return b;
}

/// One stage of the plane pipeline of the 3D step (UnsplitGodunov::computeFluxes): the
/// planes along z of the stage's box, computed in order, each once.
template <int D>
struct PlaneStage {
  Box<D> box;
  int next = 0;  ///< the first plane not yet computed
  PlaneStage() = default;
  explicit PlaneStage(const Box<D>& b) : box(b), next(b.lo(2)) {}
  /// Runs `run` on the planes of box from next up to min(upto, its last), if any.
  template <class Run>
  void advanceTo(int upto, Run&& run) {
    const int last = std::min(upto, box.hi(2));
    if (box.empty() || last < next) return;
    IntVect<D> lo = box.lo(), hi = box.hi();
    lo[2] = next;
    hi[2] = last;
    run(Box<D>(lo, hi, box.type()));
    next = last + 1;
  }
  bool done() const { return box.empty() || next > box.hi(2); }
};

}  // namespace detail

template <int D>
void BoxFluxes<D>::define(const Box<D>& cells, int nComp) {
  // Every face is written before it is read: the storage is reused from box to box
  // (its values unspecified; new arrays start at 0).
  for (int d = 0; d < D; ++d) f[d].reshapeScratch(surroundingNodes(cells, d), nComp);
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::Workspace::define(const Box<D>& v, int planeSlab) {
  constexpr int NPr = Physics::kNumPrim, NCo = Physics::kNumCons;
  rowLen = v.size(0) + 3;  // a row of faces of the box grown by one
  const std::size_t rowsNeeded = static_cast<std::size_t>(2 * NPr + NCo) * static_cast<std::size_t>(rowLen);
  if (rows.size() < rowsNeeded) rows.resize(rowsNeeded);
  if (v == valid && slab == planeSlab && q.nComp() == NPr) return;
  // Every array is written before it is read in a step, so their old values do not
  // matter: a new workspace starts at 0, one that held another box reuses its storage
  // (for a box of the same shape the arrays just move to it).
  valid = v;
  slab = planeSlab;
  // The planes of an array that the 3D pipeline has alive at once (computeFluxes3D): in a
  // turn its producer writes up to its lag above the turn's target P, and its readers read
  // from their first plane of the turn (P − slab + 1 + their lag) less the planes below it
  // they reach; the stretch between is slab + (producer's lag − reader's lag + reach),
  // the largest over the readers. Planes R apart share memory, so R must be at least
  // that (a smaller R changes the fluxes: the unit test of the slabs).
  //  - q, aux: written by the primitives; read by the flattening and the tracing (reach
  //    kGhost − 1 below, as above) and by the Riemann solves of every pass, the finals
  //    lowest (their left cells: reach 1);
  //  - χ: written by the flattening, read by the tracing of its own cell (reach 0);
  //  - traced states and their TracedAux values: written by the tracing, read by every
  //    face pass, the finals lowest (left cells: reach 1);
  //  - predictor fluxes: written by the predictors, read by the secondaries (the
  //    increments of their left cells: reach 1);
  //  - secondary fluxes: written by the secondaries, read by the finals (likewise).
  const auto ring = [&](int stretch) {
    return planeSlab > 0 ? planeSlab + stretch : std::numeric_limits<int>::max();
  };
  const int rQA = ring(std::max(kLagPrimitives - kLagTrace + (Physics::kGhost - 1), kLagPrimitives - kLagFinal + 1));
  const int rChi = ring(kLagFlattening - kLagTrace);
  const int rTraced = ring(kLagTrace - kLagFinal + 1);
  const int rPred = ring(kLagPredictor - kLagSecondary + 1);
  const int rSec = ring(kLagSecondary - kLagFinal + 1);
  const Box<D> g = grow(v, Physics::kGhost);
  const Box<D> c1 = grow(v, 1);
  // The passes read and write these row by row, many components of a row at a time: the
  // components of a row lie together (FArrayLayout::Rows, PlaneRingArray's layout).
  q.reshapeScratch(g, NPr, rQA);
  a.reshapeScratch(g, std::max(Physics::kNumAux, 1), rQA);
  chi.reshapeScratch(c1, 1, rChi);
  U0.reshapeScratch(v, NCo, FArrayLayout::Rows);
  for (int d = 0; d < D; ++d) {
    qm[d].reshapeScratch(c1, NPr, rTraced);
    qp[d].reshapeScratch(c1, NPr, rTraced);
    fPred[d].reshapeScratch(surroundingNodes(c1, d), NCo, rPred);
    if (NT > 0) {  // written by the tracing before the corrections read them
      tm[d].reshapeScratch(c1, NT, rTraced);
      tp[d].reshapeScratch(c1, NT, rTraced);
    }
  }
  if (D == 3)
    for (int d = 0; d < 3; ++d)
      for (int e = 0; e < 3; ++e)
        if (e != d) fSec[detail::pairIndex(d, e)].reshapeScratch(surroundingNodes(c1, d), NCo, rSec);
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::prepareSpans(const Box<D>& valid, const CellMasks& masks) {
  // With absent cells in valid grown by 1, each row's span of present cells
  // (Workspace::restricted).
  ws_.restricted = false;
  if (!masks.present.p) return;
  const Box<D> g = grow(valid, Physics::kGhost);
  CESF_REQUIRE(masks.present.contains(g.lo(0), D > 1 ? g.lo(1) : 0, D > 2 ? g.lo(2) : 0) &&
                   masks.present.contains(g.hi(0), D > 1 ? g.hi(1) : 0, D > 2 ? g.hi(2) : 0),
               "UnsplitGodunov: the presence mask must cover the box grown by kGhost");
  int lo[3], hi[3];
  boxBounds3(grow(valid, 1), lo, hi);
  const std::size_t rows = static_cast<std::size_t>(hi[1] - lo[1] + 1) * static_cast<std::size_t>(hi[2] - lo[2] + 1);
  ws_.spanJ0 = lo[1];
  ws_.spanK0 = lo[2];
  ws_.spanNj = hi[1] - lo[1] + 1;
  ws_.spanLo.assign(rows, 0);
  ws_.spanHi.assign(rows, -1);
  std::size_t r = 0;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j, ++r) {
      int first = hi[0] + 1, last = lo[0] - 1;
      for (int i = lo[0]; i <= hi[0]; ++i)
        if (masks.present(i, j, k) != 0) {
          first = std::min(first, i);
          last = i;
        }
      ws_.spanLo[r] = first;
      ws_.spanHi[r] = last;
      ws_.restricted = ws_.restricted || first != lo[0] || last != hi[0];
    }
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::primitivesOn(const Box<D>& cells, const Box<D>& valid, ConstView U,
                                              const CellMasks& masks) {
  const View q = ws_.q.view(), a = ws_.a.view();
  // The directional auxiliaries (DirectionalAux) of direction d: read by the tracing and
  // the Riemann solves on the traced cells c1, by the flattening on c1 grown by 1 along d
  // (fluid::kFlatteningAuxGhost = 1).
  std::array<Box<D>, D> waveBoxes;
  for (int d = 0; d < D; ++d) {
    waveBoxes[d] = grow(valid, 1);
    waveBoxes[d].grow(d, 1);
  }
  auto primitives = [&](const Box<D>& b) {
    if constexpr (DirectionalAux<Physics, D>)
      phys_.template primitives<D>(b, U, q, a, waveBoxes);
    else
      phys_.template primitives<D>(b, U, q, a);
  };
  // Everywhere, or on the runs of present cells of each row, with the absent-cell state in
  // absent cells.
  if (!masks.present.p) {
    primitives(cells);
    return;
  }
  Real qh[NP], ah[NA > 0 ? NA : 1];
  phys_.absentState(qh, ah);
  int lo[3], hi[3];
  boxBounds3(cells, lo, hi);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0];) {
        const bool on = masks.present(i, j, k) != 0;
        int e = i;
        while (e + 1 <= hi[0] && (masks.present(e + 1, j, k) != 0) == on) ++e;
        if (on) {
          primitives(Box<D>(IntVect<D>::fromIJK(i, j, k), IntVect<D>::fromIJK(e, j, k)));
        } else {
          for (int c = i; c <= e; ++c) {
            for (int n = 0; n < NP; ++n) q(c, j, k, n) = qh[n];
            for (int n = 0; n < NA; ++n) a(c, j, k, n) = ah[n];
          }
        }
        i = e + 1;
      }
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::flatteningOn(const Box<D>& cells, const CellMasks& masks) {
  // The flattening coefficient χ (eqs. 74–78); 0 where the caller asks for first order,
  // so that the traced states there are the cell's own plus the half-step source of the
  // tracing (eqs. 86, 136: the centring in time, which first order in space keeps).
  phys_.template flattening<D>(cells, ws_.q.constView(), ws_.a.constView(), ws_.chi.view());
  if (masks.firstOrder.p) {
    const View chi = ws_.chi.view();
    forEachCell(cells, [&](int i, int j, int k) {
      if (masks.firstOrder(i, j, k) != 0) chi(i, j, k) = 0;
    });
  }
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::traceOn(int d, const Box<D>& cells, const std::array<Real, D>& dx, Real dt,
                                         ConstView carried, bool corrected) {
  // Traced face states of direction d (eqs. 64–90): the q_L, q_R of eq. (54); with
  // TracedAux (3D), the values of each traced state for its corrections, when the step
  // has corrections (not a split sweep). Restricted: on each row's span of present cells
  // (the tracing is cell by cell, so a cell's states do not depend on the region),
  // consecutive rows of one span together.
  const ConstView q = ws_.q.constView(), a = ws_.a.constView();
  const auto trace = [&](const Box<D>& b) {
    if constexpr (NT > 0) {
      phys_.template trace<D>(d, b, dt, dx[d], q, a, ws_.chi.constView(), carried, ws_.qm[d].view(),
                              ws_.qp[d].view(), corrected ? ws_.tm[d].view() : View{},
                              corrected ? ws_.tp[d].view() : View{});
    } else {
      phys_.template trace<D>(d, b, dt, dx[d], q, a, ws_.chi.constView(), carried, ws_.qm[d].view(),
                              ws_.qp[d].view());
    }
  };
  if (!ws_.restricted) {
    trace(cells);
    return;
  }
  int lo[3], hi[3];
  boxBounds3(cells, lo, hi);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1];) {
      const auto [first, last] = span(j, k);
      int e = j;
      while (e + 1 <= hi[1] && span(e + 1, k) == std::make_pair(first, last)) ++e;
      const int f0 = std::max(first, lo[0]), l0 = std::min(last, hi[0]);
      if (f0 <= l0) trace(Box<D>(IntVect<D>::fromIJK(f0, j, k), IntVect<D>::fromIJK(l0, e, k)));
      j = e + 1;
    }
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::primitivesAndTrace(const Box<D>& valid, ConstView U, const std::array<Real, D>& dx,
                                                    Real dt, const CellMasks& masks, ConstView carried,
                                                    bool allDirections, int onlyDir) {
  Stopwatch sw;
  // Step 1. Primitives and auxiliaries on the ghosted box; each row's span of present
  // cells (restricted).
  prepareSpans(valid, masks);
  primitivesOn(grow(valid, Physics::kGhost), valid, U, masks);
  // Step 2. The flattening coefficient χ on the cells that are traced.
  flatteningOn(grow(valid, 1), masks);
  timers_.primitives += sw.lap();
  // Step 3. Traced face states of every direction (or of onlyDir) on the cells of valid
  // grown by one.
  for (int d = 0; d < D; ++d)
    if (allDirections || d == onlyDir) traceOn(d, grow(valid, 1), dx, dt, carried, allDirections);
  timers_.tracing += sw.lap();
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
std::pair<int, int> UnsplitGodunov<D, Physics>::span(int j, int k) const {
  const std::size_t r = static_cast<std::size_t>(k - ws_.spanK0) * static_cast<std::size_t>(ws_.spanNj) +
                        static_cast<std::size_t>(j - ws_.spanJ0);
  return {ws_.spanLo[r], ws_.spanHi[r]};
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::facePass(int d, const Box<D>& faces, int e, int f, Real ce, Real cf,
                                          ConstView fe, ConstView ff, View F, const CellMasks& masks) {
  const ConstView qm = ws_.qm[d].constView(), qp = ws_.qp[d].constView(), a = ws_.a.constView();
  const bool corrected = fe.p != nullptr, twoCorrections = ff.p != nullptr;
  const ConstView tm = NT > 0 && corrected ? ws_.tm[d].constView() : ConstView{},
                  tp = NT > 0 && corrected ? ws_.tp[d].constView() : ConstView{};
  const int sd[3] = {d == 0, d == 1, d == 2};
  const int se[3] = {e == 0, e == 1, e == 2};
  const int sf[3] = {f == 0, f == 1, f == 2};
  int lo[3], hi[3];
  boxBounds3(faces, lo, hi);
  const int nAll = hi[0] - lo[0] + 1;
  if (nAll <= 0) return;
  CESF_REQUIRE(nAll <= ws_.rowLen, "UnsplitGodunov: a face row is longer than the workspace rows");
  // Row scratch: corrected left and right states, and the conserved increments.
  Real* base = ws_.rows.data();
  RowsOut<NP> cL, cR;
  RowsOut<NC> dU;
  for (int m = 0; m < NP; ++m) {
    cL[m] = base + m * ws_.rowLen;
    cR[m] = base + (NP + m) * ws_.rowLen;
  }
  for (int m = 0; m < NC; ++m) dU[m] = base + (2 * NP + m) * ws_.rowLen;
  RowsIn<NC> dUin;
  for (int m = 0; m < NC; ++m) dUin[m] = dU[m];

  // The conserved increment of the n cells of a row starting at (i0, j, k) (eqs. 56, 58):
  // dU = −ce (Fe(c + e_e) − Fe(c)) − cf (Ff(c + e_f) − Ff(c)), then the corrected states.
  auto correctRow = [&](const RowsIn<NP>& qs, const RowsIn<NA>& as, const RowsIn<NT>& ts, int i0, int j, int k,
                        const RowsOut<NP>& qo, int n) {
    for (int m = 0; m < NC; ++m) {
      const Real* __restrict eh = fe.rowAt(i0 + se[0], j + se[1], k + se[2], m);
      const Real* __restrict el = fe.rowAt(i0, j, k, m);
      Real* __restrict du = dU[m];
      for (int i = 0; i < n; ++i) du[i] = -ce * (eh[i] - el[i]);
      if (twoCorrections) {
        const Real* __restrict fh = ff.rowAt(i0 + sf[0], j + sf[1], k + sf[2], m);
        const Real* __restrict fl = ff.rowAt(i0, j, k, m);
        for (int i = 0; i < n; ++i) du[i] -= cf * (fh[i] - fl[i]);
      }
    }
    if constexpr (NT > 0)
      phys_.correctRow(d, n, qs, as, ts, dUin, qo);
    else
      phys_.correctRow(d, n, qs, as, dUin, qo);
  };

  Stopwatch sw;
  double& solveTimer = corrected ? timers_.finalSolves : timers_.predictorSolves;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      // Step 0. The faces of the row to solve: all, or (restricted) those whose two cells
      // lie in their rows' spans of present cells; the others have an absent side, flux 0.
      int i0 = lo[0], n = nAll;
      if (ws_.restricted) {
        const auto [aR0, bR0] = span(j, k);
        const auto [aL0, bL0] = span(j - sd[1], k - sd[2]);
        const int first = std::max({lo[0], aR0, aL0 + sd[0]}), last = std::min({hi[0], bR0, bL0 + sd[0]});
        i0 = first;
        n = std::max(0, last - first + 1);
        for (int m = 0; m < NC; ++m) {
          Real* f = F.rowAt(lo[0], j, k, m);
          for (int i = lo[0]; i < first && i <= hi[0]; ++i) f[i - lo[0]] = 0;
          for (int i = std::max(last + 1, lo[0]); i <= hi[0]; ++i) f[i - lo[0]] = 0;
        }
        if (n == 0) {
          solveTimer += sw.lap();
          continue;
        }
      }
      // Step 1. The rows of the left cells (shifted by −e_d) and of the right cells.
      const int il = i0 - sd[0], jl = j - sd[1], kl = k - sd[2];
      RowsIn<NP> qL, qR;
      RowsIn<NA> aL, aR;
      for (int m = 0; m < NP; ++m) {
        qL[m] = qp.rowAt(il, jl, kl, m);
        qR[m] = qm.rowAt(i0, j, k, m);
      }
      for (int m = 0; m < NA; ++m) {
        aL[m] = a.rowAt(il, jl, kl, m);
        aR[m] = a.rowAt(i0, j, k, m);
      }
      RowsOut<NC> Fr;
      for (int m = 0; m < NC; ++m) Fr[m] = F.rowAt(i0, j, k, m);
      // Step 2. The transverse corrections of both sides, when this pass has them. (One
      // clock reading per part and row: the previous row's last reading starts this one.)
      if (corrected) {
        RowsIn<NT> tL, tR;
        for (int m = 0; m < NT; ++m) {
          tL[m] = tp.rowAt(il, jl, kl, m);
          tR[m] = tm.rowAt(i0, j, k, m);
        }
        correctRow(qL, aL, tL, il, jl, kl, cL, n);
        correctRow(qR, aR, tR, i0, j, k, cR, n);
        for (int m = 0; m < NP; ++m) {
          qL[m] = cL[m];
          qR[m] = cR[m];
        }
        timers_.corrections += sw.lap();
      }
      // Step 3. The Riemann solves of the row (eqs. 54, 55, 57). A solve that fails is
      // found again face by face, so that the diagnosis names its face (no cost otherwise).
      try {
        phys_.fluxRow(d, n, qL, aL, qR, aR, Fr);
      } catch (const RunError& e) {
        detail::locateFailedFace(phys_, d, n, qL, aL, qR, aR, Fr, e, std::array<int, 3>{i0, j, k});
      }
      // Step 4. No flux through a face with an absent side.
      if (masks.present.p)
        for (int i = 0; i < n; ++i)
          if (masks.present(i0 + i - sd[0], jl, kl) == 0 || masks.present(i0 + i, j, k) == 0)
            for (int m = 0; m < NC; ++m) Fr[m][i] = 0;
      solveTimer += sw.lap();
    }
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::computeFluxes(const Box<D>& valid, ConstView U, const std::array<Real, D>& dx,
                                               Real dt, BoxFluxes<D>& F, const CellMasks& masks, ConstView carried) {
  using detail::growExcept;
  ws_.define(valid, D == 3 ? planeSlab_ : 0);  // 3D: the plane pipeline's arrays
  F.define(valid, NC);
  if constexpr (D == 3) {
    computeFluxes3D(valid, U, dx, dt, F, masks, carried);
    return;
  }
  // Steps 1–4. Primitives, flattening, the traced states of every direction.
  primitivesAndTrace(valid, U, dx, dt, masks, carried, true, 0);
  if (D == 1) {
    // One direction: the predictor flux is the flux of eq. (53).
    facePass(0, surroundingNodes(valid, 0), 0, 0, 0, 0, {}, {}, F.f[0].view(), masks);
    return;
  }
  // Step 5. Predictor fluxes F̃^d (eq. 54) on the d-faces of valid grown by one in the
  // transverse directions.
  for (int d = 0; d < D; ++d)
    facePass(d, surroundingNodes(growExcept(valid, d), d), d, d, 0, 0, {}, {}, ws_.fPred[d].view(), masks);
  // Step 6 (2D). Final fluxes: states corrected by the other direction's predictor flux
  // with Δt/(2Δ) (eq. 58 with one transverse direction).
  for (int d = 0; d < D; ++d) {
    const int e = 1 - d;
    facePass(d, surroundingNodes(valid, d), e, e, dt / (2 * dx[e]), 0, ws_.fPred[e].constView(), {}, F.f[d].view(),
             masks);
  }
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::computeFluxes3D(const Box<D>& valid, ConstView U, const std::array<Real, D>& dx,
                                                 Real dt, BoxFluxes<D>& F, const CellMasks& masks, ConstView carried) {
  if constexpr (D == 3) {
    using detail::growExcept;
    using detail::pairIndex;
    using detail::PlaneStage;
    // The stages of the 3D step, each on its box: primitives (Step 1), flattening (Step 2),
    // tracing (Step 3), predictor fluxes F̃^d (Step 5, eq. 54), six secondary fluxes
    // F̃^{d|e} (Step 6, eqs. 55–56: d-states corrected by the e predictor with Δt/(3Δe), on
    // the d-faces of valid grown by one in the third direction), corner-coupled final fluxes
    // (Step 7, eqs. 57–58: d-states corrected by F̃^{e|f} and F̃^{f|e} with Δt/(2Δ)).
    //
    // They run as a pipeline along z (planeSlab_ planes a turn, each stage a fixed number of
    // planes ahead of the next), not stage after stage over the whole box: what a stage
    // writes is read by the next ones while it is still in cache (a 32³ box's traced states
    // and fluxes are ~150 MB; a few planes of them are a few MB), and the arrays' planes
    // repeat in memory after those alive at once (Workspace::define), so that a stage also
    // writes into memory still in cache, not into lines fetched from main memory first
    // (PlaneRingArray). Every stage computes each of its planes once, from inputs computed
    // before, so the results are those of the stages in sequence, bit for bit. A stage may
    // read its inputs up to R planes above the plane it writes (its upward reach; planes
    // below are always done), so it runs R planes behind them:
    //  - finals at plane p read the secondaries F̃^{z|e} of faces p and p + 1 (the z-faces of
    //    cell p): reach 1;
    //  - secondaries read the predictor F̃^z of faces p and p + 1 likewise: reach 1;
    //  - predictors at face p read the traced states of cells p − 1 and p: reach 0;
    //  - the tracing reads χ of its own cell (χ lives on the traced cells only): reach 0,
    //    and q, aux up to kGhost − 1 planes above (they live on valid grown by kGhost, the
    //    traced cells on valid grown by 1, and a stencil is the same in every cell);
    //  - the flattening reads q, aux up to kGhost − 1 planes above likewise.
    // (The lags kLag* are the class's: Workspace::define derives the arrays' rings from them.)
    const Box<D> g = grow(valid, Physics::kGhost), c1 = grow(valid, 1);
    PlaneStage<D> prim(g), flat(c1);
    std::array<PlaneStage<D>, 3> trace{PlaneStage<D>(c1), PlaneStage<D>(c1), PlaneStage<D>(c1)};
    std::array<PlaneStage<D>, 3> pred, fin;
    std::array<PlaneStage<D>, 6> sec;
    for (int d = 0; d < 3; ++d) {
      pred[d] = PlaneStage<D>(surroundingNodes(growExcept(valid, d), d));
      fin[d] = PlaneStage<D>(surroundingNodes(valid, d));
      for (int e = 0; e < 3; ++e)
        if (e != d) {
          Box<D> b = valid;
          b.grow(3 - d - e, 1);
          sec[pairIndex(d, e)] = PlaneStage<D>(surroundingNodes(b, d));
        }
    }
    prepareSpans(valid, masks);
    Stopwatch sw;
    // One turn: every stage up to its planes for target plane P (the last turn: all).
    auto turn = [&](int P) {
      prim.advanceTo(P + kLagPrimitives, [&](const Box<D>& b) { primitivesOn(b, valid, U, masks); });
      flat.advanceTo(P + kLagFlattening, [&](const Box<D>& b) { flatteningOn(b, masks); });
      timers_.primitives += sw.lap();
      for (int d = 0; d < 3; ++d)
        trace[d].advanceTo(P + kLagTrace, [&](const Box<D>& b) { traceOn(d, b, dx, dt, carried, true); });
      timers_.tracing += sw.lap();
      for (int d = 0; d < 3; ++d)
        pred[d].advanceTo(P + kLagPredictor, [&](const Box<D>& b) {
          facePass(d, b, d, d, 0, 0, {}, {}, ws_.fPred[d].view(), masks);
        });
      for (int d = 0; d < 3; ++d)
        for (int e = 0; e < 3; ++e) {
          if (e == d) continue;
          sec[pairIndex(d, e)].advanceTo(P + kLagSecondary, [&](const Box<D>& b) {
            facePass(d, b, e, e, dt / (3 * dx[e]), 0, ws_.fPred[e].constView(), {}, ws_.fSec[pairIndex(d, e)].view(),
                     masks);
          });
        }
      for (int d = 0; d < 3; ++d) {
        const int e = (d + 1) % 3, f = (d + 2) % 3;
        fin[d].advanceTo(P + kLagFinal, [&](const Box<D>& b) {
          facePass(d, b, e, f, dt / (2 * dx[e]), dt / (2 * dx[f]), ws_.fSec[pairIndex(e, f)].constView(),
                   ws_.fSec[pairIndex(f, e)].constView(), F.f[d].view(), masks);
        });
      }
      sw.lap();  // the face passes keep their own timers
    };
    // The first turn's target: the primitives' first planes; the last turn's: all of every
    // stage (a slab of at least the box's height: every stage over its box in the first).
    // Every stage's box ends at most kLagPrimitives planes above the finals' last plane (the
    // top z-faces, valid.hi + 1): the turn of that target completes them all.
    const long first = long(g.lo(2)) - kLagPrimitives - 1;
    for (long P = first + planeSlab_;; P += planeSlab_) {
      turn(int(std::min<long>(P, std::numeric_limits<int>::max() - kLagPrimitives)));
      if (P >= valid.hi(2) + 1) break;
    }
    for (const PlaneStage<D>* s : {&prim, &flat, &trace[0], &trace[1], &trace[2], &pred[0], &pred[1], &pred[2],
                                   &sec[0], &sec[1], &sec[2], &sec[3], &sec[4], &sec[5], &fin[0], &fin[1], &fin[2]})
      CESF_REQUIRE(s->done(), "UnsplitGodunov: a stage of the plane pipeline left planes undone");
  }
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::update(const Box<D>& valid, View U, const BoxFluxes<D>& F,
                                        const std::array<Real, D>& dx, Real dt) {
  Stopwatch sw;
  int lo[3], hi[3];
  boxBounds3(valid, lo, hi);
  const int n = hi[0] - lo[0] + 1;
  // Eq. (53): U −= Δt/Δx_d (F_{hi} − F_{lo}), direction after direction.
  for (int d = 0; d < D; ++d) {
    const ConstView f = F.f[d].constView();
    CESF_REQUIRE(f.contains(lo[0], lo[1], lo[2]) && f.contains(hi[0] + (d == 0), hi[1] + (d == 1), hi[2] + (d == 2)),
                 "UnsplitGodunov::update: the fluxes must cover the faces of the box");
    const Real c = dt / dx[d];
    const int s[3] = {d == 0, d == 1, d == 2};
    for (int m = 0; m < NC; ++m)
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j) {
          Real* __restrict u = U.rowAt(lo[0], j, k, m);
          const Real* __restrict fl = f.rowAt(lo[0], j, k, m);
          const Real* __restrict fh = f.rowAt(lo[0] + s[0], j + s[1], k + s[2], m);
          for (int i = 0; i < n; ++i) u[i] -= c * (fh[i] - fl[i]);
        }
  }
  timers_.update += sw.lap();
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::sources(const Box<D>& valid, ConstView U0, View U1, Real dt, View carried) {
  Stopwatch sw;
  phys_.template sources<D>(valid, U0, U1, dt, carried);
  timers_.sources += sw.lap();
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::advanceBox(const Box<D>& valid, View U, const std::array<Real, D>& dx, Real dt,
                                            View carried) {
  // Part 1. The face fluxes (eqs. 54–58).
  computeFluxes(valid, U, dx, dt, fluxes_, CellMasks{}, carried);
  // Part 2. Uⁿ kept for eq. (63c), then the conservative update of eq. (53).
  const View u0 = ws_.U0.view();
  forEachCell(valid, [&](int i, int j, int k) {
    for (int m = 0; m < NC; ++m) u0(i, j, k, m) = U(i, j, k, m);
  });
  update(valid, U, fluxes_, dx, dt);
  // Part 3. Time-centred sources, eqs. (63b)–(63d).
  sources(valid, ws_.U0.constView(), U, dt, carried);
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void UnsplitGodunov<D, Physics>::sweepBox(int d, const Box<D>& valid, View U, const std::array<Real, D>& dx, Real dt,
                                          bool withSources, View carried) {
  ws_.define(valid, 0);  // whole arrays: the sweep runs its stages over the whole box
  fluxes_.define(valid, NC);
  // Step 1. Primitives, flattening and the tracing of direction d only.
  primitivesAndTrace(valid, U, dx, dt, CellMasks{}, carried, false, d);
  // Step 2. The d-fluxes of valid and the one-direction update.
  facePass(d, surroundingNodes(valid, d), d, d, 0, 0, {}, {}, fluxes_.f[d].view(), CellMasks{});
  const View u0 = ws_.U0.view();
  forEachCell(valid, [&](int i, int j, int k) {
    for (int m = 0; m < NC; ++m) u0(i, j, k, m) = U(i, j, k, m);
  });
  Stopwatch sw;
  const ConstView f = fluxes_.f[d].constView();
  const Real c = dt / dx[d];
  const int s[3] = {d == 0, d == 1, d == 2};
  for (int m = 0; m < NC; ++m)
    forEachCell(valid, [&](int i, int j, int k) { U(i, j, k, m) -= c * (f(i + s[0], j + s[1], k + s[2], m) - f(i, j, k, m)); });
  timers_.update += sw.lap();
  if (withSources) sources(valid, ws_.U0.constView(), U, dt, carried);
}

}  // namespace cesf::hydro
