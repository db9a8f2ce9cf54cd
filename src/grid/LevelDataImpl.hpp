#pragma once
/// \file LevelDataImpl.hpp
/// \brief Definitions of LevelData<D> and the exchange.
#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <cstdint>

#include "grid/CopierImpl.hpp"
#include "grid/LevelData.hpp"
#include "parallel/Mpi.hpp"

namespace cesf {

template <int D>
LevelData<D>::LevelData(const BoxLayout<D>& layout, int ncomp, const IntVect<D>& ghost, Real init)
    : layout_(layout), ncomp_(ncomp), ghost_(ghost) {
  CESF_REQUIRE(ncomp >= 0 && ghost.allGE(IntVect<D>::zero()), "LevelData: negative ncomp or ghost width");
  const int np = mpi::size();
  for (int b = 0; b < layout_.size(); ++b)
    CESF_REQUIRE(layout_.owner(b) < np, "LevelData: a box is owned by a rank outside the communicator");
  local_ = layout_.boxesOf(mpi::rank());
  data_.resize(local_.size());
  for (std::size_t l = 0; l < local_.size(); ++l) data_[l].define(grow(layout_.box(local_[l]), ghost_), ncomp_, init);
}

template <int D>
int LevelData<D>::localIndex(int b) const {
  auto it = std::lower_bound(local_.begin(), local_.end(), b);
  return (it != local_.end() && *it == b) ? static_cast<int>(it - local_.begin()) : -1;
}

template <int D>
const Copier<D>& LevelData<D>::copier() const {
  if (!copier_) copier_ = std::make_shared<Copier<D>>(layout_, ghost_, mpi::rank());
  return *copier_;
}

namespace detail {
using farray_detail::copyRow;  // (FArray.hpp)
/// Packs components [c0, c0+nc) of `src` on `region` (component-major, i fastest).
template <int D>
inline Real* pack(const FArray<D>& src, const Box<D>& region, int c0, int nc, Real* out) {
  if (region.empty()) return out;
  ConstView s = src.view();
  int lo[3], hi[3];
  boxBounds3(region, lo, hi);
  const int nx = hi[0] - lo[0] + 1;
  for (int n = c0; n < c0 + nc; ++n)
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        copyRow(s.rowAt(lo[0], j, k, n), nx, out);
        out += nx;
      }
  return out;
}
/// Unpacks what `pack` wrote for `region` into components [c0, c0+nc) of `dst`.
template <int D>
inline const Real* unpack(FArray<D>& dst, const Box<D>& region, int c0, int nc, const Real* in) {
  if (region.empty()) return in;
  View d = dst.view();
  int lo[3], hi[3];
  boxBounds3(region, lo, hi);
  const int nx = hi[0] - lo[0] + 1;
  for (int n = c0; n < c0 + nc; ++n)
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        copyRow(in, nx, d.rowAt(lo[0], j, k, n));
        in += nx;
      }
  return in;
}
/// dst(p, n) = src(p - shift, n) for p in `region` and n in [c0, c0+nc).
template <int D>
inline void copyShifted(FArray<D>& dst, const FArray<D>& src, const Box<D>& region, const IntVect<D>& shift, int c0,
                        int nc) {
  if (region.empty()) return;
  View d = dst.view();
  ConstView s = src.view();
  int lo[3], hi[3], sh[3] = {0, 0, 0};
  boxBounds3(region, lo, hi);
  for (int dd = 0; dd < D; ++dd) sh[dd] = shift[dd];
  const int nx = hi[0] - lo[0] + 1;
  for (int n = c0; n < c0 + nc; ++n)
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        copyRow(s.rowAt(lo[0] - sh[0], j - sh[1], k - sh[2], n), nx, d.rowAt(lo[0], j, k, n));
      }
}
}  // namespace detail

