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

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/Registry.hpp"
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

/// A material model as the deck knows it: its name (`model = "..."`), one line about it,
/// its parameters as a variant of `[[material]]`, and how a validated table becomes the
/// model. A new model is its class (docs/adding-a-scheme.md), its parameter list and one
/// entry in materialModels() (MaterialsSchema.cpp).
struct MaterialModelEntry {
  std::string name;
  std::string description;
  /// Adds the model's keys to `material` as the variant `name` (description given).
  std::function<void(io::TableSpec& material, const MaterialModelEntry& self)> addKeys;
  /// The model of a validated `[[material]]` table: `preset` is the table's preset if it
  /// has one, `material` the table's name (for messages).
  std::function<MaterialDef(const toml::table& t, const std::optional<std::string>& preset, const std::string& material)>
      build;
};

/// Every material model, in the order of the deck reference.
Registry<MaterialModelEntry>& materialModels();

/// Adds the `[[material]]` section to `s` (for globalSchema(): app::registerModuleSchemas()):
/// one variant per entry of materialModels().
void registerMaterialKeys(io::Schema& s);

/// Builds the material of one validated `[[material]]` table. InputError naming the
/// parameter (and the material) when a parameter is missing or invalid.
MaterialDef buildMaterial(const toml::table& t);

/// Builds every `[[material]]` of a validated deck, in order; InputError on duplicate names.
std::vector<MaterialDef> buildMaterials(const toml::table& deck);

}  // namespace cesf::materials
