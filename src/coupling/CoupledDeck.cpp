#include "coupling/CoupledDeck.hpp"

#include <string>

#include "interface/InterfaceReconstruction.hpp"
#include "io/DeckSchema.hpp"

namespace cesf::coupling {

void registerCoupledKeys(io::Schema& s) {
  using io::KeySpec;
  using io::NumRange;
  io::TableSpec& c = s.addSection("coupled", "Two phases on one grid (§2): the [riemann] problem's left material as "
                                          "phase 0, its right one (or vacuum) as phase 1, coupled at their interface "
                                          "(run.physics = \"coupled\").",
                               io::Presence::Optional);
  c.add(KeySpec::string("contact", "two solids: stick (eq. 132: all velocity and traction components continuous) "
                                   "or slip (eq. 131: no shear traction, separation under tension)")
            .byDefault(std::string("stick"))
            .oneOf({"stick", "slip"}));
  c.add(KeySpec::real("vof_floor", "epsilon of eq. (27): fractions at or below it become 0, at or above 1 - epsilon 1")
            .byDefault(1e-7)
            .in(NumRange::closedOpen(0, 0.5)));
  c.add(KeySpec::string("interface_reconstruction", "the plane fit of the mixed cells (§3.1)")
            .byDefault(std::string("elvira"))
            .fromRegistry(interface::interfaceReconstructions()));
  c.add(KeySpec::boolean("velocity_correction", "the interface-velocity correction of the extended states, eqs. "
                                                 "(50)-(52): their velocity moved toward the interface's normal velocity "
                                                 "(off by default: docs/method.md)")
            .byDefault(false));
  c.add(KeySpec::string("interface_velocity",
                         "where the interface problems' velocity (eq. 153) enters the field that moves the fractions: "
                         "neighbourhood (the interface cells and their face neighbours, where the star state has matter "
                         "on each material side: eq. 28 then gives an interface cell's faces that velocity alone) or "
                         "cells (the interface cells only, their faces averaged with the neighbours' material "
                         "velocities by eq. 28; docs/method.md)")
            .byDefault(std::string("neighbourhood"))
            .oneOf({"neighbourhood", "cells"}));
  c.add(KeySpec::real("curl_diffusion", "nu of a solid phase's correction g <- g - nu h^2 curl(curl g^T) after each "
                                        "step in 2D and 3D (§6.2.3, as solid.curl_diffusion), in the cells whose "
                                        "neighbourhood is all solid; 0 turns it off")
            .byDefault(0.1)
            .in(NumRange::closed(0, 1.0 / 6.0)));
  c.add(KeySpec::reals("normal", "the normal n of the [riemann] plane (need not be unit): the interface is n.x = x0 "
                                 "with n unit, the left state on n.x < x0; the sides' states are given in the tube "
                                 "frame (v, g and Fp along n first) and rotated into the grid (eq. 126). Default: x")
            .optional()
            .withLength(io::Length::point()));
  io::addPhysicsSection(s, "coupled");
  s.addRule({"coupled-normal", "coupled.normal is not zero and lies in the grid's directions",
             [](io::RuleContext& ctx) { io::checkVectorInGrid(ctx, "coupled.normal"); }});
  s.addRule({"coupled-riemann", "run.physics = \"coupled\" needs a [riemann] section (its two sides are the phases)",
             [](io::RuleContext& ctx) {
               if (ctx.string("run.physics").value_or("") == "coupled" && !ctx.node("riemann"))
                 ctx.error("run.physics", "run.physics = \"coupled\" needs a [riemann] section: its left and right "
                                          "materials are the two phases");
             }});
}

}  // namespace cesf::coupling
