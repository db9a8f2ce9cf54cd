#pragma once
/// \file ElasticSolid.hpp
/// \brief The elastically isotropic elastic-plastic solid of §5.2.2 (eqs. 107–122),
/// with the acoustic tensor (eqs. 135, 139), bulk modulus (eqs. 155–156) and the
/// plastic return (eqs. 118–120).
///
/// Energy convention: 𝓔_h of eq. (109) is shifted by the constant 4K₀S/(ρ₀(K'₀S − 1)²)
/// so that 𝓔_h(ρ₀) = 0; with 𝓔_t = 𝓔_s = 𝓔_w = 0 at the reference state, 𝓔 = 0 there.
/// A constant changes no stress, temperature or wave speed.
///
/// Density: the energy depends on g through Cᵉ, and so on ρ̃ = ρ₀ det g = ρ₀/det Fᵉ
/// (eqs. 96a, 108c; det Fᵖ = 1). Stress and wave speeds use ρ̃; the conserved ρ of the
/// state is only used by the conversions. The solver keeps ρ = ρ̃ (eq. 96b).

#include <string>

#include "core/Real.hpp"
#include "materials/AcousticTensor.hpp"
#include "materials/Lanes.hpp"
#include "materials/MaterialModel.hpp"
#include "materials/Plasticity.hpp"
#include "materials/SolidParams.hpp"
#include "materials/SolidState.hpp"
#include "materials/Tensor.hpp"

namespace cesf::materials {

/// SolidStates of several SIMD lanes, one state a lane (the fields of SolidState).
struct SolidStateLanes {
  RealLanes rho, e, kappa;
  Vec3Lanes v;
  Mat3Lanes g, Fp;
};

/// The isotropic invariants (I₁, I₂, I₃) of a symmetric tensor (eq. 108).
Vec3 invariants(const Mat3& C);

/// The elastically isotropic solid with J2 plasticity and isotropic work hardening.
class ElasticPlasticSolid final : public SolidModel {
 public:
  /// A solid with validated parameters (InputError otherwise).
  explicit ElasticPlasticSolid(const SolidParams& p);

  /// The parameters.
  const SolidParams& params() const { return p_; }
  std::string modelName() const override { return "elastic-plastic-solid"; }
  Real referenceDensity() const override { return p_.rho0; }

  // --- kinematics --------------------------------------------------------------
  /// Fᵉ = 𝓕 𝓕ᵖ⁻¹ = (Fᵖ g)⁻¹ (eqs. 98, 100).
  static Mat3 elasticDeformation(const Mat3& g, const Mat3& Fp);
  /// Cᵉ = (Fᵖ g)⁻ᵀ (Fᵖ g)⁻¹ (eq. 100).
  static Mat3 elasticGreen(const Mat3& g, const Mat3& Fp);

  // --- energy terms (functions of ρ are functions of I₃ by eq. 108c) ------------
  /// 𝓔_h(ρ) (eqs. 109–110), shifted so that 𝓔_h(ρ₀) = 0.
  Real hydrostaticEnergy(Real rho) const;
  /// P_h = ρ² d𝓔_h/dρ = 3K₀S (1 − x) x⁻² exp(−r_K), x = (ρ₀/ρ)^(1/3) (Vinet).
  Real hydrostaticPressure(Real rho) const;
  /// γ(ρ) (eq. 112).
  Real gruneisen(Real rho) const;
  /// 𝓔_t(ρ, S) (eq. 111), dS = S − S₀ [kJ/(g K)].
  Real thermalEnergy(Real rho, Real dS) const;
  /// G(ρ) (eqs. 114–115).
  Real shearModulus(Real rho) const;
  /// dG/dρ.
  Real shearModulusSlope(Real rho) const;
  /// 𝓔_s(I₁, I₂, I₃) (eq. 113), with ρ = ρ₀ I₃^(−1/2).
  Real shearEnergy(Real I1, Real I2, Real I3) const;
  /// 𝓔_w(κ) (eq. 116).
  Real workHardeningEnergy(Real kappa) const;
  /// ϑ(ρ, κ) = ρ ∂𝓔/∂κ = ϑ₀ (ρ/ρ₀)(1 − exp(−ϑ₁ κ)) (eq. 117).
  Real hardeningModulus(Real rho, Real kappa) const;
  /// The fundamental equation 𝓔(Cᵉ, κ, S) = 𝓔_h + 𝓔_t + 𝓔_s + 𝓔_w (eq. 107) as a
  /// function of (g, Fᵖ, κ, S − S₀). RunError when det(Fᵖ g) ≤ 0 or NaN.
  Real energy(const Mat3& g, const Mat3& Fp, Real kappa, Real dS) const;
  /// 𝓔_t = 𝓔 − 𝓔_h − 𝓔_s − 𝓔_w (eq. 121).
  Real thermalEnergyFromTotal(const SolidState& s) const;
  /// 𝓔 such that 𝓔_t = 0: 𝓔_h + 𝓔_s + 𝓔_w (eq. 121 with 𝓔_t = 0; reading notes).
  Real energyWithZeroThermal(const Mat3& g, const Mat3& Fp, Real kappa) const;
  /// S − S₀ of the state, from eqs. (111) and (121). RunError when T ≤ 0.
  Real entropy(const SolidState& s) const;

