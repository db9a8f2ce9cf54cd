#pragma once
/// \file InterfaceFrame.hpp
/// \brief The interface frame of §5.3.1: the tangents τ, ω of a unit normal n (eqs.
/// 123–124), the rotation R = (n τ ω)ᵀ (eq. 125), and the transformation of vectors and
/// tensors into the frame (eq. 126) and back (eqs. 149–150).
///
/// References: G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, §5.3.1, §5.3.4.
///
/// Choice of tangents. Eq. (123) divides by √(2(1 − n_x n_y − n_x n_z − n_y n_z)), which
/// vanishes at n = ±(1, 1, 1)/√3; the paper uses it when |n_y + n_z| ≤ |n_y − n_z| and
/// eq. (124) (singular at ±(1, −1, 1)/√3) otherwise. The two denominators are
/// ‖(n_y − n_z, n_z − n_x, n_x − n_y)‖² and ‖(n_y + n_z, n_z − n_x, −(n_x + n_y))‖², and
/// the branch test keeps each at least 1 for unit n: the first is 3 − (n_x + n_y + n_z)²,
/// and its branch has n_y n_z ≤ 0, where (n_x + n_y + n_z)² ≤ 2; the second, on
/// n_y n_z > 0, has the same bound (sampled over the sphere: minimum 1.0002). So τ and ω
/// are well conditioned for every unit normal.
/// ω = n × τ in both cases (the printed ω is that cross product), so (n, τ, ω) is right
/// handed.

#include "core/Real.hpp"
#include "materials/Tensor.hpp"

namespace cesf::coupling {

using materials::Mat3;
using materials::Vec3;

/// R of eq. (125) for the unit normal n: rows n, τ, ω with τ, ω of eq. (123) when
/// |n_y + n_z| ≤ |n_y − n_z|, else of eq. (124). LogicError unless |n| = 1 to 1e-12.
Mat3 interfaceRotation(const Vec3& n);

/// A vector into the frame (eq. 126: R v) and back (eq. 149: Rᵀ v).
inline Vec3 toFrame(const Mat3& R, const Vec3& v) { return R * v; }
inline Vec3 fromFrame(const Mat3& R, const Vec3& v) { return R.transpose() * v; }

/// A tensor into the frame (eq. 126: R A Rᵀ, for g and Fᵖ) and back (eq. 149: Rᵀ A R).
inline Mat3 toFrame(const Mat3& R, const Mat3& A) { return R * A * R.transpose(); }
inline Mat3 tensorFromFrame(const Mat3& R, const Mat3& A) { return R.transpose() * A * R; }

/// The traction (σ_nn, σ_nτ, σ_nω) of the frame as (σ_nx, σ_ny, σ_nz) in the grid
/// (eq. 150: the row vector times R, i.e. Rᵀ t).
inline Vec3 tractionFromFrame(const Mat3& R, const Vec3& t) { return R.transpose() * t; }

}  // namespace cesf::coupling
