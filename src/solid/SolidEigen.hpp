#pragma once
/// \file SolidEigen.hpp
/// \brief The characteristic structure of the solid phase along a grid direction: the
/// eigenvalues and the right (eq. 138) and left eigenvectors of the quasi-linear matrix
/// A of eq. (134), in the global components of the 27 primitives of SolidVars.hpp.
///
/// References: G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, §5.3.3,
/// eqs. (133)-(139); G. H. Miller, P. Colella, J. Comput. Phys. 167 (2001) 131-176 ([25]).
///
/// Direction and components. n = e_d for a grid direction d. Eq. (134) is written in the
/// rotated frame (n, τ, ω) of eq. (125); here it stays in the global components of
/// SolidVars.hpp: v = (v_x, v_y, v_z), g and Fᵖ by global columns, σ e_d. The blocks of
/// (134) become: the ρ row has ρ at v_d; the g rows have g (∂v/∂x_d) in column d of g
/// only (g δ_βn); the σ row has −𝒜_nn with 𝒜_nn = AcousticModes::A for n = e_d. That
/// 𝒜_nn is the derivative at fixed entropy (AcousticTensor.hpp), which (134) needs: along
/// the flow D(σe_n)/Dt = ∂(σe_n)/∂g|_𝓔 : Dg/Dt + ∂(σe_n)/∂𝓔 D𝓔/Dt = 𝒜_nn ∂v/∂x_n with
/// Dg/Dt = −g (∂v/∂x_n) nᵀ and D𝓔/Dt = (σe_n)·∂v/∂x_n / ρ; a derivative at fixed 𝓔 would
/// miss the second term (docs/method.md).
///
/// Waves, in the column order of eq. (138):
///  - 0 ≤ j < 21, the "0" family, λ = v_n: the unit vectors of ρ, 𝓔, g (9, by columns),
///    Fᵖ (9, by columns), κ, in the order of the primitive vector (kZeroWavePrim). For
///    d = 0 this is the order of (138); for d = 1, 2 the g and Fᵖ columns stay in global
///    order instead of (n, τ, ω).
///  - 21 ≤ j < 24, the "−" family, λ = v_n − λ_ac,k, k = j − 21;
///  - 24 ≤ j < 27, the "+" family, λ = v_n + λ_ac,k, k = j − 24;
/// with λ_ac,k descending (k = 0 the quasi-longitudinal wave), as AcousticModes orders
/// them. Eq. (138) as printed has twelve block columns for the eleven blocks of q: its
/// tenth is zero in every row (blocks 1–9 are the "0" family, 11–12 the acoustic pairs);
/// the 27 columns here are the other eleven blocks (docs/method.md).
///
/// Density. The rows ρ and v of (134) carry the state's density ρ (the momentum equation
/// ρ Dv/Dt = ∇·σ), while the acoustic tensor comes from g through ρ̃ = ρ₀ det(Fᵖ g)
/// (eq. 96a). The speeds here are λ_ac,k² = x_kᵀ 𝒜_nn x_k / ρ with the state's ρ, so that
/// eq. (139) 𝒜_nn X_ac = ρ X_ac Λ_ac² holds as written; when ρ = ρ̃ (eq. 96b) they equal
/// AcousticModes::speeds to round-off.
///
/// Cost: SolidWaves is made once per cell and direction; amplitudes and synthesize are
/// the closed forms below (fixed-size arithmetic, no allocation, no matrix inverse). The
/// dense 27x27 matrices are for tests and diagnostics only.

#include <array>

#include <Eigen/Dense>

#include "core/Real.hpp"
#include "materials/AcousticTensor.hpp"
#include "materials/MaterialModel.hpp"
#include "materials/SolidState.hpp"
#include "solid/SolidVars.hpp"

