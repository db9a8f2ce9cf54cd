/// \file AcousticTensor.cpp
/// \brief Acoustic tensor (eq. 135) by forward (dual-number) differentiation of the
/// closed-form stress (and by the complex step, for the tests), its eigen-decomposition
/// (eq. 139), and the bulk modulus (eqs. 155–156).

#include "materials/AcousticTensor.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <complex>

#include "materials/ElasticSolid.hpp"
#include "materials/ElasticResponse.hpp"
#include "materials/SolidKernels.hpp"
#include "materials/StateCheck.hpp"

namespace cesf::materials {

namespace {

using Cplx = std::complex<double>;
using CMat3 = Eigen::Matrix<Cplx, 3, 3>;

/// Complex step. Any h ≪ 1 works (no cancellation); the truncation error is
/// O(h² |σ'''|/6) relative to σ', i.e. ≈ 1e-60 here, far below round-off.
constexpr double kComplexStep = 1e-30;

/// Dσ[dFe] = d/dε σ(Fᵉ + ε dFe) at fixed entropy amplitude A by the complex step (the
/// reference the dual-number derivative is tested against).
Mat3 stressDerivativeComplex(const SolidParams& p, const Mat3& Fe, const Mat3& dFe, double A) {
  const CMat3 Fc = Fe.cast<Cplx>() + Cplx(0.0, kComplexStep) * dFe.cast<Cplx>();
  const CMat3 sc = kernels::stressAtEntropy(p, Fc, A);
  return sc.imag() / kComplexStep;
}

/// Dσ[dFe_k] for N directions dFe_k at once by dual numbers (exact forward derivatives;
/// the value part of the stress is computed once for all of them). S: double, or SIMD
/// lanes of doubles (one state a lane, the same operations).
template <int N, class S>
std::array<Eigen::Matrix<S, 3, 3>, N> stressDerivatives(const SolidParams& p, const Eigen::Matrix<S, 3, 3>& Fe,
                                                        const std::array<Eigen::Matrix<S, 3, 3>, N>& dFe, const S& A) {
  Eigen::Matrix<DualN<N, S>, 3, 3> Fd;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      Fd(i, j) = DualN<N, S>(Fe(i, j));
      for (int k = 0; k < N; ++k) Fd(i, j).d[k] = dFe[k](i, j);
    }
  const Eigen::Matrix<DualN<N, S>, 3, 3> sd = kernels::stressAtEntropy(p, Fd, A);
  std::array<Eigen::Matrix<S, 3, 3>, N> out;
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) out[k](i, j) = sd(i, j).d[k];
  return out;
}

Vec3 unitDirection(const Vec3& n) {
  const Real len = n.norm();
  if (!(std::isfinite(len) && len > 0.0))
    throw RunError(fmt::format("acoustic tensor: direction n = {} must be a finite non-zero vector", formatVec3(n)));
  return n / len;
}

/// Voigt pairs (a, μ) of eq. (156): xx, yy, zz, yz ↔ (z, y), xz ↔ (z, x), xy ↔ (y, x).
constexpr int kVoigtA[6] = {0, 1, 2, 2, 2, 1};
constexpr int kVoigtMu[6] = {0, 1, 2, 1, 0, 0};

/// λ = √(l/ρ) of an eigenvalue l = ρλ² of 𝒜_nn (eq. 139); RunError when l < 0 (no real
/// wave speed: loss of hyperbolicity) or not finite.
Real acousticSpeed(Real l, Real rho, const Mat3& A) {
  if (!(l >= 0.0) || !std::isfinite(l))
    throw RunError(fmt::format("acoustic tensor has eigenvalue {:.17g} < 0 (no real wave speed): A = {}", l,
                               formatMat3(A)));
  return std::sqrt(l / rho);
}

