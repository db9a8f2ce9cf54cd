// Explicit instantiations of the fluid integrator and its initial data for D = 2.
#include "fluid/FluidInitImpl.hpp"
#include "fluid/FluidIntegratorImpl.hpp"

template class cesf::hydro::UnsplitGodunov<2, cesf::fluid::FluidPhysics>;
template class cesf::hydro::LevelIntegrator<2, cesf::fluid::FluidPhysics>;
template class cesf::fluid::FluidIntegrator<2>;
template void cesf::fluid::fillFluidInit<2>(cesf::LevelData<2>&, const cesf::io::Deck&,
                                             const cesf::materials::FluidEos&);
