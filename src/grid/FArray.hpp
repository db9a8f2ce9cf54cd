#pragma once
/// \file FArray.hpp
/// \brief FArray<D>: field data on a box (box x components), and its light views.
///
/// Storage is component-major with i fastest (Fortran order): the index of
/// (i, j, k, n) is ((n*nz + k-klo)*ny + j-jlo)*nx + i-ilo. This is the order of the
/// Chombo HDF5 plotfile, so output is a copy, not a transpose.

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>
#ifdef CESF_DEBUG
#include <source_location>
#include <string>
#endif

#include "core/Real.hpp"
#include "core/Error.hpp"
#include "grid/Box.hpp"

namespace cesf {

#ifdef CESF_DEBUG
namespace debug {
/// The debug build's bounds-check failure: a LogicError naming the caller's file:line,
/// the index, the component and the bounds of the view (or array).
[[noreturn, gnu::cold, gnu::noinline]] inline void throwIndexError(const std::source_location& at,
                                                               const char* what, const int* idx, int nidx, int n,
                                                               const int* lo, const int* hi, int nd, int ncomp) {
  auto tuple = [](const int* v, int m) {
    std::string s = "(";
    for (int d = 0; d < m; ++d) s += (d ? ", " : "") + std::to_string(v[d]);
    return s + ")";
  };
  throw LogicError(std::string(at.file_name()) + ":" + std::to_string(at.line()) + ": " + what + ": index " +
                   tuple(idx, nidx) + ", component " + std::to_string(n) + " outside the bounds " +
                   tuple(lo, nd) + ".." + tuple(hi, nd) + " with " + std::to_string(ncomp) + " components");
}
}  // namespace debug
#endif

/// A light, non-owning view of box x components data, indexed (i, j, k, n) in every
/// dimension (j, k are 0 when D < 2, 3), in the AMReX Array4 style. Kernels take
/// views by value; the unit-stride index i belongs in the innermost loop.
///
/// With CESF_DEBUG (the debug build, `make test-debug`) operator() checks that (i, j, k)
/// is in [lo, hi] and 0 <= n < ncomp, and row() the same for (j, k, n) (a row pointer
/// is indexed along i by its user), throwing a LogicError that names the caller's line.
/// In Release they are the bare index computations.
template <typename T>
struct ArrayView {
  T* p = nullptr;
  int lo[3] = {0, 0, 0};
  int hi[3] = {-1, -1, -1};
  std::ptrdiff_t sj = 0, sk = 0, sn = 0;  // strides of j, k and the component
  int ncomp = 0;

