#pragma once
/// \file WaveCurve.hpp
/// \brief One side of a Riemann problem: the curve u*(σ*) of the states that the
/// right-facing waves can connect to an undisturbed state, and the fan that does it.
///
/// Every material implements a *right-facing* curve: the undisturbed state lies on the
/// right of the contact and the waves run to the right into it. The left side of a
/// problem is solved by mirroring (x → −x), see `MirroredCurve` in Riemann.hpp: that is
/// exact for isotropic materials and keeps one implementation per material.
///
/// Sign conventions: σ is tension positive, so σ* < σ_ahead is compression; on the right
/// side more compression pushes the material faster to the right, so u*(σ*) decreases
/// as σ* increases (strictly for a hyperbolic model).

#include <memory>

#include "PointState.hpp"
#include "Wave.hpp"

namespace cesf::reference {

/// A right-facing wave curve.
class RightWaveCurve {
 public:
  virtual ~RightWaveCurve() = default;
  /// The undisturbed state on the right (complete: σ, T, 𝓔 consistent with the model).
  virtual const PointState& ahead() const = 0;
  /// u*(σ*): the normal velocity behind the right-facing waves that take the normal
  /// stress from ahead().sigmaN() to σ*. For a gas σ* = −P*, and σ* = 0 is the release
  /// into vacuum (u* = u − 2c/(γ−1) for an ideal gas; the mirrored left side of a problem
  /// gets u + 2c/(γ−1)).
  virtual Real velocity(Real sigmaStar) const = 0;
  /// The largest σ* the model represents: 0 for a fluid (no tension); a solid's
  /// tensile limit. Beyond it `velocity` and `fan` throw InputError.
  virtual Real maxNormalStress() const = 0;
  /// The waves and the solution on [u*, +∞): segments in increasing ξ, the last one the
  /// constant undisturbed state up to +∞ (xiHi = +inf).
  virtual SideFan fan(Real sigmaStar) const = 0;
};

}  // namespace cesf::reference
