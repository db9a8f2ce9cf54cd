/// \file StiffenedGas.cpp
/// \brief The stiffened-gas EOS (docs/adding-a-scheme.md).

#include "materials/StiffenedGas.hpp"

#include <fmt/format.h>

#include <cmath>

#include "materials/StateCheck.hpp"

namespace cesf::materials {

namespace {
const char* const kModel = "stiffened-gas";
}

void StiffenedGasParams::validate() const {
  requireGreaterParameter(kModel, "gamma", gamma, 1.0);
  requireNonNegativeParameter(kModel, "p_inf", pInf);
  requirePositiveParameter(kModel, "CV", CV);
  requirePositiveParameter(kModel, "rho0", rho0);
  requirePositiveParameter(kModel, "E0", E0);
}

StiffenedGas::StiffenedGas(const StiffenedGasParams& p) : p_(p) { p_.validate(); }

Real StiffenedGas::thermal(Real rho, Real e) const {
  if (!(std::isfinite(rho) && rho > 0.0 && std::isfinite(e)))
    throwInvalidState(kModel, "density must be > 0 and values finite", fmt::format("rho = {:.17g}, e = {:.17g}", rho, e));
  const Real et = e - p_.pInf / rho;
  if (!(et > 0.0))
    throwInvalidState(kModel, "e - p_inf/rho must be > 0 (temperature > 0)", fmt::format("rho = {:.17g}, e = {:.17g}", rho, e));
  return et;
}

Real StiffenedGas::energyFromEntropy(Real rho, Real dS) const {
  if (!(std::isfinite(rho) && rho > 0.0 && std::isfinite(dS)))
    throwInvalidState(kModel, "density must be > 0 and values finite", fmt::format("rho = {:.17g}, S - S0 = {:.17g}", rho, dS));
  return p_.pInf / rho + p_.E0 * std::pow(rho / p_.rho0, p_.gamma - 1.0) * std::exp(dS / p_.CV);
}

Real StiffenedGas::entropy(Real rho, Real e) const {
  const Real et = thermal(rho, e);
  return p_.CV * (std::log(et / p_.E0) - (p_.gamma - 1.0) * std::log(rho / p_.rho0));
}

Real StiffenedGas::pressure(Real rho, Real e) const {
  (void)thermal(rho, e);
  return (p_.gamma - 1.0) * rho * e - p_.gamma * p_.pInf;
}

Real StiffenedGas::energyFromPressure(Real rho, Real p) const {
  const Real e = (p + p_.gamma * p_.pInf) / ((p_.gamma - 1.0) * rho);
  (void)thermal(rho, e);
  return e;
}

Real StiffenedGas::temperature(Real rho, Real e) const { return thermal(rho, e) / p_.CV; }

Real StiffenedGas::soundSpeedSquared(Real rho, Real e) const {
  return p_.gamma * (pressure(rho, e) + p_.pInf) / rho;
}

Real StiffenedGas::dPdE(Real rho, Real e) const {
  (void)thermal(rho, e);
  return (p_.gamma - 1.0) * rho;
}

Real StiffenedGas::dPdRho(Real rho, Real e) const {
  (void)thermal(rho, e);
  return (p_.gamma - 1.0) * e;
}

}  // namespace cesf::materials
