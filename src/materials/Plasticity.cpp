/// \file Plasticity.cpp
/// \brief The rate-independent return map of eqs. (118)–(120).
///
/// With g fixed (the total deformation is preserved), the flow rule (119a),
/// Ḟᵖ = ζ Fᵖ g N 𝓕 with N = dev σ/‖dev σ‖, gives Ḟᵉ = −ζ N Fᵉ, hence
/// d/dt ln bᵉ = −2ζN for bᵉ = Fᵉ Fᵉᵀ (σ is coaxial with bᵉ for an isotropic energy).
/// In the principal logarithmic elastic strains ē (deviatoric; the volume does not
/// change because tr N = 0) the flow is dē/dt = −ζ N̂(ē), and κ̇ = ζ sqrt(2/3) ρ₀/ρ
/// (eq. 119b). The return map is its implicit (backward-Euler, exponential-map) step
///     ē = ē_tr − Δζ N̂(ē),  f(ē, κ₀ + sqrt(2/3)(ρ₀/ρ)Δζ) = 0,  Δζ ≥ 0     (eq. 120),
/// solved by Newton's method with the analytic Jacobian to round-off (the final yield
/// residual is checked against 1e-12 relative). Fᵉ_new = exp(−ΔζN) Fᵉ_tr keeps the
/// principal axes of the trial state; Fᵖ_new = (g Fᵉ_new)⁻¹ and det Fᵖ_new = det Fᵖ_tr
/// (exp of a traceless tensor), rescaled to exactly 1. The step is exact for the
/// rate-independent model whenever the flow direction is constant along the path (in
/// particular in the small-elastic-strain limit, where N̂ ∥ ē); otherwise it is the
/// standard first-order (in the change of N̂) closest-point return. 𝓔 is unchanged:
/// plastic work is converted into 𝓔_t (eq. 121), which rises by the dissipation.

#include <fmt/format.h>

#include <cmath>

#include "materials/ElasticSolid.hpp"
#include "materials/SolidKernels.hpp"
#include "materials/StateCheck.hpp"

