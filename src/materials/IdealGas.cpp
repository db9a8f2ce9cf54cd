/// \file IdealGas.cpp
/// \brief The reacting ideal gas (eqs. 102–106).

#include "materials/IdealGas.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "materials/StateCheck.hpp"

namespace cesf::materials {

namespace {
const char* const kModel = "reacting-ideal-gas";
}

void GasParams::validate() const {
  requirePositiveParameter(kModel, "E0", E0);
  requirePositiveParameter(kModel, "rho0", rho0);
  requireGreaterParameter(kModel, "gamma_p", gamma, 1.0);
  requireNonNegativeParameter(kModel, "Qdot0", Qdot0);
  requireNonNegativeParameter(kModel, "T_R", TR);
  requirePositiveParameter(kModel, "MW", MW);
}

ReactingIdealGas::ReactingIdealGas(const GasParams& p) : p_(p) { p_.validate(); }

ReactingIdealGas::ReactingIdealGas(const GasParams& p, std::string modelName) : ReactingIdealGas(p) {
  name_ = std::move(modelName);
}

GasParams IdealGasParams::asGasParams() const {
  GasParams p;
  p.gamma = gamma;
  p.E0 = E0;
  p.rho0 = rho0;
  p.Qdot0 = 0;
  p.TR = 0;
  p.MW = kGasConstantPerMole / (CV * (gamma - 1));  // so that R/(γ − 1) = C_V (eq. 105)
  return p;
}

void ReactingIdealGas::check(Real rho, Real e, const char* eName) const {
  if (!(std::isfinite(rho) && rho > 0.0))
    throwInvalidState(kModel, "density must be finite and > 0", fmt::format("rho = {:.17g}, {} = {:.17g}", rho, eName, e));
  if (!(std::isfinite(e) && e >= 0.0))
    throwInvalidState(kModel, fmt::format("{} must be finite and >= 0", eName),
                      fmt::format("rho = {:.17g}, {} = {:.17g}", rho, eName, e));
}

// eq. (102)
Real ReactingIdealGas::energyFromEntropy(Real rho, Real dS) const {
  if (!std::isfinite(dS)) throwInvalidState(kModel, "entropy must be finite", fmt::format("rho = {:.17g}, S - S0 = {:.17g}", rho, dS));
  check(rho, 0.0, "e");
  return p_.E0 * std::pow((rho / p_.rho0) * std::exp(dS / p_.R()), p_.gamma - 1.0);
}

// eq. (102) solved for S − S₀.
Real ReactingIdealGas::entropy(Real rho, Real e) const {
  check(rho, e, "e");
  if (e == 0.0) throwInvalidState(kModel, "entropy needs e > 0", fmt::format("rho = {:.17g}, e = 0", rho));
  return p_.R() * (std::log(e / p_.E0) / (p_.gamma - 1.0) - std::log(rho / p_.rho0));
}

// eq. (103)
Real ReactingIdealGas::pressure(Real rho, Real e) const {
  check(rho, e, "e");
  return (p_.gamma - 1.0) * rho * e;
}

// eq. (103) solved for 𝓔.
Real ReactingIdealGas::energyFromPressure(Real rho, Real p) const {
  check(rho, p, "p");
  return p / ((p_.gamma - 1.0) * rho);
}

// eq. (104), with C_V of eq. (105).
Real ReactingIdealGas::temperature(Real rho, Real e) const {
  check(rho, e, "e");
  return e / p_.CV();
}

// c² = ∂P/∂ρ|_S: along eq. (102) at fixed S, 𝓔 ∝ ρ^(γ−1), so P ∝ ρ^γ and c² = γ P/ρ.
Real ReactingIdealGas::soundSpeedSquared(Real rho, Real e) const {
  check(rho, e, "e");
  return p_.gamma * (p_.gamma - 1.0) * e;
}

// eq. (103) differentiated at fixed ρ.
Real ReactingIdealGas::dPdE(Real rho, Real e) const {
  check(rho, e, "e");
  return (p_.gamma - 1.0) * rho;
}

// eq. (103) differentiated at fixed 𝓔.
Real ReactingIdealGas::dPdRho(Real rho, Real e) const {
  check(rho, e, "e");
  return (p_.gamma - 1.0) * e;
}

// eq. (106)
Real ReactingIdealGas::reactionRate(Real rho, Real e) const { return temperature(rho, e) >= p_.TR ? p_.Qdot0 : 0.0; }

Real ReactingIdealGas::chemicalRelease(Real rho, Real e, Real Q, Real dt) const {
  if (!(std::isfinite(Q) && Q >= 0.0))
    throwInvalidState(kModel, "chemical energy Q must be finite and >= 0", fmt::format("rho = {:.17g}, e = {:.17g}, Q = {:.17g}", rho, e, Q));
  return std::min(Q, reactionRate(rho, e) * dt);  // eq. (106) integrated exactly
}

}  // namespace cesf::materials
