#pragma once
/// \file Wave.hpp
/// \brief The pieces of a self-similar Riemann solution: waves (with their kind, speeds
/// and the states on either side) and segments (constant states and fans in ξ = x/t).

#include <functional>
#include <string>
#include <vector>

#include "PointState.hpp"

namespace cesf::reference {

/// What a wave is.
enum class WaveKind {
  Shock,                 ///< gas shock (Rankine–Hugoniot)
  Rarefaction,           ///< gas centred rarefaction (isentropic)
  Contact,               ///< material interface or contact discontinuity (v_n, σ_nn continuous)
  VacuumFront,           ///< edge of a vacuum region (ρ → 0 for a gas, free surface for a solid)
  CJDetonation,          ///< Chapman–Jouguet detonation (instantaneous-reaction limit)
  OverdrivenDetonation,  ///< detonation on the strong branch of the reactive Hugoniot
  ElasticShock,          ///< solid shock with Fᵖ unchanged
  ElasticRarefaction,    ///< solid rarefaction at fixed Fᵖ and entropy
  PlasticShock,          ///< solid shock ending on the yield surface
  PlasticRarefaction,    ///< solid rarefaction along the yield surface
};

/// The kind as a word ("shock", "plastic-rarefaction", ...).
std::string toString(WaveKind k);

/// One wave. A discontinuity has head == tail.
struct Wave {
  WaveKind kind = WaveKind::Contact;
  int family = 0;   ///< −1 left-facing, 0 contact, +1 right-facing
  Real head = 0;    ///< ξ of the edge next to the undisturbed side (`ahead`) [km/s]
  Real tail = 0;    ///< ξ of the edge next to the state behind [km/s]
  PointState ahead;   ///< state the wave runs into (for a contact: the left state)
  PointState behind;  ///< state it leaves (for a contact: the right state)
};

/// A piece of the solution on ξ ∈ [xiLo, xiHi]: a constant state or a smooth fan.
struct Segment {
  Real xiLo = 0;
  Real xiHi = 0;
  bool constant = true;
  PointState value;                          ///< the state when constant
  std::function<PointState(Real)> fan;       ///< ξ ↦ state when not constant (smooth)

  /// The state at ξ (clamped to the segment).
  PointState at(Real xi) const;
};

/// A constant segment holding `s` on [lo, hi].
inline Segment constantSegment(Real lo, Real hi, const PointState& s) {
  Segment seg;
  seg.xiLo = lo;
  seg.xiHi = hi;
  seg.constant = true;
  seg.value = s;
  return seg;
}

/// The waves and segments on one side of the contact.
struct SideFan {
  std::vector<Wave> waves;        ///< ordered from the contact outward
  std::vector<Segment> segments;  ///< ordered by increasing ξ, covering [contact, far field]
  PointState star;                ///< state next to the contact
};

}  // namespace cesf::reference
