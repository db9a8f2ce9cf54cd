/// \file RunFluid.cpp
/// \brief Deck → fluid options and EOS.

#include <fmt/format.h>

#include "app/RunFluidImpl.hpp"

namespace cesf::app {

fluid::FluidOptions fluidOptions(const io::Deck& deck) {
  fluid::FluidOptions o;
  o.reconstruction = fluid::parseReconstruction(deck.getString("fluid.reconstruction"));
  o.riemann = &fluid::riemannSolver(deck.getString("fluid.riemann_solver"));
  o.flattening.enabled = deck.getBool("fluid.flattening");
  o.split = deck.getBool("fluid.split");
  const auto g = deck.getReals("fluid.body_force");
  o.bodyForce = materials::Vec3(g[0], g[1], g[2]);
  o.traceReaction = deck.getBool("fluid.trace_reaction");
  return o;
}

std::shared_ptr<const materials::FluidEos> fluidEos(const io::Deck& deck) {
  const std::string name = deck.getString("fluid.material");
  for (const auto& m : materials::buildMaterials(deck.resolved()))
    if (m.name == name) {
      if (!m.fluid) throw InputError(fmt::format("fluid.material = \"{}\" is not a fluid", name));
      return m.fluid;
    }
  throw InputError(fmt::format("fluid.material = \"{}\" names no [[material]]", name));
}

}  // namespace cesf::app
