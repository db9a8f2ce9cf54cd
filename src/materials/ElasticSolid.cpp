/// \file ElasticSolid.cpp
/// \brief Energy terms, stress and temperature of the isotropic solid (eqs. 101, 107–122).

#include "materials/ElasticSolid.hpp"
#include "materials/ElasticResponse.hpp"

#include <fmt/format.h>

#include <cmath>

#include "materials/SolidKernels.hpp"
#include "materials/StateCheck.hpp"

namespace cesf::materials {

namespace {
const char* const kModel = "elastic-plastic-solid";

void checkDensity(Real rho) {
  if (!(std::isfinite(rho) && rho > 0.0))
    throwInvalidState(kModel, "density must be finite and > 0", fmt::format("rho = {:.17g}", rho));
}

/// 𝓔_t = 𝓔 − 𝓔_h − 𝓔_s − 𝓔_w of state s (eq. 121), from its elastic response ev.
Real thermalPart(const SolidParams& p, const kernels::ElasticEval<Real>& ev, const SolidState& s) {
  return kernels::thermalPart(p, ev, s.e, s.kappa);  // eq. (121)
}
}  // namespace

void SolidParams::validate() const {
  requirePositiveParameter(kModel, "rho0", rho0);
  requirePositiveParameter(kModel, "K0S", K0S);
  requireGreaterParameter(kModel, "K0S_prime", K0Sprime, 1.0);
  requirePositiveParameter(kModel, "G0", G0);
  if (!std::isfinite(G0prime)) throwBadParameter(kModel, "G0_prime", G0prime, "finite");
  requireParameterIn(kModel, "beta", beta, 0.0, 1.0);
  requirePositiveParameter(kModel, "T0", T0);
  requirePositiveParameter(kModel, "CV", CV);
  if (!std::isfinite(gamma0)) throwBadParameter(kModel, "gamma0", gamma0, "finite");
  requireNonZeroParameter(kModel, "q", q);
  requirePositiveParameter(kModel, "sigma_Y", sigmaY);
  requireNonNegativeParameter(kModel, "theta0", theta0);
  requirePositiveParameter(kModel, "theta1", theta1);
}

Vec3 invariants(const Mat3& C) {
  const Real I1 = C.trace();                                  // eq. (108a)
  const Real I2 = 0.5 * (I1 * I1 - (C * C).trace());          // eq. (108b)
  return Vec3(I1, I2, C.determinant());                       // eq. (108c)
}

ElasticPlasticSolid::ElasticPlasticSolid(const SolidParams& p) : p_(p) { p_.validate(); }

// eqs. (98), (100): 𝓕 = g⁻¹ = Fᵉ Fᵖ  ⇒  Fᵉ = (Fᵖ g)⁻¹.
Mat3 ElasticPlasticSolid::elasticDeformation(const Mat3& g, const Mat3& Fp) {
  return kernels::elasticDeformation(g, Fp);
}

// eq. (100)
Mat3 ElasticPlasticSolid::elasticGreen(const Mat3& g, const Mat3& Fp) {
  const Mat3 Fe = elasticDeformation(g, Fp);
  return Fe.transpose() * Fe;
}

// eqs. (109)–(110), offset so that 𝓔_h(ρ₀) = 0.
Real ElasticPlasticSolid::hydrostaticEnergy(Real rho) const {
  checkDensity(rho);
  const Real x = std::cbrt(p_.rho0 / rho);
  return kernels::hydroEnergy(p_, x, std::exp(-kernels::rK(p_, x)));
}

Real ElasticPlasticSolid::hydrostaticPressure(Real rho) const {
  checkDensity(rho);
  const Real x = std::cbrt(p_.rho0 / rho);
  return kernels::hydroPressure(p_, x, std::exp(-kernels::rK(p_, x)));
}

// eq. (112)
Real ElasticPlasticSolid::gruneisen(Real rho) const {
  checkDensity(rho);
  return kernels::gruneisen(p_, p_.rho0 / rho);
}

// eq. (111)
Real ElasticPlasticSolid::thermalEnergy(Real rho, Real dS) const {
  checkDensity(rho);
  const Real gam = gruneisen(rho);
  return p_.CV * p_.T0 * std::expm1(dS / p_.CV) * kernels::thermalFactor(p_, gam);
}

// eqs. (114)–(115)
Real ElasticPlasticSolid::shearModulus(Real rho) const {
  checkDensity(rho);
  Real G, dGdx;
  kernels::shearModulus(p_, std::cbrt(p_.rho0 / rho), G, dGdx);
  return G;
}

Real ElasticPlasticSolid::shearModulusSlope(Real rho) const {
  checkDensity(rho);
  const Real x = std::cbrt(p_.rho0 / rho);
  Real G, dGdx;
  kernels::shearModulus(p_, x, G, dGdx);
  return -(x / (3.0 * rho)) * dGdx;  // dx/dρ = −x/(3ρ)
}

// eq. (113)
Real ElasticPlasticSolid::shearEnergy(Real I1, Real I2, Real I3) const {
  if (!(std::isfinite(I3) && I3 > 0.0 && std::isfinite(I1) && std::isfinite(I2)))
    throwInvalidState(kModel, "invariants need I3 > 0 and finite values",
                      fmt::format("I1 = {:.17g}, I2 = {:.17g}, I3 = {:.17g}", I1, I2, I3));
  const Real rho = p_.rho0 / std::sqrt(I3);  // eq. (108c)
  const Real G = shearModulus(rho);
  const Real c = std::cbrt(I3);
  return G / (2.0 * rho) * (p_.beta * I1 / c + (1.0 - p_.beta) * I2 / (c * c) - 3.0);
}

// eq. (116)
Real ElasticPlasticSolid::workHardeningEnergy(Real kappa) const { return kernels::workHardeningEnergy<Real>(p_, kappa); }

// eq. (117)
Real ElasticPlasticSolid::hardeningModulus(Real rho, Real kappa) const {
  return p_.theta0 * (rho / p_.rho0) * (1.0 - std::exp(-p_.theta1 * kappa));
}

// eq. (107)
Real ElasticPlasticSolid::energy(const Mat3& g, const Mat3& Fp, Real kappa, Real dS) const {
  const Mat3 Fe = elasticDeformation(g, Fp);
  const Real J = Fe.determinant();
  if (!(Fe.allFinite() && std::isfinite(J) && J > 0.0 && std::isfinite(kappa) && std::isfinite(dS)))
    throwInvalidState(kModel, "energy needs det(Fp g) > 0 and finite values",
                      fmt::format("g = {}, Fp = {}, kappa = {:.17g}, S - S0 = {:.17g}", formatMat3(g), formatMat3(Fp),
                                  kappa, dS));
  const kernels::ElasticEval<Real> ev = kernels::evaluateElastic(p_, Fe);
  const Real Et = p_.CV * p_.T0 * std::expm1(dS / p_.CV) * kernels::thermalFactor(p_, ev.gamma);  // eq. (111)
  return ev.Eh + Et + ev.Es + kernels::workHardeningEnergy<Real>(p_, kappa);
}

// eq. (121)
Real ElasticPlasticSolid::thermalEnergyFromTotal(const SolidState& s) const {
  checkSolidState(s, kModel);
  const kernels::ElasticEval<Real> ev = kernels::evaluateElastic(p_, elasticDeformation(s.g, s.Fp));
  return thermalPart(p_, ev, s);
}

Real ElasticPlasticSolid::energyWithZeroThermal(const Mat3& g, const Mat3& Fp, Real kappa) const {
  SolidState s;
  s.rho = p_.rho0 * g.determinant();
  s.g = g;
  s.Fp = Fp;
  s.kappa = kappa;
  s.e = 0.0;
  return -thermalEnergyFromTotal(s);  // eq. (121) with 𝓔 = 0 gives −(𝓔_h + 𝓔_s + 𝓔_w)
}

// The entropy amplitude A = 𝓔_t / exp[(γ₀ − γ)/q] = C_V T₀ (exp[(S − S₀)/C_V] − 1) (eq. 111).
Real ElasticPlasticSolid::entropyAmplitude(const SolidState& s, Mat3& Fe) const {
  checkSolidState(s, kModel);
  Fe = elasticDeformation(s.g, s.Fp);
  const kernels::ElasticEval<Real> ev = kernels::evaluateElastic(p_, Fe);
  const Real Et = thermalPart(p_, ev, s);  // eq. (121)
  return Et / kernels::thermalFactor(p_, ev.gamma);
}

Real ElasticPlasticSolid::entropy(const SolidState& s) const {
  Mat3 Fe;
  const Real A = entropyAmplitude(s, Fe);
  const Real y = A / (p_.CV * p_.T0);
  if (!(y > -1.0)) throwInvalidState(kModel, "temperature must be > 0 (energy below the cold curve)", describe(s));
  return p_.CV * std::log1p(y);  // eq. (111) solved for S − S₀
}

// eq. (122)
Real ElasticPlasticSolid::temperature(const SolidState& s) const {
  checkSolidState(s, kModel);
  const kernels::ElasticEval<Real> ev = kernels::evaluateElastic(p_, elasticDeformation(s.g, s.Fp));
  const Real Et = thermalPart(p_, ev, s);  // eq. (121)
  return Et / p_.CV + p_.T0 * kernels::thermalFactor(p_, ev.gamma);  // eq. (122)
}

// eq. (101) in closed form (see the header and docs/materials.md for the derivation).
Mat3 ElasticPlasticSolid::stress(const SolidState& s) const {
  checkSolidState(s, kModel);
  const Mat3 Fe = elasticDeformation(s.g, s.Fp);
  const kernels::ElasticEval<Real> ev = kernels::evaluateElastic(p_, Fe);
  const Real Et = thermalPart(p_, ev, s);  // eq. (121)
  return kernels::stressFrom(ev, Et);
}

namespace {
/// checkSolidState's conditions on the states of the lanes: the lanes where it would not throw.
LaneMask checkedLanes(const SolidStateLanes& s) {
  LaneMask finite = stdx::isfinite(s.rho) && stdx::isfinite(s.e) && stdx::isfinite(s.kappa);
  for (int c = 0; c < 3; ++c) finite = finite && stdx::isfinite(s.v(c));
  for (int c = 0; c < 9; ++c) finite = finite && stdx::isfinite(s.g.data()[c]) && stdx::isfinite(s.Fp.data()[c]);
  return finite && s.rho > 0.0 && s.g.determinant() > 0.0 && s.Fp.determinant() > 0.0;
}
}  // namespace

// stress() lane by lane: checkSolidState's conditions as a mask, then the same kernels.
Mat3Lanes ElasticPlasticSolid::stress(const SolidStateLanes& s, LaneMask& valid) const {
  valid = checkedLanes(s);
  const kernels::ElasticEval<RealLanes> ev = kernels::evaluateElastic(p_, kernels::elasticDeformation(s.g, s.Fp));
  return kernels::stressFrom(ev, kernels::thermalPart(p_, ev, s.e, s.kappa));  // eqs. (101), (121)
}

// stress() and entropyAmplitude() of s at once: Fᵉ, ev and 𝓔_t are the same in both.
ElasticResponse::ElasticResponse(const ElasticPlasticSolid& m, const SolidState& s) : p_(m.params()) {
  checkSolidState(s, kModel);
  Fe_ = ElasticPlasticSolid::elasticDeformation(s.g, s.Fp);
  const kernels::ElasticEval<Real> ev = kernels::evaluateElastic(p_, Fe_);
  const Real Et = thermalPart(p_, ev, s);  // eq. (121)
  sigma_ = kernels::stressFrom(ev, Et);
  A_ = Et / kernels::thermalFactor(p_, ev.gamma);
  rho_ = p_.rho0 * s.g.determinant() * s.Fp.determinant();
}

// ElasticResponse lane by lane.
ElasticResponseLanes::ElasticResponseLanes(const ElasticPlasticSolid& m, const SolidStateLanes& s, LaneMask& valid)
    : p_(m.params()) {
  valid = checkedLanes(s);
  Fe_ = kernels::elasticDeformation(s.g, s.Fp);
  const kernels::ElasticEval<RealLanes> ev = kernels::evaluateElastic(p_, Fe_);
  const RealLanes Et = kernels::thermalPart(p_, ev, s.e, s.kappa);  // eq. (121)
  sigma_ = kernels::stressFrom(ev, Et);
  A_ = Et / kernels::thermalFactor(p_, ev.gamma);
  rho_ = p_.rho0 * s.g.determinant() * s.Fp.determinant();
}

// ∂/∂𝓔 of stress() at fixed (g, Fᵖ, κ): −ρ̃ γ ∂𝓔_t/∂𝓔 I with ∂𝓔_t/∂𝓔 = 1 (eq. 121).
Mat3 ElasticPlasticSolid::stressEnergyDerivative(const SolidState& s) const {
  checkSolidState(s, kModel);
  const Real J = elasticDeformation(s.g, s.Fp).determinant();  // det Fᵉ = ρ₀/ρ̃ (eqs. 96a, 108c)
  const Real rhoT = p_.rho0 / J;
  return (-rhoT * kernels::gruneisen(p_, J)) * Mat3::Identity();  // eqs. (111)–(112)
}

Mat3 ElasticPlasticSolid::stressAtEntropy(const Mat3& g, const Mat3& Fp, Real dS) const {
  const Mat3 Fe = elasticDeformation(g, Fp);
  if (!(Fe.allFinite() && Fe.determinant() > 0.0 && std::isfinite(dS)))
    throwInvalidState(kModel, "stress needs det(Fp g) > 0 and finite values",
                      fmt::format("g = {}, Fp = {}, S - S0 = {:.17g}", formatMat3(g), formatMat3(Fp), dS));
  return kernels::stressAtEntropy(p_, Fe, p_.CV * p_.T0 * std::expm1(dS / p_.CV));
}

Real ElasticPlasticSolid::pressure(const SolidState& s) const { return -stress(s).trace() / 3.0; }

// eq. (118) with eq. (117): (ρ₀/ρ)ϑ = ϑ₀ (1 − exp(−ϑ₁ κ)).
Real ElasticPlasticSolid::flowStress(Real kappa) const {
  return p_.sigmaY + p_.theta0 * (1.0 - std::exp(-p_.theta1 * kappa));
}

// eq. (118)
Real ElasticPlasticSolid::yieldFunction(const SolidState& s) const {
  return std::sqrt(1.5) * schurNorm(deviator(stress(s))) - flowStress(s.kappa);
}

}  // namespace cesf::materials
