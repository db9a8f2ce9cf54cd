#pragma once
/// \file Detonation.hpp
/// \brief The Chapman–Jouguet detonation of a fluid EOS from its own Rankine–Hugoniot
/// relations (the instantaneous-reaction limit used by the reacting reference solutions).

#include "core/Real.hpp"
#include "materials/MaterialModel.hpp"

namespace cesf::materials {

/// The Chapman–Jouguet state behind a steady detonation into (ρ₀, 𝓔₀) at rest.
struct ChapmanJouguetState {
  Real D = 0;    ///< detonation speed [km/s]
  Real rho = 0;  ///< burnt density
  Real e = 0;    ///< burnt specific internal energy 𝓔 (Q = 0)
  Real p = 0;    ///< burnt pressure
  Real u = 0;    ///< burnt particle velocity (lab frame, the unburnt gas at rest)
  Real c = 0;    ///< burnt sound speed; D = u + c at the CJ point
};

/// Solves the Rankine–Hugoniot relations of a detonation,
///   mass ρ₀D = ρ(D − u), momentum p − p₀ = ρ₀ D u, energy 𝓔 − (𝓔₀ + Q) = ½(p + p₀)(V₀ − V),
/// with the CJ (sonic) condition D − u = c, for a gas whose burnt and unburnt states
/// share `eos` (no change of mole number, §5.2.1). Bisection on the burnt specific
/// volume to 1e-14 relative; the Hugoniot energy is found by Newton on 𝓔 at fixed V.
/// RunError if no CJ point is found.
ChapmanJouguetState chapmanJouguet(const FluidEos& eos, Real rho0, Real e0, Real Q);

}  // namespace cesf::materials
