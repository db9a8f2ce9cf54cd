#pragma once
/// \file FluidIntegrator.hpp
/// \brief A level of the single-phase fluid: the level integrator of hydro/ with the
/// fluid Physics (ghost filling, the CFL step of §5.4, the unsplit PPM step of §4.2).

#include <string>
#include <vector>

#include "fluid/FluidPhysics.hpp"
#include "grid/LevelData.hpp"
#include "grid/PhysBC.hpp"
#include "hydro/LevelIntegrator.hpp"

namespace cesf::fluid {

/// How the conserved components mirror at a reflecting wall or symmetry plane:
/// ρ, ρE, ρQ even; ρv_a odd under the mirror normal to a (FluidPhysics::parities).
inline std::vector<Parity> fluidParities() { return FluidPhysics::parities(); }

/// Names of the conserved components for plotfiles ("density", "momentum_x", …).
std::vector<std::string> conservedNames();

/// The single-phase fluid on one level: hydro::LevelIntegrator with FluidPhysics, split
/// sweeps when the options ask for them.
template <int D>
class FluidIntegrator : public hydro::LevelIntegrator<D, FluidPhysics> {
 public:
  /// Keeps references to `phys` and `bc`, which must outlive the integrator.
  FluidIntegrator(const FluidPhysics& phys, const PhysBC<D>& bc)
      : hydro::LevelIntegrator<D, FluidPhysics>(phys, bc, phys.options().split) {}
};

}  // namespace cesf::fluid
