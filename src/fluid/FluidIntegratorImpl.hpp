#pragma once
/// \file FluidIntegratorImpl.hpp
/// \brief Everything FluidIntegrator<D> needs instantiated: the level integrator and the
/// box kernels of the fluid.

#include "fluid/FluidIntegrator.hpp"
#include "fluid/FluidPhysicsImpl.hpp"
#include "hydro/LevelIntegratorImpl.hpp"
