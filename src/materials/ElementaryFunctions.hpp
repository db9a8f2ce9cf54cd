#pragma once
/// \file ElementaryFunctions.hpp
/// \brief exp and the cube root written once for a double and for SIMD lanes of doubles
/// (Lanes.hpp), so that a lane computes, bit for bit, what the double computes for its
/// value — and with no per-lane call into libm (the library's simd exp and cbrt are loops
/// over the lanes' scalar calls: ≈ 10 % of a 3D solid step before these).
///
/// exp (the reduction of Cody & Waite, "Software Manual for the Elementary Functions",
/// 1980, ch. 6; the constants of fdlibm's e_exp.c):
///   x = n ln 2 + r, n = nearest integer to x/ln 2, |r| ≤ ½ ln 2, r = (x − n L_hi) − n L_lo
///   with L_hi + L_lo = ln 2 and L_hi of 32 significant bits (n L_hi and x − n L_hi exact);
///   eʳ = 1 + (r + r² q(r)), q the Taylor series of (eʳ − 1 − r)/r² to r¹¹: its remainder
///   r¹⁴/14! ≤ 4.2e-18 relative at |r| = ½ ln 2, below 0.02 ulp; the sum is rounded once
///   at the end;
///   eˣ = eʳ · 2^⌊n/2⌋ · 2^(n−⌊n/2⌋): two exact scalings by normal powers of two, so that
///   a subnormal result is rounded once (x is clamped to [−746, 710] first: beyond it the
///   result is 0 or ∞ anyway).
/// Measured error: ≤ 1 ulp against the 64-bit-mantissa exp (test_elementary_functions.cpp).
///
/// cbrt: |x| = a; a subnormal a is scaled by 2⁵⁴ (its root then by 2⁻¹⁸), an a ≥ 2¹⁰²⁰ by
/// 2⁻⁵⁴ (so that y³ + 2a below cannot overflow); the first guess y₀ from the bits
/// (exponent and mantissa divided by 3, plus the bias constant of fdlibm's s_cbrt.c:
/// ≤ 3.2 % error, Kahan's trick), then two of Halley's steps for y³ = a,
///   y ← y (y³ + 2a)/(2y³ + a),
/// each cubing the relative error (0.032 → 2.1e-5 → below 1e-14 with the rounding of the
/// step), and one of Newton's, y ← y + (a/y² − y)/3, which squares it (below 1e-28) and
/// adds a correction of ≲ 1e-14 y, so its own rounding errors stay below an ulp of y.
/// Three divisions, where four Newton steps from the guess took five: the divisions were
/// two thirds of the function's time in a 3D solid step (its stress at J = det Fᵉ).
/// cbrt(±0) = ±0, cbrt(±∞) = ±∞, NaN stays NaN; cbrt(−x) = −cbrt(x).
/// Measured error: ≤ 1 ulp against the 64-bit-mantissa cbrt (0.73 ulp at most on 10⁶
/// arguments, as for the four Newton steps).
///
/// Both use only +, −, ×, ÷ (never contracted: CMakeLists.txt), integer adds and shifts of
/// the bits, and int64 ↔ double conversions, which a lane and a double round alike.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "materials/Dual.hpp"
#include "materials/Lanes.hpp"

