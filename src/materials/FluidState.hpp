#pragma once
/// \file FluidState.hpp
/// \brief Primitive and conserved variables of a fluid phase (eq. 91) and the
/// conversions between them, with E = 𝓔 + ½ v·v + Q (eq. 92).

#include "core/Real.hpp"
#include "materials/MaterialModel.hpp"
#include "materials/Tensor.hpp"

namespace cesf::materials {

/// Primitive fluid state.
struct FluidPrimitive {
  Real rho = 0;            ///< density [g/cc]
  Vec3 v = Vec3::Zero();   ///< velocity [km/s]
  Real p = 0;              ///< pressure [GPa]
  Real Q = 0;              ///< chemical potential energy [kJ/g]
};

/// Conserved fluid state (eq. 91): ρ, ρv, ρE, ρQ.
struct FluidConserved {
  Real rho = 0;            ///< ρ
  Vec3 mom = Vec3::Zero(); ///< ρv
  Real rhoE = 0;           ///< ρE, E = 𝓔 + ½ v·v + Q (eq. 92)
  Real rhoQ = 0;           ///< ρQ
};

/// Primitive → conserved: E = 𝓔(ρ, P) + ½ v·v + Q (eq. 92). RunError on an invalid state.
FluidConserved toConserved(const FluidEos& eos, const FluidPrimitive& w);

/// Conserved → primitive: 𝓔 = E − ½ v·v − Q (eq. 92), P = P(ρ, 𝓔). RunError naming the
/// state when ρ ≤ 0, a component is NaN, or 𝓔 is outside the EOS's domain.
FluidPrimitive toPrimitive(const FluidEos& eos, const FluidConserved& u);

/// The specific internal energy 𝓔 = E − ½ v·v − Q of a conserved state (eq. 92).
/// RunError when ρ ≤ 0 or a component is NaN.
Real internalEnergy(const FluidConserved& u);

}  // namespace cesf::materials
