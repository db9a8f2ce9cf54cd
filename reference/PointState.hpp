#pragma once
/// \file PointState.hpp
/// \brief The state at one point of a 1D (uniaxial, normal x) exact solution, its
/// conserved variables and its x-flux.
///
/// One struct serves every phase: a fluid has σ = −P I and leaves g, Fᵖ, κ at their
/// defaults; vacuum has `material = kVacuum` and ρ = 0. Units: mm, µs, g/cc (km/s, kJ/g,
/// GPa), as everywhere in cesf.

#include <array>
#include <limits>
#include <string>

#include "core/Real.hpp"
#include "materials/SolidState.hpp"
#include "materials/Tensor.hpp"

namespace cesf::reference {

using materials::Mat3;
using materials::Vec3;

/// Material index of vacuum.
inline constexpr int kVacuum = -1;

/// A point state. Fluids: ρ, v, 𝓔, Q, σ = −P I, T. Solids add g, Fᵖ, κ (eq. 93).
struct PointState {
  int material = kVacuum;             ///< index of the material (0 left, 1 right), kVacuum
  Real rho = 0;                       ///< density ρ [g/cc]
  Vec3 v = Vec3::Zero();              ///< velocity [km/s]; v(0) is the normal velocity u
  Real e = 0;                         ///< specific internal energy 𝓔 [kJ/g] (eq. 92/99)
  Real Q = 0;                         ///< chemical energy still to be released [kJ/g]
  Mat3 sigma = Mat3::Zero();          ///< Cauchy stress σ [GPa] (tension positive)
  Real T = std::numeric_limits<Real>::quiet_NaN();  ///< temperature [K] (NaN in vacuum)
  Mat3 g = Mat3::Identity();          ///< inverse deformation g (solids)
  Mat3 Fp = Mat3::Identity();         ///< plastic deformation Fᵖ (solids)
  Real kappa = 0;                     ///< work hardening κ (solids)

  /// Normal velocity u = v_x.
  Real u() const { return v(0); }
  /// Normal stress σ_xx.
  Real sigmaN() const { return sigma(0, 0); }
  /// Pressure P = −tr σ / 3.
  Real pressure() const { return -sigma.trace() / 3.0; }
  /// True for vacuum.
  bool isVacuum() const { return material == kVacuum; }
};

/// Number of conserved components of a point state.
inline constexpr int kNumConserved = 25;

/// Conserved variables: [0] ρ, [1..3] ρv, [4] ρE with E = 𝓔 + ½v·v + Q (eqs. 92, 99),
/// [5] ρQ, [6..14] g (row-major), [15..23] ρFᵖ (row-major), [24] ρκ. Vacuum is all zero,
/// including g and ρFᵖ.
using Conserved = std::array<Real, kNumConserved>;

/// Names of the conserved components, for CSV headers ("rho", "mom_x", ...).
const std::array<std::string, kNumConserved>& conservedNames();

/// The conserved variables of a point state.
Conserved conserved(const PointState& s);

/// The x-flux of mass, momentum and energy, F = (ρu, ρu v − σ e_x, ρE u − (σ v)_x)
/// (eqs. 91, 93 in one dimension); components 5.. (ρQ, g, ρFᵖ, ρκ) are advective only
/// for ρQ and ρκ (ρQ u, ρκ u) and left zero for g and ρFᵖ, which the uniaxial
/// verification does not ledger.
Conserved flux(const PointState& s);

/// The solid-model view of a point state (ρ, v, 𝓔, g, Fᵖ, κ; eq. 93).
materials::SolidState toSolidState(const PointState& s);

/// A short description of a state for messages and docs ("rho=… u=… sigma_xx=…").
std::string describe(const PointState& s);

}  // namespace cesf::reference
