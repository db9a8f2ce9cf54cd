#pragma once
/// \file StiffenedGas.hpp
/// \brief The stiffened gas, P = (γ − 1) ρ 𝓔 − γ P∞: the worked example of
/// docs/adding-a-scheme.md (a FluidEos in one file).

#include <string>

#include "core/Real.hpp"
#include "materials/MaterialModel.hpp"

namespace cesf::materials {

/// Parameters of the stiffened gas. Deck names: gamma, p_inf, CV, rho0, E0.
struct StiffenedGasParams {
  Real gamma = 4.4;   ///< γ (> 1) [-]
  Real pInf = 0.6;    ///< P∞, stiffening pressure (>= 0) [GPa]
  Real CV = 3.6e-3;   ///< C_V (> 0) [kJ/(g K)]
  Real rho0 = 1.0;    ///< reference density (> 0) [g/cc]
  Real E0 = 1.0;      ///< thermal energy 𝓔 − P∞/ρ at (ρ₀, S₀) (> 0) [kJ/g]
  /// InputError naming the parameter, its value and the allowed range.
  void validate() const;
};

/// The stiffened gas as a fundamental equation:
///   𝓔(ρ, S) = P∞/ρ + 𝓔₀ (ρ/ρ₀)^(γ−1) exp((S − S₀)/C_V),
/// so that P = ρ² ∂𝓔/∂ρ|_S = (γ − 1) ρ 𝓔 − γ P∞, T = ∂𝓔/∂S = (𝓔 − P∞/ρ)/C_V and
/// c² = γ (P + P∞)/ρ. With P∞ = 0 it is the ideal gas of eq. (102) (with C_V free).
/// Valid states have P + P∞ > 0 (T > 0).
class StiffenedGas final : public FluidEos {
 public:
  /// A stiffened gas with validated parameters.
  explicit StiffenedGas(const StiffenedGasParams& p);
  /// The parameters.
  const StiffenedGasParams& params() const { return p_; }

  std::string modelName() const override { return "stiffened-gas"; }
  Real energyFromEntropy(Real rho, Real dS) const override;
  Real entropy(Real rho, Real e) const override;
  Real pressure(Real rho, Real e) const override;
  Real energyFromPressure(Real rho, Real p) const override;
  Real temperature(Real rho, Real e) const override;
  Real soundSpeedSquared(Real rho, Real e) const override;
  /// K_S = γ(P + P∞), so K′_S = γ.
  Real bulkModulusPressureDerivative(Real, Real) const override { return p_.gamma; }
  /// −P∞: the liquid holds tension down to P + P∞ = 0.
  Real minPressure() const override { return -p_.pInf; }
  Real dPdE(Real rho, Real e) const override;
  Real dPdRho(Real rho, Real e) const override;

 private:
  /// The thermal part 𝓔 − P∞/ρ, checked > 0 (RunError naming the state otherwise).
  Real thermal(Real rho, Real e) const;
  StiffenedGasParams p_;
};

}  // namespace cesf::materials
