#pragma once
/// \file ReactingGasCurve.hpp
/// \brief Closed forms of the reactive Rankine–Hugoniot relations of the polytropic
/// reacting gas of §5.2.1 in the instantaneous-reaction (Chapman–Jouguet) limit.
///
/// The burnt and unburnt gas share γ and the molecular weight (eqs. 102–105), the front
/// releases all of Q, and total energy E = 𝓔 + ½v² + Q (eq. 92) is conserved across it.
/// With V = 1/ρ the relations for a right-facing front into (ρ₀, u₀, P₀, Q) are
///   mass        m = ρ₀ (D − u₀) = ρ (D − u),
///   momentum    P − P₀ = m² (V₀ − V),                       (Rayleigh line)
///   energy      𝓔 − 𝓔₀ − Q = ½ (P + P₀)(V₀ − V),             (reactive Hugoniot)
/// and with 𝓔 = PV/(γ − 1) (eq. 103) the Hugoniot is the hyperbola
///   V [(γ+1)P + (γ−1)P₀] = V₀ [(γ−1)P + (γ+1)P₀] + 2(γ−1)Q.
/// GasCurve uses these to build the detonation branch of its wave curve; Q = 0 gives the
/// inert shock (Toro, Riemann Solvers and Numerical Methods, 3rd ed., §4.2).

#include "core/Real.hpp"

namespace cesf::reference {

/// The burnt state behind a steady right-facing detonation front, and the front speed.
struct DetonationFront {
  Real D = 0;    ///< front speed, lab frame [km/s]
  Real rho = 0;  ///< burnt density [g/cc]
  Real u = 0;    ///< burnt normal velocity, lab frame [km/s]
  Real p = 0;    ///< burnt pressure [GPa]
};

/// The reactive Hugoniot of a polytropic gas centred on an unburnt state (ρ₀, u₀, P₀)
/// with chemical energy Q > 0, for right-facing fronts.
class ReactiveHugoniot {
 public:
  /// Needs γ > 1, ρ₀ > 0, P₀ ≥ 0, Q > 0 (InputError naming the value otherwise).
  ReactiveHugoniot(Real gamma, Real rho0, Real u0, Real p0, Real Q);

  /// The Chapman–Jouguet point: the Rayleigh line tangent to the Hugoniot, where the
  /// burnt gas leaves the front sonically (D − u = c). In closed form, with c₀ the
  /// unburnt sound speed and K = sqrt(2(γ² − 1)Q), the relative front speed is
  /// w = D − u₀ = (K + sqrt(K² + 4c₀²))/2 (→ K for a cold gas).
  const DetonationFront& chapmanJouguet() const { return cj_; }

  /// The point of the Hugoniot at burnt pressure p ≥ P_CJ (the strong, overdriven
  /// branch; p = P_CJ is the CJ point). InputError below P_CJ.
  DetonationFront strongBranch(Real p) const;

  /// The inverse of strongBranch(p).u: the burnt pressure behind the overdriven front
  /// that moves the burnt gas at u ≥ u_CJ. InputError below u_CJ.
  Real strongBranchPressure(Real u) const;

  /// The pressure of the inert shock (same gas, Q not released) from (ρ₀, P₀) whose
  /// shocked specific internal energy is eR (> 𝓔₀): the ignition threshold of eq. (106)
  /// with eR = C_V T_R (eq. 104).
  static Real inertShockPressureAtEnergy(Real gamma, Real rho0, Real p0, Real eR);

 private:
  Real gamma_, rho0_, u0_, p0_, Q_;
  DetonationFront cj_;
};

}  // namespace cesf::reference
