#pragma once
/// \file MaterialsSchema.hpp
/// \brief The deck's `[[material]]` section: a named material, its model, an optional
/// preset (Table I) and parameter overrides; and the builder of material models.
///
/// \code
///   [[material]]
///   name = "liner"
///   model = "elastic-plastic-solid"   # or "reacting-ideal-gas", "stiffened-gas"
///   preset = "copper"                 # optional; without it every parameter is required
///   sigma_Y = 0.3                     # any parameter may override the preset
/// \endcode
/// Ranges are checked when the deck is validated (file:line messages); the model's own
/// validation (e.g. q ≠ 0) runs again when it is built.

#include <memory>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "io/Schema.hpp"
#include "materials/MaterialModel.hpp"

namespace cesf::materials {

/// A material built from one `[[material]]` table: exactly one of fluid / solid is set.
struct MaterialDef {
  std::string name;                          ///< the deck's name
  std::string model;                         ///< model name
  std::shared_ptr<const FluidEos> fluid;     ///< fluid models
  std::shared_ptr<const SolidModel> solid;   ///< solid models
};

/// Adds the `[[material]]` section to `s` (for globalSchema(): app::registerModuleSchemas()).
void registerMaterialKeys(io::Schema& s);

/// Builds the material of one validated `[[material]]` table. InputError naming the
/// parameter (and the material) when a parameter is missing or invalid.
MaterialDef buildMaterial(const toml::table& t);

/// Builds every `[[material]]` of a validated deck, in order; InputError on duplicate names.
std::vector<MaterialDef> buildMaterials(const toml::table& deck);

}  // namespace cesf::materials
