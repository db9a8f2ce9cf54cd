/// \file Presets.cpp
/// \brief Table I of Miller & Colella (2002) as named presets.

#include "materials/Presets.hpp"

#include <fmt/format.h>

#include "core/Error.hpp"

namespace cesf::materials {

// Table I, reacting gas (§5.2.1, "approximating PBX 9404").
GasParams pbx9404LikeGas() {
  GasParams p;
  p.E0 = 2.938e-5;  // kJ/g
  p.rho0 = 1.84;    // g/cc
  p.gamma = 2.85;
  p.Qdot0 = 100.0;  // kJ/(g µs) (printed kJ/g·s; reading notes)
  p.TR = 2000.0;    // K
  p.MW = 25.0;      // g/mol
  return p;
}

// Table I, elastically isotropic solid (§5.2.2, "oxygen-free annealed copper").
SolidParams copperSolid() {
  SolidParams p;
  p.rho0 = 8.93;      // g/cc
  p.K0S = 138.0;      // GPa (printed K'0S; reading notes)
  p.K0Sprime = 4.96;
  p.G0 = 46.9;        // GPa
  p.G0prime = 0.57;
  p.beta = 0.0;
  p.T0 = 300.0;       // K
  p.CV = 3.9e-4;      // kJ/(g K)
  p.gamma0 = 1.96;
  p.q = 1.0;
  p.sigmaY = 0.23;    // GPa
  p.theta0 = 0.12;    // GPa
  p.theta1 = 1.0;
  return p;
}

std::vector<std::string> gasPresetNames() { return {kPbx9404LikeName}; }
std::vector<std::string> solidPresetNames() { return {kCopperName}; }

GasParams gasPreset(const std::string& name) {
  if (name == kPbx9404LikeName) return pbx9404LikeGas();
  throw InputError(fmt::format("unknown gas preset \"{}\": known presets are \"{}\"", name,
                               fmt::join(gasPresetNames(), "\", \"")));
}

SolidParams solidPreset(const std::string& name) {
  if (name == kCopperName) return copperSolid();
  throw InputError(fmt::format("unknown solid preset \"{}\": known presets are \"{}\"", name,
                               fmt::join(solidPresetNames(), "\", \"")));
}

}  // namespace cesf::materials
