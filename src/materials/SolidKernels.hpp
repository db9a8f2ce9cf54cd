#pragma once
/// \file SolidKernels.hpp
/// \brief The energy terms and the closed-form stress of the isotropic solid as
/// templates on the scalar type, so that the same code runs in double precision, with
/// dual numbers (the exact derivative for the acoustic tensor, eq. 135) and with complex
/// numbers (the complex-step check of the dual derivative in the tests).
/// Internal to src/materials: other modules call ElasticPlasticSolid.
///
/// Notation: Fᵉ = (Fᵖ g)⁻¹ (eqs. 98, 100), J = det Fᵉ = ρ₀/ρ̃, x = J^(1/3) = (ρ₀/ρ)^(1/3),
/// b = Fᵉ Fᵉᵀ (same invariants as Cᵉ = Fᵉᵀ Fᵉ, eq. 108), b̄ = b/x², Ī₁ = tr b̄ = I₁ I₃^(−1/3),
/// Ī₂ = ½(Ī₁² − tr b̄²) = I₂ I₃^(−2/3).

#include <Eigen/Dense>

#include <cmath>
#include <complex>

#include "materials/Dual.hpp"
#include "materials/ElementaryFunctions.hpp"
#include "materials/Lanes.hpp"
#include "materials/SolidParams.hpp"

namespace cesf::materials {

/// Complex cube root and exp (principal branch; the argument is near the positive real
/// axis), for the complex-step check; a double, lanes and dual numbers take those of
/// ElementaryFunctions.hpp.
inline std::complex<double> cbrtT(const std::complex<double>& z) { return std::pow(z, 1.0 / 3.0); }
inline std::complex<double> expT(const std::complex<double>& z) { return std::exp(z); }

}  // namespace cesf::materials

namespace cesf::materials::kernels {

/// r_K of eq. (110) at x = (ρ₀/ρ)^(1/3).
template <class T>
T rK(const SolidParams& p, const T& x) {
  return 1.5 * (p.K0Sprime - 1.0) * (x - 1.0);  // eq. (110)
}

/// 𝓔_h (eq. 109), shifted by +4K₀S/(ρ₀(K'₀S−1)²) so that 𝓔_h(ρ₀) = 0 (docs/materials.md).
template <class T>
T hydroEnergy(const SolidParams& p, const T& x, const T& expMinusR) {
  const T r = rK(p, x);
  const double k = p.K0Sprime - 1.0;
  return (4.0 * p.K0S / (p.rho0 * k * k)) * (1.0 - (1.0 + r) * expMinusR);  // eq. (109) + offset
}

/// P_h = ρ² d𝓔_h/dρ = 3 K₀S (1 − x)/x² exp(−r_K) (derivative of eq. 109 with eq. 110).
template <class T>
T hydroPressure(const SolidParams& p, const T& x, const T& expMinusR) {
  return 3.0 * p.K0S * (1.0 - x) / (x * x) * expMinusR;
}

/// G(ρ) of eqs. (114)–(115) at x = (ρ₀/ρ)^(1/3), and dG/dx. Uses the identity
/// (4/3) r_G (K₀S G'₀/G₀ − 1)⁻¹ = 2(x − 1), which also removes the apparent
/// singularity of eq. (114) at K₀S G'₀ = G₀.
template <class T>
void shearModulus(const SolidParams& p, const T& x, T& G, T& dGdx) {
  const double m = p.K0S * p.G0prime / p.G0 - 1.0;
  const double rp = 1.5 * m;         // dr_G/dx
  const T r = rp * (x - 1.0);        // eq. (115)
  const T ex = expT(-r);
  const T ix = 1.0 / x;
  const T h = (1.0 - r) * ix - 2.0 * (x - 1.0) * ix * ix;  // eq. (114) bracket, with ρ/ρ₀ = x⁻³
  const T hp = -rp * ix - (1.0 - r) * ix * ix - 2.0 * ix * ix + 4.0 * (x - 1.0) * ix * ix * ix;
  G = p.G0 * h * ex;                 // eq. (114)
  dGdx = p.G0 * (hp - rp * h) * ex;
}

/// γ(ρ) = γ₀ (ρ₀/ρ)^q = γ₀ J^q (eq. 112) at J = ρ₀/ρ: for q = 1 (copper) the product
/// γ₀ J, exact and without the power (a pow of x = J^(1/3) was ≈ 3 % of a 3D solid step).
template <class T>
T gruneisen(const SolidParams& p, const T& J) {
  using std::pow;
  if (p.q == 1.0) return p.gamma0 * J;  // eq. (112), q = 1
  return p.gamma0 * pow(J, p.q);        // eq. (112)
}

/// The volume factor of eq. (111): exp[(γ₀ − γ)/q].
template <class T>
T thermalFactor(const SolidParams& p, const T& gamma) {
  return expT((p.gamma0 - gamma) / p.q);
}

// The 3 × 3 products, trace and inverse the kernels need, written out: the same operations
// in the same order for every scalar type (Eigen's own for double may group the sums of a
// product or a trace differently from those for a scalar type it has no packets of), so
// that a SIMD lane computes what the double kernel computes for its state (Lanes.hpp).

/// a b, each entry Σ_k a_ik b_kj summed in k's order.
template <class T>
Eigen::Matrix<T, 3, 3> product(const Eigen::Matrix<T, 3, 3>& a, const Eigen::Matrix<T, 3, 3>& b) {
  Eigen::Matrix<T, 3, 3> c;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) c(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return c;
}

/// a aᵀ, each entry Σ_k a_ik a_jk summed in k's order.
template <class T>
Eigen::Matrix<T, 3, 3> productTransposed(const Eigen::Matrix<T, 3, 3>& a) {
  Eigen::Matrix<T, 3, 3> c;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) c(i, j) = a(i, 0) * a(j, 0) + a(i, 1) * a(j, 1) + a(i, 2) * a(j, 2);
  return c;
}

