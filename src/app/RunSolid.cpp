/// \file RunSolid.cpp
/// \brief Deck → solid options and model.

#include <fmt/format.h>

#include "app/RunSolidImpl.hpp"
#include "materials/MaterialsSchema.hpp"

namespace cesf::app {

solid::SolidOptions solidOptions(const io::Deck& deck) {
  solid::SolidOptions o;
  o.reconstruction = solid::parseSolidReconstruction(deck.getString("solid.reconstruction"));
  o.flattening.enabled = deck.getBool("solid.flattening");
  o.flattening.Z0 = deck.getReal("solid.flattening_z0");
  o.flattening.Z1 = deck.getReal("solid.flattening_z1");
  o.detgRelaxation = deck.getReal("solid.detg_relaxation");
  o.traceSource = deck.getBool("solid.trace_source");
  o.plasticShockMinmod = deck.getString("solid.plastic_shock_limiter") == "minmod";
  o.returnCorrectedStates = deck.getBool("solid.return_corrected_states");
  o.tractionIncrement = deck.getBool("solid.traction_increment");
  return o;
}

std::shared_ptr<const materials::ElasticPlasticSolid> solidModel(const io::Deck& deck) {
  const std::string name = deck.getString("solid.material");
  for (const auto& m : materials::buildMaterials(deck.resolved()))
    if (m.name == name) {
      auto s = std::dynamic_pointer_cast<const materials::ElasticPlasticSolid>(m.solid);
      if (!s) throw InputError(fmt::format("solid.material = \"{}\" is not an elastic-plastic solid", name));
      return s;
    }
  throw InputError(fmt::format("solid.material = \"{}\" names no [[material]]", name));
}

}  // namespace cesf::app
