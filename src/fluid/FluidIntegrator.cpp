#include "fluid/FluidIntegrator.hpp"

namespace cesf::fluid {

std::vector<Parity> fluidParities() {
  return {Parity::scalar(), Parity::vector(0), Parity::vector(1), Parity::vector(2), Parity::scalar(),
          Parity::scalar()};
}

std::vector<std::string> conservedNames() {
  return {"density", "momentum_x", "momentum_y", "momentum_z", "energy_density", "chemical_energy_density"};
}

}  // namespace cesf::fluid
