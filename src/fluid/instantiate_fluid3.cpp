// Explicit instantiations of the fluid integrator and its initial data for D = 3.
#include "fluid/FluidInitImpl.hpp"
#include "fluid/FluidIntegratorImpl.hpp"

template class cesf::hydro::UnsplitGodunov<3, cesf::fluid::FluidPhysics>;
template class cesf::hydro::LevelIntegrator<3, cesf::fluid::FluidPhysics>;
template class cesf::fluid::FluidIntegrator<3>;
template void cesf::fluid::fillFluidInit<3>(cesf::LevelData<3>&, const cesf::io::Deck&,
                                             const cesf::materials::FluidEos&);
