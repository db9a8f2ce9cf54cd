#pragma once
/// \file Lanes.hpp
/// \brief SIMD lanes of doubles as a scalar type of Eigen's fixed 3 × 3 matrices, so that
/// the solid's kernels (SolidKernels.hpp), written once for a scalar type T, evaluate
/// several states at once: a matrix of lanes holds the same entry of |RealLanes| states.
/// Eigen evaluates such matrices coefficient by coefficient (it has no packets of this
/// type), in the order its scalar code has; the kernels write their products and traces as
/// loops (SolidKernels.hpp), so that each lane computes what the double kernel computes
/// for its state, operation for operation (the build does not contract a·b + c into a
/// fused multiply–add: CMakeLists.txt).

#include <Eigen/Dense>

#include <experimental/simd>

#include "core/Real.hpp"

namespace cesf::materials {

namespace stdx = std::experimental;

/// The widest SIMD lanes of doubles of the target (8 with AVX-512, 4 with AVX2).
using RealLanes = stdx::native_simd<Real>;
/// Which lanes.
using LaneMask = RealLanes::mask_type;
/// A 3-vector and a 3 × 3 matrix whose entries are lanes (column-major, as Mat3).
using Vec3Lanes = Eigen::Matrix<RealLanes, 3, 1>;
using Mat3Lanes = Eigen::Matrix<RealLanes, 3, 3>;

/// Lane by lane a where m, else b; for Real and bool the plain choice, so that a kernel
/// written once with masks runs on one state or on lanes.
inline Real select(bool m, Real a, Real b) { return m ? a : b; }
template <class Abi>
[[gnu::always_inline]] inline stdx::simd<Real, Abi> select(const stdx::simd_mask<Real, Abi>& m, const stdx::simd<Real, Abi>& a,
                             const stdx::simd<Real, Abi>& b) {
  stdx::simd<Real, Abi> r = b;
  stdx::where(m, r) = a;
  return r;
}
/// Whether m holds in some lane (for bool: m).
inline bool anyOf(bool m) { return m; }
template <class Abi>
bool anyOf(const stdx::simd_mask<Real, Abi>& m) {
  return stdx::any_of(m);
}

}  // namespace cesf::materials

namespace Eigen {

template <class Abi>
struct NumTraits<std::experimental::simd<double, Abi>> : NumTraits<double> {
  using Real = std::experimental::simd<double, Abi>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1
  };
};

template <class Abi, typename BinaryOp>
struct ScalarBinaryOpTraits<std::experimental::simd<double, Abi>, double, BinaryOp> {
  using ReturnType = std::experimental::simd<double, Abi>;
};
template <class Abi, typename BinaryOp>
struct ScalarBinaryOpTraits<double, std::experimental::simd<double, Abi>, BinaryOp> {
  using ReturnType = std::experimental::simd<double, Abi>;
};

}  // namespace Eigen
