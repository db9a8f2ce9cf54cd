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

}  // namespace cesf::materials
