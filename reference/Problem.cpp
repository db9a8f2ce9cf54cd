#include "Problem.hpp"

#include <cmath>
#include <fmt/format.h>

#include "GasCurve.hpp"
#include "SolidCurve.hpp"
#include "core/Error.hpp"
#include "materials/ElasticSolid.hpp"
#include "materials/IdealGas.hpp"
#include "materials/MaterialsSchema.hpp"
#include "setup/RiemannDeck.hpp"

namespace cesf::reference {
namespace {

using materials::MaterialDef;

MaterialSpec specOf(const std::string& name, const std::vector<MaterialDef>& defs, const std::string& key) {
  MaterialSpec m;
  m.name = name;
  if (name == "vacuum") return m;
  for (const MaterialDef& d : defs) {
    if (d.name != name) continue;
    if (const auto* gas = dynamic_cast<const materials::ReactingIdealGas*>(d.fluid.get())) {
      m.kind = MaterialSpec::Kind::Gas;
      m.gas = gas->params();
      return m;
    }
    if (const auto* solid = dynamic_cast<const materials::ElasticPlasticSolid*>(d.solid.get())) {
      m.kind = MaterialSpec::Kind::Solid;
      m.solid = solid->params();
      return m;
    }
    throw InputError(fmt::format("{} = \"{}\": model \"{}\" has no exact wave curve (the oracles cover the "
                                 "reacting ideal gas and the elastic-plastic solid)",
                                 key, name, d.model));
  }
  throw InputError(fmt::format("{} = \"{}\" names no [[material]]", key, name));
}

PointState stateOf(const MaterialSpec& m, const setup::RiemannSide& s, const std::string& key) {
  try {
    switch (m.kind) {
      case MaterialSpec::Kind::Vacuum: return PointState{};
      case MaterialSpec::Kind::Gas: {
        const materials::ReactingIdealGas eos(m.gas);
        const Real rho = *s.rho;
        const Real p = s.p ? *s.p : eos.pressure(rho, *s.e);
        return gasState(m.gas, rho, s.v, p, s.Q);
      }
      case MaterialSpec::Kind::Solid: {
        const materials::ElasticPlasticSolid model(m.solid);
        Mat3 g = Mat3::Identity();
        if (s.g) g = s.g->asDiagonal();
        else if (s.rho) g = std::cbrt(*s.rho / m.solid.rho0) * Mat3::Identity();  // Tables II, III (reading notes)
        const Mat3 Fp = s.Fp.asDiagonal();
        const Real e = s.e ? *s.e : model.energyWithZeroThermal(g, Fp, s.kappa);  // eq. (121), 𝓔_t = 0
        return solidState(m.solid, s.v, g, Fp, s.kappa, e);
      }
    }
  } catch (const RunError& e) {
    throw InputError(fmt::format("{}: the state is outside the model: {}", key, e.what()));
  }
  return PointState{};
}

}  // namespace

ExactProblem problemFromDeck(const io::Deck& deck) {
  const setup::RiemannSetup r = setup::readRiemann(deck);
  const std::vector<MaterialDef> defs = materials::buildMaterials(deck.resolved());
  ExactProblem p;
  p.x0 = r.x0;
  p.options.stick = r.stick;
  p.leftMaterial = specOf(r.left.material, defs, "riemann.left.material");
  p.rightMaterial = specOf(r.right.material, defs, "riemann.right.material");
  p.left = stateOf(p.leftMaterial, r.left, "riemann.left");
  p.right = stateOf(p.rightMaterial, r.right, "riemann.right");
  p.left.material = p.leftMaterial.kind == MaterialSpec::Kind::Vacuum ? kVacuum : 0;
  p.right.material = p.rightMaterial.kind == MaterialSpec::Kind::Vacuum ? kVacuum : 1;
  return p;
}

}  // namespace cesf::reference
