#pragma once
/// \file CoupledLevelImpl.hpp
/// \brief Definitions of CoupledLevel<D> (the coupled step of §2; CoupledLevel.hpp).

#include <algorithm>
#include <cmath>
#include <limits>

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
/// where it is at tⁿ⁺¹ (frac1 > 0): elsewhere U^ref (all deficit, no state) is set to U0
/// for the call (a state the sources accept) and put back after.
template <int D>
void sourcesWherePresent(MaterialPhase<D>& m, int l, const Box<D>& cells, ConstView U0, View U1, ConstView frac1,
                         Real dt) {
  const int nc = m.nComp();
  std::vector<Real> kept;
  forEachCell(cells, [&](int i, int j, int k) {
    if (frac1(i, j, k) > 0) return;
    for (int c = 0; c < nc; ++c) {
      kept.push_back(U1(i, j, k, c));
      U1(i, j, k, c) = U0(i, j, k, c);
    }
  });
  m.sources(l, U0, U1, dt);
  std::size_t n = 0;
  forEachCell(cells, [&](int i, int j, int k) {
    if (frac1(i, j, k) > 0) return;
    for (int c = 0; c < nc; ++c) U1(i, j, k, c) = kept[n++];
  });
}

inline std::vector<Parity> velocityParities() { return {Parity::vector(0), Parity::vector(1), Parity::vector(2)}; }

}  // namespace detail

template <int D>
CoupledLevel<D>::CoupledLevel(const BoxLayout<D>& layout, std::array<CoupledPhase<D>, 2> phases,
                              const std::array<std::array<BCKind, 2>, D>& kinds, CoupledOptions options)
    : layout_(layout),
      phases_(std::move(phases)),
      scalarBC_(kinds, std::vector<Parity>(2, Parity::scalar())),
      vectorBC_(kinds, detail::velocityParities()),
      oneBC_(kinds, std::vector<Parity>(1, Parity::scalar())),
      vof_(scalarBC_, options.vof),
      options_(options) {
  if (!phases_[0].material && !phases_[1].material)
    throw InputError("coupled level: at least one of the two phases must be a material, not vacuum");
  int clsGhost = 2;
  for (const auto& p : phases_)
    if (p.material) clsGhost = std::max(clsGhost, p.material->ghost() + p.material->reach());
  frac_ = LevelData<D>(layout, 2, std::max(2, interface::VofAdvection<D>::ghostWidth()));
  for (int a = 0; a < 2; ++a) {
    cls_[a] = LevelData<D>(layout, 1, clsGhost);
    if (phases_[a].material) {
      fB_[a] = LevelData<D>(layout, phases_[a].material->nComp(), 2);
      outflow_[a].assign(phases_[a].material->nComp(), 0.0);
      exchange_[a].assign(phases_[a].material->nComp(), 0.0);
    }
  }
  // Three ghosts: the interface velocity field reads the stars of the neighbours of the
  // cells it fills (InterfaceFields.hpp).
  vInterface_ = LevelData<D>(layout, 3, 3);
  normal_ = LevelData<D>(layout, 3, 2);
  hasStar_ = LevelData<D>(layout, 1, 3);
  spreads_ = LevelData<D>(layout, 1, 3);
}

template <int D>
void CoupledLevel<D>::extendPhases() {
  for (int a = 0; a < 2; ++a) {
    MaterialPhase<D>* m = phases_[a].material.get();
    cls_[a].setVal(kAbsent);
    if (!m) continue;
    for (int l = 0; l < frac_.numLocal(); ++l) {
      const Box<D>& vb = frac_.validBox(l);
      extendStates<D>(vb, componentView(frac_[l].constView(), a), m->U()[l].view(), cls_[a][l].view(),
                      m->extension());
      m->afterExtension(l, vb, cls_[a][l].constView());
    }
    // The classes and the extended states of the neighbours' cells, and the physical
    // boundaries (the classes mirror as scalars).
    cls_[a].exchange();
    oneBC_.fill(cls_[a]);
    m->fillGhosts();
  }
}