template <int D>
void LevelData<D>::exchange(int c0, int nc, const std::vector<char>* into) {
  CESF_REQUIRE(c0 >= 0 && nc >= 0 && c0 + nc <= ncomp_, "LevelData::exchange: component range out of bounds");
  CESF_REQUIRE(!into || static_cast<int>(into->size()) == layout_.size(), "LevelData::exchange: one flag per box");
  const Copier<D>& cp = copier();
  MPI_Comm comm = mpi::comm();
  const int tag = 7101;
  // The ops into the flagged boxes (all without flags); sender and receiver skip the same.
  auto wanted = [&](const CopyOp<D>& op) { return !into || (*into)[static_cast<std::size_t>(op.dst)] != 0; };
  auto cellsOf = [&](const typename Copier<D>::Peer& peer) {
    if (!into) return peer.cells;
    std::size_t n = 0;
    for (const auto& op : peer.ops)
      if (wanted(op)) n += static_cast<std::size_t>(op.dstRegion.numPts());
    return n;
  };
  // Step 1. Post the receives.
  std::vector<std::vector<Real>> rbuf(cp.recvs().size()), sbuf(cp.sends().size());
  std::vector<MPI_Request> rreq(cp.recvs().size()), sreq(cp.sends().size());
  for (std::size_t p = 0; p < cp.recvs().size(); ++p) {
    rbuf[p].resize(cellsOf(cp.recvs()[p]) * nc);
    CESF_REQUIRE(rbuf[p].size() <= static_cast<std::size_t>(INT32_MAX), "LevelData::exchange: message too large");
    MPI_Irecv(rbuf[p].data(), static_cast<int>(rbuf[p].size()), MPI_DOUBLE, cp.recvs()[p].rank, tag, comm, &rreq[p]);
  }
  // Step 2. Pack and send; the source cells are the dst region shifted back, packed
  // in the dst region's order so the receiver unpacks cell for cell.
  for (std::size_t p = 0; p < cp.sends().size(); ++p) {
    sbuf[p].resize(cellsOf(cp.sends()[p]) * nc);
    CESF_REQUIRE(sbuf[p].size() <= static_cast<std::size_t>(INT32_MAX), "LevelData::exchange: message too large");
    Real* out = sbuf[p].data();
    for (const auto& op : cp.sends()[p].ops)
      if (wanted(op)) out = detail::pack(data_[localIndex(op.src)], op.srcRegion(), c0, nc, out);
    MPI_Isend(sbuf[p].data(), static_cast<int>(sbuf[p].size()), MPI_DOUBLE, cp.sends()[p].rank, tag, comm, &sreq[p]);
  }
  // Step 3. Local copies while the messages travel.
  for (const auto& op : cp.localOps())
    if (wanted(op))
      detail::copyShifted(data_[localIndex(op.dst)], data_[localIndex(op.src)], op.dstRegion, op.shift, c0, nc);
  // Step 4. Unpack each message as it arrives.
  for (std::size_t done = 0; done < cp.recvs().size(); ++done) {
    int p = MPI_UNDEFINED;
    MPI_Waitany(static_cast<int>(rreq.size()), rreq.data(), &p, MPI_STATUS_IGNORE);
    const Real* in = rbuf[p].data();
    for (const auto& op : cp.recvs()[p].ops)
      if (wanted(op)) in = detail::unpack(data_[localIndex(op.dst)], op.dstRegion, c0, nc, in);
  }
  MPI_Waitall(static_cast<int>(sreq.size()), sreq.data(), MPI_STATUSES_IGNORE);
}

template <int D>
FArray<D> gatherToRoot(const LevelData<D>& ld, int root) {
  const int me = mpi::rank(), np = mpi::size();
  const int nc = ld.nComp();
  // Step 1. Each rank packs its valid cells, box by box in global order.
  std::vector<Real> mine;
  for (int l = 0; l < ld.numLocal(); ++l) {
    const Box<D>& b = ld.validBox(l);
    const std::size_t at = mine.size();
    mine.resize(at + static_cast<std::size_t>(b.numPts()) * nc);
    detail::pack(ld[l], b, 0, nc, mine.data() + at);
  }
  std::vector<int> counts(np, 0), displs(np, 0);
  CESF_REQUIRE(ld.layout().numCells() * nc <= INT32_MAX, "gatherToRoot: level too large to gather");
  for (int b = 0; b < ld.layout().size(); ++b)
    counts[ld.layout().owner(b)] += static_cast<int>(ld.layout().box(b).numPts() * nc);
  for (int r = 1; r < np; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<Real> all(me == root ? static_cast<std::size_t>(displs[np - 1] + counts[np - 1]) : 0);
  MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(), displs.data(),
              MPI_DOUBLE, root, mpi::comm());
  FArray<D> out;
  if (me != root) return out;
  // Step 2. Root unpacks rank by rank, each rank's boxes in global order.
  out.define(ld.domain().box(), nc);
  for (int r = 0; r < np; ++r) {
    const Real* in = all.data() + displs[r];
    for (int b : ld.layout().boxesOf(r)) in = detail::unpack(out, ld.layout().box(b), 0, nc, in);
  }
  return out;
}

}  // namespace cesf
