#pragma once
/// \file SolidUniaxial.hpp
/// \brief Internal to SolidCurve: the solid of §5.2.2 restricted to uniaxial strain along
/// x about a transversely isotropic diagonal state — the kinematics, the yield surface in
/// that restriction and the characteristic speeds of its elastic and plastic paths.
///
/// Notation (see SolidCurve.hpp for the modelling choices):
///  - t = ln ρ, ρ = ρ₀ det g (eq. 96); only g₁₁ changes, g₁₁ = ρ/(ρ₀ g₂₂ g₃₃);
///  - Fᵖ = diag(p₁, p₂, p₃), det Fᵖ = 1; plastic flow moves it along
///    p ← (p₁ e^{Δπ}, p₂ e^{−Δπ/2}, p₃ e^{−Δπ/2}) (eq. 119a with N ∝ diag(2, −1, −1));
///  - the elastic stretches are λ₁ = 1/(g₁₁p₁), λ₂ = λ₃ = 1/sqrt(g₂₂g₃₃p₂p₃) (eq. 100), and
///    η = ln(λ₁/λ₂) is the only isochoric elastic strain;
///  - D = σ_xx − σ_yy = G(ρ) h(η), h(η) = β(e^{4η/3} − e^{−2η/3}) + (1−β)(e^{2η/3} − e^{−4η/3})
///    (from the closed-form stress of eq. 101 with eq. 113), and the yield function (118)
///    is f = |D| − (σ_Y + ϑ₀(1 − e^{−ϑ₁κ})) because sqrt(3/2)‖dev σ‖ = |D| here.

#include <functional>
#include <string>

#include "PointState.hpp"
#include "materials/ElasticSolid.hpp"

namespace cesf::reference::solid {

/// The variables that change across longitudinal waves in uniaxial strain.
struct PathPoint {
  Real lnRho = 0;          ///< t = ln ρ
  Vec3 p = Vec3::Ones();   ///< diagonal of Fᵖ
  Real kappa = 0;          ///< κ
  Real e = 0;              ///< 𝓔 [kJ/g]
  Real u = 0;              ///< normal velocity [km/s]
};

/// Slope of the plastic path (on the yield surface) per unit ln ρ, and its sound speed.
struct PlasticSlope {
  Real dPi = 0;  ///< dΔπ/d ln ρ, from the consistency condition f = 0 (eq. 120)
  Real c2 = 0;   ///< c² = −(1/ρ) dσ_xx/d ln ρ along the path [km²/s²]
};

/// A safeguarded Newton–bisection root of an increasing or decreasing f on [lo, hi]
/// (f(lo), f(hi) of opposite signs or zero); `f(x, &df)` returns f and writes f'.
/// Converges to round-off (|Δx| ≤ 4e-16 |x|). RunError naming `what` otherwise.
Real newtonRoot(const std::function<Real(Real, Real*)>& f, Real lo, Real hi, Real x0,
                const std::string& what);

/// The uniaxial-strain restriction of the elastic-plastic solid about a given state.
class Uniaxial {
 public:
  /// Validates `ahead` (InputError naming the value: vacuum, non-diagonal g or Fᵖ,
  /// g₂₂ ≠ g₃₃ or Fᵖ₂₂ ≠ Fᵖ₃₃ beyond 1e-12, det Fᵖ ≠ 1, ρ ≠ ρ₀ det g, f > 0, T ≤ 0)
  /// and completes its σ and T from the model.
  Uniaxial(const materials::SolidParams& p, const PointState& ahead);

  /// The material model.
  const materials::ElasticPlasticSolid& model() const { return model_; }
  /// The validated, completed ahead state.
  const PointState& ahead() const { return ahead_; }
  /// The ahead state as a path point.
  PathPoint aheadPoint() const;

  /// The model state of a path point (ρ = e^t, g = diag(g₁₁, g₂₂, g₃₃), Fᵖ = diag p).
  materials::SolidState solidState(const PathPoint& q) const;
  /// The complete point state (σ, T from the model, material and tangential velocity
  /// of the ahead state).
  PointState complete(const PathPoint& q) const;
  /// σ_xx of a path point (eq. 101).
  Real sigmaXX(const PathPoint& q) const;

  /// η = ln(λ₁/λ₂) at density e^t and plastic deformation p.
  Real eta(Real lnRho, const Vec3& p) const;
  /// h(η) (see the file comment).
  Real h(Real eta) const;
  /// h'(η).
  Real hPrime(Real eta) const;
  /// D = σ_xx − σ_yy = G(ρ) h(η).
  Real shearDifference(Real lnRho, const Vec3& p) const;
  /// The flow stress Y(κ) = σ_Y + ϑ₀(1 − e^{−ϑ₁κ}) (eqs. 117–118).
  Real flowStress(Real kappa) const { return model_.flowStress(kappa); }
  /// dY/dκ.
  Real flowStressSlope(Real kappa) const;
  /// η on the yield surface f = 0 with D of sign s (±1) at density e^t and hardening κ.
  Real yieldEta(Real lnRho, Real kappa, int s) const;
  /// p moved by Δπ along the uniaxial flow direction (det unchanged).
  static Vec3 plasticStrain(const Vec3& pBase, Real dPi);

  /// Longitudinal sound speed squared at fixed Fᵖ, κ, S: 𝒜_xx,xx/ρ (eqs. 135, 139).
  Real elasticC2(const PathPoint& q) const;
  /// The slope and sound speed of the plastic path on the yield branch of sign s.
  PlasticSlope plasticSlope(const PathPoint& q, int s) const;

 private:
  materials::ElasticPlasticSolid model_;
  PointState ahead_;
  Real g2_ = 1, g3_ = 1;   ///< transverse g (unchanged by longitudinal waves)
  Real lnRho0g2g3_ = 0;    ///< ln(ρ₀ g₂₂ g₃₃): ln g₁₁ = t − this
};

}  // namespace cesf::reference::solid