template <int D>
void CoupledLevel<D>::solveInterfaces(const std::vector<typename interface::VofAdvection<D>::Planes>& planes, Real dt) {
  vInterface_.setVal(0);
  normal_.setVal(0);
  hasStar_.setVal(0);
  spreads_.setVal(0);
  for (int a = 0; a < 2; ++a)
    if (phases_[a].material) fB_[a].setVal(0);
  long count = 0, sep = 0;
  // Full and empty as eq. (27) counts them (within ε of 1 and 0), so that fractions a
  // rounding away from 0 or 1 (an initial plane on a face) still see the face.
  const Real eps = std::max(vof_.options().floor, Real(64) * std::numeric_limits<Real>::epsilon());
  auto full = [&](Real x) { return x >= 1 - eps; };
  auto empty = [&](Real x) { return x <= eps; };
  hydro::collectively([&] {
  for (int l = 0; l < frac_.numLocal(); ++l) {
    const ConstView L = frac_[l].constView(), P = planes[l].planes[0].constView();
    const View vi = vInterface_[l].view(), hs = hasStar_[l].view(), nv = normal_[l].view(), sp = spreads_[l].view();
    forEachCell(frac_.validBox(l), [&](int i, int j, int k) {
      const Real l0 = L(i, j, k, 0);
      // Step 1. The normal out of phase 0 and the frame of eq. (125): in a two-phase
      // cell the tⁿ plane's; in a one-phase cell whose face is the interface (a face
      // neighbour holds only the other phase), the sum of the outward face normals toward
      // phase 1 — the cell's own and the other phase's extended state meet there.
      materials::Vec3 n = materials::Vec3::Zero();
      const bool oneSided = full(l0) || empty(l0);
      if (!oneSided) {
        for (int d = 0; d < D; ++d) n(d) = P(i, j, k, d);
      } else {
        for (int d = 0; d < D; ++d)
          for (int s = -1; s <= 1; s += 2) {
            const Real ln = L(i + s * (d == 0), j + s * (d == 1), k + s * (d == 2), 0);
            if (full(l0) && empty(ln)) n(d) += s;  // phase 1 beyond this face
            if (empty(l0) && full(ln)) n(d) -= s;  // phase 0 beyond it: n points back here
          }
      }
      if (!(n.norm() > 0)) return;  // no interface here (or no plane: §6.2.2's estimate)
      n.normalize();
      const Mat3 R = interfaceRotation(n);
      // Step 2. The two sides in the frame, the interface problem (§5.3).
      auto sideOf = [&](int a) {
        const MaterialPhase<D>* m = phases_[a].material.get();
        return m ? m->side(l, i, j, k, R, n, dt) : (phases_[a].rigid ? rigidSide(0) : vacuumSide());
      };
      const std::array<InterfaceSide, 2> side = {sideOf(0), sideOf(1)};
      const InterfaceStar st = solveInterface(side[0], side[1], options_.contact);
      ++count;
      // Step 3. The interface velocity (eq. 153; separated sides: their mass-weighted mean).
      sep += st.separated;
      const materials::Vec3 vg = fromFrame(R, st.separated ? massWeightedVelocity(st) : interfaceVelocity(st));
      for (int c = 0; c < 3; ++c) {
        vi(i, j, k, c) = vg(c);
        nv(i, j, k, c) = n(c);
      }
      hs(i, j, k) = 1;
      // The neighbourhood rule where the star state has matter on each material side and
      // the sides hold together (InterfaceVelocityRule).
      const bool dense = (!phases_[0].material || st.rhoL > 0) && (!phases_[1].material || st.rhoR > 0);
      sp(i, j, k) = options_.interfaceVelocity == InterfaceVelocityRule::Neighbourhood && dense && !st.separated;
      // Step 4. Each material side's F^B (eq. 151) with the normal out of its phase.
      const materials::Vec3 t = tractionFromFrame(R, st.t);
      for (int a = 0; a < 2; ++a) {
        const MaterialPhase<D>* m = phases_[a].material.get();
        if (!m) continue;
        const Real sg = a == 0 ? 1 : -1;
        Real F[64];
        m->boundaryFlux(l, i, j, k, side[a], R, sg * n, sg * t, fromFrame(R, a == 0 ? st.vL : st.vR),
                        a == 0 ? st.cL : st.cR, F);
        const View fb = fB_[a][l].view();
        for (int c = 0; c < m->nComp(); ++c) fb(i, j, k, c) = F[c];
      }
    });
  }
  });
  interfaces_ = mpi::allSumInt(count);
  separated_ = mpi::allSumInt(sep);
  vInterface_.exchange();
  vectorBC_.fill(vInterface_);
  normal_.exchange();
  vectorBC_.fill(normal_);
  hasStar_.exchange();
  oneBC_.fill(hasStar_);
  spreads_.exchange();
  oneBC_.fill(spreads_);
  for (int a = 0; a < 2; ++a)
    if (phases_[a].material) fB_[a].exchange();
}

