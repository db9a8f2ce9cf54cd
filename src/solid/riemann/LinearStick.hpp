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

#include <Eigen/Core>

#include <cmath>

#include "core/Error.hpp"
#include "core/Real.hpp"
#include "materials/Tensor.hpp"

namespace cesf::solid {

using materials::Mat3;
using materials::Vec3;

/// One side of a solid face problem: its density, velocity and traction σ e_n on the
/// face (global components, n the face normal), and the acoustic decomposition of
/// eq. (139) for n at the state the linearization is made about. T is Real, or SIMD
/// lanes of Real (materials/Lanes.hpp) for several faces at once.
template <class T>
struct BasicAcousticSide {
  using V3 = Eigen::Matrix<T, 3, 1>;
  using M3 = Eigen::Matrix<T, 3, 3>;
  T rho = 0.0;             ///< ρ [g/cc]
  V3 v = V3::Zero();       ///< velocity [km/s]
  V3 t = V3::Zero();       ///< traction σ e_n [GPa], tension positive
  V3 lam = V3::Zero();     ///< λ_ac, the three acoustic speeds (all > 0) [km/s]
  M3 X = M3::Identity();   ///< X_ac, orthonormal polarizations (columns)
};
using AcousticSide = BasicAcousticSide<Real>;

/// The stuck interface state of two solid sides, with the wave amplitudes of eq. (140).
template <class T>
struct BasicStickStar {
  using V3 = Eigen::Matrix<T, 3, 1>;
  V3 v = V3::Zero();   ///< v*, the common velocity
  V3 t = V3::Zero();   ///< σ* e_n, the common traction
  V3 cL = V3::Zero();  ///< amplitudes of the left side's "−" waves (columns 22–24 of eq. 138)
  V3 cR = V3::Zero();  ///< amplitudes of the right side's "+" waves (columns 25–27)
};
using StickStar = BasicStickStar<Real>;

// The sums and products below are written out, the same operations in the same order for
// every T, so that a SIMD lane computes what the Real solver computes for its face.

/// Z = ρ X_ac Λ_ac X_acᵀ, the acoustic impedance tensor of a side.
template <class T>
Eigen::Matrix<T, 3, 3> impedance(const BasicAcousticSide<T>& s) {
  Eigen::Matrix<T, 3, 3> Z;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      Z(i, j) = s.rho * (s.X(i, 0) * s.lam(0) * s.X(j, 0) + s.X(i, 1) * s.lam(1) * s.X(j, 1) +
                         s.X(i, 2) * s.lam(2) * s.X(j, 2));
  return Z;
}

/// A x.
template <class T>
Eigen::Matrix<T, 3, 1> timesVector(const Eigen::Matrix<T, 3, 3>& A, const Eigen::Matrix<T, 3, 1>& x) {
  Eigen::Matrix<T, 3, 1> y;
  for (int i = 0; i < 3; ++i) y(i) = A(i, 0) * x(0) + A(i, 1) * x(1) + A(i, 2) * x(2);
  return y;
}

/// The solution of A x = b for symmetric A by its Cholesky factors A = L Lᵀ; `ok` false
/// where a pivot is ≤ 0 (A not positive definite; x unspecified there). The diagonal's
/// reciprocals are taken once (three divisions instead of nine: the divisions were most
/// of the solve's time, twelve solves per cell and step in 3D).
template <class T, class Mask>
Eigen::Matrix<T, 3, 1> choleskySolve(const Eigen::Matrix<T, 3, 3>& A, const Eigen::Matrix<T, 3, 1>& b, Mask& ok) {
  using std::sqrt;
  const T p0 = A(0, 0);
  const T r00 = 1.0 / sqrt(p0);  // 1/l00
  const T l10 = A(1, 0) * r00, l20 = A(2, 0) * r00;
  const T p1 = A(1, 1) - l10 * l10;
  const T r11 = 1.0 / sqrt(p1);
  const T l21 = (A(2, 1) - l20 * l10) * r11;
  const T p2 = A(2, 2) - l20 * l20 - l21 * l21;
  const T r22 = 1.0 / sqrt(p2);
  ok = !(p0 <= 0.0) && !(p1 <= 0.0) && !(p2 <= 0.0);
  const T y0 = b(0) * r00;
  const T y1 = (b(1) - l10 * y0) * r11;
  const T y2 = (b(2) - l20 * y0 - l21 * y1) * r22;
  Eigen::Matrix<T, 3, 1> x;
  x(2) = y2 * r22;
  x(1) = (y1 - l21 * x(2)) * r11;
  x(0) = (y0 - l10 * x(1) - l20 * x(2)) * r00;
  return x;
}

/// The stick solution of the linearized solid–solid face problem (see the file comment);
/// `ok` false where Z_L + Z_R is not positive definite (a side has lost hyperbolicity;
/// the solution unspecified there).
template <class T, class Mask>
BasicStickStar<T> stickStar(const BasicAcousticSide<T>& L, const BasicAcousticSide<T>& R, Mask& ok) {
  using V3 = Eigen::Matrix<T, 3, 1>;
  // Step 1. The impedance tensors of the two sides.
  const Eigen::Matrix<T, 3, 3> ZL = impedance(L), ZR = impedance(R);
  // Step 2. The left velocity change from stick: (Z_L + Z_R) a_L = Δσ + Z_R Δv.
  Eigen::Matrix<T, 3, 3> Z;
  for (int c = 0; c < 9; ++c) Z.data()[c] = ZL.data()[c] + ZR.data()[c];
  V3 dv, b;
  for (int c = 0; c < 3; ++c) dv(c) = R.v(c) - L.v(c);
  const V3 zdv = timesVector(ZR, dv);
  for (int c = 0; c < 3; ++c) b(c) = (R.t(c) - L.t(c)) + zdv(c);
  const V3 aL = choleskySolve(Z, b, ok);
  V3 aR;
  for (int c = 0; c < 3; ++c) aR(c) = dv(c) - aL(c);
  // Step 3. The common state and the amplitudes c = Λ⁻¹ Xᵀ a of each side (eq. 141).
  BasicStickStar<T> s;
  const V3 za = timesVector(ZL, aL);
  for (int c = 0; c < 3; ++c) {
    s.v(c) = L.v(c) + aL(c);
    s.t(c) = L.t(c) + za(c);
    s.cL(c) = (L.X(0, c) * aL(0) + L.X(1, c) * aL(1) + L.X(2, c) * aL(2)) / L.lam(c);
    s.cR(c) = (R.X(0, c) * aR(0) + R.X(1, c) * aR(1) + R.X(2, c) * aR(2)) / R.lam(c);
  }
  return s;
}

/// The stick solution of one face; RunError when Z_L + Z_R is not positive definite.
inline StickStar stickStar(const AcousticSide& L, const AcousticSide& R) {
  bool ok = true;
  StickStar s = stickStar(L, R, ok);
  if (!ok) [[unlikely]]
    throw RunError("solid stick Riemann solver: the sum of the impedances is not positive definite "
                   "(acoustic speeds left " +
                   materials::formatVec3(L.lam) + ", right " + materials::formatVec3(R.lam) + ")");
  return s;
}

}  // namespace cesf::solid
