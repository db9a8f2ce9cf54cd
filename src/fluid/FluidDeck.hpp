#pragma once
/// \file FluidDeck.hpp
/// \brief The deck's `[fluid]` section: the single-phase gas-dynamics integrator of §4.2
/// (run.physics = "fluid") and its initial data.
///
/// \code
///   [fluid]
///   material = "gas"                  # a fluid [[material]]
///   reconstruction = "ppm"            # "ppm" (§4.2.2), "plm", "godunov"
///   riemann_solver = "colella-glaz"   # "colella-glaz", "hllc", "exact"
///   flattening = true                 # eqs. (74)–(78)
///   [fluid.init]
///   kind = "riemann"                  # the [riemann] problem along `axis`
///   axis = "x"
/// \endcode
/// Other initial data: kind = "wave" (a sound or entropy wave on a uniform background),
/// kind = "regions" (a background state and `[[fluid.init.region]]` shapes with their states).

#include "io/Schema.hpp"

namespace cesf::fluid {

/// Adds `[fluid]` (and run.physics = "fluid") to `s`.
void registerFluidKeys(io::Schema& s);

}  // namespace cesf::fluid