template <int D>
void CoupledLevel<D>::correctExtendedVelocities() {
  for (int a = 0; a < 2; ++a) {
    MaterialPhase<D>* m = phases_[a].material.get();
    if (!m) continue;
    hydro::collectively([&] {
      for (int l = 0; l < frac_.numLocal(); ++l) {
        // Eq. (50) in the interface cells: Δv = [n·(v^interface − v)] n with this phase's
        // own (or extended) velocity v there.
        const Box<D> g2 = grow(frac_.validBox(l), 2);
        FArray<D> dv(g2, 3, 0.0);
        const View DV = dv.view();
        const ConstView hs = hasStar_[l].constView(), vi = vInterface_[l].constView(), nv = normal_[l].constView();
        const ConstView cl = cls_[a][l].constView();
        forEachCell(g2, [&](int i, int j, int k) {
          if (!(hs(i, j, k) > 0) || int(cl(i, j, k)) == kAbsent) return;
          const materials::Vec3 n(nv(i, j, k, 0), nv(i, j, k, 1), nv(i, j, k, 2));
          const materials::Vec3 d = n.dot(materials::Vec3(vi(i, j, k, 0), vi(i, j, k, 1), vi(i, j, k, 2)) -
                                          m->velocity(l, i, j, k)) * n;
          for (int c = 0; c < 3; ++c) DV(i, j, k, c) = d(c);
        });
        // Eqs. (51)–(52) on the extended cells (ρ and the internal energy kept).
        correctExtendedVelocity<D>(frac_.validBox(l), cls_[a][l].constView(), dv.view(), hasStar_[l].constView(),
                                   m->U()[l].view(), 1, 4);
      }
    });
    m->fillGhosts();
  }
}

template <int D>
Real CoupledLevel<D>::stableDt(Real cfl) {
  CESF_REQUIRE(cfl > 0 && cfl <= 1, "CoupledLevel::stableDt: the CFL number must be in (0, 1]");
  frac_.exchange();
  Real rate = 0;
  hydro::collectively([&] {
    for (int a = 0; a < 2; ++a) {
      const MaterialPhase<D>* m = phases_[a].material.get();
      if (!m) continue;
      for (int l = 0; l < frac_.numLocal(); ++l) {
        const ConstView L = frac_[l].constView();
        // §5.4: the phase's rate over the cells it occupies, fractions not weighed in.
        forEachCell(frac_.validBox(l), [&](int i, int j, int k) {
          if (L(i, j, k, a) > 0) rate = std::max(rate, m->maxRate(l, i, j, k));
        });
      }
    }
  });
  // The interface moves at a material velocity (or its extension), below |v| + c, so the
  // VOF's Courant condition (≤ 1) holds with cfl ≤ 1.
  const Real dt = rate > 0 ? cfl / rate : std::numeric_limits<Real>::max();
  return mpi::allMin(dt);
}

