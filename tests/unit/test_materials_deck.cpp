// The [[material]] deck section: presets, overrides, range errors with file:line, and
// the models built from a validated deck.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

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

/// The materials of a deck that must validate without a diagnostic.
std::vector<MaterialDef> buildValid(const std::string& text) {
  toml::table deck;
  const std::string diags = validate(text, deck);
  INFO(diags);
  REQUIRE(diags.empty());
  return buildMaterials(deck);
}

}  // namespace

TEST_CASE("deck: presets with overrides build the Table I materials", "[materials]") {
  const auto mats = buildValid(R"(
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
)");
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

TEST_CASE("deck: the plain ideal gas by its own name", "[materials]") {
  // model = "ideal-gas" with γ and C_V: P = (γ − 1)ρ𝓔 and c² = γP/ρ (eqs. 103, 80) as
  // the reacting gas of the same γ gives them (bitwise: the fluid solvers and the oracle
  // see the same gas), T = 𝓔/C_V (eq. 104 with eq. 105's C_V), no reaction at any T.
  const auto mats = buildValid(R"(
[[material]]
name = "air"
model = "ideal-gas"
gamma = 1.4
CV = 0.718e-3

[[material]]
name = "old"
model = "reacting-ideal-gas"
preset = "PBX-9404-like"
gamma_p = 1.4
Qdot0 = 0.0
)");
  const auto* air = dynamic_cast<const ReactingIdealGas*>(mats[0].fluid.get());
  const auto* old = dynamic_cast<const ReactingIdealGas*>(mats[1].fluid.get());
  REQUIRE(air);
  REQUIRE(old);
  CHECK(air->modelName() == "ideal-gas");
  for (Real rho : {0.125, 1.0, 7.5})
    for (Real e : {1e-3, 2.5, 40.0}) {
      CHECK(air->pressure(rho, e) == old->pressure(rho, e));
      CHECK(air->soundSpeedSquared(rho, e) == old->soundSpeedSquared(rho, e));
      CHECK(air->pressure(rho, e) == Approx(0.4 * rho * e).epsilon(1e-15));
      CHECK(air->temperature(rho, e) == Approx(e / 0.718e-3).epsilon(1e-14));
      CHECK(air->reactionRate(rho, e) == 0.0);
    }
  // γ is required; a preset is refused (there are none).
  toml::table bad;
  CHECK_THAT(validate("[[material]]\nname = \"x\"\nmodel = \"ideal-gas\"\nCV = 1e-3\n", bad),
             Catch::Contains("material[0].gamma is required"));
  CHECK_THROWS_WITH(buildMaterials(bad), Catch::Contains("gamma is required"));
}