namespace cesf::solid {

/// Number of waves (= kNumPrim: A of eq. 134 is 27x27).
inline constexpr int kNumWaves = kNumPrim;
/// Number of waves of the "0" family (λ = v_n).
inline constexpr int kNumZeroWaves = 21;
/// First wave of the "−" family (λ = v_n − λ_ac,k): waves 21, 22, 23 (eq. 138 columns 22–24).
inline constexpr int kWaveMinus = 21;
/// First wave of the "+" family (λ = v_n + λ_ac,k): waves 24, 25, 26 (eq. 138 columns 25–27).
inline constexpr int kWavePlus = 24;

/// The primitive component whose unit vector is zero wave j (eq. 138 columns 1–21):
/// ρ, 𝓔, then g, Fᵖ by columns, then κ.
inline constexpr std::array<int, kNumZeroWaves> kZeroWavePrim = {
    QRHO,    QE,      QG + 0,  QG + 1,  QG + 2,  QG + 3,  QG + 4,  QG + 5,  QG + 6,  QG + 7, QG + 8,
    QFP + 0, QFP + 1, QFP + 2, QFP + 3, QFP + 4, QFP + 5, QFP + 6, QFP + 7, QFP + 8, QK};

/// What the characteristic decomposition needs of one cell and one direction d (T: Real,
/// or SIMD lanes of Real for several cells at once, as the face fluxes take them).
template <class T>
struct BasicSolidWaves {
  using V3 = Eigen::Matrix<T, 3, 1>;
  using M3 = Eigen::Matrix<T, 3, 3>;
  int d = 0;                     ///< the grid direction, n = e_d
  T vn = 0.0;                    ///< v_n = v·n
  T rho = 0.0;                   ///< ρ, the state's density
  T invRho = 0.0;                ///< 1/ρ
  V3 sn = V3::Zero();            ///< σ e_n, the traction on the faces normal to n
  M3 g = M3::Identity();         ///< g
  V3 lam = V3::Zero();           ///< λ_ac,k > 0, descending (eq. 139 with the state's ρ)
  V3 invLam = V3::Zero();        ///< 1/λ_ac,k
  M3 X = M3::Identity();         ///< X_ac: column k the unit polarisation of λ_ac,k (orthonormal)
};
using SolidWaves = BasicSolidWaves<Real>;

/// The waves of direction d from a state's ρ, v_d, σe_d (sn), g (by columns) and its
/// acoustic decomposition (speeds lam, polarizations X by columns), as arrays of T.
template <class T>
BasicSolidWaves<T> wavesFromArrays(int d, const T& rho, const T& vn, const T sn[3], const T g[9], const T lam[3],
                                   const T X[9]) {
  BasicSolidWaves<T> w;
  w.d = d;
  w.rho = rho;
  w.invRho = 1.0 / rho;
  w.vn = vn;
  for (int c = 0; c < 3; ++c) {
    w.sn(c) = sn[c];
    w.lam(c) = lam[c];
    w.invLam(c) = 1.0 / lam[c];
  }
  for (int c = 0; c < 9; ++c) {
    w.g.data()[c] = g[c];
    w.X.data()[c] = X[c];
  }
  return w;
}

/// The cell's SolidWaves for direction d from its density, velocity, g, traction σ e_d
/// and the acoustic decomposition `modes` of 𝒜_nn, n = e_d (eq. 139). RunError naming
/// the values when ρ ≤ 0, a speed is not > 0 (𝒜_nn not positive definite: no wave
/// speed, or a shear modulus of zero) or an input is not finite; LogicError for d ∉ {0, 1, 2}.
SolidWaves makeWaves(int d, Real rho, const Vec3& v, const Mat3& g, const Vec3& sigmaEn,
                     const materials::AcousticModes& modes);

/// makeWaves from a state and its model: σ e_d from `stress`, modes from `acousticModes`.
SolidWaves makeWaves(const materials::SolidModel& model, const materials::SolidState& s, int d);

/// The 27 eigenvalues of A (eq. 134) in the column order of eq. (138): 21 × v_n, then
/// v_n − λ_ac,k, then v_n + λ_ac,k.
template <class T>
void eigenvalues(const BasicSolidWaves<T>& w, T lambda[kNumWaves]) {
  for (int j = 0; j < kNumZeroWaves; ++j) lambda[j] = w.vn;
  for (int k = 0; k < 3; ++k) {
    lambda[kWaveMinus + k] = w.vn - w.lam(k);
    lambda[kWavePlus + k] = w.vn + w.lam(k);
  }
}

/// The wave amplitudes α = L dq of a primitive increment dq: the left eigenvectors
/// L = X⁻¹ of eq. (138) in closed form (X_ac⁻¹ = X_acᵀ, no numerical inverse).
///
/// Derivation. Write dq = Σ_j α_j X_j with the columns X_j of (138); for acoustic pair k
/// let c₋,k = α_{21+k}, c₊,k = α_{24+k}, s = c₋ + c₊, t = c₋ − c₊ (3-vectors). Only the
/// acoustic columns have v and σe_n entries, so (138) rows v and σe_n give
///   dv = X_ac Λ_ac t,   d(σe_n) = ρ X_ac Λ_ac² s,
/// hence, with X_ac⁻¹ = X_acᵀ,
///   s = c₋ + c₊ = Λ_ac⁻² X_acᵀ d(σe_n)/ρ,   t = c₋ − c₊ = Λ_ac⁻¹ X_acᵀ dv,
///   c₋ = (s + t)/2,   c₊ = (s − t)/2.
/// The zero family's amplitude is its own component of dq less what the acoustic waves
/// put there; with u = X_ac s = X_ac Λ_ac⁻² X_acᵀ d(σe_n)/ρ = 𝒜_nn⁻¹ d(σe_n), rows ρ, 𝓔
/// and g e_n of (138) give
///   α_ρ = dρ + ρ n·u,   α_𝓔 = d𝓔 − (σe_n)·u/ρ,   α_{g e_n} = d(g e_n) + g u,
/// and α = dq for the other g columns, Fᵖ and κ (rows that the acoustic columns leave 0).
template <class T>
void amplitudes(const BasicSolidWaves<T>& w, const T dq[kNumPrim], T alpha[kNumWaves]) {
  // Step 1. s = Λ⁻² Xᵀ d(σe_n)/ρ and t = Λ⁻¹ Xᵀ dv (rows v, σe_n of eq. 138).
  T s[3], t[3];
  for (int k = 0; k < 3; ++k) {
    const T y = w.X(0, k) * dq[QSIG] + w.X(1, k) * dq[QSIG + 1] + w.X(2, k) * dq[QSIG + 2];
    const T z = w.X(0, k) * dq[QU] + w.X(1, k) * dq[QU + 1] + w.X(2, k) * dq[QU + 2];
    s[k] = y * w.invRho * w.invLam(k) * w.invLam(k);
    t[k] = z * w.invLam(k);
    alpha[kWaveMinus + k] = 0.5 * (s[k] + t[k]);  // c₋
    alpha[kWavePlus + k] = 0.5 * (s[k] - t[k]);   // c₊
  }
  // Step 2. u = X s = 𝒜_nn⁻¹ d(σe_n).
  T u[3];
  for (int a = 0; a < 3; ++a) u[a] = w.X(a, 0) * s[0] + w.X(a, 1) * s[1] + w.X(a, 2) * s[2];
  // Step 3. The "0" family (rows ρ, 𝓔, g e_n of eq. 138; the rest unit vectors).
  alpha[0] = dq[QRHO] + w.rho * u[w.d];
  alpha[1] = dq[QE] - (w.sn(0) * u[0] + w.sn(1) * u[1] + w.sn(2) * u[2]) * w.invRho;
  for (int c = 0; c < 18; ++c) alpha[2 + c] = dq[QG + c];
  alpha[20] = dq[QK];
  T* an = alpha + 2 + tensorEntry(0, w.d);  // α of column n of g
  for (int mu = 0; mu < 3; ++mu) an[mu] += w.g(mu, 0) * u[0] + w.g(mu, 1) * u[1] + w.g(mu, 2) * u[2];
}

/// The primitive increment dq = X α of wave amplitudes α: the right eigenvectors of
/// eq. (138) applied in closed form. With s = c₋ + c₊, t = c₋ − c₊ and u = X_ac s:
///   dρ = α_ρ − ρ n·u,  dv = X_ac Λ_ac t,  d𝓔 = α_𝓔 + (σe_n)·u/ρ,
///   d(g e_n) = α_{g e_n} − g u,  d(σe_n) = ρ X_ac Λ_ac² s,
/// and dq = α for the other g columns, Fᵖ and κ.
template <class T>
void synthesize(const BasicSolidWaves<T>& w, const T alpha[kNumWaves], T dq[kNumPrim]) {
  // Step 1. The acoustic sums s = c₋ + c₊, t = c₋ − c₊, scaled by Λ and Λ².
  T s[3], lt[3], l2s[3];
  for (int k = 0; k < 3; ++k) {
    s[k] = alpha[kWaveMinus + k] + alpha[kWavePlus + k];
    lt[k] = w.lam(k) * (alpha[kWaveMinus + k] - alpha[kWavePlus + k]);
    l2s[k] = w.rho * w.lam(k) * w.lam(k) * s[k];
  }
  // Step 2. u = X s; dv = X Λ t and d(σe_n) = ρ X Λ² s (eq. 138 rows v, σe_n).
  T u[3];
  for (int a = 0; a < 3; ++a) {
    u[a] = w.X(a, 0) * s[0] + w.X(a, 1) * s[1] + w.X(a, 2) * s[2];
    dq[QU + a] = w.X(a, 0) * lt[0] + w.X(a, 1) * lt[1] + w.X(a, 2) * lt[2];
    dq[QSIG + a] = w.X(a, 0) * l2s[0] + w.X(a, 1) * l2s[1] + w.X(a, 2) * l2s[2];
  }
  // Step 3. The "0" family plus the acoustic entries of rows ρ, 𝓔, g e_n (eq. 138).
  dq[QRHO] = alpha[0] - w.rho * u[w.d];
  dq[QE] = alpha[1] + (w.sn(0) * u[0] + w.sn(1) * u[1] + w.sn(2) * u[2]) * w.invRho;
  for (int c = 0; c < 18; ++c) dq[QG + c] = alpha[2 + c];
  dq[QK] = alpha[20];
  T* gn = dq + QG + tensorEntry(0, w.d);  // column n of g
  for (int mu = 0; mu < 3; ++mu) gn[mu] -= w.g(mu, 0) * u[0] + w.g(mu, 1) * u[1] + w.g(mu, 2) * u[2];
}

/// A dense 27x27 matrix over the primitive and wave components.
using Mat27 = Eigen::Matrix<Real, kNumPrim, kNumWaves>;

/// The right eigenvectors X of eq. (138), column j wave j, entry by entry as printed.
Mat27 rightEigenvectors(const SolidWaves& w);

/// The left eigenvectors L = X⁻¹, row j wave j, entry by entry from the closed form of
/// `amplitudes` (its comment gives the derivation).
Mat27 leftEigenvectors(const SolidWaves& w);

/// The quasi-linear matrix A of eq. (134) in the global components, with the acoustic
/// tensor `Ann` = 𝒜_nn (eq. 135, n = e_d) given separately (the model's, for a test of
/// the decomposition; SolidWaves holds only its eigen-decomposition).
Mat27 quasiLinearMatrix(const SolidWaves& w, const Mat3& Ann);

}  // namespace cesf::solid
