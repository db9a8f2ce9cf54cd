#pragma once
/// \file CoupledLevelStagesImpl.hpp
/// \brief The stages of the coupled step that CoupledLevel<D>::advance calls
/// (CoupledLevel.hpp): the boxes far from interfaces, the classes and extended states
/// (§4.1, §6.2.4), the interface problems of the mixed cells (§5.3), the extended
/// velocities' correction (eqs. 50–52) and the missing F^B (§6.2.2). Included by
/// CoupledLevelImpl.hpp.

#include "coupling/CoupledLevelImpl.hpp"

namespace cesf::coupling {

template <int D>
void CoupledLevel<D>::findPureBoxes() {
  const int N = numPhases();
  const Box<D>& dom = layout_.domain().box();
  constexpr int T = kPureTile;
  // Step 1. The tiles of T^D cells from the domain's lower corner (the last of a direction
  // may be shorter), and per tile and phase the number of its cells where Λ ≠ 1 or another
  // phase's Λ ≠ 0.
  std::array<long, D> nt{}, stride{};
  long tiles = 1;
  for (int d = 0; d < D; ++d) {
    nt[d] = (dom.size(d) + T - 1) / T;
    stride[d] = tiles;
    tiles *= nt[d];
  }
  auto tileIndex = [&](const std::array<long, D>& t) {
    long s = 0;
    for (int d = 0; d < D; ++d) s += t[d] * stride[d];
    return s;
  };
  std::vector<long> notFull(static_cast<std::size_t>(tiles * N), 0);
  std::vector<int> nonzero;  // per cell of a row: how many phases have Λ ≠ 0
  boxTileCounts_.resize(static_cast<std::size_t>(frac_.numLocal()));
  for (int l = 0; l < frac_.numLocal(); ++l) {
    const Box<D>& vb = frac_.validBox(l);
    // The tiles the box meets (t0 … t0 + ln − 1 per direction) and its counts of them.
    std::array<long, D> t0{}, ln{}, ls{};
    long nloc = 1;
    for (int d = 0; d < D; ++d) {
      t0[d] = (vb.lo(d) - dom.lo(d)) / T;
      ln[d] = (vb.hi(d) - dom.lo(d)) / T - t0[d] + 1;
      ls[d] = nloc;
      nloc *= ln[d];
    }
    std::vector<long>& cnt = boxTileCounts_[static_cast<std::size_t>(l)];
    // A box one phase filled at the last count keeps its counts while the fractions have
    // not been written since (filledValid_): the step leaves its fractions as they are
    // (the VOF skips it), so the counts are those it would give again.
    const bool kept = filledValid_ && static_cast<std::size_t>(l) < filled_.size() && filled_[l] >= 0 &&
                      cnt.size() == static_cast<std::size_t>(nloc * N);
    if (!kept) {
      cnt.assign(static_cast<std::size_t>(nloc * N), 0);
      const ConstView L = frac_[l].constView();
      // Row by row (the row's tiles differ along x only), a phase at a time, each row
      // segment of one tile counted at once.
      int lo[3], hi[3];
      boxBounds3(vb, lo, hi);
      const int n = hi[0] - lo[0] + 1, x0 = lo[0] - dom.lo(0);
      nonzero.resize(static_cast<std::size_t>(n));
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j) {
          const int idx[3] = {lo[0], j, k};
          long rowTile = 0;  // the local tile of the row's first cell
          for (int d = 1; d < D; ++d) rowTile += ((idx[d] - dom.lo(d)) / T - t0[d]) * ls[d];
          long* base = &cnt[static_cast<std::size_t>(rowTile * N)];
          int* nz = nonzero.data();
          for (int i = 0; i < n; ++i) nz[i] = 0;
          for (int q = 0; q < N; ++q) {
            const Real* __restrict r = L.rowAt(lo[0], j, k, q);
            for (int i = 0; i < n; ++i) nz[i] += r[i] != 0;
          }
          for (int q = 0; q < N; ++q) {
            const Real* __restrict r = L.rowAt(lo[0], j, k, q);
            for (int s0 = 0; s0 < n;) {
              const int tile = (x0 + s0) / T, s1 = std::min(n, (tile + 1) * T - x0);
              long count = 0;
              for (int i = s0; i < s1; ++i) count += !(r[i] == 1 && nz[i] == 1);
              base[static_cast<std::ptrdiff_t>(tile - t0[0]) * N + q] += count;
              s0 = s1;
            }
          }
        }
    }
    // Into the level's counts (a tile several boxes meet sums theirs).
    for (long t = 0; t < nloc; ++t) {
      std::array<long, D> g{};
      long r = t;
      for (int d = D - 1; d >= 0; --d) {
        g[d] = t0[d] + r / ls[d];
        r %= ls[d];
      }
      long* to = &notFull[static_cast<std::size_t>(tileIndex(g) * N)];
      const long* from = &cnt[static_cast<std::size_t>(t * N)];
      for (int q = 0; q < N; ++q) to[q] += from[q];
    }
  }
  mpi::allSumInts(notFull);
  // Step 2. A box is filled by phase a within a margin when Λ_a = 1 in every tile that
  // meets the box grown by it: along a periodic direction the cells wrap around the
  // domain (their images), along another they stop at the boundary — the ghosts beyond
  // it are images of cells within the margin, which the tiles inside already cover. Every
  // box of the layout (the tiles are the level's): the exchanges into the cut boxes only
  // need the flags of the other ranks' boxes too.
  auto fillsWithin = [&](const Box<D>& vb, int a, int margin) {
    // The tiles of each direction that the grown box meets.
    std::array<std::vector<long>, D> along;
    for (int d = 0; d < D; ++d) {
      const int n = dom.size(d);
      int lo = vb.lo(d) - margin, hi = vb.hi(d) + margin;
      if (!layout_.domain().isPeriodic(d)) {
        lo = std::max(lo, dom.lo(d));
        hi = std::min(hi, dom.hi(d));
      }
      std::vector<char> met(static_cast<std::size_t>(nt[d]), 0);
      for (int c = lo; c <= hi && c - lo < n; ++c) {
        const int w = ((c - dom.lo(d)) % n + n) % n;  // the cell's image in the domain
        met[static_cast<std::size_t>(w / T)] = 1;
      }
      for (long t = 0; t < nt[d]; ++t)
        if (met[static_cast<std::size_t>(t)]) along[d].push_back(t);
    }
    std::array<std::size_t, D> at{};
    while (true) {
      std::array<long, D> t{};
      for (int d = 0; d < D; ++d) t[d] = along[d][at[d]];
      if (notFull[static_cast<std::size_t>(tileIndex(t) * N + a)] != 0) return false;
      int d = 0;
      while (d < D && ++at[d] == along[d].size()) at[d++] = 0;
      if (d == D) return true;
    }
  };
  cutBoxes_.assign(static_cast<std::size_t>(layout_.size()), 1);
  maskedBoxes_.assign(static_cast<std::size_t>(layout_.size()), 1);
  phaseBoxes_.assign(static_cast<std::size_t>(N), std::vector<char>(static_cast<std::size_t>(layout_.size()), 1));
  pure_.assign(static_cast<std::size_t>(frac_.numLocal()), -1);
  filled_.assign(static_cast<std::size_t>(frac_.numLocal()), -1);
  for (int b = 0; b < layout_.size(); ++b) {
    const Box<D>& vb = layout_.box(b);
    const int l = frac_.localIndex(b);
    // The first phase (at most one can) that fills the box within filledMargin_, and
    // whether it does within pureMargin_ too.
    for (int a = 0; a < N && options_.boxShortcuts != CoupledOptions::BoxShortcuts::None; ++a) {
      if (!fillsWithin(vb, a, filledMargin_)) continue;
      cutBoxes_[static_cast<std::size_t>(b)] = 0;
      if (l >= 0) filled_[static_cast<std::size_t>(l)] = a;
      for (int q = 0; q < N; ++q)
        if (q != a) phaseBoxes_[static_cast<std::size_t>(q)][static_cast<std::size_t>(b)] = 0;
      if (options_.boxShortcuts == CoupledOptions::BoxShortcuts::FilledAndPure && fillsWithin(vb, a, pureMargin_)) {
        maskedBoxes_[static_cast<std::size_t>(b)] = 0;
        if (l >= 0) pure_[static_cast<std::size_t>(l)] = a;
      }
      break;
    }
  }
  filledBoxFlags_.resize(filled_.size());
  for (std::size_t l = 0; l < filled_.size(); ++l) filledBoxFlags_[l] = filled_[l] >= 0;
  filledValid_ = true;
}