namespace cesf::materials {

namespace elementary {

/// The operations on the bits that the functions need, for a double and for lanes.
template <class T>
struct Bits;

template <>
struct Bits<double> {
  using Int = std::int64_t;
  static Int of(double x) { return std::bit_cast<Int>(x); }
  static double from(Int b) { return std::bit_cast<double>(b); }
  static double toReal(Int b) { return static_cast<double>(b); }
  static Int truncate(double x) { return static_cast<Int>(x); }
  static double abs(double x) { return std::fabs(x); }
};

template <class Abi>
struct Bits<stdx::simd<double, Abi>> {
  using V = stdx::simd<double, Abi>;
  using Int = stdx::rebind_simd_t<std::int64_t, V>;
  static Int of(const V& x) { return stdx::__proposed::simd_bit_cast<Int>(x); }
  static V from(const Int& b) { return stdx::__proposed::simd_bit_cast<V>(b); }
  static V toReal(const Int& b) { return stdx::static_simd_cast<V>(b); }
  static Int truncate(const V& x) { return stdx::static_simd_cast<Int>(x); }
  static V abs(const V& x) { return stdx::abs(x); }
};

/// 2^n for integer n with −1022 ≤ n ≤ 1023 (the exponent field n + 1023).
template <class T>
T powerOfTwo(const typename Bits<T>::Int& n) {
  return Bits<T>::from((n + 1023) << 52);
}

template <class T>
[[gnu::always_inline]] inline T exp(T x) {
  using B = Bits<T>;
  constexpr double kLog2e = 0x1.71547652b82fep0;    // 1/ln 2
  constexpr double kLn2Hi = 0x1.62e42fee00000p-1;   // ln 2, its first 32 bits
  constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;  // ln 2 − kLn2Hi
  constexpr double kShift = 0x1.8p52;               // t + kShift − kShift rounds t to an integer
  // Step 1. Clamp (NaN passes: its comparisons are false).
  x = select(x > 710.0, T(710.0), x);
  x = select(x < -746.0, T(-746.0), x);
  // Step 2. n = nearest integer to x/ln 2 (as a double, and its bits minus the shift's
  // as the integer), r = x − n ln 2 in two parts.
  const T t = x * kLog2e + kShift;
  const T nd = t - kShift;
  const typename B::Int n = B::of(t) - B::of(T(kShift));
  const T r = (x - nd * kLn2Hi) - nd * kLn2Lo;
  // Step 3. eʳ − 1 − r = r² q(r), q = Σ_{k=0}^{11} c_k rᵏ, c_k = 1/(k+2)!, by Estrin's
  // scheme (pairs, then pairs of pairs: a chain of 6 operations instead of Horner's 22,
  // which the lanes would wait for).
  const T r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const T p01 = 0.5 + r * (1.0 / 6.0), p23 = 1.0 / 24.0 + r * (1.0 / 120.0);
  const T p45 = 1.0 / 720.0 + r * (1.0 / 5040.0), p67 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
  const T p89 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0), pAB = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const T q = (p01 + r2 * p23 + r4 * (p45 + r2 * p67)) + r8 * (p89 + r2 * pAB);
  const T er = 1.0 + (r + r2 * q);
  // Step 4. Scale by 2ⁿ in two normal factors.
  const typename B::Int n1 = n >> 1;
  return (er * powerOfTwo<T>(n1)) * powerOfTwo<T>(n - n1);
}

template <class T>
[[gnu::always_inline]] inline T cbrt(const T& x) {
  using B = Bits<T>;
  const T a = B::abs(x);
  // Step 1. A subnormal a into the normal range, cbrt(a 2⁵⁴) = cbrt(a) 2¹⁸; a huge one
  // down, cbrt(a 2⁻⁵⁴) = cbrt(a) 2⁻¹⁸.
  const auto tiny = a < 0x1p-1022;
  const auto huge = a >= 0x1p1020;
  const T as = select(tiny, a * 0x1p54, select(huge, a * 0x1p-54, a));
  // Step 2. The first guess: the bits divided by 3 plus the bias (s_cbrt.c's B1 in the
  // high word), the division as a product in double (the low bits do not matter for a
  // guess).
  constexpr std::int64_t kBias = std::int64_t{715094163} << 32;
  constexpr double kThird = 1.0 / 3.0;
  T y = B::from(B::truncate(B::toReal(B::of(as)) * kThird) + kBias);
  // Step 3. Two Halley steps, one Newton step.
  for (int s = 0; s < 2; ++s) {
    const T y3 = y * y * y;
    y = y * ((y3 + 2.0 * as) / (2.0 * y3 + as));
  }
  y = y + (as / (y * y) - y) * kThird;
  y = select(tiny, y * 0x1p-18, select(huge, y * 0x1p18, y));
  // Step 4. The sign; ±0, ±∞ and NaN are their own roots.
  y = select(x < 0.0, -y, y);
  const auto regular = a > 0.0 && a <= std::numeric_limits<double>::max();
  return select(regular, y, x);
}

}  // namespace elementary

/// eˣ (see the file's comment), for a double or for lanes.
inline double expT(double x) { return elementary::exp(x); }
template <class Abi>
stdx::simd<double, Abi> expT(const stdx::simd<double, Abi>& x) {
  return elementary::exp(x);
}
/// ∛x (see the file's comment), for a double or for lanes.
inline double cbrtT(double x) { return elementary::cbrt(x); }
template <class Abi>
stdx::simd<double, Abi> cbrtT(const stdx::simd<double, Abi>& x) {
  return elementary::cbrt(x);
}
/// The same for dual numbers over either (the derivative by the chain rule).
template <int N, class S>
DualN<N, S> expT(const DualN<N, S>& a) {
  const S e = expT(a.v);
  return a.chain(e, e);
}
template <int N, class S>
DualN<N, S> cbrtT(const DualN<N, S>& a) {
  const S c = cbrtT(a.v);
  return a.chain(c, 1.0 / (3.0 * c * c));
}

}  // namespace cesf::materials
