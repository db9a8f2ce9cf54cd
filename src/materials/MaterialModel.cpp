/// \file MaterialModel.cpp
/// \brief The non-virtual helpers of FluidEos (eqs. 59, 60, 154).

#include "materials/MaterialModel.hpp"

#include <cmath>

namespace cesf::materials {

Real FluidEos::soundSpeed(Real rho, Real e) const { return std::sqrt(soundSpeedSquared(rho, e)); }

// eq. (59): with ρ = (ρ𝓔)/𝓔 at constant ρ𝓔, ∂ρ/∂𝓔 = −ρ/𝓔.
Real FluidEos::pE(Real rho, Real e) const { return dPdE(rho, e) - (rho / e) * dPdRho(rho, e); }

// eq. (60): at constant 𝓔, ∂ρ/∂(ρ𝓔) = 1/𝓔.
Real FluidEos::pRhoE(Real rho, Real e) const { return dPdRho(rho, e) / e; }

Real FluidEos::bulkModulusPressureDerivative(Real rho, Real e) const {
  // Central differences along the isentrope through (ρ, 𝓔): δρ = 10⁻⁴ρ balances the
  // O(δρ²) truncation against the round-off of P₊ − P₋ (relative 10⁻¹⁶/10⁻⁴).
  const Real dS = entropy(rho, e), h = 1e-4;
  const Real rp = rho * (1 + h), rm = rho * (1 - h);
  const Real ep = energyFromEntropy(rp, dS), em = energyFromEntropy(rm, dS);
  return (bulkModulus(rp, ep) - bulkModulus(rm, em)) / (pressure(rp, ep) - pressure(rm, em));
}

}  // namespace cesf::materials
