#include "fluid/FluidIntegrator.hpp"

namespace cesf::fluid {

std::vector<std::string> conservedNames() {
  return {"density", "momentum_x", "momentum_y", "momentum_z", "energy_density", "chemical_energy_density"};
}

}  // namespace cesf::fluid