  /// A view of mutable data converts to a view of const data.
  operator ArrayView<const T>() const {
    ArrayView<const T> c;
    c.p = p;
    for (int d = 0; d < 3; ++d) { c.lo[d] = lo[d]; c.hi[d] = hi[d]; }
    c.sj = sj; c.sk = sk; c.sn = sn; c.ncomp = ncomp;
    return c;
  }

#ifdef CESF_DEBUG
  T& operator()(int i, int j, int k, int n = 0, std::source_location at = std::source_location::current()) const {
    if (!contains(i, j, k) || n < 0 || n >= ncomp) {
      const int idx[3] = {i, j, k};
      debug::throwIndexError(at, "ArrayView", idx, 3, n, lo, hi, 3, ncomp);
    }
    return p[(i - lo[0]) + (j - lo[1]) * sj + (k - lo[2]) * sk + n * sn];
  }
#else
  T& operator()(int i, int j, int k, int n = 0) const {
    return p[(i - lo[0]) + (j - lo[1]) * sj + (k - lo[2]) * sk + n * sn];
  }
#endif
  bool contains(int i, int j, int k) const {
    return i >= lo[0] && i <= hi[0] && j >= lo[1] && j <= hi[1] && k >= lo[2] && k <= hi[2];
  }
  /// Pointer to the start of row (j, k) of component n, indexed by i - lo[0].
#ifdef CESF_DEBUG
  T* row(int j, int k, int n = 0, std::source_location at = std::source_location::current()) const {
    if (j < lo[1] || j > hi[1] || k < lo[2] || k > hi[2] || n < 0 || n >= ncomp) {
      const int idx[2] = {j, k};
      debug::throwIndexError(at, "ArrayView::row (j, k)", idx, 2, n, lo + 1, hi + 1, 2, ncomp);
    }
    return p + (j - lo[1]) * sj + (k - lo[2]) * sk + n * sn;
  }
#else
  T* row(int j, int k, int n = 0) const { return p + (j - lo[1]) * sj + (k - lo[2]) * sk + n * sn; }
#endif
  /// Pointer to the entry (i0, j, k, n): row (j, k) of component n from column i0 on,
  /// indexed by i - i0 (with CESF_DEBUG, row()'s check of j, k and n, naming the
  /// caller's line; i0 and the row's extent are the caller's to keep in bounds, as with
  /// row()).
#ifdef CESF_DEBUG
  T* rowAt(int i0, int j, int k, int n = 0, std::source_location at = std::source_location::current()) const {
    return row(j, k, n, at) + (i0 - lo[0]);
  }
#else
  T* rowAt(int i0, int j, int k, int n = 0) const { return row(j, k, n) + (i0 - lo[0]); }
#endif
};

using View = ArrayView<Real>;
using ConstView = ArrayView<const Real>;

/// Low and high corners of a box padded to three directions (unused ones are 0..0).
template <int D>
inline void boxBounds3(const Box<D>& b, int lo[3], int hi[3]) {
  for (int d = 0; d < 3; ++d) {
    lo[d] = d < D ? b.lo(d) : 0;
    hi[d] = d < D ? b.hi(d) : 0;
  }
}

/// True when view v holds every point of `b` with at least nc components.
template <int D, typename T>
inline bool holdsBox(const ArrayView<T>& v, const Box<D>& b, int nc) {
  int lo[3], hi[3];
  boxBounds3(b, lo, hi);
  return v.p != nullptr && v.ncomp >= nc && v.contains(lo[0], lo[1], lo[2]) && v.contains(hi[0], hi[1], hi[2]);
}

/// Component c of a view as a one-component view of the same points.
template <typename T>
inline ArrayView<T> componentView(ArrayView<T> v, int c) {
  v.p += c * v.sn;
  v.ncomp = 1;
  return v;
}

/// Calls f(i, j, k) for every point of `b`, i innermost (unit stride).
template <int D, typename F>
inline void forEachCell(const Box<D>& b, F&& f) {
  if (b.empty()) return;
  int lo[3], hi[3];
  boxBounds3(b, lo, hi);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) f(i, j, k);
}

/// Calls f(a, b, c) for every point of the (2r+1)^D neighbourhood of (i, j, k), the
/// point itself included (directions ≥ D stay at their index).
template <int D, typename F>
inline void forNeighbours(int i, int j, int k, int r, F&& f) {
  const int rj = D > 1 ? r : 0, rk = D > 2 ? r : 0;
  for (int c = -rk; c <= rk; ++c)
    for (int b = -rj; b <= rj; ++b)
      for (int a = -r; a <= r; ++a) f(i + a, j + b, k + c);
}

/// How the components of an FArray lie in memory (its views' strides say it: sn, sj, sk).
enum class FArrayLayout {
  /// Each component one block of all the points (i fastest, then j, k; the component
  /// slowest): the layout of a level's data, which the exchange and the I/O copy.
  Blocks,
  /// The components of a row of points together: row (j, k) of component 0, of component
  /// 1, …, then row (j + 1, k). A pass that reads or writes many components of one row at
  /// a time (the row kernels of UnsplitGodunov) then streams through one contiguous
  /// stretch instead of one stream per component, which the hardware prefetchers do not
  /// follow when there are dozens (the solid's 27 primitives and 36 wave values).
  Rows,
};

