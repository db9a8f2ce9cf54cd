#pragma once
/// \file MaterialModel.hpp
/// \brief The interfaces a new equation of state or constitutive model implements.
///
/// Two small abstract classes:
///  - `FluidEos`: a fluid phase, described by its fundamental equation 𝓔(ρ, S) (§5.2)
///    and the derived quantities the gas dynamics needs (P, c², T, the derivatives of
///    eqs. 59–60, a reaction rate). `ReactingIdealGas` and `StiffenedGas` implement it.
///  - `SolidModel`: a solid phase, described by its stress and acoustic tensor as
///    functions of the state (ρ, 𝓔, g, Fᵖ, κ) and by its plastic return.
///    `ElasticPlasticSolid` implements it.
///
/// The virtual interface is for the code that selects a model by name from a deck.
/// A hot loop that knows its model may call the concrete (final) class directly;
/// every concrete class is `final`, so such calls are devirtualised.
///
/// Units everywhere: mm, µs, g/cm³ → velocity km/s, specific energy kJ/g, stress GPa,
/// temperature K, specific entropy kJ/(g K). See docs/materials.md and
/// docs/adding-a-scheme.md for a worked example.

#include <memory>
#include <string>

#include "core/Real.hpp"
#include "materials/Tensor.hpp"

namespace cesf::materials {

/// A fluid equation of state in fundamental-equation form (§5.2). Specific internal
/// energy 𝓔 excludes kinetic and chemical energy (eq. 92).
///
/// Validity: implementations throw `cesf::RunError` naming the state when ρ ≤ 0, when an
/// argument is NaN, or when the state lies outside the model's domain.
class FluidEos {
 public:
  virtual ~FluidEos() = default;

  /// Short model name ("reacting-ideal-gas", "stiffened-gas", ...).
  virtual std::string modelName() const = 0;

  /// The fundamental equation 𝓔(ρ, S); `dS` = S − S₀ [kJ/(g K)] relative to the model's
  /// reference entropy.
  virtual Real energyFromEntropy(Real rho, Real dS) const = 0;
  /// The inverse of energyFromEntropy: S − S₀ at (ρ, 𝓔).
  virtual Real entropy(Real rho, Real e) const = 0;
  /// Pressure P = ρ² ∂𝓔/∂ρ|_S.
  virtual Real pressure(Real rho, Real e) const = 0;
  /// The specific internal energy 𝓔 at (ρ, P) (inverse of pressure()).
  virtual Real energyFromPressure(Real rho, Real p) const = 0;
  /// Temperature T = ∂𝓔/∂S|_ρ [K].
  virtual Real temperature(Real rho, Real e) const = 0;
  /// Squared isentropic sound speed c² = ∂P/∂ρ|_S.
  virtual Real soundSpeedSquared(Real rho, Real e) const = 0;
  /// ∂P/∂𝓔 at constant ρ.
  virtual Real dPdE(Real rho, Real e) const = 0;
  /// ∂P/∂ρ at constant 𝓔.
  virtual Real dPdRho(Real rho, Real e) const = 0;
  /// Rate of conversion of chemical energy Q into 𝓔, Q̇ [kJ/(g µs)]; 0 for inert models.
  virtual Real reactionRate(Real rho, Real e) const {
    (void)rho;
    (void)e;
    return 0.0;
  }

  /// K′_S = (∂K_S/∂P)_S, the pressure derivative of the isentropic bulk modulus K_S = ρc²
  /// along the isentrope. The face Riemann problems carry ρc² from a cell to a traced
  /// state of another pressure by K_S + K′_S (P_face − P): exact for the ideal and the
  /// stiffened gas (K_S = γ(P + P∞), K′_S = γ), first order in ΔP otherwise. This default
  /// differentiates numerically along the isentrope (central differences at ρ(1 ± 10⁻⁴),
  /// 𝓔 from energyFromEntropy); models override it when they know it.
  virtual Real bulkModulusPressureDerivative(Real rho, Real e) const;
  /// The lowest admissible pressure: 0 for a gas, −P∞ for a stiffened gas (a liquid in
  /// tension). The positivity safeguards of traced and corrected states test P > this.
  virtual Real minPressure() const { return 0.0; }

  /// Sound speed c.
  Real soundSpeed(Real rho, Real e) const;
  /// Isentropic bulk modulus K_S = ρ c² = ∂P/∂ln ρ|_S (eq. 154: the fluid's modulus M^F).
  Real bulkModulus(Real rho, Real e) const { return rho * soundSpeedSquared(rho, e); }
  /// P_𝓔 = ∂P/∂𝓔 at constant ρ𝓔 (eq. 59) = ∂P/∂𝓔|_ρ − (ρ/𝓔) ∂P/∂ρ|_𝓔. Singular at 𝓔 = 0.
  Real pE(Real rho, Real e) const;
  /// P_ρ𝓔 = ∂P/∂(ρ𝓔) at constant 𝓔 (eq. 60) = ∂P/∂ρ|_𝓔 / 𝓔. Singular at 𝓔 = 0.
  Real pRhoE(Real rho, Real e) const;
};

struct SolidState;
struct AcousticModes;
struct PlasticReturn;

/// A solid constitutive model: stress, acoustic tensor and plastic return as functions
/// of the state (ρ, v, 𝓔, g, Fᵖ, κ) of eq. (93).
class SolidModel {
 public:
  virtual ~SolidModel() = default;
  /// Short model name ("elastic-plastic-solid", ...).
  virtual std::string modelName() const = 0;
  /// Reference (zero-pressure) density ρ₀.
  virtual Real referenceDensity() const = 0;
  /// Cauchy stress σ (eq. 101).
  virtual Mat3 stress(const SolidState& s) const = 0;
  /// ∂σ/∂𝓔 at fixed g, Fᵖ and κ: the change of the stress with the specific internal
  /// energy 𝓔 (the ∂σe_n/∂𝓔 of the source b_n, eq. 137), entry (μ, β) = ∂σ_μβ/∂𝓔.
  virtual Mat3 stressEnergyDerivative(const SolidState& s) const = 0;
  /// Temperature (eq. 122 for the isotropic solid).
  virtual Real temperature(const SolidState& s) const = 0;
  /// The acoustic tensor 𝒜_nn (eq. 135) for unit direction n.
  virtual Mat3 acousticTensor(const SolidState& s, const Vec3& n) const = 0;
  /// The acoustic eigen-decomposition of eq. (139) for unit direction n.
  virtual AcousticModes acousticModes(const SolidState& s, const Vec3& n) const = 0;
  /// Bulk modulus M^S (eqs. 155–156).
  virtual Real bulkModulus(const SolidState& s) const = 0;
  /// Brings a trial state back to the yield surface (eqs. 118–120).
  virtual PlasticReturn plasticReturn(const SolidState& trial) const = 0;
};

}  // namespace cesf::materials
