#pragma once
/// \file SolidParams.hpp
/// \brief Parameters of the elastically isotropic elastic-plastic solid (§5.2.2,
/// Table I "elastically isotropic solid"). Names follow the deck.

#include "core/Real.hpp"

namespace cesf::materials {

/// Parameters of eqs. (107)–(122). Defaults are the copper of Table I (see Presets.hpp).
struct SolidParams {
  Real rho0 = 8.93;       ///< ρ₀, zero-pressure density [g/cc]
  Real K0S = 138.0;       ///< K₀S, zero-pressure isentropic bulk modulus [GPa] (printed "K'₀S", reading notes)
  Real K0Sprime = 4.96;   ///< K'₀S, its pressure derivative [-] (> 1)
  Real G0 = 46.9;         ///< G₀, zero-pressure shear modulus [GPa]
  Real G0prime = 0.57;    ///< G'₀, its pressure derivative [-]
  Real beta = 0.0;        ///< β, shear-potential symmetry, in [0, 1] [-]
  Real T0 = 300.0;        ///< T₀, reference temperature [K]
  Real CV = 3.9e-4;       ///< C_V, heat capacity [kJ/(g K)]
  Real gamma0 = 1.96;     ///< γ₀, Grüneisen parameter at ρ₀ [-]
  Real q = 1.0;           ///< q, Grüneisen exponent (≠ 0) [-]
  Real sigmaY = 0.23;     ///< σ_Y, yield stress [GPa]
  Real theta0 = 0.12;     ///< ϑ₀, asymptotic work-hardening modulus [GPa]
  Real theta1 = 1.0;      ///< ϑ₁, work-hardening rate [-] (> 0)

  /// Throws InputError naming the parameter, its value and the allowed range:
  /// rho0, K0S, G0, T0, CV, sigma_Y > 0; K0S_prime > 1; beta in [0, 1]; q ≠ 0;
  /// theta0 >= 0; theta1 > 0; gamma0, G0_prime finite. (A solid without strength is a fluid.)
  void validate() const;
};

}  // namespace cesf::materials
