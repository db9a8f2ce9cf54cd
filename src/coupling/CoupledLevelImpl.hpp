#pragma once
/// \file CoupledLevelImpl.hpp
/// \brief Definitions of CoupledLevel<D> (the coupled step of §2; CoupledLevel.hpp).

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "advection/CellToFace.hpp"
#include "core/Error.hpp"
#include "coupling/Apertures.hpp"
#include "coupling/CoupledLevel.hpp"
#include "coupling/CutCellUpdate.hpp"
#include "coupling/InterfaceFields.hpp"
#include "coupling/InterfaceFrame.hpp"
#include "hydro/LevelIntegratorImpl.hpp"
#include "interface/VofAdvectionImpl.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::coupling {

namespace detail {

/// b = a (box, components, layout and values), in b's storage (no allocation once it has
/// held as many values; nothing filled before the copy).
template <int D>
void copyInto(FArray<D>& b, const FArray<D>& a) {
  b.reshapeScratch(a.box(), a.nComp(), a.layout());
  b.copy(a, a.box(), 0, 0, a.nComp());
}

/// A copy of an FArray (box, components and values).
template <int D>
FArray<D> copyOf(const FArray<D>& a) {
  FArray<D> b(a.box(), a.nComp());
  b.copy(a, a.box(), 0, 0, a.nComp());
  return b;
}

/// The planes of the other phase of a two-phase cell: n → −n, α → −α (local coordinates).
template <int D>
FArray<D> negatedPlanes(const FArray<D>& p) {
  FArray<D> q = copyOf(p);
  const View v = q.view();
  forEachCell(q.box(), [&](int i, int j, int k) {
    for (int c = 0; c <= D; ++c) v(i, j, k, c) = -v(i, j, k, c) + Real(0);  // + 0: no −0 where no plane
  });
  return q;
}

/// A phase's sources on box l (MaterialPhase::sources) before the redistribution, only
/// where it is at tⁿ⁺¹ (frac1 > 0) with a state it can hold: elsewhere U^ref (all
/// deficit, no state; or a cut cell's hybrid state that only the redistribution makes
/// admissible, as a cold explosive's next to a strong shock) is set to U0 for the call
/// (a state the sources accept) and put back after. A cell so skipped has no source this
/// step (a cold explosive's reaction rate is 0 below its threshold anyway).
template <int D>
void sourcesWherePresent(MaterialPhase<D>& m, int l, const Box<D>& cells, ConstView U0, View U1, ConstView frac1,
                         Real dt) {
  const int nc = m.nComp();
  std::vector<Real> kept;
  std::vector<char> skip;
  skip.reserve(static_cast<std::size_t>(cells.numPts()));
  forEachCell(cells, [&](int i, int j, int k) {
    const bool s = !(frac1(i, j, k) > 0) || !m.admissible(U1, i, j, k);
    skip.push_back(s);
    if (!s) return;
    for (int c = 0; c < nc; ++c) {
      kept.push_back(U1(i, j, k, c));
      U1(i, j, k, c) = U0(i, j, k, c);
    }
  });
  m.sources(l, U0, U1, dt);
  std::size_t n = 0, q = 0;
  forEachCell(cells, [&](int i, int j, int k) {
    if (!skip[q++]) return;
    for (int c = 0; c < nc; ++c) U1(i, j, k, c) = kept[n++];
  });
}

/// f(i, j, k, s) for the faces of `faces` (d-faces) on the domain's ends in d, s = −1 at
/// dom.lo(d) and +1 at dom.hi(d) + 1, in forEachCell's order (so that sums over them add
/// in the order of a loop over every face); nothing for a box that touches neither end.
template <int D, class F>
void forEachDomainFace(const Box<D>& faces, int d, const Box<D>& dom, const F& f) {
  const int bl = dom.lo(d), bh = dom.hi(d) + 1;
  if (faces.lo(d) > bl && faces.hi(d) < bh) return;
  int lo[3], hi[3];
  boxBounds3(faces, lo, hi);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      if (d == 0) {  // a row's two end faces, low before high
        if (lo[0] == bl) f(lo[0], j, k, Real(-1));
        if (hi[0] == bh) f(hi[0], j, k, Real(1));
        continue;
      }
      const int at = d == 1 ? j : k;  // a whole row of faces on an end, or none
      if (at != bl && at != bh) continue;
      for (int i = lo[0]; i <= hi[0]; ++i) f(i, j, k, at == bl ? Real(-1) : Real(1));
    }
}