/// The eigenvalues (descending) and, with V, the unit eigenvectors (columns of V) of the
/// symmetric matrix a, by cyclic Jacobi rotations (Golub & Van Loan, Matrix Computations,
/// 4th ed., §8.5.2, the symmetric Schur decomposition of each 2 × 2 pair): sweeps over the
/// pairs (0, 1), (0, 2), (1, 2) until the off-diagonal entries sum to at most 2⁻⁶⁰ of the
/// diagonal's (convergence is quadratic: 3 to 5 sweeps for a full matrix, 0 for a diagonal
/// one). V is a product of rotations, so its columns are orthonormal to round-off also
/// where two eigenvalues coincide (the shear pair of an undeformed solid), which the
/// closed-form solvers of a cubic lose. T is Real or SIMD lanes: every decision is a
/// mask of the lane's own entries, so each lane computes what the Real version does.
/// (The eigenvectors' signs and, for equal eigenvalues, their basis are the rotations'.)
template <class T>
void symmetricEigen(Eigen::Matrix<T, 3, 3> a, T lam[3], Eigen::Matrix<T, 3, 3>* V) {
  using std::abs;
  using std::sqrt;
  if (V) *V = Eigen::Matrix<T, 3, 3>::Identity();
  constexpr int kMaxSweeps = 12;
  constexpr int kPairs[3][3] = {{0, 1, 2}, {0, 2, 1}, {1, 2, 0}};  // p, q and the third index r
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    const T off = abs(a(0, 1)) + abs(a(0, 2)) + abs(a(1, 2));
    const auto active = off > 0x1p-60 * (abs(a(0, 0)) + abs(a(1, 1)) + abs(a(2, 2)));
    if (!anyOf(active)) break;
    for (const auto& pr : kPairs) {
      const int p = pr[0], q = pr[1], r = pr[2];
      const T apq = a(p, q);
      const auto rotate = active && apq != 0.0;
      // The rotation that zeroes a_pq: t = tan θ the smaller root of t² + 2τt − 1 = 0.
      const T tau = (a(q, q) - a(p, p)) / (2.0 * apq);
      const T t = select(tau >= 0.0, T(1.0), T(-1.0)) / (abs(tau) + sqrt(1.0 + tau * tau));
      const T c = 1.0 / sqrt(1.0 + t * t), s = t * c;
      const T app = a(p, p) - t * apq, aqq = a(q, q) + t * apq;
      const T arp = c * a(r, p) - s * a(r, q), arq = s * a(r, p) + c * a(r, q);
      a(p, p) = select(rotate, app, a(p, p));
      a(q, q) = select(rotate, aqq, a(q, q));
      a(p, q) = a(q, p) = select(rotate, T(0.0), apq);
      a(r, p) = a(p, r) = select(rotate, arp, a(r, p));
      a(r, q) = a(q, r) = select(rotate, arq, a(r, q));
      if (V)
        for (int i = 0; i < 3; ++i) {
          const T vp = (*V)(i, p), vq = (*V)(i, q);
          (*V)(i, p) = select(rotate, c * vp - s * vq, vp);
          (*V)(i, q) = select(rotate, s * vp + c * vq, vq);
        }
    }
  }
  for (int k = 0; k < 3; ++k) lam[k] = a(k, k);
  // Descending, the vectors with their values (three compare-and-swaps).
  constexpr int kSwaps[3][2] = {{0, 1}, {1, 2}, {0, 1}};
  for (const auto& sw : kSwaps) {
    const int i = sw[0], j = sw[1];
    const auto swap = lam[j] > lam[i];
    const T li = lam[i];
    lam[i] = select(swap, lam[j], li);
    lam[j] = select(swap, li, lam[j]);
    if (V)
      for (int m = 0; m < 3; ++m) {
        const T vi = (*V)(m, i);
        (*V)(m, i) = select(swap, (*V)(m, j), vi);
        (*V)(m, j) = select(swap, vi, (*V)(m, j));
      }
  }
}

/// (𝒜 + 𝒜ᵀ)/2.
template <class T>
Eigen::Matrix<T, 3, 3> symmetricPart(const Eigen::Matrix<T, 3, 3>& A) {
  Eigen::Matrix<T, 3, 3> S;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) S(i, j) = 0.5 * (A(i, j) + A(j, i));
  return S;
}
}  // namespace