template <int D>
CoupledStepReport CoupledLevel<D>::advance(Real dt) {
  CoupledStepReport rep;
  const std::array<Real, D>& dx = layout_.domain().dx();
  // Step 1. Ghosts of the phases and of the fractions.
  for (auto& p : phases_)
    if (p.material) p.material->fillGhosts();
  frac_.exchange();
  scalarBC_.fill(frac_);
  // Step 2. Classes and extended states (§4.1, §6.2.4).
  extendPhases();
  // Step 3. The tⁿ planes; the interface problems of the two-phase cells (§5.3).
  const auto planes0 = vof_.planesOfLevel(frac_, 1);
  solveInterfaces(planes0, dt);
  if (options_.velocityCorrection) correctExtendedVelocities();
  // Step 4. The interface velocity field (eqs. 152–153, extended into vacuum), its face
  // averages (eq. 28), the fractions at tⁿ⁺¹ (eqs. 24–27) and their planes.
  LevelData<D> vField(layout_, 3, 2);
  for (int l = 0; l < frac_.numLocal(); ++l) {
    const Box<D> g2 = grow(frac_.validBox(l), 2);
    FArray<D> mf(g2, 1, 0.0), vm(g2, 3, 0.0);
    const View MF = mf.view(), VM = vm.view();
    const ConstView L = frac_[l].constView();
    forEachCell(g2, [&](int i, int j, int k) {
      Real w = 0;
      materials::Vec3 v = materials::Vec3::Zero();
      for (int a = 0; a < 2; ++a) {
        const MaterialPhase<D>* m = phases_[a].material.get();
        if (!m || !(L(i, j, k, a) > 0)) continue;
        w += L(i, j, k, a);
        v += L(i, j, k, a) * m->velocity(l, i, j, k);
      }
      MF(i, j, k) = w;
      if (w > 0)
        for (int c = 0; c < 3; ++c) VM(i, j, k, c) = v(c) / w;  // eq. 152 (one material: its own)
    });
    interfaceVelocityField<D>(frac_.validBox(l), mf.view(), hasStar_[l].constView(), vInterface_[l].constView(),
                              spreads_[l].constView(), vm.view(), vField[l].view());
  }
  vField.exchange();
  vectorBC_.fill(vField);
  typename interface::VofAdvection<D>::FaceVelocities fv(static_cast<std::size_t>(frac_.numLocal()));
  for (int l = 0; l < frac_.numLocal(); ++l) {
    fv[l].define(grow(frac_.validBox(l), 1));
    advection::averageToFaces<D>(vField[l], 0, fv[l]);
  }
  LevelData<D> frac0(layout_, 2, frac_.ghost());
  for (int l = 0; l < frac_.numLocal(); ++l) frac0[l].copy(frac_[l], frac_[l].box(), 0, 0, 2);
  // A rigid wall at rest does not move: the fractions stay (the interface velocity at
  // its faces is 0 by eq. 153, but eq. 28 would average in the fluid's).
  const bool wall = phases_[0].rigid || phases_[1].rigid;
  if (!wall) rep.vof = vof_.advance(frac_, dt, fv, planes0);  // the tⁿ planes of Step 3
  const auto planes1 = vof_.planesOfLevel(frac_, 1);  // (fills the fractions' ghosts)

  // Steps 5–7 for each material phase.
  for (int a = 0; a < 2; ++a) {
    MaterialPhase<D>* m = phases_[a].material.get();
    if (!m) continue;
    const int nc = m->nComp();
    LevelData<D>& U = m->U();
    LevelData<D> Uref(layout_, nc, 2), deficit(layout_, nc, 2);
    std::vector<FArray<D>> U0(static_cast<std::size_t>(frac_.numLocal()));
    std::vector<int> ids;
    std::vector<std::vector<Real>> outByBox, exByBox;
    // Every box of this rank in one collective section: a RunError on one rank (a state
    // its solver refuses) stops every rank at the same point, with the message.
    hydro::collectively([&] {
    for (int l = 0; l < frac_.numLocal(); ++l) {
      const Box<D>& vb = U.validBox(l);
      // A box where the phase is neither present nor extended computes nothing for it
      // (its cells hold the absent state; U^ref = 0 and no deficit, so it neither gives
      // nor receives in the redistribution).
      bool active = false;
      const ConstView cl = cls_[a][l].constView();
      forEachCell(vb, [&](int i, int j, int k) { active = active || int(cl(i, j, k)) != kAbsent; });
      if (!active) {
        ids.push_back(U.globalIndex(l));
        outByBox.push_back(std::vector<Real>(nc, 0.0));
        exByBox.push_back(std::vector<Real>(nc, 0.0));
        U0[l] = detail::copyOf(U[l]);
        continue;
      }
      // Step 5. The apertures (eqs. 42–47) from this phase's planes, and F^B (§6.2.2).
      // Phase 0's planes as ELVIRA gave them, phase 1's the same planes seen from it.
      FArray<D> neg0, neg1;
      if (a == 1) {
        neg0 = detail::negatedPlanes(planes0[l].planes[0]);
        neg1 = detail::negatedPlanes(planes1[l].planes[0]);
      }
      ApertureInputs<D> ai;
      ai.planes0 = a == 0 ? planes0[l].planes[0].view() : neg0.view();
      ai.planes1 = a == 0 ? planes1[l].planes[0].view() : neg1.view();
      ai.frac0 = componentView(frac0[l].constView(), a);
      ai.frac1 = componentView(frac_[l].constView(), a);
      ai.velocity0 = vField[l].constView();
      ai.dt = dt;
      ai.dx = dx;
      std::array<FArray<D>, D> A;
      std::array<View, D> Av;
      for (int d = 0; d < D; ++d) {
        A[d].define(surroundingNodes(vb, d), 1);
        Av[d] = A[d].view();
      }
      FArray<D> AB(vb, 1, 0.0), nT(vb, 3, 0.0);
      spaceTimeApertures<D>(vb, ai, Av, AB.view(), nT.view());
      FArray<D> has = detail::copyOf(hasStar_[l]), FB = detail::copyOf(fB_[a][l]);
      rep.unresolvedFB += estimateMissingBoundaryFlux<D>(vb, nc, AB.view(), has.view(), FB.view());
      // Step 6. The phase's own CTU fluxes on its present and extended cells (§4.2).
      const Box<D> gm = grow(vb, m->ghost());
      FArray<D> present(gm, 1, 0.0), first(gm, 1, 0.0);
      phaseMasks<D>(gm, cls_[a][l].constView(), m->reach(), present.view(), first.view());
      hydro::CellMasks masks;
      masks.present = present.view();
      masks.firstOrder = first.view();
      hydro::BoxFluxes<D> F;
      m->computeFluxes(l, masks, dt, F);
      // Step 7a. The hybrid update and the deficits (eqs. 11, 13–15).
      U0[l] = detail::copyOf(U[l]);
      CutCellInputs<D> in;
      in.ncomp = nc;
      in.U0 = U0[l].view();
      for (int d = 0; d < D; ++d) {
        in.flux[d] = F.f[d].view();
        in.aperture[d] = A[d].view();
      }
      in.boundaryFlux = FB.view();
      in.boundaryAperture = AB.view();
      in.frac0 = ai.frac0;
      in.frac1 = ai.frac1;
      in.dt = dt;
      in.dx = dx;
      hybridUpdate<D>(vb, in, Uref[l].view(), deficit[l].view());
      // Step 7b. Eq. (159): a fluid's sources (the reaction) in the single-phase update,
      // before the redistribution. They change U^ref, not the deficit (which eq. 15
      // takes from the difference of two updates that both carry them).
      if (m->sourcePlacement() == SourcePlacement::BeforeRedistribution)
        detail::sourcesWherePresent<D>(*m, l, vb, U0[l].view(), Uref[l].view(), ai.frac1, dt);
      // The ledger: what leaves the domain through this box's boundary faces (Σ A F,
      // outward positive).
      std::vector<Real> out(nc, 0.0);
      const Box<D>& dom = layout_.domain().box();
      for (int d = 0; d < D; ++d) {
        if (layout_.domain().isPeriodic(d)) continue;
        const ConstView Fd = F.f[d].view(), Ad = A[d].view();
        forEachCell(surroundingNodes(vb, d), [&](int i, int j, int k) {
          const int idx[3] = {i, j, k};
          const Real s = idx[d] == dom.lo(d) ? -1 : (idx[d] == dom.hi(d) + 1 ? 1 : 0);
          if (s == 0) return;
          for (int c = 0; c < nc; ++c) out[c] += s * Ad(i, j, k) * Fd(i, j, k, c);
        });
      }
      // And what it gives through its interfaces (Σ A^B F^B).
      std::vector<Real> ex(nc, 0.0);
      const ConstView ab = AB.view(), fb = FB.view();
      forEachCell(vb, [&](int i, int j, int k) {
        if (ab(i, j, k) != 0)
          for (int c = 0; c < nc; ++c) ex[c] += ab(i, j, k) * fb(i, j, k, c);
      });
      ids.push_back(U.globalIndex(l));
      outByBox.push_back(std::move(out));
      exByBox.push_back(std::move(ex));
    }
    });
    const std::vector<Real> o = mpi::orderedSum(ids, outByBox, layout_.size(), nc);
    const std::vector<Real> x = mpi::orderedSum(ids, exByBox, layout_.size(), nc);
    for (int c = 0; c < nc; ++c) {
      outflow_[a][c] += o[c];
      exchange_[a][c] += x[c];
    }
    // Step 7c. Redistribution (eqs. 16–17) with the neighbours' deficits and weights.
    Uref.exchange();
    deficit.exchange();
    std::vector<std::vector<Real>> lostByBox;
    std::vector<Real> absent(nc);
    m->absentConserved(absent.data());
    hydro::collectively([&] {
    for (int l = 0; l < frac_.numLocal(); ++l) {
      const Box<D>& vb = U.validBox(l);
      std::vector<Real> lost(nc, 0.0);
      redistribute<D>(vb, nc, componentView(frac_[l].constView(), a), Uref[l].constView(), deficit[l].constView(),
                      0, dx, U[l].view(), lost.data());
      lostByBox.push_back(std::move(lost));
      // Cells the phase has left hold its absent state.
      const View u = U[l].view();
      const ConstView L1 = frac_[l].constView();
      forEachCell(vb, [&](int i, int j, int k) {
        if (L1(i, j, k, a) > 0) return;
        for (int c = 0; c < nc; ++c) u(i, j, k, c) = absent[c];
      });
      // Step 7d. Eqs. (157)–(158): a solid's sources (the plastic return and the
      // constraints) on the redistributed state (the cells the phase left hold its
      // absent state, which they leave alone).
      if (m->sourcePlacement() == SourcePlacement::AfterRedistribution) m->sources(l, U0[l].view(), u, dt);
    }
    });
    rep.unplaced[a] = mpi::orderedSum(ids, lostByBox, layout_.size(), nc);  // same boxes, same order as ids
  }
  // Step 8. The constraint passes of the phases (§6.2.3: a solid's ∇×gᵀ correction in
  // 2D and 3D), on the fractions at tⁿ⁺¹ with fresh ghosts.
  if (D > 1 && options_.curlDiffusion > 0) {
    frac_.exchange();
    scalarBC_.fill(frac_);
    for (int a = 0; a < 2; ++a)
      if (MaterialPhase<D>* m = phases_[a].material.get()) m->constraintPasses(frac_, a, options_.curlDiffusion);
  }
  rep.interfaceCells = interfaces_;
  rep.separatedCells = separated_;
  rep.unresolvedFB = mpi::allSumInt(rep.unresolvedFB);
  return rep;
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
    const ConstView u = m->U()[l].constView(), L = frac_[l].constView();
    forEachCell(frac_.validBox(l), [&](int i, int j, int k) {
      for (int c = 0; c < nc; ++c) s[c] += L(i, j, k, a) * u(i, j, k, c);
    });
    ids.push_back(frac_.globalIndex(l));
    vals.push_back(std::move(s));
  }
  std::vector<Real> t = mpi::orderedSum(ids, vals, layout_.size(), nc);
  for (Real& x : t) x *= layout_.domain().cellVolume();
  return t;
}

}  // namespace cesf::coupling
