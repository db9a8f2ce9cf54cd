#pragma once
/// \file BoxLayout.hpp
/// \brief BoxLayout<D>: the disjoint boxes of one level and the rank that owns each.

#include <cstdint>
#include <vector>

#include "grid/Box.hpp"
#include "grid/ProblemDomain.hpp"

namespace cesf {

/// A level cut into disjoint boxes (Chombo's DisjointBoxLayout): box `b` covers
/// `box(b)` and lives on rank `owner(b)`. Boxes are numbered along a Morton
/// (Z-order) space-filling curve, and consecutive runs of the curve of about equal
/// cell count are given to consecutive ranks, so neighbours tend to share a rank.
///
/// The layout is the same on every rank (it is replicated metadata); which boxes a
/// rank holds data for is decided by `owner`.
template <int D>
class BoxLayout {
 public:
  BoxLayout() = default;

  /// Cuts `domain.box()` into boxes of at most `maxBoxSize` cells per direction
  /// (as equal as possible), orders them along the Morton curve and distributes them
  /// over `nRanks` ranks by cell count.
  BoxLayout(const ProblemDomain<D>& domain, int maxBoxSize, int nRanks);
  /// From given boxes (must be disjoint and inside the domain) and owners.
  BoxLayout(const ProblemDomain<D>& domain, std::vector<Box<D>> boxes, std::vector<int> owners);

  const ProblemDomain<D>& domain() const { return domain_; }
  int size() const { return static_cast<int>(boxes_.size()); }
  const Box<D>& box(int b) const { return boxes_[b]; }
  int owner(int b) const { return owners_[b]; }
  const std::vector<Box<D>>& boxes() const { return boxes_; }
  /// Global indices of the boxes owned by `rank`, in increasing order.
  std::vector<int> boxesOf(int rank) const;
  std::int64_t numCells() const;

  /// Boxes sorted along the Morton curve of their lower corners (stable, deterministic).
  static void mortonSort(std::vector<Box<D>>& boxes);
  /// Owners for boxes in curve order: contiguous runs of about equal cell count
  /// (see `distributeWeighted`, with each box weighted by its cells).
  static std::vector<int> distribute(const std::vector<Box<D>>& boxes, int nRanks);
  /// Owners for items in curve order with the given costs (>= 0): non-decreasing
  /// owners (contiguous runs) by the midpoint rule, so that each rank's total differs
  /// from total/nRanks by less than the largest weight; and every rank owns at least
  /// one item when there are at least nRanks items (which may override the balance
  /// bound when one item outweighs several ranks' shares).
  static std::vector<int> distributeWeighted(const std::vector<double>& weights, int nRanks);

 private:
  ProblemDomain<D> domain_;
  std::vector<Box<D>> boxes_;
  std::vector<int> owners_;
};

/// Morton (Z-order) key of a non-negative point: the bits of its components
/// interleaved, direction 0 least significant.
template <int D>
std::uint64_t mortonKey(const IntVect<D>& p);

}  // namespace cesf
