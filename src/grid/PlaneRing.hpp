#pragma once
/// \file PlaneRing.hpp
/// \brief PlaneRingArray<D>: a scratch array on a box whose planes along the last
/// direction repeat in memory every R planes — plane k and plane k + R are the same memory
/// — for a pipeline that sweeps the box plane by plane and keeps only the last R planes of
/// the array alive (UnsplitGodunov's 3D plane pipeline).
///
/// Why: a pipeline along z reads a plane soon after it was written, so those reads come
/// from cache; but with whole-box arrays every plane written is memory untouched since
/// the last box, and each store first fetches its line from main memory (the 3D solid
/// step's traced states and fluxes are ~150 MB for a 32³ box, far beyond the caches).
/// With the planes repeating, the pipeline writes into the R planes it used a few turns
/// before, which are still in cache, and the arrays hold R planes instead of the box's.
///
/// How: the R planes are one memory file (memfd) mapped again and again over the box's
/// address range, so that views index the whole box as usual (the same strides, i fastest,
/// a plane's stride padded to whole pages) and no kernel knows of the ring. The user
/// guarantees that no plane is read after the plane R above it was written — that is, that
/// every stretch of planes written and still to be read is at most R long
/// (UnsplitGodunov derives its R from the pipeline's lags and reaches). Where memory files
/// are not available, or R is at least the box's extent, the planes do not repeat (plain
/// memory, the same results). An array takes ⌈planes/R⌉ mappings; a process's resident-set
/// figure counts a page once for each mapping of it, so it overstates the memory used (the
/// system's shared-memory figure has it right).
///
/// Layout: FArrayLayout::Rows (the components of a row of points together, then the next
/// row), so that a plane holds all the components of its points.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "grid/Box.hpp"
#include "grid/FArray.hpp"

namespace cesf {

namespace ring_detail {

/// The system's page size in bytes.
std::size_t pageSize();

/// `planes` planes of `planeBytes` bytes each (a multiple of pageSize()) that repeat every
/// `ring` planes: one memory file of `ring` planes mapped over the range again and again.
/// Zero at creation. Movable, not copyable; unmapped on destruction. `repeats()` is false
/// (and there is no memory) where the system gave no memory file or mapping.
class RepeatingPlanes {
 public:
  RepeatingPlanes() = default;
  RepeatingPlanes(std::size_t planeBytes, int planes, int ring);
  RepeatingPlanes(RepeatingPlanes&& o) noexcept { swap(o); }
  RepeatingPlanes& operator=(RepeatingPlanes&& o) noexcept {
    RepeatingPlanes t(std::move(o));
    swap(t);
    return *this;
  }
  RepeatingPlanes(const RepeatingPlanes&) = delete;
  RepeatingPlanes& operator=(const RepeatingPlanes&) = delete;
  ~RepeatingPlanes() { release(); }

  void* data() const { return base_; }
  bool repeats() const { return base_ != nullptr; }
  /// Bytes of memory behind the planes (ring planes where they repeat).
  std::size_t residentBytes() const { return resident_; }

 private:
  void swap(RepeatingPlanes& o) noexcept;
  void release() noexcept;
  void* base_ = nullptr;
  std::size_t bytes_ = 0, resident_ = 0;
};

}  // namespace ring_detail

/// Scratch data of `ncomp` components on a box, its planes along direction D − 1
/// repeating every ring() planes (see the file comment); in 1D and 2D, and with a ring of
/// at least the box's extent, an ordinary array. Values are unspecified after
/// reshapeScratch (a new array is 0); the user writes every value it reads.
///
/// A level's boxes come in a few shapes, and new storage for a repeating array costs its
/// mappings' page faults when first touched (each mapping of a page faults once: about
/// the box's planes in pages, not the ring's). The storage of the last kKeptShapes shapes
/// is kept, so that boxes of alternating shapes map nothing anew.
template <int D>
class PlaneRingArray {
 public:
  /// Repeating storages kept for the shapes used last (a ring's memory is a few planes).
  static constexpr std::size_t kKeptShapes = 4;

  PlaneRingArray() = default;

