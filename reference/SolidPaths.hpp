#pragma once
/// \file SolidPaths.hpp
/// \brief Internal to SolidCurve: the Hugoniots (SolidShock.cpp) and the tabulated
/// rarefaction paths (SolidRarefaction.cpp) of the solid in uniaxial strain.

#include <array>
#include <memory>
#include <vector>

#include "SolidUniaxial.hpp"

namespace cesf::reference::solid {

/// The state behind a right-facing shock and its speed.
struct ShockEnd {
  PathPoint behind;  ///< lnRho, p, κ, 𝓔, u behind
  Real sigma = 0;    ///< σ_xx behind
  Real speed = 0;    ///< shock speed s = u_a + m/ρ_a, m = sqrt((σ_b − σ_a)/(τ_b − τ_a))
};

/// Elastic shock from `a` (σ_xx = sigA) to density e^lnRho > ρ_a: Fᵖ and κ unchanged,
/// 𝓔 from the Hugoniot energy equation, u and s from mass and momentum.
ShockEnd elasticShock(const Uniaxial& ux, const PathPoint& a, Real sigA, Real lnRho);

/// Plastic shock from `a` to density e^lnRho ending on the yield branch of sign s
/// (compression: s = −1): the plastic strain w = s Δπ ≥ 0 and κ_b = κ_a + (ρ₀/ρ_b) w solve
/// f = 0 at the behind state (the closest-point return of eq. 120 from the elastic trial
/// state at ρ_b). RunError if the elastic trial state is not beyond the yield surface.
ShockEnd plasticShock(const Uniaxial& ux, const PathPoint& a, Real sigA, Real lnRho, int s);

/// ln ρ at which the elastic path from `a` (Fᵖ, κ fixed) reaches the yield branch of
/// sign s (s = −1 compression, ρ > ρ_a; s = +1 tension, ρ < ρ_a).
Real elasticYieldDensity(const Uniaxial& ux, const PathPoint& a, int s);

/// One leg of a rarefaction (elastic at fixed Fᵖ, κ, S; or plastic on the yield branch
/// of sign s), tabulated in t = ln ρ decreasing from its start: y = (u, κ, 𝓔) at the nodes
/// with y' = dy/dt, integrated once with the adaptive rk8pd driver, and cubic Hermite
/// interpolation between nodes. The ODEs (per unit ln ρ):
///   du = c,  d𝓔 = −σ_xx/ρ  (de = σ_xx dτ),  dκ = 0 (elastic) or (ρ₀/ρ) s dΔπ (plastic).
class RarefactionLeg {
 public:
  /// Elastic leg from `start` to tEnd (< start.lnRho), or to the loss of hyperbolicity.
  static std::shared_ptr<const RarefactionLeg> elastic(std::shared_ptr<const Uniaxial> ux,
                                                       const PathPoint& start, Real tEnd);
  /// Plastic leg from `start` (on the yield branch s) to the loss of hyperbolicity
  /// (c² = 0), where σ_xx peaks, or to where the model stops being evaluable.
  static std::shared_ptr<const RarefactionLeg> plastic(std::shared_ptr<const Uniaxial> ux,
                                                       const PathPoint& start, int s);

  /// True for a plastic leg.
  bool isPlastic() const { return plastic_; }
  /// t = ln ρ at the start of the tabulated leg.
  Real tStart() const { return t_.front(); }
  /// t = ln ρ at its end.
  Real tEnd() const { return t_.back(); }
  /// σ_xx at the start (σ increases along the leg).
  Real sigmaStart() const { return sigma_.front(); }
  /// σ_xx at the end.
  Real sigmaEnd() const { return sigma_.back(); }
  /// True when the leg ends at the loss of hyperbolicity (c = 0) rather than at tEnd.
  bool endsAtSpinodal() const { return spinodal_; }

  /// The path point at t (clamped to the leg), from the interpolated y.
  PathPoint at(Real t) const;
  /// The sound speed c ≥ 0 of the leg's path at a path point.
  Real soundSpeed(const PathPoint& q) const;
  /// t where σ_xx = sigma (sigmaStart ≤ sigma ≤ sigmaEnd).
  Real tAtSigma(Real sigma) const;
  /// t in [tLo, tHi] where u + c = xi (clamped).
  Real tAtXi(Real xi, Real tLo, Real tHi) const;
  /// The complete state at t.
  PointState state(Real t) const { return ux_->complete(at(t)); }
  /// The restriction of the model the leg lives in.
  const Uniaxial& uniaxial() const { return *ux_; }

 private:
  RarefactionLeg(std::shared_ptr<const Uniaxial> ux, const PathPoint& start, bool plastic, int s);
  PathPoint point(Real t, const Real* y) const;
  void rhs(Real t, const Real* y, Real* dy) const;
  Real c2(const PathPoint& q) const;
  void addNode(Real t, const std::array<Real, 3>& y);
  bool march(Real tStop, Real h);
  int interval(Real t) const;
  std::array<Real, 3> interpolate(Real t) const;
  void finish();

  std::shared_ptr<const Uniaxial> ux_;
  bool plastic_;
  int s_;
  Vec3 pBase_;
  Real kappaBase_;
  bool spinodal_ = false;
  std::vector<Real> t_, sigma_, xi_;
  std::vector<std::array<Real, 3>> y_, dy_;
};

}  // namespace cesf::reference::solid
