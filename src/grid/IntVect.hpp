#pragma once
/// \file IntVect.hpp
/// \brief IntVect<D>: an integer point of the D-dimensional index space.

#include <array>
#include <algorithm>
#include <initializer_list>
#include <cstdint>
#include <ostream>

namespace cesf {

/// An integer vector of D components: a cell index, a box corner, a ghost width or a
/// refinement ratio. Arithmetic is componentwise. Ordering (`lexLess`) is
/// lexicographic with the last direction most significant, the order in which cells
/// are stored (i fastest).
template <int D>
struct IntVect {
  static_assert(D >= 1 && D <= 3, "cesf supports D = 1, 2, 3");
  std::array<int, D> v{};

  constexpr IntVect() = default;
  /// All components equal to `a`.
  static constexpr IntVect uniform(int a) {
    IntVect r;
    for (int d = 0; d < D; ++d) r.v[d] = a;
    return r;
  }
  static constexpr IntVect zero() { return uniform(0); }
  static constexpr IntVect unit() { return uniform(1); }
  /// The unit vector in direction `dir`, scaled by `s`.
  static constexpr IntVect basis(int dir, int s = 1) {
    IntVect r;
    r.v[dir] = s;
    return r;
  }
  /// The first D of the three indices (i, j, k) that `forEachCell` passes.
  static constexpr IntVect fromIJK(int i, int j, int k) {
    const int idx[3] = {i, j, k};
    IntVect r;
    for (int d = 0; d < D; ++d) r.v[d] = idx[d];
    return r;
  }
  /// From an initializer (extra components are ignored, missing ones are 0).
  constexpr IntVect(std::initializer_list<int> l) {
    int d = 0;
    for (int x : l) {
      if (d < D) v[d] = x;
      ++d;
    }
  }

  constexpr int& operator[](int d) { return v[d]; }
  constexpr int operator[](int d) const { return v[d]; }

  constexpr IntVect& operator+=(const IntVect& o) { for (int d = 0; d < D; ++d) v[d] += o.v[d]; return *this; }
  constexpr IntVect& operator-=(const IntVect& o) { for (int d = 0; d < D; ++d) v[d] -= o.v[d]; return *this; }
  constexpr IntVect& operator*=(int s) { for (int d = 0; d < D; ++d) v[d] *= s; return *this; }
  friend constexpr IntVect operator+(IntVect a, const IntVect& b) { return a += b; }
  friend constexpr IntVect operator-(IntVect a, const IntVect& b) { return a -= b; }
  friend constexpr IntVect operator*(IntVect a, int s) { return a *= s; }
  friend constexpr IntVect operator*(int s, IntVect a) { return a *= s; }
  friend constexpr IntVect operator-(IntVect a) { for (int d = 0; d < D; ++d) a.v[d] = -a.v[d]; return a; }
  /// Componentwise product (e.g. by a refinement ratio).
  friend constexpr IntVect operator*(IntVect a, const IntVect& b) { for (int d = 0; d < D; ++d) a.v[d] *= b.v[d]; return a; }
  friend constexpr bool operator==(const IntVect& a, const IntVect& b) { return a.v == b.v; }
  friend constexpr bool operator!=(const IntVect& a, const IntVect& b) { return !(a == b); }

  /// True when every component is <= the other's (the partial order of boxes).
  constexpr bool allLE(const IntVect& o) const { for (int d = 0; d < D; ++d) if (v[d] > o.v[d]) return false; return true; }
  constexpr bool allGE(const IntVect& o) const { return o.allLE(*this); }
  constexpr int min() const { return *std::min_element(v.begin(), v.end()); }
  constexpr int max() const { return *std::max_element(v.begin(), v.end()); }
  constexpr std::int64_t product() const { std::int64_t p = 1; for (int d = 0; d < D; ++d) p *= v[d]; return p; }

  /// Lexicographic order, last direction most significant (the storage order).
  static constexpr bool lexLess(const IntVect& a, const IntVect& b) {
    for (int d = D - 1; d >= 0; --d) {
      if (a.v[d] != b.v[d]) return a.v[d] < b.v[d];
    }
    return false;
  }
};

template <int D>
constexpr IntVect<D> min(const IntVect<D>& a, const IntVect<D>& b) {
  IntVect<D> r;
  for (int d = 0; d < D; ++d) r[d] = std::min(a[d], b[d]);
  return r;
}
template <int D>
constexpr IntVect<D> max(const IntVect<D>& a, const IntVect<D>& b) {
  IntVect<D> r;
  for (int d = 0; d < D; ++d) r[d] = std::max(a[d], b[d]);
  return r;
}

/// Floor division (rounds toward minus infinity): the coarsening rule for indices.
constexpr int floorDiv(int a, int b) { return (a >= 0) ? a / b : -((-a + b - 1) / b); }

template <int D>
std::ostream& operator<<(std::ostream& os, const IntVect<D>& iv) {
  os << '(';
  for (int d = 0; d < D; ++d) os << (d ? "," : "") << iv[d];
  return os << ')';
}

}  // namespace cesf