namespace cesf::materials {

namespace {

using Mat32 = Eigen::Matrix<Real, 3, 2>;

/// Orthonormal basis of the deviatoric plane {x : Σx = 0}.
Mat32 deviatoricBasis() {
  Mat32 U;
  U.col(0) = Vec3(1.0, -1.0, 0.0) / std::sqrt(2.0);
  U.col(1) = Vec3(1.0, 1.0, -2.0) / std::sqrt(6.0);
  return U;
}

/// Principal deviatoric stress s(ē) for the shear energy of eq. (113), with
/// d = b̄ eigenvalues − 1 = expm1(2ē): s = G dev[β d + (1−β)((1 + Σd) d − d²)].
/// Optionally its Jacobian ∂s/∂ē.
Vec3 principalDeviator(Real G, Real beta, const Vec3& ebar, Mat3* jac) {
  Vec3 d;
  for (int i = 0; i < 3; ++i) d(i) = std::expm1(2.0 * ebar(i));
  const Real sd = d.sum();
  Vec3 m;
  for (int i = 0; i < 3; ++i) m(i) = beta * d(i) + (1.0 - beta) * ((1.0 + sd) * d(i) - d(i) * d(i));
  const Vec3 s = G * (m.array() - m.mean()).matrix();
  if (jac) {
    Mat3 dm;  // ∂m_i/∂d_j
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        dm(i, j) = (1.0 - beta) * d(i) + (i == j ? beta + (1.0 - beta) * (1.0 + sd - 2.0 * d(i)) : 0.0);
    const Mat3 Pdev = Mat3::Identity() - Mat3::Constant(1.0 / 3.0);
    Vec3 dd;  // ∂d_i/∂ē_i
    for (int i = 0; i < 3; ++i) dd(i) = 2.0 * (1.0 + d(i));
    *jac = G * Pdev * dm * dd.asDiagonal();
  }
  return s;
}

}  // namespace

// eqs. (118)–(120)
PlasticReturn ElasticPlasticSolid::plasticReturn(const SolidState& trial) const {
  checkSolidState(trial, "elastic-plastic-solid");
  PlasticReturn out;
  out.state = trial;

  const Mat3 FeTr = elasticDeformation(trial.g, trial.Fp);
  const Real J = FeTr.determinant();  // ρ₀/ρ̃
  const Real x = std::cbrt(J);
  Real G, dGdx;
  kernels::shearModulus(p_, x, G, dGdx);
  if (!(G > 0.0))
    throwInvalidState("elastic-plastic-solid", fmt::format("shear modulus G = {:.17g} <= 0 at this density", G),
                      describe(trial));

  // Principal axes and deviatoric log strains of b̄ = bᵉ/x² (decomposing B = b̄ − I keeps
  // the small strains accurate).
  Mat3 B = FeTr * FeTr.transpose() / (x * x);
  B.diagonal().array() -= 1.0;
  const Eigen::SelfAdjointEigenSolver<Mat3> es(B);
  const Mat3& axes = es.eigenvectors();
  Vec3 eTr;
  for (int i = 0; i < 3; ++i) eTr(i) = 0.5 * std::log1p(es.eigenvalues()(i));
  eTr.array() -= eTr.mean();

  const Real beta = p_.beta;
  const Real sq32 = std::sqrt(1.5);
  const Vec3 sTr = principalDeviator(G, beta, eTr, nullptr);
  out.fTrial = sq32 * sTr.norm() - flowStress(trial.kappa);  // eq. (118)
  if (out.fTrial <= 0.0) return out;                          // elastic: untouched

  const Real c = std::sqrt(2.0 / 3.0) * J;  // dκ/dζ (eq. 119b), ρ₀/ρ = J
  const Mat32 U = deviatoricBasis();
  const Eigen::Matrix<Real, 2, 1> aTr = U.transpose() * eTr;

  auto hardeningSlope = [&](Real kappa) { return p_.theta0 * p_.theta1 * std::exp(-p_.theta1 * kappa); };

  // Initial guess: the radial return, ē = λ ē_tr with f(λ ē_tr, κ₀ + c(1 − λ)|ē_tr|) = 0,
  // solved by bracketed Newton in λ ∈ (0, 1) (f < 0 at λ = 0, f > 0 at λ = 1). It is the
  // exact answer in the small-strain limit, where N̂ ∥ ē.
  const Real eNorm = eTr.norm();
  Real lam = 1.0, lamLo = 0.0, lamHi = 1.0;
  for (int k = 0; k < 60; ++k) {
    Mat3 dsde;
    const Vec3 s = principalDeviator(G, beta, lam * eTr, &dsde);
    const Real ns = s.norm();
    const Real kap = trial.kappa + c * (1.0 - lam) * eNorm;
    const Real g = sq32 * ns - flowStress(kap);
    if (g > 0.0) lamHi = lam; else lamLo = lam;
    const Real dg = sq32 * (s / ns).dot(dsde * eTr) + c * eNorm * hardeningSlope(kap);
    Real next = lam - g / dg;
    if (!(next > lamLo && next < lamHi)) next = 0.5 * (lamLo + lamHi);
    if (std::abs(next - lam) <= 1e-15) { lam = next; break; }
    lam = next;
  }
  Real dz = (1.0 - lam) * eNorm;
  Eigen::Matrix<Real, 2, 1> a = lam * aTr;

  const Real scaleA = std::max(aTr.norm(), 1e-300);
  const Real Y0 = flowStress(trial.kappa);
  // Residual (rA, f) of the implicit step and its Jacobian with respect to (a, Δζ).
  auto residual = [&](const Eigen::Matrix<Real, 2, 1>& aa, Real zz, Vec3& r, Eigen::Matrix<Real, 3, 3>* Jm) {
    Mat3 dsde;
    const Vec3 s = principalDeviator(G, beta, U * aa, Jm ? &dsde : nullptr);
    const Real ns = s.norm();
    const Vec3 N = s / ns;
    const Real kappa = trial.kappa + c * zz;
    const Eigen::Matrix<Real, 2, 1> rA = aa - aTr + zz * (U.transpose() * N);
    r << rA(0), rA(1), sq32 * ns - flowStress(kappa);
    if (Jm) {
      const Mat3 dNde = (Mat3::Identity() - N * N.transpose()) * dsde / ns;
      Jm->block<2, 2>(0, 0) = Eigen::Matrix<Real, 2, 2>::Identity() + zz * (U.transpose() * dNde * U);
      Jm->block<2, 1>(0, 2) = U.transpose() * N;
      Jm->block<1, 2>(2, 0) = sq32 * (N.transpose() * dsde * U);
      (*Jm)(2, 2) = -c * hardeningSlope(kappa);
    }
  };
  // Merit function for the line search: residuals scaled to O(1).
  auto merit = [&](const Vec3& r) {
    return (r.head<2>() / scaleA).squaredNorm() + (r(2) / Y0) * (r(2) / Y0);
  };

  Vec3 r;
  Eigen::Matrix<Real, 3, 3> Jm;
  int it = 0;
  const int maxIt = 60;
  for (; it < maxIt; ++it) {
    residual(a, dz, r, &Jm);
    if (std::abs(r(2)) <= 1e-15 * flowStress(trial.kappa + c * dz) && r.head<2>().norm() <= 1e-16 * scaleA)
      break;  // exact to round-off
    Vec3 delta = Jm.partialPivLu().solve(-r);
    // Keep Δζ ≥ 0 (Kuhn–Tucker, eq. 120): never step past half-way to zero.
    if (dz + delta(2) < 0.5 * dz) delta *= 0.5 * dz / std::max(-delta(2), 1e-300);
    // Backtracking: accept the full Newton step whenever it reduces the merit function
    // (always, near the solution, so the convergence stays quadratic).
    const Real m0 = merit(r);
    Real t = 1.0;
    Vec3 rt;
    for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
      residual(a + t * delta.head<2>(), dz + t * delta(2), rt, nullptr);
      if (merit(rt) < m0 || m0 < 1e-28) break;
    }
    a += t * delta.head<2>();
    dz += t * delta(2);
    // Quadratic convergence: a full step at the 1e-14 level leaves a round-off residual.
    if (t == 1.0 && std::abs(delta(2)) <= 1e-14 * dz && delta.head<2>().norm() <= 1e-14 * scaleA) {
      r = rt;
      ++it;
      break;
    }
  }
  const Real fRes = r(2);
  const Real Yend = flowStress(trial.kappa + c * dz);
  if (!(std::abs(fRes) <= 1e-12 * Yend))
    throwInvalidState("elastic-plastic-solid",
                      fmt::format("plastic return did not converge (f = {:.3e} after {} iterations)", fRes, it),
                      describe(trial));

  // Fᵉ_new = exp(−Δζ N) Fᵉ_tr in the trial principal axes: stretch ratios exp(ē − ē_tr).
  const Vec3 e = U * a;
  Vec3 ratio;
  for (int i = 0; i < 3; ++i) ratio(i) = std::exp(e(i) - eTr(i));
  const Mat3 Mexp = axes * ratio.asDiagonal() * axes.transpose();
  const Mat3 FeNew = Mexp * FeTr;
  Mat3 FpNew = (trial.g * FeNew).inverse();           // 𝓕 = Fᵉ Fᵖ (eq. 98) with 𝓕 = g⁻¹
  FpNew /= std::cbrt(FpNew.determinant());            // det Fᵖ = 1 (isochoric plastic flow)
  out.state.Fp = FpNew;
  out.state.kappa = trial.kappa + c * dz;             // eq. (119b)
  out.plastic = true;
  out.dZeta = dz;
  out.iterations = it;
  return out;
}

}  // namespace cesf::materials