inline std::vector<Parity> velocityParities() { return {Parity::vector(0), Parity::vector(1), Parity::vector(2)}; }

}  // namespace detail

template <int D>
CoupledLevel<D>::CoupledLevel(const BoxLayout<D>& layout, std::vector<CoupledPhase<D>> phases,
                              const std::array<std::array<BCKind, 2>, D>& kinds, CoupledOptions options)
    : layout_(layout),
      phases_(std::move(phases)),
      scalarBC_(kinds, std::vector<Parity>(phases_.size(), Parity::scalar())),
      vectorBC_(kinds, detail::velocityParities()),
      oneBC_(kinds, std::vector<Parity>(1, Parity::scalar())),
      vof_(scalarBC_, options.vof),
      options_(options) {
  const int N = numPhases();
  if (N < 2 || N > kMaxPhases)
    throw InputError(fmt::format("coupled level: {} phases given; a level holds 2 to {}", N, kMaxPhases));
  bool anyMaterial = false, anyRigid = false;
  for (const auto& p : phases_) {
    anyMaterial = anyMaterial || p.material != nullptr;
    anyRigid = anyRigid || p.rigid;
  }
  if (!anyMaterial) throw InputError("coupled level: at least one phase must be a material, not vacuum");
  if (options.vof.reconstruction->slabs)
    throw InputError(fmt::format("coupled level: the interface reconstruction \"{}\" gives cells two planes; the "
                                 "apertures (eqs. 42-46) and interface problems take one plane a cell",
                                 options.vof.reconstruction->name));
  if (anyRigid && N > 2)
    throw InputError("coupled level: a rigid wall is a phase of two-phase levels only (its fractions stay while "
                     "the others' would move)");
  int clsGhost = 2;
  for (const auto& p : phases_)
    if (p.material) clsGhost = std::max(clsGhost, p.material->ghost() + p.material->reach());
  pureMargin_ = clsGhost + 3;  // + the extension's 2 cells and the interface's motion (< 1 cell)
  frac_ = LevelData<D>(layout, N, std::max(2, interface::VofAdvection<D>::ghostWidth()));
  cls_.resize(N);
  fB_.resize(N);
  hasFB_.resize(N);
  outflow_.resize(N);
  exchange_.resize(N);
  for (int a = 0; a < N; ++a) {
    cls_[a] = LevelData<D>(layout, 1, clsGhost);
    if (phases_[a].material) {
      fB_[a] = LevelData<D>(layout, phases_[a].material->nComp(), 2);
      hasFB_[a] = LevelData<D>(layout, 1, 2);
      outflow_[a].assign(phases_[a].material->nComp(), 0.0);
      exchange_[a].assign(phases_[a].material->nComp(), 0.0);
    }
  }
  // The step's arrays, kept across steps (CoupledLevel.hpp).
  vField_ = LevelData<D>(layout, 3, 2);
  frac0_ = LevelData<D>(layout, N, frac_.ghost());
  scratch_.resize(N);
  uref_.resize(N);
  deficit_.resize(N);
  weights_.resize(N);
  for (int a = 0; a < N; ++a)
    if (const MaterialPhase<D>* m = phases_[a].material.get()) {
      uref_[a] = LevelData<D>(layout, m->nComp(), 2);
      deficit_[a] = LevelData<D>(layout, m->nComp(), 2);
      if (m->weighsComponents()) weights_[a] = LevelData<D>(layout, m->nComp(), 2);
    }
  // Three ghosts: the interface velocity field reads the stars of the neighbours of the
  // cells it fills (InterfaceFields.hpp).
  vInterface_ = LevelData<D>(layout, 3, 3);
  normal_ = LevelData<D>(layout, 3, 2);
  hasStar_ = LevelData<D>(layout, 1, 3);
  spreads_ = LevelData<D>(layout, 1, 3);
  if (N > 2 && options_.phaseVelocities) {
    phaseV_ = LevelData<D>(layout, 3 * N, 0);
    hasPhaseV_ = LevelData<D>(layout, N, 0);
  }
}