/// tr a.
template <class T>
T trace(const Eigen::Matrix<T, 3, 3>& a) {
  return a(0, 0) + a(1, 1) + a(2, 2);
}

/// a⁻¹ by cofactors: a⁻¹ = cof(a)ᵀ / det a, det a by the first row's cofactors.
template <class T>
Eigen::Matrix<T, 3, 3> inverse(const Eigen::Matrix<T, 3, 3>& a) {
  Eigen::Matrix<T, 3, 3> c;  // c(j, i) = the cofactor of a_ij
  c(0, 0) = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  c(1, 0) = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
  c(2, 0) = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
  c(0, 1) = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2);
  c(1, 1) = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0);
  c(2, 1) = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
  c(0, 2) = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
  c(1, 2) = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2);
  c(2, 2) = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  const T invDet = 1.0 / (a(0, 0) * c(0, 0) + a(0, 1) * c(1, 0) + a(0, 2) * c(2, 0));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) c(i, j) = c(i, j) * invDet;
  return c;
}

/// Fᵉ = (Fᵖ g)⁻¹ (eqs. 98, 100).
template <class T>
Eigen::Matrix<T, 3, 3> elasticDeformation(const Eigen::Matrix<T, 3, 3>& g, const Eigen::Matrix<T, 3, 3>& Fp) {
  return inverse(product(Fp, g));
}

/// Everything the stress needs, computed once from Fᵉ.
template <class T>
struct ElasticEval {
  using M3 = Eigen::Matrix<T, 3, 3>;
  T J;          ///< det Fᵉ = ρ₀/ρ̃
  T rho;        ///< ρ̃ = ρ₀/J (eq. 96a)
  T x;          ///< J^(1/3)
  T Eh;         ///< 𝓔_h (eq. 109, offset convention)
  T Ph;         ///< hydrostatic pressure
  T gamma;      ///< γ (eq. 112); the volume factor exp[(γ₀ − γ)/q] of eq. (111) is
                ///< thermalFactor(p, gamma), computed by the callers that need it (the
                ///< stress at given energy does not)
  T G;          ///< G (eq. 114)
  T W;          ///< β Ī₁ + (1−β) Ī₂ − 3 (eq. 113 bracket)
  T Es;         ///< 𝓔_s (eq. 113)
  M3 sigmaS;    ///< shear stress part (deviatoric part plus the isotropic ½(G − ρG_ρ)W)
};

