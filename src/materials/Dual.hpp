#pragma once
/// \file Dual.hpp
/// \brief Forward-mode dual numbers a + Σ_k a'_k ε_k (ε_j ε_k = 0) as an Eigen scalar: N
/// exact directional derivatives of the closed-form stress (eq. 101) in one evaluation,
/// for the acoustic tensor (eq. 135: the N = 3 columns of 𝒜_nn at once). The same result
/// as a complex step to round-off, without the complex library's cost (complex pow =
/// exp·log with atan2 and sincos, checked multiplication and division) and with the
/// value part computed once for all N derivatives. Only the operations of
/// SolidKernels.hpp are provided.

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <type_traits>

namespace cesf::materials {

/// v + Σ_k d[k] ε_k: d carries the derivatives along N directions. S is the type of the
/// value and of each derivative: double, or SIMD lanes of doubles (Lanes.hpp) to
/// differentiate several states at once with the same operations.
template <int N, class S = double>
struct DualN {
  S v = 0.0;
  std::array<S, N> d{};
  DualN() = default;
  constexpr DualN(const S& value) : v(value) {}  // NOLINT: constants promote implicitly
  constexpr DualN(double value) requires(!std::is_same_v<S, double>) : v(value) {}  // NOLINT: as above
  DualN& operator+=(const DualN& b) {
    v += b.v;
    for (int k = 0; k < N; ++k) d[k] += b.d[k];
    return *this;
  }
  DualN& operator-=(const DualN& b) {
    v -= b.v;
    for (int k = 0; k < N; ++k) d[k] -= b.d[k];
    return *this;
  }
  DualN& operator*=(const DualN& b) {
    for (int k = 0; k < N; ++k) d[k] = d[k] * b.v + v * b.d[k];
    v *= b.v;
    return *this;
  }
  DualN& operator/=(const DualN& b) {
    const S iv = 1.0 / b.v;
    v *= iv;
    for (int k = 0; k < N; ++k) d[k] = (d[k] - v * b.d[k]) * iv;
    return *this;
  }
  /// a ↦ (f(a.v), f'(a.v) · a.d): the chain rule for a scalar function.
  DualN chain(const S& f, const S& fp) const {
    DualN r(f);
    for (int k = 0; k < N; ++k) r.d[k] = fp * d[k];
    return r;
  }
};

// (The plain operand of a mixed operation is a value of S, S deduced from the dual one:
// a double constant promotes to lanes.)
template <int N, class S> using Plain = std::type_identity_t<S>;

template <int N, class S> DualN<N, S> operator-(const DualN<N, S>& a) { return a.chain(-a.v, S(-1.0)); }
template <int N, class S> DualN<N, S> operator+(DualN<N, S> a, const DualN<N, S>& b) { return a += b; }
template <int N, class S> DualN<N, S> operator-(DualN<N, S> a, const DualN<N, S>& b) { return a -= b; }
template <int N, class S> DualN<N, S> operator*(DualN<N, S> a, const DualN<N, S>& b) { return a *= b; }
template <int N, class S> DualN<N, S> operator/(DualN<N, S> a, const DualN<N, S>& b) { return a /= b; }
template <int N, class S> DualN<N, S> operator+(DualN<N, S> a, const Plain<N, S>& b) { a.v += b; return a; }
template <int N, class S> DualN<N, S> operator+(const Plain<N, S>& a, DualN<N, S> b) { b.v += a; return b; }
template <int N, class S> DualN<N, S> operator-(DualN<N, S> a, const Plain<N, S>& b) { a.v -= b; return a; }
template <int N, class S> DualN<N, S> operator-(const Plain<N, S>& a, const DualN<N, S>& b) { return b.chain(a - b.v, S(-1.0)); }
template <int N, class S> DualN<N, S> operator*(const DualN<N, S>& a, const Plain<N, S>& b) { return a.chain(a.v * b, b); }
template <int N, class S> DualN<N, S> operator*(const Plain<N, S>& a, const DualN<N, S>& b) { return b.chain(a * b.v, a); }
template <int N, class S> DualN<N, S> operator/(const DualN<N, S>& a, const Plain<N, S>& b) { return a.chain(a.v / b, 1.0 / b); }
template <int N, class S> DualN<N, S> operator/(const Plain<N, S>& a, const DualN<N, S>& b) { const S q = a / b.v; return b.chain(q, -q / b.v); }
template <int N> bool operator==(const DualN<N>& a, const DualN<N>& b) { return a.v == b.v && a.d == b.d; }
template <int N> bool operator!=(const DualN<N>& a, const DualN<N>& b) { return !(a == b); }

/// d exp(a) = exp(a) da.
template <int N, class S> DualN<N, S> exp(const DualN<N, S>& a) { using std::exp; const S e = exp(a.v); return a.chain(e, e); }
/// d a^y = y a^(y−1) da (a > 0).
template <int N, class S> DualN<N, S> pow(const DualN<N, S>& a, double y) { using std::pow; const S p = pow(a.v, S(y)); return a.chain(p, y * p / a.v); }
/// d a^(1/3) = da / (3 a^(2/3)).
template <int N, class S> DualN<N, S> cbrt(const DualN<N, S>& a) { using std::cbrt; const S c = cbrt(a.v); return a.chain(c, 1.0 / (3.0 * c * c)); }

}  // namespace cesf::materials

namespace Eigen {

template <int N, class S>
struct NumTraits<cesf::materials::DualN<N, S>> : NumTraits<double> {
  using Real = cesf::materials::DualN<N, S>;
  using NonInteger = cesf::materials::DualN<N, S>;
  using Nested = cesf::materials::DualN<N, S>;
  using Literal = cesf::materials::DualN<N, S>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N,
    AddCost = 1 + N,
    MulCost = 1 + 2 * N
  };
};

template <int N, class S, typename BinaryOp>
struct ScalarBinaryOpTraits<cesf::materials::DualN<N, S>, double, BinaryOp> {
  using ReturnType = cesf::materials::DualN<N, S>;
};
template <int N, class S, typename BinaryOp>
struct ScalarBinaryOpTraits<double, cesf::materials::DualN<N, S>, BinaryOp> {
  using ReturnType = cesf::materials::DualN<N, S>;
};

}  // namespace Eigen
