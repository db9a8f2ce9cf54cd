// Explicit instantiations of the fluid integrator and its initial data for D = 1.
#include "fluid/FluidInitImpl.hpp"
#include "fluid/FluidIntegratorImpl.hpp"

template class cesf::hydro::UnsplitGodunov<1, cesf::fluid::FluidPhysics>;
template class cesf::hydro::LevelIntegrator<1, cesf::fluid::FluidPhysics>;
template class cesf::fluid::FluidIntegrator<1>;
template void cesf::fluid::fillFluidInit<1>(cesf::LevelData<1>&, const cesf::io::Deck&,
                                             const cesf::materials::FluidEos&);