  /// Makes this an array of `ncomp` components on `box` whose planes repeat every `ring`
  /// planes (≥ 1; a ring of at least the box's extent along D − 1: no repetition). For a
  /// box of a shape it had lately the storage of that shape is taken again (the array
  /// moves to the box); a new repeating shape gets new storage (at 0); a plain array is
  /// an FArray in the Rows layout (FArray::reshapeScratch).
  void reshapeScratch(const Box<D>& box, int ncomp, int ring) {
    CESF_REQUIRE(ring >= 1, "PlaneRingArray: the ring needs at least one plane");
    box_ = box;
    int lo[3], hi[3];
    boxBounds3(box, lo, hi);
    const Shape shape{std::max(hi[0] - lo[0] + 1, 0), std::max(hi[1] - lo[1] + 1, 0), std::max(hi[2] - lo[2] + 1, 0),
                      ncomp, ring};
    if (shape != shape_) {
      shape_ = shape;
      repeating_ = takeRepeating();
    }
    if (!repeating_) plain_.reshapeScratch(box, ncomp, FArrayLayout::Rows);
  }

  const Box<D>& box() const { return box_; }
  int nComp() const { return shape_.ncomp; }
  /// Planes after which the storage repeats (the box's extent along D − 1 when it does not).
  int ring() const { return repeating_ ? shape_.ring : static_cast<int>(std::max<std::ptrdiff_t>(shape_.nz, 1)); }
  /// True when the planes do share storage (ring() below the box's extent, memory files).
  bool repeats() const { return repeating_; }
  /// Bytes of memory behind the array now (the storages kept for other shapes apart).
  std::size_t residentBytes() const {
    return repeating_ ? kept_.front().mem.residentBytes() : plain_.size() * sizeof(Real);
  }

  View view() { return repeating_ ? makeView<Real>(static_cast<Real*>(kept_.front().mem.data())) : plain_.view(); }
  ConstView view() const {
    return repeating_ ? makeView<const Real>(static_cast<const Real*>(kept_.front().mem.data())) : plain_.view();
  }
  ConstView constView() const { return view(); }

 private:
  struct Shape {
    std::ptrdiff_t nx = 0, ny = 0, nz = 0;
    int ncomp = 0, ring = 0;
    bool operator==(const Shape&) const = default;
  };
  struct Kept {
    Shape shape;
    std::ptrdiff_t sk = 0;  ///< the plane stride, padded to whole pages
    ring_detail::RepeatingPlanes mem;
  };

  /// Repeating storage for shape_ in front of kept_: kept for it, or new (a plane's stride
  /// in whole pages, so that the planes can repeat). False where the planes do not repeat
  /// (1D, 2D, a ring of the box's extent, no memory files).
  bool takeRepeating() {
    const std::ptrdiff_t plane = shape_.nx * shape_.ny * shape_.ncomp;
    if (!(D == 3 && shape_.ring < shape_.nz && plane > 0)) return false;
    for (auto it = kept_.begin(); it != kept_.end(); ++it)
      if (it->shape == shape_) {
        std::rotate(kept_.begin(), it, it + 1);
        return true;
      }
    const auto page = static_cast<std::ptrdiff_t>(ring_detail::pageSize() / sizeof(Real));
    const std::ptrdiff_t sk = (plane + page - 1) / page * page;
    ring_detail::RepeatingPlanes m(static_cast<std::size_t>(sk) * sizeof(Real), static_cast<int>(shape_.nz),
                                   shape_.ring);
    if (!m.repeats()) return false;
    if (kept_.size() == kKeptShapes) kept_.pop_back();
    kept_.insert(kept_.begin(), Kept{shape_, sk, std::move(m)});
    return true;
  }

  template <typename T>
  ArrayView<T> makeView(T* p) const {
    ArrayView<T> a;
    a.p = p;
    boxBounds3(box_, a.lo, a.hi);
    a.sj = shape_.nx * shape_.ncomp;  // FArrayLayout::Rows, the plane stride padded
    a.sk = kept_.front().sk;
    a.sn = shape_.nx;
    a.ncomp = shape_.ncomp;
    return a;
  }

  Box<D> box_;
  Shape shape_;
  bool repeating_ = false;
  std::vector<Kept> kept_;  ///< repeating storages, the one in use (repeating_) first
  FArray<D> plain_;         ///< the storage where the planes do not repeat
};

}  // namespace cesf