namespace farray_detail {
/// Copies the n values of a row: short rows (the ghost slabs normal to x are a few
/// cells wide) by fixed-size moves, not a call of memmove per row, whose overhead is
/// several times the copy there; long rows by memcpy. (The source and destination never
/// overlap: distinct arrays, or a buffer.)
inline void copyRow(const Real* __restrict src, int n, Real* __restrict dst) {
  if (n > 16) {
    std::memcpy(dst, src, static_cast<std::size_t>(n) * sizeof(Real));
    return;
  }
  int i = 0;
  for (; i + 4 <= n; i += 4) std::memcpy(dst + i, src + i, 4 * sizeof(Real));
  switch (n - i) {  // (no loop: a copy loop would be turned into the call again)
    case 3: dst[i + 2] = src[i + 2]; [[fallthrough]];
    case 2: dst[i + 1] = src[i + 1]; [[fallthrough]];
    case 1: dst[i] = src[i]; [[fallthrough]];
    default: break;
  }
}

/// std::allocator, except that an element made without a value (a vector's resize) is
/// default-initialized, which for a double leaves it as it is: FArray::reshapeScratch
/// grows an array without writing it. Elements made from a value (assign, copies) are
/// made as by std::allocator.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
}  // namespace farray_detail

/// Field data: `ncomp` components on the points of a box (cells or faces).
template <int D>
class FArray {
 public:
  FArray() = default;
  FArray(const Box<D>& box, int ncomp, Real init = 0.0, FArrayLayout layout = FArrayLayout::Blocks) {
    define(box, ncomp, init, layout);
  }

  void define(const Box<D>& box, int ncomp, Real init = 0.0, FArrayLayout layout = FArrayLayout::Blocks) {
    box_ = box;
    ncomp_ = ncomp;
    layout_ = layout;
    data_.assign(static_cast<std::size_t>(box.numPts()) * static_cast<std::size_t>(ncomp), init);
  }

  /// Scratch arrays of changing shape: the array now holds `ncomp` components on `box`
  /// with values unspecified (whatever the storage held; a growth is not written), and
  /// allocates nothing once its storage has held as many values (a box workspace reused
  /// for boxes of a few shapes: no allocation and no fill each time). An array without
  /// storage yet starts at 0 (define).
  void reshapeScratch(const Box<D>& box, int ncomp, FArrayLayout layout = FArrayLayout::Blocks) {
    if (data_.empty()) {
      define(box, ncomp, 0.0, layout);
      return;
    }
    box_ = box;
    ncomp_ = ncomp;
    layout_ = layout;
    data_.resize(static_cast<std::size_t>(box.numPts()) * static_cast<std::size_t>(ncomp));
  }

  /// Moves the array to `box`, which must have the same shape as box(): no allocation,
  /// and the values stay in place (they now belong to the shifted points). For scratch
  /// arrays reused from box to box.
  void rebox(const Box<D>& box) {
    CESF_REQUIRE(box.size() == box_.size(), "FArray::rebox needs a box of the same shape");
    box_ = box;
  }

  /// Makes this a scratch array of `ncomp` components on `box` without clearing it: moved
  /// there (rebox) when it has that shape, defined otherwise. The caller writes every
  /// value it reads (the values left are the last box's).
  void reshape(const Box<D>& box, int ncomp, FArrayLayout layout = FArrayLayout::Blocks) {
    if (box_ == box && ncomp_ == ncomp && layout_ == layout) return;
    if (ncomp_ == ncomp && layout_ == layout && box_.size() == box.size() && box_.type() == box.type())
      rebox(box);
    else
      define(box, ncomp, 0.0, layout);
  }

  const Box<D>& box() const { return box_; }
  int nComp() const { return ncomp_; }
  FArrayLayout layout() const { return layout_; }
  std::size_t size() const { return data_.size(); }
  Real* data() { return data_.data(); }
  const Real* data() const { return data_.data(); }

  View view() { return makeView<Real>(data_.data()); }
  ConstView view() const { return makeView<const Real>(data_.data()); }
  ConstView constView() const { return view(); }

#ifdef CESF_DEBUG
  Real& operator()(const IntVect<D>& p, int n = 0, std::source_location at = std::source_location::current()) {
    check(p, n, at);
    return data_[offset(p, n)];
  }
  Real operator()(const IntVect<D>& p, int n = 0, std::source_location at = std::source_location::current()) const {
    check(p, n, at);
    return data_[offset(p, n)];
  }
#else
  Real& operator()(const IntVect<D>& p, int n = 0) { return data_[offset(p, n)]; }
  Real operator()(const IntVect<D>& p, int n = 0) const { return data_[offset(p, n)]; }
#endif

