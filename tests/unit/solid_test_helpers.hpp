#pragma once
/// \file solid_test_helpers.hpp
/// \brief Copper states and the oracle's material descriptions (copper, an inert gas) for the
/// solid-phase and coupling tests.

#include "PointState.hpp"
#include "Riemann.hpp"
#include "SolidCurve.hpp"
#include "materials/Presets.hpp"

namespace cesf::testing {

/// The copper preset as a material of the exact oracle.
inline reference::MaterialSpec copperSpec() {
  reference::MaterialSpec m;
  m.kind = reference::MaterialSpec::Kind::Solid;
  m.name = "copper";
  m.solid = materials::copperSolid();
  return m;
}

/// The PBX-like gas of Table I made inert (Q̇₀ = 0), with polytropic index gamma, as a
/// material of the exact oracle.
inline reference::MaterialSpec inertGasSpec(Real gamma = 2.85) {
  reference::MaterialSpec m;
  m.kind = reference::MaterialSpec::Kind::Gas;
  m.name = "inert gas";
  m.gas = materials::pbx9404LikeGas();
  m.gas.Qdot0 = 0;
  m.gas.gamma = gamma;
  return m;
}

/// Copper with g = gScale·I (isotropically compressed for gScale > 1), velocity v, at the
/// reference entropy (zero thermal energy).
inline reference::PointState copperAt(Real gScale, const materials::Vec3& v) {
  return reference::solidStateZeroThermal(materials::copperSolid(), v, gScale * materials::Mat3::Identity(),
                                          materials::Mat3::Identity(), 0.0);
}

}  // namespace cesf::testing
