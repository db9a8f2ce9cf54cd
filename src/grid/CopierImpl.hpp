#pragma once
/// \file CopierImpl.hpp
/// \brief Definitions of Copier<D>.
#include <map>

#include "grid/Copier.hpp"

namespace cesf {

template <int D>
Copier<D>::Copier(const BoxLayout<D>& layout, const IntVect<D>& ghost, int myRank) {
  const ProblemDomain<D>& dom = layout.domain();
  // Step 1. The periodic images to try: shifts by -1, 0, +1 domain lengths in each
  // periodic direction (a ghost width never exceeds a domain length).
  std::vector<IntVect<D>> shifts;
  IntVect<D> span;
  for (int d = 0; d < D; ++d) span[d] = dom.isPeriodic(d) ? 1 : 0;
  forEachCell(Box<D>(-span, span), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    IntVect<D> s;
    for (int d = 0; d < D; ++d) s[d] = idx[d] * dom.box().size(d);
    shifts.push_back(s);
  });
  // Step 2. For every destination box, the overlaps of its ghost region with every
  // (shifted) source box. A box never sends to its own valid cells.
  for (int dst = 0; dst < layout.size(); ++dst) {
    const Box<D> valid = layout.box(dst);
    const Box<D> grown = grow(valid, ghost);
    for (int src = 0; src < layout.size(); ++src) {
      for (const auto& s : shifts) {
        if (src == dst && s == IntVect<D>::zero()) continue;
        const Box<D> region = grown & shift(layout.box(src), s);
        if (region.empty()) continue;
        all_.push_back(CopyOp<D>{src, dst, region, s});
      }
    }
  }
  // Step 3. Split into local copies and messages grouped by peer rank.
  std::map<int, Peer> sends, recvs;
  for (const auto& op : all_) {
    const int so = layout.owner(op.src), dow = layout.owner(op.dst);
    if (so == myRank && dow == myRank) {
      local_.push_back(op);
    } else if (so == myRank) {
      Peer& p = sends[dow];
      p.rank = dow;
      p.ops.push_back(op);
      p.cells += static_cast<std::size_t>(op.dstRegion.numPts());
    } else if (dow == myRank) {
      Peer& p = recvs[so];
      p.rank = so;
      p.ops.push_back(op);
      p.cells += static_cast<std::size_t>(op.dstRegion.numPts());
    }
  }
  for (auto& [r, p] : sends) sends_.push_back(std::move(p));
  for (auto& [r, p] : recvs) recvs_.push_back(std::move(p));
}

}  // namespace cesf