template <int D>
void CoupledLevel<D>::extendPhases() {
  clsKept_.resize(static_cast<std::size_t>(numPhases()));
  for (int a = 0; a < numPhases(); ++a) {
    MaterialPhase<D>* m = phases_[a].material.get();
    std::vector<int>& kept = clsKept_[static_cast<std::size_t>(a)];
    kept.resize(static_cast<std::size_t>(frac_.numLocal()), kClsNotKept);
    for (int l = 0; l < frac_.numLocal(); ++l) {
      const Box<D>& vb = frac_.validBox(l);
      int& k = kept[static_cast<std::size_t>(l)];
      // A vacuum's classes are absent everywhere, for good (nothing writes them again); a
      // box filled by the phase that filled it when its classes were last set keeps them
      // (below).
      if (!m) {
        if (k != kClsVacuum) cls_[a][l].setVal(kAbsent);
        k = kClsVacuum;
        continue;
      }
      if (filled_[l] >= 0) {
        // What extendStates gives in a filled box (no cell within two lacks its phase):
        // its phase present on the cells grown by 1, the others absent; nothing extended,
        // so nothing to average or rescale. Kept from the last step when the same phase
        // filled the box then: its valid cells hold those classes (the exchanges write
        // ghosts only); its ghosts are written again by the exchange below where they are
        // read beyond the cells grown by 1 (a box with masks), and otherwise hold
        // present on the cells grown by 1 (set so, or exchanged from cells full of the
        // phase then and now) — for another phase, absent (a box another phase fills takes
        // none of its exchanges).
        if (k == filled_[l]) continue;
        cls_[a][l].setVal(kAbsent);
        if (filled_[l] == a) cls_[a][l].setVal(kPresent, grow(vb, 1), 0, 1);
        k = filled_[l];
        continue;
      }
      k = kClsNotKept;
      cls_[a][l].setVal(kAbsent);
      extendStates<D>(vb, componentView(frac_[l].constView(), a), m->U()[l].view(), cls_[a][l].view(),
                      m->extension());
      m->afterExtension(l, vb, cls_[a][l].constView());
    }
    if (!m) continue;
    // The classes and the extended states of the neighbours' cells, and the physical
    // boundaries (the classes mirror as scalars), in the boxes whose CTU takes masks and
    // computes this phase (maskedPhaseBoxes): a pure box reads no class beyond its cells
    // grown by 1, and its ghosts' states, which the extension leaves alone (its phase
    // fills them; no other phase reaches them), are Step 1's; a box another phase fills
    // computes nothing for this one.
    const std::vector<char> into = maskedPhaseBoxes(a);
    cls_[a].exchangeInto(into);
    oneBC_.fillInto(cls_[a], into);
    m->fillGhosts(&into);
  }
}

