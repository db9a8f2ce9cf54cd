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
  // Three ghosts: the interface velocity field reads the stars of the neighbours of the
  // cells it fills (InterfaceFields.hpp).
  vField_ = LevelData<D>(layout, 3, 2);
  frac0_ = LevelData<D>(layout, N, frac_.ghost());
  uref_.resize(N);
  deficit_.resize(N);
  weights_.resize(N);
  for (int a = 0; a < N; ++a)
    if (const MaterialPhase<D>* m = phases_[a].material.get()) {
      uref_[a] = LevelData<D>(layout, m->nComp(), 2);
      deficit_[a] = LevelData<D>(layout, m->nComp(), 2);
      if (m->weighsComponents()) weights_[a] = LevelData<D>(layout, m->nComp(), 2);
    }
  vInterface_ = LevelData<D>(layout, 3, 3);
  normal_ = LevelData<D>(layout, 3, 2);
  hasStar_ = LevelData<D>(layout, 1, 3);
  spreads_ = LevelData<D>(layout, 1, 3);
}

template <int D>
void CoupledLevel<D>::findPureBoxes() {
  const int N = numPhases();
  // Step 1. Each box's own verdict: the phase whose fraction is 1 in all its cells (+1), or 0.
  std::vector<long> uniform(static_cast<std::size_t>(layout_.size()), 0);
  for (int l = 0; l < frac_.numLocal(); ++l) {
    const ConstView L = frac_[l].constView();
    int a = -1;
    for (int q = 0; q < N && a < 0; ++q) {
      bool all = true;
      forEachCell(frac_.validBox(l), [&](int i, int j, int k) { all = all && L(i, j, k, q) == 1; });
      if (all) a = q;
    }
    uniform[static_cast<std::size_t>(frac_.globalIndex(l))] = a + 1;
  }
  mpi::allSumInts(uniform);
  // Step 2. A box is pure when every box within the margin (and its periodic images) is
  // uniform in the same phase. Beyond a non-periodic boundary the ghosts are images of
  // cells within the margin, which the boxes inside already cover.
  const Box<D>& dom = layout_.domain().box();
  pure_.assign(static_cast<std::size_t>(frac_.numLocal()), -1);
  for (int l = 0; l < frac_.numLocal(); ++l) {
    const long mine = uniform[static_cast<std::size_t>(frac_.globalIndex(l))];
    if (mine == 0) continue;
    const Box<D> reach = grow(frac_.validBox(l), pureMargin_);
    bool ok = true;
    const int nShift = D == 1 ? 3 : (D == 2 ? 9 : 27);
    for (int s = 0; s < nShift && ok; ++s) {
      IntVect<D> sh;
      int code = s;
      bool skip = false;
      for (int d = 0; d < D; ++d) {
        const int o = code % 3 - 1;
        code /= 3;
        if (o != 0 && !layout_.domain().isPeriodic(d)) skip = true;
        sh[d] = o * dom.size(d);
      }
      if (skip) continue;
      const Box<D> r = shift(reach, sh);
      for (int b = 0; b < layout_.size() && ok; ++b)
        if (uniform[static_cast<std::size_t>(b)] != mine && layout_.box(b).intersects(r)) ok = false;
    }
    if (ok) pure_[static_cast<std::size_t>(l)] = static_cast<int>(mine - 1);
  }
}

