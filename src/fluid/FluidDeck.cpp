#include "fluid/FluidDeck.hpp"

#include <fmt/format.h>

#include "fluid/Reconstruction.hpp"
#include "fluid/riemann/RiemannSolvers.hpp"
#include "io/DeckSchema.hpp"

namespace cesf::fluid {
namespace {

using io::KeySpec;
using io::Length;
using io::NumRange;
using io::TableSpec;

// The keys of a gas state (background, region, wave background).
template <class T>
void addStateKeys(T& t, bool required) {
  auto rho = KeySpec::real("rho", "density [g/cc]").in(NumRange::greaterThan(0));
  auto p = KeySpec::real("p", "pressure [GPa]").in(NumRange::greaterThan(0));
  if (required) {
    rho.required();
    p.required();
  } else {
    rho.optional();
    p.optional();
  }
  t.add(rho);
  t.add(p);
  t.add(KeySpec::reals("v", "velocity [km/s]").byDefaultEach(0.0).withLength(Length::point()));
  t.add(KeySpec::real("Q", "chemical energy still to be released [kJ/g], eq. (92)")
            .byDefault(0.0)
            .in(NumRange::atLeast(0)));
}

}  // namespace

void registerFluidKeys(io::Schema& s) {
  TableSpec& f = s.addSection("fluid", "Single-phase gas dynamics: unsplit PPM with characteristic tracing and "
                                       "a Riemann solver, §4.2 (run.physics = \"fluid\").",
                                io::Presence::Optional);
  f.add(KeySpec::string("material", "the [[material]] of the gas (a fluid model)").required());
  f.add(KeySpec::string("reconstruction", "reconstruction of the predictor states")
            .byDefault(std::string("ppm"))
            .fromRegistry(fluidReconstructions()));
  // The names and their descriptions from the registry (RiemannSolvers.cpp).
  f.add(KeySpec::string("riemann_solver", "face Riemann solver")
            .byDefault(std::string("colella-glaz"))
            .fromRegistry(riemannSolvers()));
  f.add(KeySpec::boolean("flattening", "multidimensional flattening of eqs. (74)-(78) near strong shocks")
            .byDefault(true));
  f.add(KeySpec::boolean("split", "dimensionally split sweeps instead of the unsplit CTU (for comparisons)")
            .byDefault(false));
  f.add(KeySpec::reals("body_force", "body-force acceleration g in the sources of eq. (63) [mm/us^2]")
            .byDefaultEach(0.0)
            .withLength(Length::point()));
  f.add(KeySpec::boolean("trace_reaction",
                         "add the reaction's half-step release to the traced states (eq. 86); off by default: "
                         "with a threshold rate it burns the face states of the front cell and runs the "
                         "detonation ahead (docs/method.md)")
            .byDefault(false));

  auto init = TableSpec::make("The initial state of the gas.");
  init->setDiscriminator("kind", "kind of initial data");
  init->addVariant("riemann", "The two states of [riemann], meeting at the plane axis = x0.")
      .add(KeySpec::string("axis", "the axis normal to the initial interface").byDefault(std::string("x")).oneOf(
          {"x", "y", "z"}));
  {
    io::Variant& w = init->addVariant("wave", "A small sound or entropy wave on a uniform background: "
                                              "q = q0 + amplitude sin(2π k·(x − lo)/L) along the wave's eigenvector.");
    w.add(KeySpec::string("wave", "sound: the u + c family; entropy: a density wave at rest in the flow")
              .byDefault(std::string("sound"))
              .oneOf({"sound", "entropy"}));
    w.add(KeySpec::real("amplitude", "relative amplitude of the density perturbation [-]")
              .byDefault(1e-5)
              .in(NumRange::greaterThan(0)));
    w.add(KeySpec::integers("wavevector", "whole periods across the domain in x, y, z [-]")
              .required()
              .withLength(Length::point()));
    addStateKeys(w, true);
  }
  io::addRegionsVariant(*init, [](auto& t) { addStateKeys(t, true); });
  f.add(KeySpec::table("init", init, "the initial data").required());

  io::addPhysicsSection(s, "fluid");
  s.addRule({"fluid-wave-in-grid", "a wave's wavevector has no components outside the grid directions",
             [](io::RuleContext& c) {
               if (c.string("fluid.init.kind").value_or("") != "wave") return;
               auto k = c.reals("fluid.init.wavevector");
               if (!k) return;
               for (std::size_t d = static_cast<std::size_t>(c.dim()); d < k->size(); ++d)
                 if ((*k)[d] != 0.0)
                   c.error("fluid.init.wavevector",
                           fmt::format("fluid.init.wavevector[{}] = {} must be 0 with run.dim = {}", d, (*k)[d],
                                       c.dim()));
             }});
  s.addRule({"fluid-material", "fluid.material names a fluid [[material]]; a riemann init needs [riemann] with "
                               "that material on both sides",
             [](io::RuleContext& c) {
               io::checkSinglePhaseMaterial(
                   c, "fluid", [](const std::string& m) { return m != "elastic-plastic-solid"; },
                   [](const std::string&) { return std::string("is a solid, not a fluid"); });
             }});
}

}  // namespace cesf::fluid
