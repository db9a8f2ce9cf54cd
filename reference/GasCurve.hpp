#pragma once
/// \file GasCurve.hpp
/// \brief The exact right-facing wave curve of the polytropic (reacting) ideal gas of
/// §5.2.1, P = (γ−1)ρ𝓔 (eq. 103): shocks, centred rarefactions, release to vacuum, and —
/// for a reacting gas — detonations in the INSTANTANEOUS-REACTION (CHAPMAN–JOUGUET)
/// LIMIT of the threshold rate law (106).
///
/// Inert curve (Toro, Riemann Solvers and Numerical Methods, 3rd ed., §4.2–4.3, §4.6),
/// from the ahead state (ρ_a, u_a, P_a, c_a):
///  - P* > P_a: a shock, u* = u_a + (P* − P_a)/m with the mass flux
///    m² = ρ_a((γ+1)P* + (γ−1)P_a)/2 and speed S = u_a + m/ρ_a;
///  - P* < P_a: a centred rarefaction on the isentrope P/ρ^γ = const with the Riemann
///    invariant u − 2c/(γ−1) constant, head u_a + c_a, tail u* + c*;
///  - P* = 0: the release to vacuum, the fan ending in a ρ = 0 state at the vacuum front
///    u_a − 2c_a/(γ−1) (a vacuum-like state: the gas's material, ρ = 𝓔 = P = T = 0).
///
/// Reacting curve (params.Qdot0 > 0 and ahead.Q > 0). The reaction zone of eq. (106) is
/// shrunk to zero width: a compressive wave whose inert shock would reach T ≥ T_R
/// releases all of Q at its front. With P_ign the pressure of the inert shock that reaches
/// exactly T_R, u_ign its velocity, and P_det > P_ign the pressure of the detonation
/// solution that moves the burnt gas at u_ign, the curve is, as P* = −σ* grows:
///  - P* < P_a: inert rarefaction; P_a ≤ P* < P_ign: inert shock (T < T_R, no ignition);
///  - P_ign ≤ P* < P_det: the ignition gap. velocity() returns u_ign there, so u*(σ*) stays
///    continuous and monotone and Brent converges; but no self-similar wave reaches such
///    a P* (the inert shock would ignite, and the detonation it ignites needs P* ≥ P_det at
///    that velocity), so fan() throws InputError naming the gap;
///  - P_det ≤ P* < P_CJ: a CJ detonation (speed D_CJ, burnt gas sonic behind it) followed
///    by a Taylor rarefaction in the burnt gas (Q = 0) whose head is at D_CJ;
///  - P* ≥ P_CJ: an overdriven detonation on the strong branch of the reactive Hugoniot.
/// Burnt states have Q = 0 and 𝓔 raised so that E = 𝓔 + ½v² + Q is conserved (eq. 92).
/// An unburnt ahead state already at T ≥ T_R would be burning (not undisturbed) and is
/// rejected.

#include <memory>
#include <optional>

#include "ReactingGasCurve.hpp"
#include "WaveCurve.hpp"
#include "materials/IdealGas.hpp"

namespace cesf::reference {

/// A complete gas point state: material index 0, 𝓔 from P = (γ−1)ρ𝓔 (eq. 103),
/// σ = −P I, T from eq. (104). InputError naming the value for ρ ≤ 0, P < 0, Q < 0 or a
/// non-finite input (and for invalid parameters).
PointState gasState(const materials::GasParams& p, Real rho, const Vec3& v, Real pressure,
                    Real Q = 0);

/// The exact right-facing wave curve of the polytropic gas (see the file comment).
class GasCurve final : public RightWaveCurve {
 public:
  /// The curve from a complete gas state `ahead` (not vacuum; σ_xx consistent with
  /// P(ρ, 𝓔)). InputError for an invalid ahead state or parameters, and for a reacting
  /// ahead state that is already above T_R.
  GasCurve(const materials::GasParams& params, const PointState& ahead);
  ~GasCurve() override;

  const PointState& ahead() const override { return ahead_; }
  /// u*(σ*), σ* = −P*; InputError for σ* > 0 (a gas carries no tension) or NaN.
  Real velocity(Real sigmaStar) const override;
  /// 0: a gas carries no tension.
  Real maxNormalStress() const override { return 0.0; }
  /// The waves and segments on [u*, +∞). InputError for σ* > 0 and in the ignition gap.
  SideFan fan(Real sigmaStar) const override;

  /// True when the curve detonates (Qdot0 > 0 and ahead.Q > 0).
  bool reacting() const { return reacting_; }
  /// P_ign: the inert shock pressure at which T = T_R (NaN when inert) [GPa].
  Real ignitionPressure() const { return pIgn_; }
  /// u_ign: the inert shock velocity at P_ign, the value of u* in the gap [km/s].
  Real ignitionVelocity() const { return uIgn_; }
  /// P_det: the lowest pressure reached by a detonation, the top of the gap [GPa].
  Real detonationThreshold() const { return pDet_; }
  /// The Chapman–Jouguet state (burnt, Q = 0); InputError when inert.
  const PointState& chapmanJouguetState() const;
  /// The Chapman–Jouguet front speed D_CJ (lab frame); InputError when inert.
  Real chapmanJouguetSpeed() const;

 private:
  Real inertVelocity(Real p) const;
  SideFan inertFan(Real p) const;
  SideFan detonationFan(Real p) const;
  PointState state(Real rho, Real u, Real p, Real Q) const;

  materials::GasParams params_;
  materials::ReactingIdealGas eos_;
  PointState ahead_;
  Real gamma_, rhoA_, uA_, pA_, cA_;
  bool reacting_ = false;
  Real pIgn_, uIgn_, pDet_;
  std::optional<ReactiveHugoniot> hugoniot_;
  PointState cj_;
  std::unique_ptr<GasCurve> taylor_;  ///< the inert curve of the burnt gas from the CJ state
};

}  // namespace cesf::reference
