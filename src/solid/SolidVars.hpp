#pragma once
/// \file SolidVars.hpp
/// \brief Component layout of the solid phase: the conserved variables U of eq. (93) and
/// the primitive vector q of eq. (133), in global (grid) components, with helpers that
/// read and write them from a pointer with a component stride.
///
/// Tensors are stored BY COLUMNS: entry (μ, β) of g (or Fᵖ) is component 3β + μ of its
/// block, so column β, g e_β, is contiguous. This is the order of the conserved rows
/// g e_x, g e_y, g e_z of eq. (93) and the memory order of Eigen's (column-major) Mat3.
///
/// A "strided" pointer `x` with stride `s` holds component c at x[c·s]: s = 1 for a
/// packed vector (Real q[kNumPrim]), s = the component stride `sn` of an ArrayView for a
/// cell of a box (component c of cell (i, j, k) at &view(i, j, k, 0) + c·sn).

#include <cstddef>

#include "core/Real.hpp"
#include "materials/SolidState.hpp"
#include "materials/Tensor.hpp"

namespace cesf::solid {

using materials::Mat3;
using materials::Vec3;

// --- conserved variables U (eq. 93) ---------------------------------------------------

/// ρ.
inline constexpr int URHO = 0;
/// ρv_x; ρv_y and ρv_z follow at UMY, UMZ.
inline constexpr int UMX = 1;
/// ρv_y.
inline constexpr int UMY = 2;
/// ρv_z.
inline constexpr int UMZ = 3;
/// ρE, with E = 𝓔 + ½ v·v the total specific energy (eq. 99).
inline constexpr int UENER = 4;
/// g, nine entries by columns: UG + 3β + μ holds g_μβ (eq. 94).
inline constexpr int UG = 5;
/// ρFᵖ, nine entries by columns: UFP + 3β + μ holds ρFᵖ_μβ (eq. 97).
inline constexpr int UFP = 14;
/// ρκ.
inline constexpr int URHOK = 23;
/// Number of conserved components.
inline constexpr int kNumCons = 24;

// --- primitive variables q (eq. 133) --------------------------------------------------

/// ρ.
inline constexpr int QRHO = 0;
/// v: v_x, v_y, v_z at QU, QU + 1, QU + 2 (global components, not rotated).
inline constexpr int QU = 1;
/// 𝓔, the specific internal energy (eq. 99: E minus the kinetic energy).
inline constexpr int QE = 4;
/// g by columns: QG + 3β + μ holds g_μβ.
inline constexpr int QG = 5;
/// Fᵖ by columns: QFP + 3β + μ holds Fᵖ_μβ.
inline constexpr int QFP = 14;
/// κ.
inline constexpr int QK = 23;
/// σ e_d, the traction on the faces normal to the direction d the state was traced in
/// (the last entry of q in eq. 133 with n = e_d): σ_xd, σ_yd, σ_zd at QSIG, QSIG + 1,
/// QSIG + 2. A primitive array of cell centres, which belongs to no direction, holds
/// σ e_0 (= σ e_x) here; the tracing of direction d ≠ 0 forms its own σ e_d.
inline constexpr int QSIG = 24;
/// Number of primitive components.
inline constexpr int kNumPrim = 27;

/// Offset of entry (μ, β) inside a by-columns tensor block (UG, UFP, QG, QFP).
constexpr int tensorEntry(int mu, int beta) { return 3 * beta + mu; }

// --- strided access ---------------------------------------------------------------------

/// The 3x3 tensor stored by columns at x (entry (μ, β) at x[(3β + μ)·stride]).
inline Mat3 loadMat3(const Real* x, std::ptrdiff_t stride = 1) {
  Mat3 a;
  for (int c = 0; c < 9; ++c) a.data()[c] = x[c * stride];  // Mat3 is column-major: data()[3β + μ] = a(μ, β)
  return a;
}

/// Stores `a` by columns at x (entry (μ, β) at x[(3β + μ)·stride]).
inline void storeMat3(const Mat3& a, Real* x, std::ptrdiff_t stride = 1) {
  for (int c = 0; c < 9; ++c) x[c * stride] = a.data()[c];
}

/// The 3-vector at x (component a at x[a·stride]).
inline Vec3 loadVec3(const Real* x, std::ptrdiff_t stride = 1) { return Vec3(x[0], x[stride], x[2 * stride]); }

/// Stores `v` at x (component a at x[a·stride]).
inline void storeVec3(const Vec3& v, Real* x, std::ptrdiff_t stride = 1) {
  for (int a = 0; a < 3; ++a) x[a * stride] = v(a);
}

/// The material state (ρ, v, 𝓔, g, Fᵖ, κ) of the primitive vector at q; the traction
/// QSIG is not part of it (it is a function of the state, eq. 101).
inline materials::SolidState stateFromPrimitive(const Real* q, std::ptrdiff_t stride = 1) {
  materials::SolidState s;
  s.rho = q[QRHO * stride];
  s.v = loadVec3(q + QU * stride, stride);
  s.e = q[QE * stride];
  s.g = loadMat3(q + QG * stride, stride);
  s.Fp = loadMat3(q + QFP * stride, stride);
  s.kappa = q[QK * stride];
  return s;
}

/// Stores the state `s` and the traction σ e_d (`traction`) as the primitive vector at q.
inline void storePrimitive(const materials::SolidState& s, const Vec3& traction, Real* q, std::ptrdiff_t stride = 1) {
  q[QRHO * stride] = s.rho;
  storeVec3(s.v, q + QU * stride, stride);
  q[QE * stride] = s.e;
  storeMat3(s.g, q + QG * stride, stride);
  storeMat3(s.Fp, q + QFP * stride, stride);
  q[QK * stride] = s.kappa;
  storeVec3(traction, q + QSIG * stride, stride);
}

/// The conserved state at u (eq. 93).
inline materials::SolidConserved conservedFrom(const Real* u, std::ptrdiff_t stride = 1) {
  materials::SolidConserved c;
  c.rho = u[URHO * stride];
  c.mom = loadVec3(u + UMX * stride, stride);
  c.rhoE = u[UENER * stride];
  c.g = loadMat3(u + UG * stride, stride);
  c.rhoFp = loadMat3(u + UFP * stride, stride);
  c.rhoKappa = u[URHOK * stride];
  return c;
}

/// Stores the conserved state `c` at u (eq. 93).
inline void storeConserved(const materials::SolidConserved& c, Real* u, std::ptrdiff_t stride = 1) {
  u[URHO * stride] = c.rho;
  storeVec3(c.mom, u + UMX * stride, stride);
  u[UENER * stride] = c.rhoE;
  storeMat3(c.g, u + UG * stride, stride);
  storeMat3(c.rhoFp, u + UFP * stride, stride);
  u[URHOK * stride] = c.rhoKappa;
}

}  // namespace cesf::solid