template <int D>
Real CoupledLevel<D>::stableDt(Real cfl) {
  CESF_REQUIRE(cfl > 0 && cfl <= 1, "CoupledLevel::stableDt: the CFL number must be in (0, 1]");
  Real rate = 0;
  hydro::collectively([&] {
    for (int a = 0; a < numPhases(); ++a) {
      const MaterialPhase<D>* m = phases_[a].material.get();
      if (!m) continue;
      for (int l = 0; l < frac_.numLocal(); ++l) {
        if (const int q = filledBy(l); q >= 0 && q != a) continue;  // no cell of this phase
        const ConstView L = frac_[l].constView();
        // §5.4: the phase's rate over the cells it occupies, fractions not weighed in: over
        // each row's runs of such cells, in the cells' order (a state the phase refuses is
        // reported at the same cell), one call per run rather than per cell.
        const Box<D>& vb = frac_.validBox(l);
        int lo[3], hi[3];
        boxBounds3(vb, lo, hi);
        for (int k = lo[2]; k <= hi[2]; ++k)
          for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0];) {
              if (!(L(i, j, k, a) > 0)) {
                ++i;
                continue;
              }
              const int i0 = i;
              while (i <= hi[0] && L(i, j, k, a) > 0) ++i;
              const Box<D> run(IntVect<D>::fromIJK(i0, j, k), IntVect<D>::fromIJK(i - 1, j, k));
              rate = std::max(rate, m->maxRate(l, run));
            }
      }
    }
  });
  // The interface moves at a material velocity (or its extension), below |v| + c, so the
  // VOF's Courant condition (≤ 1) holds with cfl ≤ 1.
  const Real dt = rate > 0 ? cfl / rate : std::numeric_limits<Real>::max();
  return mpi::allMin(dt);
}

template <int D>
std::vector<Real> CoupledLevel<D>::totals(int a) const {
  const MaterialPhase<D>* m = phases_[a].material.get();
  if (!m) return {};
  const int nc = m->nComp();
  std::vector<int> ids;
  std::vector<std::vector<Real>> vals;
  for (int l = 0; l < frac_.numLocal(); ++l) {
    std::vector<Real> s(nc, 0.0);
    ids.push_back(frac_.globalIndex(l));
    // (A cell without the phase adds 0 × its finite absent state: skipped, the same sum;
    // so is a box another phase fills, where every cell is without it.)
    if (const int q = filledBy(l); q >= 0 && q != a) {
      vals.push_back(std::move(s));
      continue;
    }
    const ConstView u = m->U()[l].constView(), L = frac_[l].constView();
    // Row by row, a component at a time, into kLanes partial sums (lane i mod kLanes of
    // each row), added in lane order at the box's end: vectorizable, and the same sums
    // for a box wherever it lies (rank and layout invariance hold box by box). A cell
    // without the phase adds an exact 0 (its state is not read: a select, not 0 × U).
    constexpr int kLanes = 8;
    std::vector<std::array<Real, kLanes>> acc(static_cast<std::size_t>(nc));
    for (auto& x : acc) x.fill(0);
    int lo[3], hi[3];
    boxBounds3(frac_.validBox(l), lo, hi);
    const int n = hi[0] - lo[0] + 1;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const Real* __restrict Lr = L.rowAt(lo[0], j, k, a);
        for (int c = 0; c < nc; ++c) {
          const Real* __restrict ur = u.rowAt(lo[0], j, k, c);
          Real* __restrict sc = acc[static_cast<std::size_t>(c)].data();
          int i = 0;
          for (; i + kLanes <= n; i += kLanes)
            for (int q = 0; q < kLanes; ++q) sc[q] += Lr[i + q] != 0 ? Lr[i + q] * ur[i + q] : Real(0);
          for (int q = 0; i + q < n; ++q) sc[q] += Lr[i + q] != 0 ? Lr[i + q] * ur[i + q] : Real(0);
        }
      }
    for (int c = 0; c < nc; ++c)
      for (int q = 0; q < kLanes; ++q) s[c] += acc[static_cast<std::size_t>(c)][static_cast<std::size_t>(q)];
    vals.push_back(std::move(s));
  }
  std::vector<Real> t = mpi::orderedSum(ids, vals, layout_.size(), nc);
  for (Real& x : t) x *= layout_.domain().cellVolume();
  return t;
}

template <int D>
Real CoupledLevel<D>::smallestFraction() const {
  const int N = numPhases();
  Real m = 1;
  for (int l = 0; l < frac_.numLocal(); ++l) {
    if (filledBy(l) >= 0) continue;  // one phase's 1, the others' 0: nothing below 1
    const ConstView L = frac_[l].constView();
    forEachCell(frac_.validBox(l), [&](int i, int j, int k) {
      for (int a = 0; a < N; ++a)
        if (L(i, j, k, a) > 0) m = std::min(m, L(i, j, k, a));
    });
  }
  return mpi::allMin(m);
}

}  // namespace cesf::coupling

// The stages and the step itself, in files of their own.
#include "coupling/CoupledLevelStagesImpl.hpp"
#include "coupling/CoupledLevelAdvanceImpl.hpp"