/// Evaluates the elastic (hydrostatic + shear) response at Fᵉ.
template <class T>
ElasticEval<T> evaluateElastic(const SolidParams& p, const Eigen::Matrix<T, 3, 3>& Fe) {
  using M3 = Eigen::Matrix<T, 3, 3>;
  ElasticEval<T> ev;
  ev.J = Fe.determinant();
  ev.rho = p.rho0 / ev.J;                         // eq. (96a), (108c)
  ev.x = cbrtT(ev.J);
  const T expMinusR = expT(-rK(p, ev.x));
  ev.Eh = hydroEnergy(p, ev.x, expMinusR);
  ev.Ph = hydroPressure(p, ev.x, expMinusR);
  ev.gamma = gruneisen(p, ev.J);
  T dGdx;
  shearModulus(p, ev.x, ev.G, dGdx);
  const T rhoGrho = -(ev.x / 3.0) * dGdx;         // ρ dG/dρ, since dx/dρ = −x/(3ρ)
  // B = b̄ − I is small near the hydrostat; writing the shear terms in B avoids the
  // cancellation of O(G) terms in the deviator (relative accuracy ~1e-14 instead of ~1e-12).
  // b̄ = b/x² as b times 1/x² (one division instead of nine: the divisions were most of
  // this function's time in lanes).
  const T ix2 = 1.0 / (ev.x * ev.x);
  M3 B = productTransposed(Fe);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) B(i, j) = B(i, j) * ix2;
  for (int c = 0; c < 3; ++c) B(c, c) = B(c, c) - 1.0;
  const M3 B2 = product(B, B);
  const T trB = trace(B);
  const T trB2 = trace(B2);
  const double beta = p.beta;
  // Ī₁ = 3 + tr B (eq. 108a · I₃^(−1/3)); Ī₂ = 3 + 2 tr B + ½((tr B)² − tr B²) (eq. 108b · I₃^(−2/3)).
  ev.W = beta * trB + (1.0 - beta) * (2.0 * trB + 0.5 * (trB * trB - trB2));  // βĪ₁ + (1−β)Ī₂ − 3
  ev.Es = ev.G / (2.0 * ev.rho) * ev.W;                                       // eq. (113)
  // σ_s = 2ρ Fᵉ ∂𝓔_s/∂Cᵉ Fᵉᵀ (eq. 101 for an isotropic 𝓔(I₁, I₂, I₃)):
  //     = G dev[β b̄ + (1−β)(Ī₁ b̄ − b̄²)] + ½(G − ρ dG/dρ) W I,
  // and β b̄ + (1−β)(Ī₁ b̄ − b̄²) = M + (isotropic), M = β B + (1−β)((1 + tr B) B − B²).
  M3 M;
  const T onePlusTrB = 1.0 + trB;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) M(i, j) = beta * B(i, j) + (1.0 - beta) * (onePlusTrB * B(i, j) - B2(i, j));
  const T trM3 = trace(M) * (1.0 / 3.0);
  const T iso = 0.5 * (ev.G - rhoGrho) * ev.W;
  for (int c = 0; c < 3; ++c) M(c, c) = M(c, c) - trM3;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) ev.sigmaS(i, j) = ev.G * M(i, j);
  for (int c = 0; c < 3; ++c) ev.sigmaS(c, c) = ev.sigmaS(c, c) + iso;
  return ev;
}

/// True when x is 0 (for lanes: in every lane); never for dual numbers, whose derivative
/// parts the shortcut below would not keep.
inline bool allZero(double x) { return x == 0.0; }
template <class Abi>
bool allZero(const stdx::simd<double, Abi>& x) {
  return stdx::all_of(x == 0.0);
}
template <class T>
bool allZero(const T&) {
  return false;
}

/// 𝓔_w (eq. 116). A state that never yielded (κ = 0: most of a solid, most of the time)
/// has 𝓔_w = 0, which the formula gives exactly (exp(0) = 1 exactly; tested): the
/// exponential is skipped then.
template <class T>
T workHardeningEnergy(const SolidParams& p, const T& kappa) {
  if (allZero(kappa)) return T(0.0);
  return p.theta0 / p.rho0 * (kappa + (expT(-p.theta1 * kappa) - 1.0) / p.theta1);  // eq. (116)
}

/// 𝓔_t = 𝓔 − 𝓔_h − 𝓔_s − 𝓔_w (eq. 121) of the state of energy e and hardening κ whose
/// elastic response is ev.
template <class T>
T thermalPart(const SolidParams& p, const ElasticEval<T>& ev, const T& e, const T& kappa) {
  return e - ev.Eh - ev.Es - workHardeningEnergy(p, kappa);  // eq. (121)
}

/// Eq. (101) in closed form from the elastic response ev and the thermal energy Et (eq.
/// 121): the shear part less the hydrostatic and the Mie–Grüneisen thermal pressure.
template <class T>
Eigen::Matrix<T, 3, 3> stressFrom(const ElasticEval<T>& ev, const T& Et) {
  Eigen::Matrix<T, 3, 3> sigma = ev.sigmaS;
  const T P = ev.Ph + ev.rho * ev.gamma * Et;
  for (int c = 0; c < 3; ++c) sigma(c, c) = sigma(c, c) - P;
  return sigma;
}

/// Cauchy stress at fixed entropy: the thermal energy is 𝓔_t = A · exp[(γ₀ − γ)/q] with
/// the entropy amplitude A = C_V T₀ (exp[(S − S₀)/C_V] − 1) held fixed (eq. 111), so the
/// thermal pressure is ρ γ 𝓔_t (Mie–Grüneisen).
template <class T, class Amplitude>
Eigen::Matrix<T, 3, 3> stressAtEntropy(const SolidParams& p, const Eigen::Matrix<T, 3, 3>& Fe, const Amplitude& A) {
  const ElasticEval<T> ev = evaluateElastic(p, Fe);
  const T Pt = ev.rho * ev.gamma * (A * thermalFactor(p, ev.gamma));  // −2ρ I₃ ∂𝓔_t/∂I₃ = ρ γ 𝓔_t (eqs. 111, 112)
  Eigen::Matrix<T, 3, 3> s = ev.sigmaS;
  const T P = ev.Ph + Pt;
  for (int c = 0; c < 3; ++c) s(c, c) = s(c, c) - P;
  return s;
}

}  // namespace cesf::materials::kernels
