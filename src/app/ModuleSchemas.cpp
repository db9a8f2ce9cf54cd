#include "app/ModuleSchemas.hpp"

#include "fluid/FluidDeck.hpp"
#include "io/Schema.hpp"
#include "materials/MaterialsSchema.hpp"
#include "setup/RiemannDeck.hpp"

namespace cesf::app {

void registerModuleSchemas() {
  static const bool done = [] {
    io::Schema& s = io::globalSchema();
    materials::registerMaterialKeys(s);
    setup::registerRiemannKeys(s);
    fluid::registerFluidKeys(s);
    return true;
  }();
  (void)done;
}

}  // namespace cesf::app