  void setVal(Real x) { std::fill(data_.begin(), data_.end(), x); }
  void setVal(Real x, const Box<D>& region, int n0, int nc) {
    View v = view();
    const Box<D> r = region & box_;
    if (r.empty()) return;
    int lo[3], hi[3];
    boxBounds3(r, lo, hi);
    const int nx = hi[0] - lo[0] + 1;
    for (int n = n0; n < n0 + nc; ++n)  // (row by row)
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j) std::fill_n(v.rowAt(lo[0], j, k, n), nx, x);
  }
  /// Copies components [sc, sc+nc) of `src` on `region` into [dc, dc+nc) here (row by
  /// row: the shells and slabs copied are often a few cells wide, farray_detail::copyRow).
  void copy(const FArray& src, const Box<D>& region, int sc, int dc, int nc) {
    View d = view();
    ConstView s = src.view();
    const Box<D> r = region & box_ & src.box();
    if (r.empty()) return;
    if (&src == this) {  // (within one array: cell by cell, as the rows may overlap)
      for (int n = 0; n < nc; ++n)
        forEachCell(r, [&](int i, int j, int k) { d(i, j, k, dc + n) = s(i, j, k, sc + n); });
      return;
    }
    int lo[3], hi[3];
    boxBounds3(r, lo, hi);
    const int nx = hi[0] - lo[0] + 1;
    for (int n = 0; n < nc; ++n)
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
          farray_detail::copyRow(s.rowAt(lo[0], j, k, sc + n), nx, d.rowAt(lo[0], j, k, dc + n));
  }

  /// Linear index of (p, n) in the storage (the views' strides).
  std::size_t offset(const IntVect<D>& p, int n) const {
    int q[3] = {0, 0, 0}, lo[3], hi[3];
    for (int d = 0; d < D; ++d) q[d] = p[d];
    boxBounds3(box_, lo, hi);
    const Strides st = strides(lo, hi);
    return static_cast<std::size_t>((q[0] - lo[0]) + (q[1] - lo[1]) * st.sj + (q[2] - lo[2]) * st.sk +
                                    static_cast<std::ptrdiff_t>(n) * st.sn);
  }

 private:
#ifdef CESF_DEBUG
  /// The debug build's check of the element accessors: p in box(), 0 <= n < nComp().
  void check(const IntVect<D>& p, int n, const std::source_location& at) const {
    if (box_.contains(p) && n >= 0 && n < ncomp_) return;
    int idx[D], lo[D], hi[D];
    for (int d = 0; d < D; ++d) { idx[d] = p[d]; lo[d] = box_.lo(d); hi[d] = box_.hi(d); }
    debug::throwIndexError(at, "FArray", idx, D, n, lo, hi, D, ncomp_);
  }
#endif

  struct Strides {
    std::ptrdiff_t sj, sk, sn;
  };
  /// The strides of j, k and the component for the padded bounds lo, hi (FArrayLayout).
  Strides strides(const int lo[3], const int hi[3]) const {
    const std::ptrdiff_t nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1, nz = hi[2] - lo[2] + 1;
    if (layout_ == FArrayLayout::Rows) return {nx * ncomp_, nx * ncomp_ * ny, nx};
    return {nx, nx * ny, nx * ny * nz};
  }

  template <typename T>
  ArrayView<T> makeView(T* p) const {
    ArrayView<T> a;
    a.p = p;
    boxBounds3(box_, a.lo, a.hi);
    const Strides st = strides(a.lo, a.hi);
    a.sj = st.sj;
    a.sk = st.sk;
    a.sn = st.sn;
    a.ncomp = ncomp_;
    return a;
  }

  Box<D> box_;
  int ncomp_ = 0;
  FArrayLayout layout_ = FArrayLayout::Blocks;
  std::vector<Real, farray_detail::DefaultInitAllocator<Real>> data_;
};

}  // namespace cesf
