#pragma once
/// \file Copier.hpp
/// \brief Copier<D>: the cached plan of a ghost exchange ("how data moves"), kept
/// apart from LevelData ("what data"), as Chombo's Copier.

#include <vector>

#include "grid/BoxLayout.hpp"

namespace cesf {

/// One piece of a copy: cells `dstRegion` of box `dst` (in its index space) receive
/// the cells `dstRegion - shift` of box `src`. `shift` is non-zero for a periodic image.
template <int D>
struct CopyOp {
  int src = -1, dst = -1;
  Box<D> dstRegion;
  IntVect<D> shift;
  Box<D> srcRegion() const { return cesf::shift(dstRegion, -shift); }
};

/// The plan that fills the ghost cells (width `ghost`) of every box of a layout from
/// the valid cells of the other boxes and of their periodic images. It is computed
/// once from the layout, identically on every rank, and split into the copies this
/// rank does locally, the messages it sends and those it receives — each grouped by
/// peer rank and ordered by op index, so that packing and unpacking agree.
///
/// The ops are those of the plain loop "for dst, for src, for image: the grown dst
/// box meets the shifted src box" in that order (dst, then src, then image in
/// `periodicShifts` order), but found through a bucket grid in
/// O(boxes x neighbours). Every ghost cell in the domain or a periodic image of it
/// gets exactly one op, also for boxes narrower than the ghost width and for ghost
/// widths larger than a periodic domain length.
template <int D>
class Copier {
 public:
  Copier() = default;
  Copier(const BoxLayout<D>& layout, const IntVect<D>& ghost, int myRank);

  /// Messages to or from one peer rank: the ops, in order, and their total cells.
  struct Peer {
    int rank = -1;
    std::vector<CopyOp<D>> ops;
    std::size_t cells = 0;
  };
  const std::vector<CopyOp<D>>& localOps() const { return local_; }
  const std::vector<Peer>& sends() const { return sends_; }
  const std::vector<Peer>& recvs() const { return recvs_; }
  /// Every op of the whole layout (for tests).
  const std::vector<CopyOp<D>>& allOps() const { return all_; }

  /// The periodic image shifts that can reach a ghost cell: every multiple of the
  /// domain length up to ceil(ghost/L) lengths in each periodic direction (0 in the
  /// others), in forEachCell order (direction 0 fastest); the zero shift included.
  static std::vector<IntVect<D>> periodicShifts(const ProblemDomain<D>& dom, const IntVect<D>& ghost);

 private:
  std::vector<CopyOp<D>> all_, local_;
  std::vector<Peer> sends_, recvs_;
};

}  // namespace cesf