AcousticModes acousticModesFromTensor(const Mat3& Ann, Real rho) {
  AcousticModes m;
  m.A = symmetricPart(Ann);
  Real lam[3];
  symmetricEigen(m.A, lam, &m.vectors);  // descending: ρλ² (eq. 139)
  for (int k = 0; k < 3; ++k) m.speeds(k) = acousticSpeed(lam[k], rho, m.A);
  return m;
}

AcousticModesLanes acousticModesFromTensor(const Mat3Lanes& Ann, const RealLanes& rho, LaneMask& ok) {
  AcousticModesLanes m;
  m.A = symmetricPart(Ann);
  RealLanes lam[3];
  symmetricEigen(m.A, lam, &m.vectors);
  ok = LaneMask(true);
  for (int k = 0; k < 3; ++k) {
    ok = ok && lam[k] >= 0.0 && stdx::isfinite(lam[k]);  // acousticSpeed's test
    m.speeds(k) = stdx::sqrt(lam[k] / rho);
  }
  return m;
}

Vec3Lanes acousticSpeedsFromTensor(const Mat3Lanes& Ann, const RealLanes& rho, LaneMask& ok) {
  const Mat3Lanes A = symmetricPart(Ann);
  RealLanes lam[3];
  symmetricEigen<RealLanes>(A, lam, nullptr);
  Vec3Lanes speeds;
  ok = LaneMask(true);
  for (int k = 0; k < 3; ++k) {
    ok = ok && lam[k] >= 0.0 && stdx::isfinite(lam[k]);  // acousticSpeed's test
    speeds(k) = stdx::sqrt(lam[k] / rho);
  }
  return speeds;
}

// eq. (139), eigenvalues only: the rotations are those of the full decomposition (the
// eigenvectors are accumulated beside them, never fed back), so the speeds are
// acousticModesFromTensor's bit for bit (tested) at a fraction of its cost.
Vec3 acousticSpeedsFromTensor(const Mat3& Ann, Real rho) {
  const Mat3 A = symmetricPart(Ann);
  Real lam[3];
  symmetricEigen<Real>(A, lam, nullptr);
  Vec3 speeds;
  for (int k = 0; k < 3; ++k) speeds(k) = acousticSpeed(lam[k], rho, A);
  return speeds;
}

Mat6 elasticConstants(const AcousticTensorField& A) {
  Mat6 c;
  for (int I = 0; I < 6; ++I)
    for (int J = 0; J < 6; ++J) c(I, J) = A.A[kVoigtMu[I]][kVoigtMu[J]](kVoigtA[I], kVoigtA[J]);  // eq. (156)
  return c;
}

// eq. (155), read as the reciprocal of the volumetric compliance.
Real bulkModulusFromElasticConstants(const Mat6& ce) {
  const Mat6 s = ce.partialPivLu().inverse();
  const Real compliance = s(0, 0) + s(1, 1) + s(2, 2) + 2.0 * (s(0, 1) + s(1, 2) + s(2, 0));
  return 1.0 / compliance;
}

namespace {
// eq. (135): 𝒜_nn w = Dσ[w nᵀ Fᵉ] n for unit n, the derivative at fixed entropy
// amplitude A, Fᵖ and κ, by dual numbers (S: double or lanes; the products written out,
// the same operations for both).
template <class S>
Eigen::Matrix<S, 3, 3> acousticTensorAt(const SolidParams& p, const Eigen::Matrix<S, 3, 3>& Fe, const S& A,
                                        const Vec3& n) {
  S nT[3];  // nᵀ Fᵉ
  for (int j = 0; j < 3; ++j) nT[j] = n(0) * Fe(0, j) + n(1) * Fe(1, j) + n(2) * Fe(2, j);
  std::array<Eigen::Matrix<S, 3, 3>, 3> dFe;  // w nᵀ Fᵉ with w = e_k
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) dFe[k](i, j) = (i == k ? 1.0 : 0.0) * nT[j];
  const std::array<Eigen::Matrix<S, 3, 3>, 3> D = stressDerivatives<3>(p, Fe, dFe, A);
  Eigen::Matrix<S, 3, 3> Ann;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) Ann(i, k) = D[k](i, 0) * n(0) + D[k](i, 1) * n(1) + D[k](i, 2) * n(2);
  return Ann;
}

}  // namespace