  // --- derived quantities -------------------------------------------------------
  /// Temperature T = 𝓔_t/C_V + T₀ exp[(γ₀ − γ)/q] (eq. 122).
  Real temperature(const SolidState& s) const override;
  /// Cauchy stress σ_μβ = −ρ ∂𝓔/∂g_γβ g_γμ (eq. 101) in closed form:
  /// σ = −(P_h + ργ𝓔_t) I + G[β b̄ + (1−β)(Ī₁ b̄ − b̄²)] − ⅓G(βĪ₁ + 2(1−β)Ī₂) I
  ///     + ½(G − ρ dG/dρ) W I,   W = βĪ₁ + (1−β)Ī₂ − 3.
  /// RunError naming the state when it is invalid.
  Mat3 stress(const SolidState& s) const override;
  /// stress() of several states at once, one in each SIMD lane (Lanes.hpp), bit for bit
  /// stress() of each lane's state (the same kernels, operation for operation). `valid`
  /// gets the lanes whose state stress() takes (finite, ρ > 0, det g > 0, det Fᵖ > 0: the
  /// checks of checkSolidState); the others' stress is unspecified (no error is raised).
  Mat3Lanes stress(const SolidStateLanes& s, LaneMask& valid) const;
  /// ∂σ/∂𝓔 at fixed g, Fᵖ, κ = −ρ̃ γ(ρ̃) I, ρ̃ = ρ₀ det(Fᵖ g): in the stress above only
  /// the thermal energy 𝓔_t = 𝓔 − 𝓔_h − 𝓔_s − 𝓔_w (eq. 121) depends on 𝓔 at fixed
  /// (g, Fᵖ, κ), with ∂𝓔_t/∂𝓔 = 1, and it enters through the Mie–Grüneisen pressure
  /// ρ̃ γ 𝓔_t (eqs. 111–112). RunError naming the state when it is invalid.
  Mat3 stressEnergyDerivative(const SolidState& s) const override;
  /// Stress as a function of (g, Fᵖ, S − S₀) (fixed entropy), for derivative checks.
  Mat3 stressAtEntropy(const Mat3& g, const Mat3& Fp, Real dS) const;
  /// P = −⅓ tr σ (§5.1).
  Real pressure(const SolidState& s) const;
  /// Flow stress σ_Y + (ρ₀/ρ)ϑ = σ_Y + ϑ₀ (1 − exp(−ϑ₁ κ)) (eq. 118 with eq. 117).
  Real flowStress(Real kappa) const;
  /// The yield function f = sqrt(3/2) ‖dev σ‖ − (σ_Y + (ρ₀/ρ)ϑ) (eq. 118).
  Real yieldFunction(const SolidState& s) const;

  // --- waves (AcousticTensor.cpp) -------------------------------------------------
  /// 𝒜_nn (eq. 135) at fixed entropy, for unit n (dual-number derivative of σ).
  Mat3 acousticTensor(const SolidState& s, const Vec3& n) const override;
  /// The same tensor by the complex step instead of dual numbers (the independent
  /// evaluation the tests compare with; three times slower).
  Mat3 acousticTensorComplexStep(const SolidState& s, const Vec3& n) const;
  /// Eq. (139): speeds and polarisations for direction n.
  AcousticModes acousticModes(const SolidState& s, const Vec3& n) const override;
  /// All nine 𝒜_μβ (eq. 135).
  AcousticTensorField acousticTensorField(const SolidState& s) const;
  /// c_e (eq. 156).
  Mat6 elasticConstants(const SolidState& s) const;
  /// M^S = K_S from eqs. (155)–(156).
  Real bulkModulus(const SolidState& s) const override;

  // --- plasticity (Plasticity.cpp) -------------------------------------------------
  /// The return map of eqs. (118)–(120), see Plasticity.cpp.
  PlasticReturn plasticReturn(const SolidState& trial) const override;

 private:
  Real entropyAmplitude(const SolidState& s, Mat3& Fe) const;
  SolidParams p_;
};

}  // namespace cesf::materials
