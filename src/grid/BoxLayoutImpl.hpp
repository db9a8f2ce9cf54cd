#pragma once
/// \file BoxLayoutImpl.hpp
/// \brief Definitions of BoxLayout<D> (instantiated in instantiate{1,2,3}.cpp).
#include "grid/BoxLayout.hpp"

#include <algorithm>
#include <numeric>

#include "core/Error.hpp"
#include "grid/FArray.hpp"

namespace cesf {

template <int D>
std::uint64_t mortonKey(const IntVect<D>& p) {
  std::uint64_t key = 0;
  const int bits = 63 / D;
  for (int b = 0; b < bits; ++b)
    for (int d = 0; d < D; ++d) {
      const std::uint64_t bit = (static_cast<std::uint64_t>(p[d]) >> b) & 1u;
      key |= bit << (b * D + d);
    }
  return key;
}

template <int D>
BoxLayout<D>::BoxLayout(const ProblemDomain<D>& domain, int maxBoxSize, int nRanks) : domain_(domain) {
  CESF_REQUIRE(maxBoxSize >= 1 && nRanks >= 1, "BoxLayout: maxBoxSize and nRanks must be positive");
  const Box<D>& dom = domain.box();
  // Step 1. Number of pieces per direction, and the cut points (as equal as possible).
  std::array<std::vector<int>, D> cuts;
  for (int d = 0; d < D; ++d) {
    const int n = dom.size(d);
    const int pieces = (n + maxBoxSize - 1) / maxBoxSize;
    for (int p = 0; p <= pieces; ++p) cuts[d].push_back(dom.lo(d) + static_cast<int>((static_cast<long>(n) * p) / pieces));
  }
  // Step 2. The tensor product of the pieces.
  IntVect<D> np;
  for (int d = 0; d < D; ++d) np[d] = static_cast<int>(cuts[d].size()) - 1;
  forEachCell(Box<D>(IntVect<D>::zero(), np - IntVect<D>::unit()), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    IntVect<D> lo, hi;
    for (int d = 0; d < D; ++d) {
      lo[d] = cuts[d][idx[d]];
      hi[d] = cuts[d][idx[d] + 1] - 1;
    }
    boxes_.emplace_back(lo, hi);
  });
  // Step 3. Curve order and distribution.
  mortonSort(boxes_);
  owners_ = distribute(boxes_, nRanks);
}

template <int D>
BoxLayout<D>::BoxLayout(const ProblemDomain<D>& domain, std::vector<Box<D>> boxes, std::vector<int> owners)
    : domain_(domain), boxes_(std::move(boxes)), owners_(std::move(owners)) {
  CESF_REQUIRE(boxes_.size() == owners_.size(), "BoxLayout: one owner per box");
  for (std::size_t a = 0; a < boxes_.size(); ++a) {
    CESF_REQUIRE(!boxes_[a].empty() && boxes_[a].isCellCentred(), "BoxLayout: boxes must be non-empty cell boxes");
    CESF_REQUIRE(domain_.box().contains(boxes_[a]), "BoxLayout: box outside the domain");
    CESF_REQUIRE(owners_[a] >= 0, "BoxLayout: negative owner rank");
  }
  // Disjointness by sort and sweep along direction 0: after sorting by lo(0), box a
  // can only meet the boxes that start before it ends. O(n log n + overlaps-in-x).
  std::vector<int> order(boxes_.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return boxes_[a].lo(0) < boxes_[b].lo(0); });
  for (std::size_t a = 0; a < order.size(); ++a) {
    const Box<D>& ba = boxes_[order[a]];
    for (std::size_t b = a + 1; b < order.size() && boxes_[order[b]].lo(0) <= ba.hi(0); ++b)
      CESF_REQUIRE(!ba.intersects(boxes_[order[b]]), "BoxLayout: boxes overlap");
  }
}

template <int D>
std::vector<int> BoxLayout<D>::boxesOf(int rank) const {
  std::vector<int> r;
  for (int b = 0; b < size(); ++b)
    if (owners_[b] == rank) r.push_back(b);
  return r;
}

template <int D>
std::int64_t BoxLayout<D>::numCells() const {
  std::int64_t n = 0;
  for (const auto& b : boxes_) n += b.numPts();
  return n;
}

template <int D>
void BoxLayout<D>::mortonSort(std::vector<Box<D>>& boxes) {
  if (boxes.empty()) return;
  IntVect<D> lo = boxes[0].lo();
  for (const auto& b : boxes) lo = min(lo, b.lo());
  std::stable_sort(boxes.begin(), boxes.end(), [&](const Box<D>& a, const Box<D>& b) {
    const auto ka = mortonKey<D>(a.lo() - lo), kb = mortonKey<D>(b.lo() - lo);
    if (ka != kb) return ka < kb;
    return IntVect<D>::lexLess(a.lo(), b.lo());
  });
}

template <int D>
std::vector<int> BoxLayout<D>::distribute(const std::vector<Box<D>>& boxes, int nRanks) {
  std::vector<double> w(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) w[i] = static_cast<double>(boxes[i].numPts());
  return distributeWeighted(w, nRanks);
}

template <int D>
std::vector<int> BoxLayout<D>::distributeWeighted(const std::vector<double>& weights, int nRanks) {
  CESF_REQUIRE(nRanks >= 1, "BoxLayout::distribute: nRanks must be positive");
  const int n = static_cast<int>(weights.size());
  std::vector<int> owners(weights.size(), 0);
  if (n == 0) return owners;
  // Step 1. Item i goes to the rank whose share [r T/R, (r+1) T/R) of the cumulative
  // weight T contains the middle of item i: contiguous runs of the curve, and each
  // rank's load differs from T/R by less than the largest item.
  double total = 0;
  for (double w : weights) {
    CESF_REQUIRE(w >= 0, "BoxLayout::distribute: negative weight");
    total += w;
  }
  double before = 0;
  for (int i = 0; i < n; ++i) {
    const double mid = before + 0.5 * weights[i];
    const int r = total > 0 ? static_cast<int>(mid * nRanks / total) : static_cast<int>((i * static_cast<long>(nRanks)) / n);
    owners[i] = std::clamp(r, 0, nRanks - 1);
    before += weights[i];
  }
  if (n < nRanks) return owners;
  // Step 2. With at least one item per rank, no rank may be left empty (a very heavy
  // item can make the midpoint rule skip a rank): the first item of rank r is moved
  // into [first(r-1) + 1, n - (nRanks - r)], which keeps the runs contiguous and
  // changes nothing when every rank already has an item.
  std::vector<int> first(nRanks + 1, n);
  for (int i = n - 1; i >= 0; --i) first[owners[i]] = i;
  for (int r = nRanks - 1; r >= 0; --r) first[r] = std::min(first[r], first[r + 1]);
  first[0] = 0;
  for (int r = 1; r < nRanks; ++r) first[r] = std::clamp(first[r], first[r - 1] + 1, n - (nRanks - r));
  for (int r = 0; r < nRanks; ++r)
    for (int i = first[r]; i < first[r + 1]; ++i) owners[i] = r;
  return owners;
}

}  // namespace cesf
