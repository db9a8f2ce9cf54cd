#pragma once
/// \file PhysBCImpl.hpp
/// \brief Definitions of PhysBC<D>.
#include "grid/PhysBC.hpp"

namespace cesf {

template <int D>
std::array<bool, D> PhysBC<D>::periodicity() const {
  std::array<bool, D> p{};
  for (int d = 0; d < D; ++d) p[d] = kinds_[d][0] == BCKind::Periodic;
  return p;
}

template <int D>
void PhysBC<D>::fill(FArray<D>& f, const Box<D>& valid, const ProblemDomain<D>& dom) const {
  const Box<D>& db = dom.box();
  const int nc = f.nComp();
  CESF_REQUIRE(parity_.empty() || static_cast<int>(parity_.size()) == nc, "PhysBC: one parity per component");
  View v = f.view();
  for (int d = 0; d < D; ++d) {
    for (int side = 0; side < 2; ++side) {
      const BCKind kind = kinds_[d][side];
      if (kind == BCKind::Periodic) continue;
      // Step 1. Only boxes touching this face have ghosts beyond it.
      const int face = side == 0 ? db.lo(d) : db.hi(d);
      if ((side == 0 && valid.lo(d) != face) || (side == 1 && valid.hi(d) != face)) continue;
      // The slab: the whole ghosted extent in the other directions, beyond the face in d.
      IntVect<D> lo = f.box().lo(), hi = f.box().hi();
      if (side == 0) hi[d] = face - 1; else lo[d] = face + 1;
      const Box<D> slab(lo, hi);
      if (slab.empty()) continue;
      // Step 2. Each ghost cell takes its image: the face cell (outflow) or the
      // mirror cell (reflecting, symmetry), with the component's parity.
      const bool mirror = kind == BCKind::Reflecting || kind == BCKind::Symmetry;
      for (int n = 0; n < nc; ++n) {
        const Real sgn = (mirror && !parity_.empty()) ? Real(parity_[n].sign(d)) : Real(1);
        forEachCell(slab, [&](int i, int j, int k) {
          int src[3] = {i, j, k};
          const int m = side == 0 ? face - 1 - src[d] : src[d] - face - 1;  // 0 for the first ghost
          src[d] = mirror ? (side == 0 ? face + m : face - m) : face;
          v(i, j, k, n) = sgn * v(src[0], src[1], src[2], n);
        });
      }
    }
  }
}

template <int D>
void PhysBC<D>::fill(LevelData<D>& ld) const {
  for (int l = 0; l < ld.numLocal(); ++l) fill(ld[l], ld.validBox(l), ld.domain());
}

}  // namespace cesf
