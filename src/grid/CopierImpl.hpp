#pragma once
/// \file CopierImpl.hpp
/// \brief Definitions of Copier<D>.
#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>

#include "core/Error.hpp"
#include "grid/FArray.hpp"
#include "grid/Copier.hpp"

namespace cesf {

template <int D>
std::vector<IntVect<D>> Copier<D>::periodicShifts(const ProblemDomain<D>& dom, const IntVect<D>& ghost) {
  // A ghost cell lies at most ghost[d] cells beyond the domain, so images up to
  // ceil(ghost[d] / L[d]) domain lengths away can hold its source.
  IntVect<D> span;
  for (int d = 0; d < D; ++d) {
    const int len = dom.box().size(d);
    span[d] = (dom.isPeriodic(d) && len > 0) ? (ghost[d] + len - 1) / len : 0;
  }
  std::vector<IntVect<D>> shifts;
  forEachCell(Box<D>(-span, span), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    IntVect<D> s;
    for (int d = 0; d < D; ++d) s[d] = idx[d] * dom.box().size(d);
    shifts.push_back(s);
  });
  return shifts;
}

template <int D>
Copier<D>::Copier(const BoxLayout<D>& layout, const IntVect<D>& ghost, int myRank) {
  CESF_REQUIRE(ghost.allGE(IntVect<D>::zero()), "Copier: negative ghost width");
  const ProblemDomain<D>& dom = layout.domain();
  const Box<D>& dbox = dom.box();
  const int nb = layout.size();
  // Step 1. The periodic images to try.
  const std::vector<IntVect<D>> shifts = periodicShifts(dom, ghost);

  // Step 2. A bucket grid over the domain with buckets as large as the largest box
  // in each direction, so a box meets at most 2^D buckets. It is stored sparse, as
  // (bucket key, box) pairs sorted by key, so its size is O(boxes) whatever the
  // domain. Queries then touch only the boxes near a ghost region: the build is
  // O(boxes x images x neighbours) instead of O(boxes^2).
  IntVect<D> h = IntVect<D>::unit(), nbk;
  for (int b = 0; b < nb; ++b) h = max(h, layout.box(b).size());
  for (int d = 0; d < D; ++d) nbk[d] = std::max(1, (dbox.size(d) + h[d] - 1) / h[d]);
  auto bucketOf = [&](const IntVect<D>& p) {
    IntVect<D> q;
    for (int d = 0; d < D; ++d) q[d] = std::clamp((p[d] - dbox.lo(d)) / h[d], 0, nbk[d] - 1);
    return q;
  };
  auto keyOf = [&](const IntVect<D>& q) {
    std::int64_t key = 0;
    for (int d = D - 1; d >= 0; --d) key = key * nbk[d] + q[d];
    return key;
  };
  std::vector<std::pair<std::int64_t, int>> buckets;
  for (int b = 0; b < nb; ++b) {
    const IntVect<D> qlo = bucketOf(layout.box(b).lo()), qhi = bucketOf(layout.box(b).hi());
    forEachCell(Box<D>(qlo, qhi), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      IntVect<D> q;
      for (int d = 0; d < D; ++d) q[d] = idx[d];
      buckets.emplace_back(keyOf(q), b);
    });
  }
  std::sort(buckets.begin(), buckets.end());

  // Step 3. For every destination box and image, the source boxes whose image meets
  // its grown box (the grown box, so a box narrower than the ghost width still
  // receives from boxes two or more boxes away). Ops are ordered by (dst, src,
  // image), the order of the plain double loop; a box never sends to itself
  // unshifted (its own valid cells).
  // A typical layout has at most 3^D - 1 ops per box; reserving that avoids the
  // repeated growth of a large plan (untouched reserved pages cost nothing).
  int neighbours = 1;
  for (int d = 0; d < D; ++d) neighbours *= 3;
  all_.reserve(static_cast<std::size_t>(nb) * static_cast<std::size_t>(neighbours - 1));
  std::vector<int> stamp(static_cast<std::size_t>(nb), -1);
  int token = 0;
  struct Cand {
    int src, img;
    Box<D> region;
  };
  std::vector<Cand> cand;
  for (int dst = 0; dst < nb; ++dst) {
    const Box<D> grown = grow(layout.box(dst), ghost);
    cand.clear();
    for (int si = 0; si < static_cast<int>(shifts.size()); ++si, ++token) {
      const IntVect<D>& s = shifts[si];
      const Box<D> query = shift(grown, -s) & dbox;  // source cells, in the domain
      if (query.empty()) continue;
      const IntVect<D> qlo = bucketOf(query.lo()), qhi = bucketOf(query.hi());
      forEachCell(Box<D>(qlo, qhi), [&](int i, int j, int k) {
        const int idx[3] = {i, j, k};
        IntVect<D> q;
        for (int d = 0; d < D; ++d) q[d] = idx[d];
        const std::int64_t key = keyOf(q);
        auto it = std::lower_bound(buckets.begin(), buckets.end(), std::make_pair(key, -1));
        for (; it != buckets.end() && it->first == key; ++it) {
          const int src = it->second;
          if (stamp[src] == token) continue;  // already seen through another bucket
          stamp[src] = token;
          if (src == dst && s == IntVect<D>::zero()) continue;
          const Box<D> region = grown & shift(layout.box(src), s);
          if (!region.empty()) cand.push_back(Cand{src, si, region});
        }
      });
    }
    std::sort(cand.begin(), cand.end(),
              [](const Cand& a, const Cand& b) { return a.src != b.src ? a.src < b.src : a.img < b.img; });
    for (const Cand& c : cand) all_.push_back(CopyOp<D>{c.src, dst, c.region, shifts[c.img]});
  }

  // Step 4. Split into local copies and messages grouped by peer rank.
  std::map<int, Peer> sends, recvs;
  std::size_t nLocal = 0;
  for (const auto& op : all_) nLocal += layout.owner(op.src) == myRank && layout.owner(op.dst) == myRank;
  local_.reserve(nLocal);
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
