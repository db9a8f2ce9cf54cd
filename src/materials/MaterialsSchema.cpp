/// \file MaterialsSchema.cpp
/// \brief Registration of `[[material]]` and the construction of models from a deck.

#include "materials/MaterialsSchema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <set>

#include "core/Error.hpp"
#include "io/DeckSchema.hpp"
#include "materials/ElasticSolid.hpp"
#include "materials/IdealGas.hpp"
#include "materials/Presets.hpp"
#include "materials/StiffenedGas.hpp"

namespace cesf::materials {

namespace {

/// One deck parameter of a model: key, description with units, range, and where it goes.
template <class P>
struct Param {
  const char* key;
  const char* description;
  io::NumRange range;
  Real P::*member;
  bool nonZero = false;  ///< extra check: value ≠ 0 (q of eq. 112)
  bool defaulted = false;  ///< may be left out without a preset (the struct's default holds)
};

using io::NumRange;

const std::vector<Param<GasParams>>& gasParams() {
  static const std::vector<Param<GasParams>> v = {
      {"E0", "reference specific internal energy 𝓔₀, eq. (102) [kJ/g]", NumRange::greaterThan(0), &GasParams::E0},
      {"rho0", "reference density ρ₀, eq. (102) [g/cc]", NumRange::greaterThan(0), &GasParams::rho0},
      {"gamma_p", "polytropic index γ_p, eq. (102) [-]", NumRange::greaterThan(1), &GasParams::gamma},
      {"Qdot0", "reaction rate Q̇₀ above T_R, eq. (106) [kJ/(g µs)]", NumRange::atLeast(0), &GasParams::Qdot0},
      {"T_R", "ignition temperature T_R, eq. (106) [K]", NumRange::atLeast(0), &GasParams::TR},
      {"MW", "molecular weight, R = 8.314 J/(mol K)/MW [g/mol]", NumRange::greaterThan(0), &GasParams::MW},
  };
  return v;
}

const std::vector<Param<SolidParams>>& solidParams() {
  static const std::vector<Param<SolidParams>> v = {
      {"rho0", "zero-pressure density ρ₀ [g/cc]", NumRange::greaterThan(0), &SolidParams::rho0},
      {"K0S", "isentropic bulk modulus K₀S, eq. (109) [GPa]", NumRange::greaterThan(0), &SolidParams::K0S},
      {"K0S_prime", "dK_S/dP at zero pressure K'₀S, eq. (109) [-]", NumRange::greaterThan(1), &SolidParams::K0Sprime},
      {"G0", "shear modulus G₀, eq. (114) [GPa]", NumRange::greaterThan(0), &SolidParams::G0},
      {"G0_prime", "dG/dP at zero pressure G'₀, eq. (114) [-]", NumRange{}, &SolidParams::G0prime},
      {"beta", "shear-potential symmetry β, eq. (113) [-]", NumRange::closed(0, 1), &SolidParams::beta},
      {"T0", "reference temperature T₀, eq. (111) [K]", NumRange::greaterThan(0), &SolidParams::T0},
      {"CV", "heat capacity C_V, eq. (111) [kJ/(g K)]", NumRange::greaterThan(0), &SolidParams::CV},
      {"gamma0", "Grüneisen parameter γ₀, eq. (112) [-]", NumRange{}, &SolidParams::gamma0},
      {"q", "Grüneisen exponent q (≠ 0), eq. (112) [-]", NumRange{}, &SolidParams::q, true},
      {"sigma_Y", "yield stress σ_Y, eq. (118) [GPa]", NumRange::greaterThan(0), &SolidParams::sigmaY},
      {"theta0", "work-hardening modulus ϑ₀, eq. (116) [GPa]", NumRange::atLeast(0), &SolidParams::theta0},
      {"theta1", "work-hardening rate ϑ₁, eq. (116) [-]", NumRange::greaterThan(0), &SolidParams::theta1},
  };
  return v;
}

const std::vector<Param<IdealGasParams>>& idealParams() {
  static const std::vector<Param<IdealGasParams>> v = {
      {"gamma", "γ [-] (required)", NumRange::greaterThan(1), &IdealGasParams::gamma},
      {"CV", "heat capacity C_V [kJ/(g K)], for the temperature (default 0.718e-3, air)", NumRange::greaterThan(0),
       &IdealGasParams::CV, false, true},
      {"rho0", "reference density of the entropy [g/cc] (default 1)", NumRange::greaterThan(0), &IdealGasParams::rho0,
       false, true},
      {"E0", "specific internal energy at the entropy's reference state [kJ/g] (default 1)", NumRange::greaterThan(0),
       &IdealGasParams::E0, false, true},
  };
  return v;
}

const std::vector<Param<StiffenedGasParams>>& stiffenedParams() {
  static const std::vector<Param<StiffenedGasParams>> v = {
      {"gamma", "γ [-]", NumRange::greaterThan(1), &StiffenedGasParams::gamma},
      {"p_inf", "stiffening pressure P∞ [GPa]", NumRange::atLeast(0), &StiffenedGasParams::pInf},
      {"CV", "heat capacity C_V [kJ/(g K)]", NumRange::greaterThan(0), &StiffenedGasParams::CV},
      {"rho0", "reference density [g/cc]", NumRange::greaterThan(0), &StiffenedGasParams::rho0},
      {"E0", "thermal energy 𝓔 − P∞/ρ at the reference state [kJ/g]", NumRange::greaterThan(0), &StiffenedGasParams::E0},
  };
  return v;
}

std::string checkNonZero(const toml::node& n) {
  const auto v = n.value<double>();
  return (v && *v == 0.0) ? "must be non-zero" : "";
}

template <class P>
void addVariant(io::TableSpec& t, const char* model, const char* description, const std::vector<Param<P>>& params,
                const std::vector<std::string>& presets) {
  io::Variant& v = t.addVariant(model, description);
  for (const auto& p : params) {
    io::KeySpec k = io::KeySpec::real(p.key, p.description).optional();
    if (!p.range.unbounded()) k.in(p.range);
    if (p.nonZero) k.check("non-zero", checkNonZero);
    v.add(std::move(k));
  }
  // Without a preset, every parameter must be given; a preset must belong to the model.
  v.addCheck({fmt::format("without `preset`, the {} parameters without a default are required; `preset` is one of {}", model,
                          fmt::join(presets, ", ")),
              [params, presets, model = std::string(model)](io::RuleContext& c, const std::string& path) {
                const auto preset = c.string(path + ".preset");
                // A name that is no preset at all is already reported by the key's oneOf check.
                const auto gases = gasPresetNames(), solids = solidPresetNames();
                const bool known = preset && (std::find(gases.begin(), gases.end(), *preset) != gases.end() ||
                                              std::find(solids.begin(), solids.end(), *preset) != solids.end());
                if (preset && !known) return;
                if (preset) {
                  bool ok = false;
                  for (const auto& p : presets) ok = ok || p == *preset;
                  if (!ok)
                    c.error(path + ".preset",
                            fmt::format("{}.preset = \"{}\" is not a preset of model {}: allowed {}", path, *preset, model,
                                        presets.empty() ? std::string("none") : fmt::format("\"{}\"", fmt::join(presets, "\", \""))));
                  return;
                }
                for (const auto& p : params)
                  if (!p.defaulted && !c.node(path + "." + p.key))
                    c.error(path, fmt::format("{}.{} is required (no preset given for model \"{}\")", path, p.key, model));
              }});
}

template <class P>
P readParams(const toml::table& t, P base, const std::vector<Param<P>>& params, bool havePreset,
             const std::string& name) {
  for (const auto& p : params) {
    if (auto v = t[std::string_view(p.key)].value<double>())
      base.*(p.member) = *v;
    else if (!havePreset && !p.defaulted)
      throw InputError(fmt::format("material \"{}\": parameter {} is required (no preset given)", name, p.key));
  }
  return base;
}

/// The entry of a model without presets: its parameters as a variant of [[material]],
/// and `make(params)` its EOS; a preset named for it is refused.
template <class P, class Make>
MaterialModelEntry presetlessModel(const char* model, const char* description, const std::vector<Param<P>>& params,
                                   Make make) {
  return {model, description,
          [&params](io::TableSpec& m, const MaterialModelEntry& e) {
            addVariant(m, e.name.c_str(), e.description.c_str(), params, {});
          },
          [&params, make, model = std::string(model)](const toml::table& t, const std::optional<std::string>& preset,
                                                       const std::string& name) {
            if (preset) throw InputError(fmt::format("preset \"{}\" is not a {} preset (there are none)", *preset, model));
            return MaterialDef{name, model, make(readParams(t, P{}, params, false, name)), nullptr};
          }};
}

}  // namespace

Registry<MaterialModelEntry>& materialModels() {
  static Registry<MaterialModelEntry> r(
      "material model",
      {
          {"reacting-ideal-gas", "Reacting ideal gas, eqs. (102)-(106).",
           [](io::TableSpec& m, const MaterialModelEntry& e) {
             addVariant(m, e.name.c_str(), e.description.c_str(), gasParams(), gasPresetNames());
           },
           [](const toml::table& t, const std::optional<std::string>& preset, const std::string& name) {
             const GasParams p = readParams(t, preset ? gasPreset(*preset) : GasParams{}, gasParams(), preset.has_value(), name);
             return MaterialDef{name, "reacting-ideal-gas", std::make_shared<ReactingIdealGas>(p), nullptr};
           }},
          {"elastic-plastic-solid", "Elastically isotropic elastic-plastic solid, eqs. (107)-(122).",
           [](io::TableSpec& m, const MaterialModelEntry& e) {
             addVariant(m, e.name.c_str(), e.description.c_str(), solidParams(), solidPresetNames());
           },
           [](const toml::table& t, const std::optional<std::string>& preset, const std::string& name) {
             const SolidParams p =
                 readParams(t, preset ? solidPreset(*preset) : SolidParams{}, solidParams(), preset.has_value(), name);
             return MaterialDef{name, "elastic-plastic-solid", nullptr, std::make_shared<ElasticPlasticSolid>(p)};
           }},
          presetlessModel("ideal-gas", "Ideal gas P = (γ-1)ρ𝓔 (eqs. 102-105 without chemistry).", idealParams(),
                          [](const IdealGasParams& p) -> std::shared_ptr<const FluidEos> {
                            return std::make_shared<ReactingIdealGas>(p.asGasParams(), "ideal-gas");
                          }),
          presetlessModel("stiffened-gas", "Stiffened gas P = (γ-1)ρ𝓔 - γP∞ (docs/adding-a-scheme.md).",
                          stiffenedParams(), [](const StiffenedGasParams& p) -> std::shared_ptr<const FluidEos> {
                            return std::make_shared<StiffenedGas>(p);
                          }),
      });
  return r;
}

void registerMaterialKeys(io::Schema& s) {
  io::TableSpec& m = s.addArraySection("material", "A material model: a named EOS/constitutive model with "
                                                   "parameters from a preset (Table I) and overrides.");
  m.add(io::KeySpec::string("name", "name of the material, used by phases and regions")
            .required()
            .check("identifier", io::checkIdentifier));
  m.setDiscriminator("model", "the material model");
  std::vector<std::string> all = gasPresetNames();
  for (const auto& n : solidPresetNames()) all.push_back(n);
  m.add(io::KeySpec::string("preset", "named parameter set (Table I); keys given here override it")
            .optional()
            .oneOf(all));
  // One variant per registered model (materialModels()).
  for (const MaterialModelEntry& e : materialModels().entries()) e.addKeys(m, e);
}

MaterialDef buildMaterial(const toml::table& t) {
  const std::string name = t["name"].value_or(std::string("?"));
  const std::string model = t["model"].value_or(std::string());
  const auto preset = t["preset"].value<std::string>();
  try {
    return materialModels().get(model).build(t, preset, name);
  } catch (const InputError& e) {
    throw InputError(fmt::format("material \"{}\": {}", name, e.what()));
  }
}

std::vector<MaterialDef> buildMaterials(const toml::table& deck) {
  std::vector<MaterialDef> out;
  std::set<std::string> names;
  if (const toml::array* arr = deck["material"].as_array()) {
    for (const toml::node& n : *arr) {
      const toml::table* t = n.as_table();
      if (!t) throw InputError("[[material]] entries must be tables");
      MaterialDef d = buildMaterial(*t);
      if (!names.insert(d.name).second) throw InputError(fmt::format("material \"{}\" is defined twice", d.name));
      out.push_back(std::move(d));
    }
  }
  return out;
}

}  // namespace cesf::materials
