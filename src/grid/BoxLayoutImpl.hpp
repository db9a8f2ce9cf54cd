#pragma once
/// \file BoxLayoutImpl.hpp
/// \brief Definitions of BoxLayout<D> (instantiated in instantiate{1,2,3}.cpp).
#include "grid/BoxLayout.hpp"

#include <algorithm>
#include <numeric>

#include "core/Error.hpp"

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
    CESF_REQUIRE(domain_.box().contains(boxes_[a]), "BoxLayout: box outside the domain");
    for (std::size_t b = a + 1; b < boxes_.size(); ++b)
      CESF_REQUIRE(!boxes_[a].intersects(boxes_[b]), "BoxLayout: boxes overlap");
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
  // Box b goes to the rank whose share of the cumulative cell count contains the
  // middle of b: contiguous runs of the curve, balanced by cells.
  std::vector<int> owners(boxes.size(), 0);
  std::int64_t total = 0;
  for (const auto& b : boxes) total += b.numPts();
  std::int64_t before = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const std::int64_t mid2 = 2 * before + boxes[i].numPts();  // twice the midpoint
    int r = static_cast<int>((mid2 * nRanks) / (2 * std::max<std::int64_t>(total, 1)));
    owners[i] = std::min(r, nRanks - 1);
    before += boxes[i].numPts();
  }
  return owners;
}

}  // namespace cesf
