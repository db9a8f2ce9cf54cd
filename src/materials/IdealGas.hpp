#pragma once
/// \file IdealGas.hpp
/// \brief The reacting ideal gas of §5.2.1 (eqs. 102–106) as a fundamental equation.

#include <string>

#include "core/Real.hpp"
#include "materials/MaterialModel.hpp"

namespace cesf::materials {

/// Universal gas constant [kJ/(mol K)] (8.314 J/(mol K)).
inline constexpr Real kGasConstantPerMole = 8.314e-3;

/// Parameters of the reacting ideal gas (Table I, "reacting gas"). Names follow the deck.
struct GasParams {
  Real E0 = 2.938e-5;  ///< 𝓔₀, reference specific internal energy [kJ/g]
  Real rho0 = 1.84;    ///< ρ₀, reference density [g/cc]
  Real gamma = 2.85;   ///< γ_p, polytropic index (> 1) [-]
  Real Qdot0 = 100.0;  ///< Q̇₀, reaction rate above threshold [kJ/(g µs)]
  Real TR = 2000.0;    ///< T_R, ignition temperature [K]
  Real MW = 25.0;      ///< molecular weight [g/mol]

  /// Specific gas constant R = 8.314 J/(mol K) / MW [kJ/(g K)].
  Real R() const { return kGasConstantPerMole / MW; }
  /// C_V = R/(γ_p − 1) (eq. 105) [kJ/(g K)].
  Real CV() const { return R() / (gamma - 1.0); }
  /// Throws InputError naming the parameter, its value and the allowed range, when a
  /// parameter is invalid (E0, rho0, MW > 0; gamma_p > 1; Qdot0, T_R >= 0).
  void validate() const;
};

/// The plain ideal gas (`model = "ideal-gas"`): γ and C_V, and the reference state
/// (ρ₀, 𝓔₀) of its entropy; no chemistry. Built as the reacting gas with Q̇₀ = 0 and
/// MW = R/(C_V(γ − 1)), so every solver and the exact oracle take it as they take that.
struct IdealGasParams {
  Real gamma = 1.4;      ///< γ (> 1) [-]
  Real CV = 0.718e-3;    ///< C_V (> 0) [kJ/(g K)] (air)
  Real rho0 = 1.0;       ///< reference density of the entropy (> 0) [g/cc]
  Real E0 = 1.0;         ///< 𝓔 at (ρ₀, S₀) (> 0) [kJ/g]
  /// The reacting gas's parameters of this gas.
  GasParams asGasParams() const;
};

/// The reacting ideal gas: 𝓔(ρ, S) of eq. (102), P (103), T (104), C_V (105) and the
/// threshold reaction rate (106). Chemical energy Q is carried by the solver as ρQ; this
/// class only says how fast it is released.
class ReactingIdealGas final : public FluidEos {
 public:
  /// A gas with validated parameters (InputError otherwise).
  explicit ReactingIdealGas(const GasParams& p);
  /// The same gas under another model name (the plain `ideal-gas`: Q̇₀ = 0).
  ReactingIdealGas(const GasParams& p, std::string modelName);

  /// The parameters.
  const GasParams& params() const { return p_; }

  std::string modelName() const override { return name_; }
  /// eq. (102): 𝓔 = 𝓔₀ [(ρ/ρ₀) exp((S − S₀)/R)]^(γ_p − 1).
  Real energyFromEntropy(Real rho, Real dS) const override;
  /// Inverse of eq. (102): S − S₀ = R [ln(𝓔/𝓔₀)/(γ_p − 1) − ln(ρ/ρ₀)]; needs 𝓔 > 0.
  Real entropy(Real rho, Real e) const override;
  /// eq. (103): P = (γ_p − 1) ρ 𝓔.
  Real pressure(Real rho, Real e) const override;
  /// Inverse of eq. (103): 𝓔 = P / ((γ_p − 1) ρ).
  Real energyFromPressure(Real rho, Real p) const override;
  /// eq. (104): T = 𝓔 / C_V.
  Real temperature(Real rho, Real e) const override;
  /// c² = γ_p P/ρ = γ_p (γ_p − 1) 𝓔 (from eq. 103 along an isentrope of eq. 102).
  Real soundSpeedSquared(Real rho, Real e) const override;
  /// K_S = γP, so K′_S = γ.
  Real bulkModulusPressureDerivative(Real, Real) const override { return p_.gamma; }
  /// ∂P/∂𝓔|_ρ = (γ_p − 1) ρ.
  Real dPdE(Real rho, Real e) const override;
  /// ∂P/∂ρ|_𝓔 = (γ_p − 1) 𝓔.
  Real dPdRho(Real rho, Real e) const override;
  /// eq. (106): Q̇ = Q̇₀ if T ≥ T_R, else 0.
  Real reactionRate(Real rho, Real e) const override;

  /// Chemical energy released in a step dt at fixed (ρ, 𝓔): min(Q, Q̇ dt), the exact
  /// solution of dQ/dt = −Q̇ (eq. 106) with Q ≥ 0 while T stays above T_R (burning only
  /// heats the gas, so it does).
  Real chemicalRelease(Real rho, Real e, Real Q, Real dt) const;

 private:
  std::string name_ = "reacting-ideal-gas";
  void check(Real rho, Real e, const char* eName) const;
  GasParams p_;
};

}  // namespace cesf::materials
