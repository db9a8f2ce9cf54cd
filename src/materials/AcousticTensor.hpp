#pragma once
/// \file AcousticTensor.hpp
/// \brief The acoustic eigen-structure (eqs. 135, 139) and the bulk modulus from the
/// Eulerian elastic constants (eqs. 155–156).
///
/// The acoustic tensor is (𝒜_μβ)_ak = −∂σ_aμ/∂g_jβ g_jk (eq. 135) at fixed entropy, Fᵖ
/// and κ, with ρ = ρ₀ det g. For a direction n, 𝒜_nn w = d/dε [σ((I + ε w nᵀ) Fᵉ) n]
/// at ε = 0 — the change of the traction on the plane n under the displacement
/// gradient ε w ⊗ n. ElasticPlasticSolid evaluates that derivative exactly with dual
/// numbers (Dual.hpp: the same closed-form stress code run on a + a'ε, ε² = 0), so 𝒜 is
/// exact to round-off. The complex step f'(0) = Im f(i h)/h, h = 1e-30 (truncation
/// O(h² f''') ≈ 1e-60, no cancellation) gives the same to round-off at three times the
/// cost and is kept as the independent evaluation of the tests (docs/materials.md).

#include "core/Real.hpp"
#include "materials/Lanes.hpp"
#include "materials/Tensor.hpp"

namespace cesf::materials {

/// The decomposition 𝒜_nn X_ac = ρ X_ac Λ_ac² of eq. (139).
struct AcousticModes {
  Mat3 A = Mat3::Zero();        ///< 𝒜_nn (symmetrised: (𝒜 + 𝒜ᵀ)/2)
  Vec3 speeds = Vec3::Zero();   ///< λ_ac, descending: [0] the (quasi-)longitudinal wave, [1], [2] the shear waves [km/s]
  Mat3 vectors = Mat3::Zero();  ///< X_ac, column k the unit polarisation of speeds[k]
};

/// Eq. (139) for a symmetric 𝒜_nn at density ρ: eigenvalues ρλ², sorted by decreasing
/// speed. Throws RunError when an eigenvalue is negative (loss of hyperbolicity).
AcousticModes acousticModesFromTensor(const Mat3& Ann, Real rho);

/// AcousticModes of several SIMD lanes (Lanes.hpp), one decomposition a lane.
struct AcousticModesLanes {
  Mat3Lanes A;
  Vec3Lanes speeds;
  Mat3Lanes vectors;
};

/// acousticModesFromTensor of the tensors of the lanes, bit for bit in each; `ok` gets
/// the lanes where it would not throw (every eigenvalue ≥ 0 and finite).
AcousticModesLanes acousticModesFromTensor(const Mat3Lanes& Ann, const RealLanes& rho, LaneMask& ok);

/// The speeds of acousticModesFromTensor(Ann, rho) alone (no eigenvectors), bit for bit;
/// for the time step. Throws as acousticModesFromTensor does.
Vec3 acousticSpeedsFromTensor(const Mat3& Ann, Real rho);

/// acousticSpeedsFromTensor of the tensors of the lanes, bit for bit in each; `ok` as
/// for the modes of lanes.
Vec3Lanes acousticSpeedsFromTensor(const Mat3Lanes& Ann, const RealLanes& rho, LaneMask& ok);

/// The full tensor (𝒜_μβ)_ak of eq. (135), stored as A[μ][β](a, k).
struct AcousticTensorField {
  Mat3 A[3][3];  ///< A[μ][β] = 𝒜_μβ
};

/// The Eulerian elastic constants c_e of eq. (156) from the full acoustic tensor
/// (Voigt order xx, yy, zz, yz, xz, xy).
Mat6 elasticConstants(const AcousticTensorField& A);

/// Bulk modulus from eq. (155): the volumetric compliance s_e11 + s_e22 + s_e33 +
/// 2(s_e12 + s_e23 + s_e31) of s_e = c_e⁻¹ is 1/K_S; this returns K_S = 1/(that sum)
/// (the paper's eq. 155 writes the sum itself; read as its reciprocal, docs/materials.md).
Real bulkModulusFromElasticConstants(const Mat6& ce);

}  // namespace cesf::materials