template <int D>
std::vector<char> CoupledLevel<D>::maskedPhaseBoxes(int a) const {
  std::vector<char> into(maskedBoxes_.size());
  for (std::size_t b = 0; b < into.size(); ++b) into[b] = maskedBoxes_[b] && phaseBoxes_[static_cast<std::size_t>(a)][b];
  return into;
}

template <int D>
void CoupledLevel<D>::solveInterfaces(const std::vector<typename interface::VofAdvection<D>::Planes>& planes, Real dt) {
  const int N = numPhases();
  const bool hasPhaseV = N > 2 && options_.phaseVelocities;
  // The fields' flags cleared where this step writes them (the cut boxes) and in the
  // filled boxes that are not yet clear (fieldsClear_). The values they flag (the star's
  // velocity, the normal, the spread, F^B, a phase's own velocity) are read only where
  // their flag is set, which this step sets where it writes them: they are not cleared.
  // (An A^B ≠ 0 left without F^B fails the run: Step 5c counts it.)
  fieldsClear_.resize(static_cast<std::size_t>(frac_.numLocal()), 1);  // (constructed 0)
  for (int l = 0; l < frac_.numLocal(); ++l) {
    char& clear = fieldsClear_[static_cast<std::size_t>(l)];
    const bool cut = filled_[l] < 0;
    if (clear && !cut) continue;
    hasStar_[l].setVal(0);
    for (int a = 0; a < N; ++a)
      if (phases_[a].material) hasFB_[a][l].setVal(0);
    if (hasPhaseV) hasPhaseV_[l].setVal(0);
    clear = !cut;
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
    if (filled_[l] >= 0) continue;  // every cell full, its face neighbours too: no interface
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
    // N > 2: the normal of the pair (a, b), out of a: the mean of a's outward and b's
    // inward unit plane normals (each phase has its own planes); 0 where neither has one.
    auto pairNormal = [&](int a, int b, int i, int j, int k) {
      materials::Vec3 n = planeNormal(a, i, j, k), nb = planeNormal(b, i, j, k);
      if (n.norm() > 0) n.normalize();
      if (nb.norm() > 0) nb.normalize();
      return materials::Vec3(n - nb);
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
          const materials::Vec3 n = N > 2 ? pairNormal(a, b, i, j, k) : planeNormal(a, i, j, k);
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
      // Step 5. N > 2, vacuum and two or more materials in the cell: each material whose
      // problem above was not with the vacuum gets its own velocity for the fractions'
      // advection, that of its problem against the vacuum (its front's speed) — one cell
      // velocity would hold, e.g., a gas sliding over a solid at the solid's speed, the
      // vacuum between them trapped (CoupledOptions::phaseVelocities).
      if (c >= 0 || !hasPhaseV) return;
      int vac = -1, materials = 0;
      for (int a = 0; a < N; ++a) {
        if (empty(L(i, j, k, a))) continue;
        if (!phases_[a].material && !phases_[a].rigid) vac = a;
        if (phases_[a].material) ++materials;
      }
      if (vac < 0 || materials < 2) return;
      const View pv = phaseV_[l].view(), hp = hasPhaseV_[l].view();
      for (int a = 0; a < N; ++a) {
        const MaterialPhase<D>* m = phases_[a].material.get();
        if (!m || empty(L(i, j, k, a))) continue;
        if (pairOf[a] >= 0 && (pairs[pairOf[a]].a == vac || pairs[pairOf[a]].b == vac)) continue;
        materials::Vec3 n = pairNormal(a, vac, i, j, k);
        if (!(n.norm() > 0)) continue;
        n.normalize();
        const Mat3 R = interfaceRotation(n);
        const InterfaceSide side = m->side(l, i, j, k, R, n, dt);
        const InterfaceStar st = solveInterface(side, vacuumSide(), options_.contact);  // n: from a into the vacuum
        const materials::Vec3 vg = fromFrame(R, st.separated ? massWeightedVelocity(st) : interfaceVelocity(st));
        for (int e = 0; e < 3; ++e) pv(i, j, k, 3 * a + e) = vg(e);
        hp(i, j, k, a) = 1;
      }
    });
  }
  });
  interfaces_ = mpi::allSumInt(count);
  separated_ = mpi::allSumInt(sep);
  // Into the cut boxes only: the filled boxes read none of these (and stay clear).
  vInterface_.exchangeInto(cutBoxes_);
  vectorBC_.fillInto(vInterface_, cutBoxes_);
  normal_.exchangeInto(cutBoxes_);
  vectorBC_.fillInto(normal_, cutBoxes_);
  hasStar_.exchangeInto(cutBoxes_);
  oneBC_.fillInto(hasStar_, cutBoxes_);
  spreads_.exchangeInto(cutBoxes_);
  oneBC_.fillInto(spreads_, cutBoxes_);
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
    // (Into the boxes with masks: the corrected cells are extended ones, and within a
    // pure box's ghost width every cell is present.)
    const std::vector<char> into = maskedPhaseBoxes(a);
    m->fillGhosts(&into);
  }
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
      if (filled_[l] >= 0) continue;  // A^B = 0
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
  // (Into the cut boxes only: a filled box has no A^B, and stays clear.)
  for (int a = 0; a < N; ++a)
    if (phases_[a].material) {
      fB_[a].exchangeInto(cutBoxes_);
      hasFB_[a].exchangeInto(cutBoxes_);
    }
}

}  // namespace cesf::coupling
