#pragma once
/// \file Presets.hpp
/// \brief Named parameter sets: the materials of Table I (Miller & Colella 2002).
///
/// The values are the project's own copy of Table I, in mm/µs/g/cc units (reading
/// notes: Q̇₀ in kJ/(g µs); the first solid row of Table I is K₀S, not K'₀S).

#include <string>
#include <vector>

#include "core/Real.hpp"
#include "materials/IdealGas.hpp"
#include "materials/SolidParams.hpp"

namespace cesf::materials {

/// Name of the Table I reacting gas preset.
inline constexpr const char* kPbx9404LikeName = "PBX-9404-like";
/// Name of the Table I copper preset.
inline constexpr const char* kCopperName = "copper";

/// Heat of reaction Q of the Table I gas [kJ/g], the initial Q of Tables II and V.
inline constexpr Real kPbx9404HeatOfReaction = 5.543;

/// Table I, "Reacting gas": 𝓔₀ = 2.938e-5 kJ/g, ρ₀ = 1.84 g/cc, γ_p = 2.85,
/// Q̇₀ = 100 kJ/(g µs), T_R = 2000 K, MW = 25 g/mol.
GasParams pbx9404LikeGas();

/// Table I, "Elastically isotropic solid" (copper): ρ₀ = 8.93 g/cc, K₀S = 138 GPa,
/// K'₀S = 4.96, G₀ = 46.9 GPa, G'₀ = 0.57, β = 0, T₀ = 300 K, C_V = 3.9e-4 kJ/(g K),
/// γ₀ = 1.96, q = 1, σ_Y = 0.23 GPa, ϑ₀ = 0.12 GPa, ϑ₁ = 1.
SolidParams copperSolid();

/// Names of the gas presets.
std::vector<std::string> gasPresetNames();
/// Names of the solid presets.
std::vector<std::string> solidPresetNames();
/// The gas preset `name`; InputError listing the known names otherwise.
GasParams gasPreset(const std::string& name);
/// The solid preset `name`; InputError listing the known names otherwise.
SolidParams solidPreset(const std::string& name);

}  // namespace cesf::materials