Mat3 ElasticPlasticSolid::acousticTensor(const SolidState& s, const Vec3& nIn) const {
  const Vec3 n = unitDirection(nIn);
  Mat3 Fe;
  const Real A = entropyAmplitude(s, Fe);
  return acousticTensorAt(p_, Fe, A, n);
}

Mat3 ElasticPlasticSolid::acousticTensorComplexStep(const SolidState& s, const Vec3& nIn) const {
  const Vec3 n = unitDirection(nIn);
  Mat3 Fe;
  const Real A = entropyAmplitude(s, Fe);
  const Eigen::Matrix<Real, 1, 3> nT = n.transpose() * Fe;
  Mat3 Ann;
  for (int k = 0; k < 3; ++k) Ann.col(k) = stressDerivativeComplex(p_, Fe, Vec3::Unit(k) * nT, A) * n;
  return Ann;
}

// eq. (139)
AcousticModes ElasticPlasticSolid::acousticModes(const SolidState& s, const Vec3& n) const {
  const Mat3 Ann = acousticTensor(s, n);
  const Real rho = p_.rho0 * s.g.determinant() * s.Fp.determinant();  // ρ̃ = ρ₀ det(Fᵖ g) (eq. 96a)
  return acousticModesFromTensor(Ann, rho);
}

// eq. (139) with the response evaluated once (ElasticResponse).
AcousticModes ElasticResponse::acousticModes(const Vec3& n) const {
  return acousticModesFromTensor(acousticTensorAt(p_, Fe_, A_, unitDirection(n)), rho_);
}

// The tensor of ElasticResponse::acousticModes of each lane.
Mat3Lanes ElasticResponseLanes::acousticTensor(const Vec3& n) const {
  return acousticTensorAt(p_, Fe_, A_, unitDirection(n));
}

// The speeds of eq. (139) alone.
Vec3 ElasticResponse::acousticSpeeds(const Vec3& n) const {
  return acousticSpeedsFromTensor(acousticTensorAt(p_, Fe_, A_, unitDirection(n)), rho_);
}

// eq. (135) for every pair (μ, β): (𝒜_μβ)_ak = Dσ[e_k e_βᵀ Fᵉ]_aμ.
AcousticTensorField ElasticPlasticSolid::acousticTensorField(const SolidState& s) const {
  Mat3 Fe;
  const Real A = entropyAmplitude(s, Fe);
  std::array<Mat3, 9> dFe;
  for (int beta = 0; beta < 3; ++beta)
    for (int k = 0; k < 3; ++k) dFe[3 * beta + k] = Vec3::Unit(k) * Fe.row(beta);
  const std::array<Mat3, 9> D = stressDerivatives<9>(p_, Fe, dFe, A);
  AcousticTensorField out;
  for (int beta = 0; beta < 3; ++beta)
    for (int k = 0; k < 3; ++k)
      for (int mu = 0; mu < 3; ++mu)
        for (int a = 0; a < 3; ++a) out.A[mu][beta](a, k) = D[3 * beta + k](a, mu);
  return out;
}

// eq. (156)
Mat6 ElasticPlasticSolid::elasticConstants(const SolidState& s) const {
  return materials::elasticConstants(acousticTensorField(s));
}

// eqs. (155)–(156)
Real ElasticPlasticSolid::bulkModulus(const SolidState& s) const {
  return bulkModulusFromElasticConstants(elasticConstants(s));
}

}  // namespace cesf::materials
