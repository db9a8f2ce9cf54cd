#include "app/ModuleSchemas.hpp"

#include "coupling/CoupledDeck.hpp"
#include "fluid/FluidDeck.hpp"
#include "interface/VofDeck.hpp"
#include "io/Schema.hpp"
#include "materials/MaterialsSchema.hpp"
#include "setup/RiemannDeck.hpp"
#include "solid/SolidDeck.hpp"

namespace cesf::app {

void registerModuleSchemas() {
  static const bool done = [] {
    io::Schema& s = io::globalSchema();
    materials::registerMaterialKeys(s);
    setup::registerRiemannKeys(s);
    fluid::registerFluidKeys(s);
    solid::registerSolidKeys(s);
    interface::registerVofKeys(s);
    coupling::registerCoupledKeys(s);
    return true;
  }();
  (void)done;
}

}  // namespace cesf::app
