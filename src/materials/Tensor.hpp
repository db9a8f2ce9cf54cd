#pragma once
/// \file Tensor.hpp
/// \brief Fixed-size 3-vectors and 3x3 tensors for the material models, and a few
/// tensor helpers. Physics is always three-dimensional, whatever the grid dimension.

#include <Eigen/Dense>

#include <cmath>
#include <string>

#include "core/Real.hpp"

namespace cesf::materials {

/// A physical 3-vector (velocity, normal, ...).
using Vec3 = Eigen::Matrix<Real, 3, 1>;
/// A 3x3 tensor (g, Fᵖ, σ, Cᵉ, acoustic tensor, ...).
using Mat3 = Eigen::Matrix<Real, 3, 3>;
/// A 6x6 matrix in Voigt notation (elastic constants, eq. 156).
using Mat6 = Eigen::Matrix<Real, 6, 6>;

/// The deviator dev(A) = A − ⅓ tr(A) I (§5.2.2, below eq. 118).
inline Mat3 deviator(const Mat3& a) { return a - (a.trace() / 3.0) * Mat3::Identity(); }

/// The Schur (Frobenius) norm ‖A‖ = sqrt(A_μβ A_μβ) (§5.2.2, below eq. 118).
inline Real schurNorm(const Mat3& a) { return a.norm(); }

/// True when every entry is finite.
inline bool allFinite(const Mat3& a) { return a.allFinite(); }

/// A 3x3 tensor as text for error messages: "[[a, b, c], [d, e, f], [g, h, i]]".
std::string formatMat3(const Mat3& a);

/// A 3-vector as text for error messages: "[a, b, c]".
std::string formatVec3(const Vec3& v);

}  // namespace cesf::materials
