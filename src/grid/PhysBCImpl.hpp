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
  CESF_REQUIRE(f.box().contains(valid), "PhysBC::fill: the valid box is not inside the data box");
  View v = f.view();
  for (int d = 0; d < D; ++d) {
    CESF_REQUIRE(dom.isPeriodic(d) == (kinds_[d][0] == BCKind::Periodic),
                 "PhysBC::fill: the domain's periodicity disagrees with the boundary kinds");
    for (int side = 0; side < 2; ++side) {
      const BCKind kind = kinds_[d][side];
      if (kind == BCKind::Periodic) continue;
      // Step 1. Only data boxes reaching beyond this face have ghosts to fill: the
      // boxes touching it, and also boxes narrower than the ghost width next to them.
      const int face = side == 0 ? db.lo(d) : db.hi(d);
      IntVect<D> lo = f.box().lo(), hi = f.box().hi();
      if (side == 0) hi[d] = face - 1; else lo[d] = face + 1;
      // The slab: the whole ghosted extent in the other directions, beyond the face in d.
      const Box<D> slab(lo, hi);
      if (slab.empty()) continue;
      const int depth = slab.size(d);
      // Step 2. Each ghost cell takes its image: the face cell (outflow) or the
      // mirror cell (reflecting, symmetry), with the component's parity. The mirror
      // of the deepest ghost must be a domain cell.
      const bool mirror = kind == BCKind::Reflecting || kind == BCKind::Symmetry;
      CESF_REQUIRE(!mirror || depth <= db.size(d), "PhysBC::fill: ghost region deeper than the domain is wide");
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

template <int D>
void PhysBC<D>::fillInto(LevelData<D>& ld, const std::vector<char>& into) const {
  for (int l = 0; l < ld.numLocal(); ++l)
    if (into[static_cast<std::size_t>(ld.globalIndex(l))]) fill(ld[l], ld.validBox(l), ld.domain());
}

}  // namespace cesf
