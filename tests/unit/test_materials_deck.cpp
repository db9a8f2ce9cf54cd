// The [[material]] deck section: presets, overrides, range errors with file:line, and
// the models built from a validated deck.
#include <catch2/catch.hpp>

#include <string>

#include <toml++/toml.h>

#include "core/Error.hpp"
#include "io/Schema.hpp"
#include "materials/ElasticSolid.hpp"
#include "materials/IdealGas.hpp"
#include "materials/MaterialsSchema.hpp"

using namespace cesf;
using namespace cesf::materials;

namespace {

/// Validates `text` against a schema holding only [[material]]; returns the diagnostics.
std::string validate(const std::string& text, toml::table& deck) {
  io::Schema s;
  registerMaterialKeys(s);
  deck = toml::parse(std::string_view(text), std::string_view("deck.toml"));
  io::Diagnostics d("deck.toml");
  s.validate(deck, d);
  return d.str();
}

}  // namespace

TEST_CASE("deck: presets with overrides build the Table I materials", "[materials]") {
  toml::table deck;
  const std::string diags = validate(R"(
[[material]]
name = "explosive"
model = "reacting-ideal-gas"
preset = "PBX-9404-like"
Qdot0 = 0.0

[[material]]
name = "liner"
model = "elastic-plastic-solid"
preset = "copper"
sigma_Y = 0.3
)",
                                     deck);
  INFO(diags);
  REQUIRE(diags.empty());
  const auto mats = buildMaterials(deck);
  REQUIRE(mats.size() == 2);
  const auto* gas = dynamic_cast<const ReactingIdealGas*>(mats[0].fluid.get());
  REQUIRE(gas);
  CHECK(gas->params().gamma == 2.85);
  CHECK(gas->params().Qdot0 == 0.0);  // overridden: the inert variant
  const auto* cu = dynamic_cast<const ElasticPlasticSolid*>(mats[1].solid.get());
  REQUIRE(cu);
  CHECK(cu->params().sigmaY == 0.3);
  CHECK(cu->params().K0S == 138.0);
}

TEST_CASE("deck: invalid parameters are reported with file, line, key and range", "[materials]") {
  toml::table deck;
  const std::string d1 = validate(R"(
[[material]]
name = "liner"
model = "elastic-plastic-solid"
preset = "copper"
beta = 1.5
q = 0
G0 = -3.0
)",
                                  deck);
  CHECK_THAT(d1, Catch::Contains("deck.toml:6") && Catch::Contains("beta") && Catch::Contains("[0.0, 1.0]"));
  CHECK_THAT(d1, Catch::Contains("deck.toml:7") && Catch::Contains("non-zero"));
  CHECK_THAT(d1, Catch::Contains("deck.toml:8") && Catch::Contains("G0"));
  const std::string d2 = validate(R"(
[[material]]
name = "gas"
model = "reacting-ideal-gas"
gamma_p = 1.0
)",
                                  deck);
  CHECK_THAT(d2, Catch::Contains("gamma_p") && Catch::Contains("> 1"));
  CHECK_THAT(d2, Catch::Contains("E0 is required"));  // no preset: all parameters needed
  const std::string d3 = validate(R"(
[[material]]
name = "gas"
model = "reacting-ideal-gas"
preset = "copper"
)",
                                  deck);
  CHECK_THAT(d3, Catch::Contains("is not a preset of model reacting-ideal-gas"));
  // The model's own validation still guards a deck that skipped the schema.
  toml::table raw = toml::parse("name = \"x\"\nmodel = \"elastic-plastic-solid\"\npreset = \"copper\"\nq = 0.0\n");
  CHECK_THROWS_WITH(buildMaterial(raw), Catch::Contains("material \"x\"") && Catch::Contains("q = 0"));
}