template <int D>
void CoupledLevel<D>::extendPhases() {
  for (int a = 0; a < numPhases(); ++a) {
    MaterialPhase<D>* m = phases_[a].material.get();
    cls_[a].setVal(kAbsent);
    if (!m) continue;
    for (int l = 0; l < frac_.numLocal(); ++l) {
      const Box<D>& vb = frac_.validBox(l);
      if (pure_[l] >= 0) {
        // What extendStates gives in a pure box (no cell within two lacks its phase): its
        // phase present on the cells grown by 1, the others absent; nothing extended, so
        // nothing to average or rescale.
        if (pure_[l] == a) cls_[a][l].setVal(kPresent, grow(vb, 1), 0, 1);
        continue;
      }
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
  const int N = numPhases();
  vInterface_.setVal(0);
  normal_.setVal(0);
  hasStar_.setVal(0);
  spreads_.setVal(0);
  for (int a = 0; a < N; ++a)
    if (phases_[a].material) {
      fB_[a].setVal(0);
      hasFB_[a].setVal(0);
    }
  long count = 0, sep = 0;
  // Full and empty as eq. (27) counts them (within ε of 1 and 0), so that fractions a
  // rounding away from 0 or 1 (an initial plane on a face) still see the face.
  const Real eps = std::max(vof_.options().floor, Real(64) * std::numeric_limits<Real>::epsilon());
  auto full = [&](Real x) { return x >= 1 - eps; };
  auto empty = [&](Real x) { return x <= eps; };
  /// An interface problem of a cell: phases a < b, the normal out of a.
  struct Pair {
    int a = 0, b = 0;
    materials::Vec3 n = materials::Vec3::Zero();
  };
  hydro::collectively([&] {
  for (int l = 0; l < frac_.numLocal(); ++l) {
    if (pure_[l] >= 0) continue;  // every cell full, its face neighbours too: no interface
    const ConstView L = frac_[l].constView();
    std::array<ConstView, kMaxPhases> P;
    for (std::size_t q = 0; q < planes[l].planes.size(); ++q) P[q] = planes[l].planes[q].constView();
    const View vi = vInterface_[l].view(), hs = hasStar_[l].view(), nv = normal_[l].view(), sp = spreads_[l].view();
    // The outward plane normal of phase a (N = 2: phase 0's planes, negated for phase 1).
    auto planeNormal = [&](int a, int i, int j, int k) {
      materials::Vec3 n = materials::Vec3::Zero();
      const int q = planeSet(a);
      const Real sg = N == 2 && a == 1 ? -1 : 1;
      for (int d = 0; d < D; ++d) n(d) = sg * P[q](i, j, k, d);
      return n;
    };
    forEachCell(frac_.validBox(l), [&](int i, int j, int k) {
      // Step 1. The cell's pairs of phases and their normals (out of the first of each):
      // in a mixed cell from the tⁿ planes; in a cell full of phase c whose face is the
      // interface (a face neighbour lacks c), the sum of the outward face normals toward
      // the neighbours without c — the cell's own and the other phase's extended state
      // meet there.
      std::array<Pair, kMaxPhases> pairs;
      int np = 0;
      std::array<int, kMaxPhases> pairOf;  // the pair whose problem gives phase a its F^B
      pairOf.fill(-1);
      int c = -1;
      for (int a = 0; a < N && c < 0; ++a)
        if (full(L(i, j, k, a))) c = a;
      if (c >= 0) {
        materials::Vec3 n = materials::Vec3::Zero();
        std::array<Real, kMaxPhases> w{};
        for (int d = 0; d < D; ++d)
          for (int s = -1; s <= 1; s += 2) {
            const int in = i + s * (d == 0), jn = j + s * (d == 1), kn = k + s * (d == 2);
            if (!empty(L(in, jn, kn, c))) continue;
            n(d) += s;
            for (int b = 0; b < N; ++b)
              if (b != c) w[b] += L(in, jn, kn, b);
          }
        if (!(n.norm() > 0)) return;  // no interface here
        int o = -1;
        for (int b = 0; b < N; ++b)
          if (b != c && (o < 0 || w[b] > w[o])) o = b;
        pairs[np++] = Pair{std::min(c, o), std::max(c, o), c < o ? n : materials::Vec3(-n)};
        pairOf[c] = pairOf[o] = 0;
      } else {
        // The present phases, largest fraction first (ties by number).
        std::array<int, kMaxPhases> order{};
        int no = 0;
        for (int a = 0; a < N; ++a)
          if (!empty(L(i, j, k, a))) order[no++] = a;
        if (no < 2) return;
        std::stable_sort(order.begin(), order.begin() + no,
                         [&](int x, int y) { return L(i, j, k, x) > L(i, j, k, y); });
        auto addPair = [&](int x, int y) {
          const int a = std::min(x, y), b = std::max(x, y);
          for (int q = 0; q < np; ++q)
            if (pairs[q].a == a && pairs[q].b == b) return q;
          materials::Vec3 n = planeNormal(a, i, j, k);
          if (N > 2) {  // the mean of a's outward and b's inward unit normals
            materials::Vec3 nb = planeNormal(b, i, j, k);
            if (n.norm() > 0) n.normalize();
            if (nb.norm() > 0) nb.normalize();
            n -= nb;
          }
          if (!(n.norm() > 0)) return -1;  // no plane (§6.2.2's estimate)
          pairs[np] = Pair{a, b, n};
          return np++;
        };
        if (addPair(order[0], order[1]) != 0) return;
        for (int q = 0; q < no; ++q) pairOf[order[q]] = addPair(order[q], q == 0 ? order[1] : order[0]);
      }
      for (int q = 0; q < np; ++q) {
        const Pair& pr = pairs[q];
        const materials::Vec3 n = pr.n.normalized();
        const Mat3 R = interfaceRotation(n);
        // Step 2. The two sides in the frame, the interface problem (§5.3).
        auto sideOf = [&](int a) {
          const MaterialPhase<D>* m = phases_[a].material.get();
          return m ? m->side(l, i, j, k, R, n, dt) : (phases_[a].rigid ? rigidSide(0) : vacuumSide());
        };
        const std::array<InterfaceSide, 2> side = {sideOf(pr.a), sideOf(pr.b)};
        const InterfaceStar st = solveInterface(side[0], side[1], options_.contact);
        if (q == 0) {
          // Step 3. The cell's interface velocity (eq. 153; separated sides: their
          // mass-weighted mean) from its first pair.
          ++count;
          sep += st.separated;
          const materials::Vec3 vg = fromFrame(R, st.separated ? massWeightedVelocity(st) : interfaceVelocity(st));
          for (int e = 0; e < 3; ++e) {
            vi(i, j, k, e) = vg(e);
            nv(i, j, k, e) = n(e);
          }
          hs(i, j, k) = 1;
          // The neighbourhood rule where the star state has matter on each material side
          // and the sides hold together (InterfaceVelocityRule).
          const bool dense = (!phases_[pr.a].material || st.rhoL > 0) && (!phases_[pr.b].material || st.rhoR > 0);
          sp(i, j, k) = options_.interfaceVelocity == InterfaceVelocityRule::Neighbourhood && dense && !st.separated;
        }
        // Step 4. Each material side's F^B (eq. 151) with the normal out of its phase.
        const materials::Vec3 t = tractionFromFrame(R, st.t);
        for (int e = 0; e < 2; ++e) {
          const int a = e == 0 ? pr.a : pr.b;
          const MaterialPhase<D>* m = phases_[a].material.get();
          if (!m || pairOf[a] != q) continue;
          const Real sg = e == 0 ? 1 : -1;
          Real F[64];
          m->boundaryFlux(l, i, j, k, side[e], R, sg * n, sg * t, fromFrame(R, e == 0 ? st.vL : st.vR),
                          e == 0 ? st.cL : st.cR, F);
          const View fb = fB_[a][l].view();
          for (int cc = 0; cc < m->nComp(); ++cc) fb(i, j, k, cc) = F[cc];
          hasFB_[a][l].view()(i, j, k) = 1;
        }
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
  // (F^B and its flags get their ghosts in closeApertures, after the cells it adds.)
}

template <int D>
void CoupledLevel<D>::correctExtendedVelocities() {
  for (int a = 0; a < numPhases(); ++a) {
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
    for (int a = 0; a < numPhases(); ++a) {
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
template <class Apertures, class Planes>
void CoupledLevel<D>::closeApertures(const Apertures& aps, const Planes& planes0, const Planes& planes1,
                                     const LevelData<D>& frac0) {
  const int N = numPhases();
  hydro::collectively([&] {
  for (int a = 0; a < N; ++a) {
    MaterialPhase<D>* m = phases_[a].material.get();
    if (!m) continue;
    const int nc = m->nComp();
    for (int l = 0; l < frac_.numLocal(); ++l) {
      if (pure_[l] >= 0) continue;  // A^B = 0
      const ConstView ab = aps[a][l].AB.view(), nt = aps[a][l].nT.view();
      const ConstView L0 = frac0[l].constView(), L1 = frac_[l].constView();
      const ConstView p0 = planes0[l].planes[planeSet(a)].constView(), p1 = planes1[l].planes[planeSet(a)].constView();
      auto plane = [&](ConstView p, int i, int j, int k) {
        bool any = false;
        for (int d = 0; d < D; ++d) any = any || p(i, j, k, d) != 0;
        return any;
      };
      const View hv = hasFB_[a][l].view(), fv = fB_[a][l].view();
      Real F[64];
      forEachCell(frac_.validBox(l), [&](int i, int j, int k) {
        if (ab(i, j, k) == 0 || hv(i, j, k) != 0) return;
        const materials::Vec3 n(nt(i, j, k, 0), nt(i, j, k, 1), nt(i, j, k, 2));  // out of phase a (eq. 47)
        // A cell the apertures count as full (no plane at either time, Λⁿ + Λⁿ⁺¹ ≥ 1), or
        // nearly full at both times (another phase's sliver of at most kSliver arriving
        // or leaving): its apertures fail to close because eq. (42) averaged a face with
        // a cut neighbour's estimate, or by the sliver's share; its own state's flux
        // through ñ closes them (a uniform state stays uniform; a sliver's own interface
        // problem would differ from it by the sliver's share). Left to the neighbours'
        // mean (Step 5c) such a cell took, next to the can's detonation front, a shocked
        // cut cell's traction on its cold explosive, whose internal energy went negative.
        constexpr Real kSliver = 1e-3;
        const bool full = L0(i, j, k, a) + L1(i, j, k, a) >= 1 && !plane(p0, i, j, k) && !plane(p1, i, j, k);
        const bool nearlyFull = L0(i, j, k, a) >= 1 - kSliver && L1(i, j, k, a) >= 1 - kSliver;
        if (!full && !nearlyFull) return;
        m->ownFlux(l, i, j, k, n, F);
        for (int c = 0; c < nc; ++c) fv(i, j, k, c) = F[c];
        hv(i, j, k) = 3;  // not an interface's F^B: not averaged by the neighbours' estimates
      });
    }
  }
  });
  // Neighbours' F^B for the estimate of §6.2.2; none beyond the physical boundaries
  // (hasFB stays 0 in those ghosts: an F^B there would be a mirror image's, and F^B's
  // ghosts are not filled by the boundary conditions).
  for (int a = 0; a < N; ++a)
    if (phases_[a].material) {
      fB_[a].exchange();
      hasFB_[a].exchange();
    }
}

template <int D>
CoupledStepReport CoupledLevel<D>::advance(Real dt) {
  CoupledStepReport rep;
  const int N = numPhases();
  rep.unplaced.resize(N);
  const std::array<Real, D>& dx = layout_.domain().dx();
  hydro::Stopwatch sw;
  // Step 1. Ghosts of the phases and of the fractions.
  for (auto& p : phases_)
    if (p.material) p.material->fillGhosts();
  frac_.exchange();
  scalarBC_.fill(frac_);
  // Step 1b. The boxes far from every interface, whose step is a single-phase update.
  findPureBoxes();
  // Step 2. Classes and extended states (§4.1, §6.2.4).
  extendPhases();
  timers_.extension += sw.lap();
  // Step 3. The tⁿ planes; the interface problems of the two-phase cells (§5.3).
  const auto planes0 = vof_.planesOfLevel(frac_, 1);
  timers_.planes += sw.lap();
  solveInterfaces(planes0, dt);
  if (options_.velocityCorrection) correctExtendedVelocities();
  timers_.interfaces += sw.lap();
  // Step 4. The interface velocity field (eqs. 152–153, extended into vacuum), its face
  // averages (eq. 28), the fractions at tⁿ⁺¹ (eqs. 24–27) and their planes.
  LevelData<D>& vField = vField_;  // kept across steps; zeroed as a new one would be
  vField.setVal(0);
  for (int l = 0; l < frac_.numLocal(); ++l) {
    if (pure_[l] >= 0) {
      // A pure box: its phase's velocity everywhere (eq. 152 with one material; 0 for
      // vacuum with no material within reach), no star within reach, so the field is that
      // velocity on the cells grown by 1, as interfaceVelocityField gives it.
      const MaterialPhase<D>* m = phases_[pure_[l]].material.get();
      const View out = vField[l].view();
      forEachCell(grow(frac_.validBox(l), 1), [&](int i, int j, int k) {
        const materials::Vec3 v = m ? m->velocity(l, i, j, k) : materials::Vec3::Zero();
        for (int c = 0; c < 3; ++c) out(i, j, k, c) = v(c);
      });
      continue;
    }
    const Box<D> g2 = grow(frac_.validBox(l), 2);
    FArray<D> mf(g2, 1, 0.0), vm(g2, 3, 0.0);
    const View MF = mf.view(), VM = vm.view();
    const ConstView L = frac_[l].constView();
    forEachCell(g2, [&](int i, int j, int k) {
      Real w = 0;
      materials::Vec3 v = materials::Vec3::Zero();
      for (int a = 0; a < N; ++a) {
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
  LevelData<D>& frac0 = frac0_;  // kept across steps, every value copied
  for (int l = 0; l < frac_.numLocal(); ++l) frac0[l].copy(frac_[l], frac_[l].box(), 0, 0, N);
  // With more than two phases eq. (26) needs each phase's modulus M (eqs. 154–156) where
  // it is present or extended at tⁿ (elsewhere its Λ̃ is at most a sliver; 1 stands in):
  // vacuum 0.
  LevelData<D> moduli;
  if (N > 2) {
    moduli = LevelData<D>(layout_, N, 0);
    hydro::collectively([&] {
      for (int l = 0; l < frac_.numLocal(); ++l) {
        const View M = moduli[l].view();
        for (int a = 0; a < N; ++a) {
          const MaterialPhase<D>* m = phases_[a].material.get();
          const ConstView cl = cls_[a][l].constView();
          forEachCell(frac_.validBox(l), [&](int i, int j, int k) {
            M(i, j, k, a) = !m ? Real(0) : (int(cl(i, j, k)) != kAbsent ? m->modulus(l, i, j, k) : Real(1));
          });
        }
      }
    });
  }
  // A rigid wall at rest does not move: the fractions stay (the interface velocity at
  // its faces is 0 by eq. 153, but eq. 28 would average in the fluid's).
  const bool wall = phases_[0].rigid || phases_[1].rigid;
  if (!wall) rep.vof = vof_.advance(frac_, dt, fv, planes0, N > 2 ? &moduli : nullptr);  // the tⁿ planes of Step 3
  timers_.vof += sw.lap();
  const auto planes1 = vof_.planesOfLevel(frac_, 1);  // (fills the fractions' ghosts)
  timers_.planes += sw.lap();

  // Step 5a. Every phase's space–time apertures (eqs. 42–46) on every local box from its
  // own planes (N = 2: phase 1's are phase 0's negated); with more than two phases those
  // of all phases, vacuum's too, renormalized face by face (§3.3); then A^B (eq. 47).
  // (The arrays are the level's, kept across steps: every value is written below.)
  auto& aps = aps_;
  aps.resize(static_cast<std::size_t>(N));
  auto ensure = [](FArray<D>& f, const Box<D>& box, int nc) {
    if (f.box() != box || f.nComp() != nc) f.define(box, nc);
  };
  for (int a = 0; a < N; ++a) {
    if (!phases_[a].material && N == 2) continue;
    aps[a].resize(static_cast<std::size_t>(frac_.numLocal()));
    for (int l = 0; l < frac_.numLocal(); ++l) {
      const Box<D>& vb = frac_.validBox(l);
      if (pure_[l] >= 0) {
        // A pure box: its phase's faces open all step (eq. 42 with both estimates 1: Δt ×
        // the face's area, as spaceTimeApertures computes it), the others' closed; no A^B.
        BoxApertures& b = aps[a][l];
        for (int d = 0; d < D; ++d) {
          Real area = 1;
          for (int e = 0; e < D; ++e)
            if (e != d) area *= dx[e];
          ensure(b.A[d], surroundingNodes(vb, d), 1);
          b.A[d].setVal(pure_[l] == a ? dt * area : Real(0));
        }
        ensure(b.AB, vb, 1);
        ensure(b.nT, vb, 3);
        b.AB.setVal(0);
        b.nT.setVal(0);
        continue;
      }
      FArray<D> neg0, neg1;
      if (N == 2 && a == 1) {
        neg0 = detail::negatedPlanes(planes0[l].planes[0]);
        neg1 = detail::negatedPlanes(planes1[l].planes[0]);
      }
      const int q = planeSet(a);
      ApertureInputs<D> ai;
      ai.planes0 = N == 2 && a == 1 ? neg0.view() : planes0[l].planes[q].view();
      ai.planes1 = N == 2 && a == 1 ? neg1.view() : planes1[l].planes[q].view();
      ai.frac0 = componentView(frac0[l].constView(), a);
      ai.frac1 = componentView(frac_[l].constView(), a);
      ai.velocity0 = vField[l].constView();
      ai.dt = dt;
      ai.dx = dx;
      ai.domain = layout_.domain().box();
      for (int d = 0; d < D; ++d) ai.periodic[d] = layout_.domain().isPeriodic(d);
      BoxApertures& b = aps[a][l];
      for (int d = 0; d < D; ++d) ensure(b.A[d], surroundingNodes(vb, d), 1);
      ensure(b.AB, vb, 1);
      ensure(b.nT, vb, 3);
      spaceTimeApertures<D>(vb, ai, b.views(), b.AB.view(), b.nT.view());  // writes every face and cell
    }
  }
  if (N > 2)
    for (int l = 0; l < frac_.numLocal(); ++l) {
      if (pure_[l] >= 0) continue;  // one phase's faces full, the others' 0: nothing to scale
      std::vector<std::array<View, D>> all;
      for (int a = 0; a < N; ++a) all.push_back(aps[a][l].views());
      rep.renormalizedFaces += renormalizeApertures<D>(frac_.validBox(l), all, dt, dx);
      for (int a = 0; a < N; ++a)
        if (phases_[a].material) interfaceAperture<D>(frac_.validBox(l), aps[a][l].views(), aps[a][l].AB.view(), aps[a][l].nT.view());
    }

  // Step 5b. F^B where A^B ≠ 0 and the tⁿ interface problems gave none (§6.2.2).
  closeApertures(aps, planes0, planes1, frac0);
  timers_.apertures += sw.lap();

  // Steps 5c–7 for each material phase.
  for (int a = 0; a < N; ++a) {
    MaterialPhase<D>* m = phases_[a].material.get();
    if (!m) continue;
    const int nc = m->nComp();
    LevelData<D>& U = m->U();
    // Kept across steps: the valid cells of a box that computes are all written, its ghosts
    // by the exchange (those beyond a physical boundary are never written: 0, no weight);
    // a box that computes nothing for the phase is zeroed.
    LevelData<D>& Uref = uref_[a];
    LevelData<D>& deficit = deficit_[a];
    // Uⁿ kept apart for the sources after the redistribution (a solid's), which reads it
    // after U holds Uⁿ⁺¹.
    const bool keepU0 = m->sourcePlacement() == SourcePlacement::AfterRedistribution;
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
        Uref[l].setVal(0);
        deficit[l].setVal(0);
        ids.push_back(U.globalIndex(l));
        outByBox.push_back(std::vector<Real>(nc, 0.0));
        exByBox.push_back(std::vector<Real>(nc, 0.0));
        if (keepU0) U0[l] = detail::copyOf(U[l]);
        timers_.cutCells += sw.lap();
        continue;
      }
      // Step 5c. F^B where A^B ≠ 0 and still none: the neighbours' mean (§6.2.2).
      const std::array<FArray<D>, D>& A = aps[a][l].A;
      const FArray<D>& AB = aps[a][l].AB;
      const ConstView frac0a = componentView(frac0[l].constView(), a), frac1a = componentView(frac_[l].constView(), a);
      // A box this phase fills far from any interface (findPureBoxes) has no A^B, so no
      // F^B to estimate (its F^B stays unread), every cell of its stencil present and none
      // first-order.
      const bool pure = pure_[l] == a;
      FArray<D> has, FB;
      if (!pure) {
        has = detail::copyOf(hasFB_[a][l]);
        FB = detail::copyOf(fB_[a][l]);
        rep.unresolvedFB += estimateMissingBoundaryFlux<D>(vb, nc, AB.view(), has.view(), FB.view());
      }
      timers_.apertures += sw.lap();
      // Step 6. The phase's own CTU fluxes on its present and extended cells (§4.2).
      const Box<D> gm = grow(vb, m->ghost());
      FArray<D> present(gm, 1, pure ? 1.0 : 0.0), first(gm, 1, 0.0);
      if (!pure) phaseMasks<D>(gm, cls_[a][l].constView(), m->reach(), present.view(), first.view());
      hydro::CellMasks masks;
      masks.present = present.view();
      masks.firstOrder = first.view();
      hydro::BoxFluxes<D> F;
      m->computeFluxes(l, masks, dt, F);
      timers_.fluxes += sw.lap();
      // Step 7a. The hybrid update and the deficits (eqs. 11, 13–15); Uⁿ read in place
      // unless the sources after the redistribution need it.
      if (keepU0) U0[l] = detail::copyOf(U[l]);
      const ConstView u0 = keepU0 ? U0[l].constView() : U[l].constView();
      if (pure) {
        std::array<ConstView, D> fluxes;
        std::array<Real, D> open;
        for (int d = 0; d < D; ++d) {
          fluxes[d] = F.f[d].view();
          open[d] = A[d].view()(vb.lo(0), D > 1 ? vb.lo(1) : 0, D > 2 ? vb.lo(2) : 0);  // all equal
        }
        openBoxUpdate<D>(vb, nc, u0, fluxes, open, dx, Uref[l].view(), deficit[l].view());
      } else {
        CutCellInputs<D> in;
        in.ncomp = nc;
        in.U0 = u0;
        for (int d = 0; d < D; ++d) {
          in.flux[d] = F.f[d].view();
          in.aperture[d] = A[d].view();
        }
        in.boundaryFlux = FB.view();  // read where A^B ≠ 0 only
        in.boundaryAperture = AB.view();
        in.frac0 = frac0a;
        in.frac1 = frac1a;
        in.dt = dt;
        in.dx = dx;
        hybridUpdate<D>(vb, in, Uref[l].view(), deficit[l].view());
      }
      // Step 7b. Eq. (159): a fluid's sources (the reaction) in the single-phase update,
      // before the redistribution. They change U^ref, not the deficit (which eq. 15
      // takes from the difference of two updates that both carry them).
      // (In a pure box every cell is the phase's; a state its sources cannot take fails
      // the step there, as the run would after it.)
      if (m->sourcePlacement() == SourcePlacement::BeforeRedistribution) {
        if (pure)
          m->sources(l, u0, Uref[l].view(), dt);
        else
          detail::sourcesWherePresent<D>(*m, l, vb, u0, Uref[l].view(), frac1a, dt);
      }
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
      if (!pure) {
        const ConstView ab = AB.view(), fb = FB.view();
        forEachCell(vb, [&](int i, int j, int k) {
          if (ab(i, j, k) != 0)
            for (int c = 0; c < nc; ++c) ex[c] += ab(i, j, k) * fb(i, j, k, c);
        });
      }
      ids.push_back(U.globalIndex(l));
      outByBox.push_back(std::move(out));
      exByBox.push_back(std::move(ex));
      timers_.cutCells += sw.lap();
    }
    });
    timers_.cutCells += sw.lap();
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
    // Per-component weights where the phase has them (a fluid's energy by its thermal
    // energy), on the cells and the two ghost layers the gather reads.
    const bool ownWeights = m->weighsComponents();
    LevelData<D>& weights = weights_[a];  // kept across steps; read next to deficits only
    if (ownWeights) {
      for (int l = 0; l < frac_.numLocal(); ++l)  // read next to deficits only: none in pure boxes
        if (pure_[l] < 0) m->redistributionWeights(weights[l].box(), Uref[l].constView(), weights[l].view());
    }
    auto redistributeAll = [&](const LevelData<D>* accept) {
      lostByBox.clear();
      hydro::collectively([&] {
        for (int l = 0; l < frac_.numLocal(); ++l) {
          std::vector<Real> lost(nc, 0.0);
          if (pure_[l] >= 0) {  // no deficit within reach: U = U^ref
            U[l].copy(Uref[l], U.validBox(l), 0, 0, nc);
            lostByBox.push_back(std::move(lost));
            continue;
          }
          redistribute<D>(U.validBox(l), nc, componentView(frac_[l].constView(), a), Uref[l].constView(),
                          deficit[l].constView(), 0, dx, U[l].view(), lost.data(),
                          accept ? (*accept)[l].constView() : ConstView(),
                          ownWeights ? weights[l].constView() : ConstView());
          lostByBox.push_back(std::move(lost));
        }
      });
    };
    redistributeAll(nullptr);
    // A second pass where the first left a state the phase cannot hold (a cold gas ahead
    // of a strong shock that received a share of a shocked cell's negative deficit):
    // those cells refuse shares, their neighbours' deficits go to the others or stay
    // (CutCellUpdate.hpp). Conservation is kept either way.
    // A cell that refuses keeps refusing; the passes end when no new cell refuses (the
    // refusing set only grows, so they end), or after kPasses (the run's admissibility
    // check then stops it with the cell).
    {
      constexpr int kPasses = 8;
      LevelData<D> accept;
      bool made = false;
      auto ensure = [&] {
        if (made) return;
        accept = LevelData<D>(layout_, 1, 2);
        accept.setVal(1);
        made = true;
      };
      for (int pass = 0; pass < kPasses; ++pass) {
        long refused = 0;
        for (int l = 0; l < frac_.numLocal(); ++l) {
          if (pure_[l] >= 0) continue;  // no shares to refuse
          const ConstView L1 = frac_[l].constView();
          forEachCell(U.validBox(l), [&](int i, int j, int k) {
            if (!(L1(i, j, k, a) > 0) || m->admissible(U[l].constView(), i, j, k)) return;
            ensure();
            if (accept[l].view()(i, j, k) == 0) return;  // already refusing
            accept[l].view()(i, j, k) = 0;
            ++refused;
          });
        }
        refused = mpi::allSumInt(refused);
        if (refused == 0) break;
        ensure();
        rep.refusedCells += refused;
        accept.exchange();
        redistributeAll(&accept);
      }
    }
    timers_.redistribution += sw.lap();
    std::vector<Real> absent(nc);
    m->absentConserved(absent.data());
    hydro::collectively([&] {
    for (int l = 0; l < frac_.numLocal(); ++l) {
      const Box<D>& vb = U.validBox(l);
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
    timers_.sources += sw.lap();
  }
  // Step 8. The constraint passes of the phases (§6.2.3: a solid's ∇×gᵀ correction in
  // 2D and 3D), on the fractions at tⁿ⁺¹ with fresh ghosts.
  if (D > 1 && options_.curlDiffusion > 0) {
    frac_.exchange();
    scalarBC_.fill(frac_);
    for (int a = 0; a < N; ++a)
      if (MaterialPhase<D>* m = phases_[a].material.get()) m->constraintPasses(frac_, a, options_.curlDiffusion);
  }
  timers_.constraints += sw.lap();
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
