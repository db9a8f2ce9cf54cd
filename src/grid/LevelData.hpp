#pragma once
/// \file LevelData.hpp
/// \brief LevelData<D>: field data on all boxes of a level that this rank owns, with
/// ghost cells, and the ghost exchange across boxes and ranks.

#include <memory>
#include <vector>

#include "grid/BoxLayout.hpp"
#include "grid/Copier.hpp"
#include "grid/FArray.hpp"

namespace cesf {

/// The data of one level: for every box of `layout()` owned by this rank, an FArray
/// on the box grown by `ghost()` with `nComp()` components. Local boxes are numbered
/// 0..numLocal()-1 in increasing global index.
///
/// `exchange()` fills every ghost cell that lies inside the domain or in a periodic
/// image of it from the valid cells of the box that owns it (across ranks with
/// nonblocking MPI, using a Copier built once and cached). Ghost cells outside a
/// non-periodic domain face are left to the physical boundary conditions
/// (`PhysBC::fill`), which must run after the exchange.
template <int D>
class LevelData {
 public:
  LevelData() = default;
  LevelData(const BoxLayout<D>& layout, int ncomp, const IntVect<D>& ghost, Real init = 0.0);
  LevelData(const BoxLayout<D>& layout, int ncomp, int ghost, Real init = 0.0)
      : LevelData(layout, ncomp, IntVect<D>::uniform(ghost), init) {}

  const BoxLayout<D>& layout() const { return layout_; }
  const ProblemDomain<D>& domain() const { return layout_.domain(); }
  int nComp() const { return ncomp_; }
  const IntVect<D>& ghost() const { return ghost_; }

  int numLocal() const { return static_cast<int>(local_.size()); }
  /// Global box number of local box `l`.
  int globalIndex(int l) const { return local_[l]; }
  /// Local number of global box `b`, or -1 when another rank owns it.
  int localIndex(int b) const;
  /// The valid (un-grown) box of local box `l`.
  const Box<D>& validBox(int l) const { return layout_.box(local_[l]); }
  FArray<D>& operator[](int l) { return data_[l]; }
  const FArray<D>& operator[](int l) const { return data_[l]; }

  void setVal(Real x) {
    for (auto& f : data_) f.setVal(x);
  }
  /// Fills ghost cells of components [c0, c0+nc) from neighbouring valid cells;
  /// the other components are untouched. Collective: every rank of the
  /// communicator calls it (also a rank that owns no box).
  void exchange(int c0, int nc) { exchange(c0, nc, nullptr); }
  void exchange() { exchange(0, ncomp_, nullptr); }
  /// The exchange of all components into the boxes b of the layout with into[b] != 0
  /// only (the same flags on every rank): the ghosts of the other boxes keep their
  /// values. For a step that reads the ghosts of some boxes only. Collective.
  void exchangeInto(const std::vector<char>& into) { exchange(0, ncomp_, &into); }
  /// The cached plan (built on first use).
  const Copier<D>& copier() const;

 private:
  /// exchange(c0, nc), into the boxes `into` flags (all when null).
  void exchange(int c0, int nc, const std::vector<char>* into);

  BoxLayout<D> layout_;
  int ncomp_ = 0;
  IntVect<D> ghost_;
  std::vector<int> local_;
  std::vector<FArray<D>> data_;
  mutable std::shared_ptr<Copier<D>> copier_;
};

/// The valid cells of the whole level gathered onto `root` as one FArray on the
/// domain box (empty on the other ranks; cells no box covers are 0). Collective:
/// every rank calls it, also ranks that own no box. For tests, line-outs and small
/// outputs.
template <int D>
FArray<D> gatherToRoot(const LevelData<D>& ld, int root = 0);

}  // namespace cesf
