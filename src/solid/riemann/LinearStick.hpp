#pragma once
/// \file LinearStick.hpp
/// \brief The Riemann solver inside one solid phase (and between two stuck solids): the
/// linearized problem of eq. (133) on each side, joined by the stick conditions of
/// eq. (132), continuous velocity and traction.
///
/// References:
///  - G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82: the linearized system
///    (133)-(135), its acoustic eigenvectors (138)-(139), the one-sided solution (140)-(142)
///    that the paper writes for a solid against a fluid, and the stick conditions (132).
///  - G. H. Miller, P. Colella, "A high-order Eulerian Godunov method for elastic-plastic
///    flow in solids", J. Comput. Phys. 167 (2001) 131-176, where the same linearization
///    is the solid's single-phase Riemann solver.
///
/// The paper solves the solid's side of an interface with its three acoustic waves (140):
/// the left solid's "−" family (λ = v_n − λ_ac), the right solid's "+" family
/// (λ = v_n + λ_ac). By eq. (138) the k-th wave of amplitude c_k changes the velocity by
/// ±X_k λ_k c_k and the traction σe_n by ρ X_k λ_k² c_k (upper sign: "−" family). With
/// the velocity change a = ±X Λ c of a side, its traction change is therefore
///     Δ(σ e_n) = ρ X Λ² c = Z a,   Z = ρ X_ac Λ_ac X_acᵀ
/// (X_ac orthonormal, so X_ac⁻¹ = X_acᵀ): Z is the side's acoustic impedance tensor,
/// symmetric positive definite while the solid is hyperbolic. The paper leaves the
/// solid–solid case implied; written out, with a_L the left and −a_R the right velocity
/// change, stick (v*_L = v*_R, σ*_L e_n = σ*_R e_n) reads
///     v_L + a_L = v_R − a_R,   σ_L e_n + Z_L a_L = σ_R e_n + Z_R a_R,
/// so that
///     (Z_L + Z_R) a_L = (σ_R − σ_L) e_n + Z_R (v_R − v_L),
///     v* = v_L + a_L,   σ* e_n = σ_L e_n + Z_L a_L,
/// and the wave amplitudes are c_L = Λ_L⁻¹ X_Lᵀ a_L, c_R = Λ_R⁻¹ X_Rᵀ a_R (which is eq. 141
/// for the traction the other side imposes). For equal impedances (one material, equal
/// states) a_L = ½(Z⁻¹Δσ + Δv): the acoustic average. The normal and the two shear
/// conditions couple through Z, which is diagonal in (n, τ, ω) only when the state is
/// (transversely) isotropic about n.
///
/// The solution is exact for the linear system; for the nonlinear one its error is
/// second order in the jump (|Δq|²), which is third order after the jump's own O(h) in a
/// smooth flow — the order of a linearized Riemann solver in a second-order scheme. For
/// strong shocks it is the paper's "rarefaction shock" level of approximation only on
/// the acoustic branch: the plastic waves of the exact solution are not represented
/// (see the tests against the exact uniaxial oracle).

#include <Eigen/Cholesky>

#include "core/Error.hpp"
#include "core/Real.hpp"
#include "materials/Tensor.hpp"

namespace cesf::solid {

using materials::Mat3;
using materials::Vec3;

/// One side of a solid face problem: its density, velocity and traction σ e_n on the
/// face (global components, n the face normal), and the acoustic decomposition of
/// eq. (139) for n at the state the linearization is made about.
struct AcousticSide {
  Real rho = 0;            ///< ρ [g/cc]
  Vec3 v = Vec3::Zero();   ///< velocity [km/s]
  Vec3 t = Vec3::Zero();   ///< traction σ e_n [GPa], tension positive
  Vec3 lam = Vec3::Zero(); ///< λ_ac, the three acoustic speeds (all > 0) [km/s]
  Mat3 X = Mat3::Identity(); ///< X_ac, orthonormal polarizations (columns)
};

/// The stuck interface state of two solid sides, with the wave amplitudes of eq. (140).
struct StickStar {
  Vec3 v = Vec3::Zero();   ///< v*, the common velocity
  Vec3 t = Vec3::Zero();   ///< σ* e_n, the common traction
  Vec3 cL = Vec3::Zero();  ///< amplitudes of the left side's "−" waves (columns 22–24 of eq. 138)
  Vec3 cR = Vec3::Zero();  ///< amplitudes of the right side's "+" waves (columns 25–27)
};

/// Z = ρ X_ac Λ_ac X_acᵀ, the acoustic impedance tensor of a side.
inline Mat3 impedance(const AcousticSide& s) {
  return s.rho * (s.X * s.lam.asDiagonal() * s.X.transpose());
}

/// The stick solution of the linearized solid–solid face problem (see the file comment).
/// RunError when Z_L + Z_R is not positive definite (a side has lost hyperbolicity).
inline StickStar stickStar(const AcousticSide& L, const AcousticSide& R) {
  // Step 1. The impedance tensors of the two sides.
  const Mat3 ZL = impedance(L), ZR = impedance(R);
  // Step 2. The left velocity change from stick: (Z_L + Z_R) a_L = Δσ + Z_R Δv.
  const Eigen::LLT<Mat3> llt(ZL + ZR);
  if (llt.info() != Eigen::Success) [[unlikely]]
    throw RunError("solid stick Riemann solver: the sum of the impedances is not positive definite "
                   "(acoustic speeds left " +
                   materials::formatVec3(L.lam) + ", right " + materials::formatVec3(R.lam) + ")");
  const Vec3 aL = llt.solve((R.t - L.t) + ZR * (R.v - L.v));
  const Vec3 aR = (R.v - L.v) - aL;
  // Step 3. The common state and the amplitudes c = Λ⁻¹ Xᵀ a of each side (eq. 141).
  StickStar s;
  s.v = L.v + aL;
  s.t = L.t + ZL * aL;
  s.cL = (L.X.transpose() * aL).cwiseQuotient(L.lam);
  s.cR = (R.X.transpose() * aR).cwiseQuotient(R.lam);
  return s;
}

}  // namespace cesf::solid
