#include "solid/SolidDeck.hpp"

#include <cmath>

#include <fmt/format.h>

#include "io/DeckSchema.hpp"
#include "solid/SolidPhysics.hpp"

namespace cesf::solid {
namespace {

using io::KeySpec;
using io::Length;
using io::NumRange;
using io::TableSpec;

// The keys of a solid state (background, region, wave background): uniaxial strain
// along the axes (g and Fᵖ diagonal), as the [riemann] sides. `withEnergy`: the state
// may give 𝓔; otherwise its thermal energy is zero (eq. 121).
template <class T>
void addStateKeys(T& t, bool withEnergy) {
  t.add(KeySpec::reals("v", "velocity [km/s]").byDefaultEach(0.0).withLength(Length::point()));
  t.add(KeySpec::real("rho", "density [g/cc]: sets g = (rho/rho0)^(1/3) I (eq. 96); default rho0")
            .optional()
            .in(NumRange::greaterThan(0)));
  t.add(KeySpec::reals("g", "diagonal of the inverse deformation g (eq. 94); rho = rho0 det g")
            .optional()
            .withLength(Length::exactly(3))
            .in(NumRange::greaterThan(0)));
  t.add(KeySpec::reals("Fp", "diagonal of the plastic deformation Fp (eq. 97; product 1)")
            .byDefaultEach(1.0)
            .withLength(Length::exactly(3))
            .in(NumRange::greaterThan(0)));
  t.add(KeySpec::real("kappa", "work-hardening parameter kappa, eq. (116)").byDefault(0.0).in(NumRange::atLeast(0)));
  if (withEnergy)
    t.add(KeySpec::real("e", "specific internal energy [kJ/g]; without it the thermal energy of eq. (111) is "
                             "zero (eq. 121)")
              .optional());
}

// rho xor g, det Fᵖ = 1 for the state table at `path`.
void checkState(io::RuleContext& c, const std::string& path) {
  if (c.node(path + ".rho") && c.node(path + ".g"))
    c.error(path + ".g", fmt::format("{}: give rho or g, not both", path));
  if (auto fp = c.reals(path + ".Fp"); fp && fp->size() == 3) {
    const double det = (*fp)[0] * (*fp)[1] * (*fp)[2];
    if (std::abs(det - 1.0) > 1e-12)  // det Fᵖ = 1: plastic flow is isochoric (§5.2.2)
      c.error(path + ".Fp", fmt::format("{}.Fp has product {} but det Fp = 1 is required", path, det));
  }
}

}  // namespace

void registerSolidKeys(io::Schema& s) {
  TableSpec& f = s.addSection("solid", "Single-phase elastic-plastic solid: unsplit characteristic PLM with the "
                                       "eigenvectors of eq. (138), the stick Riemann solver, the plastic return "
                                       "(§4.2, §5.2, run.physics = \"solid\").",
                              io::Presence::Optional);
  f.add(KeySpec::string("material", "the [[material]] of the solid (model elastic-plastic-solid)").required());
  f.add(KeySpec::string("reconstruction", "reconstruction of the predictor states")
            .byDefault(std::string("plm"))
            .fromRegistry(solidReconstructions()));
  f.add(KeySpec::boolean("flattening", "flattening of eqs. (74)-(78) on -tr(sigma)/3 near strong shocks")
            .byDefault(true));
  f.add(KeySpec::real("flattening_z0", "shock strength |P(i+1) - P(i-1)| / (rho lambda0^2) at or below which "
                                      "there is no flattening (eq. 77's Z0; the gas's 0.25 misses a metal's shocks: "
                                      "docs/method.md)")
            .byDefault(0.01)
            .in(NumRange::atLeast(0)));
  f.add(KeySpec::real("flattening_z1", "shock strength at or above which the flattening is full (eq. 77's Z1)")
            .byDefault(0.05)
            .in(NumRange::greaterThan(0)));
  f.add(KeySpec::real("detg_relaxation",
                      "omega of the relaxation of det g toward rho/rho0 after each step (§6.2.3): "
                      "g <- g (1 + omega ((rho/(rho0 det g))^(1/3) - 1)); 0 leaves g alone")
            .byDefault(1.0)
            .in(NumRange::closed(0, 1)));
  f.add(KeySpec::real("curl_diffusion",
                      "nu of the correction g <- g - nu h^2 curl(curl g^T) after each step (keeps g a gradient, "
                      "eq. 95; h the smallest cell size; 0 turns it off; stable up to 1/(2 dim))")
            .byDefault(0.1)
            .in(NumRange::closed(0, 1.0 / 6.0)));
  f.add(KeySpec::boolean("trace_source", "the half-step plastic source +dt/2 s in the traced states (eq. 136)")
            .byDefault(true));
  f.add(KeySpec::boolean("return_corrected_states",
                          "2D and 3D: a transversely corrected face state beyond the yield surface is returned to it "
                          "before its stress is taken (with traction_increment false it stabilizes some long runs of "
                          "plastically flowing metal, at some accuracy of oblique plastic waves; docs/method.md, "
                          "\"Transverse corrections\")")
            .byDefault(false));
  f.add(KeySpec::boolean("traction_increment",
                          "2D and 3D: a transversely corrected face state keeps its traced traction plus the model's "
                          "change of it over the transverse increment, sigma(U + dU) - sigma(U), instead of "
                          "sigma(U + dU); false grows a grid-scale mode in long runs of plastically flowing metal "
                          "(docs/method.md, \"Transverse corrections\")")
            .byDefault(true));
  f.add(KeySpec::string("plastic_shock_limiter",
                         "plm: the acoustic waves' slope limiter in cells that flowed plastically in the last step "
                         "and are compressed (a plastic shock): minmod, or mc as elsewhere (mc holds the elastic "
                         "precursor on the plastic shock where its Courant number is small: docs/method.md)")
            .byDefault(std::string("minmod"))
            .oneOf({"minmod", "mc"}));

  auto init = TableSpec::make("The initial state of the solid.");
  init->setDiscriminator("kind", "kind of initial data");
  {
    io::Variant& r = init->addVariant("riemann", "The two states of [riemann] (both of solid.material), meeting "
                                                 "at the plane normal to `axis` (or `normal`) at x0.");
    r.add(KeySpec::string("axis", "the axis normal to the initial interface (the tube's x)")
              .byDefault(std::string("x"))
              .oneOf({"x", "y", "z"}));
    r.add(KeySpec::reals("normal", "instead of axis: the interface normal n (need not be unit); the tube's "
                                   "states are rotated into the grid (eq. 126) and the interface is n.x = x0 "
                                   "with n unit")
              .optional()
              .withLength(Length::point()));
  }
  {
    io::Variant& w = init->addVariant(
        "wave", "A small plane wave on a uniform background at zero thermal energy: "
                "g = g0 (I - eps sin(theta) p n^T), v = v0 - eps c sin(theta) p, theta = k.(x - lo), n = k/|k|, "
                "with p and c a polarization and speed of the acoustic tensor (eq. 139) for n.");
    w.add(KeySpec::string("wave", "longitudinal: the fastest acoustic family; shear: a transverse family")
              .byDefault(std::string("longitudinal"))
              .oneOf({"longitudinal", "shear"}));
    w.add(KeySpec::real("amplitude", "strain amplitude eps [-]").byDefault(1e-5).in(NumRange::greaterThan(0)));
    w.add(KeySpec::integers("wavevector", "whole periods across the domain in x, y, z [-]")
              .required()
              .withLength(Length::point()));
    w.add(KeySpec::reals("polarization", "shear waves: the wanted polarization, projected onto the shear "
                                         "eigenspace (default e_z x k, or e_y x k when k is along z)")
              .optional()
              .withLength(Length::point()));
    addStateKeys(w, false);
  }
  io::addRegionsVariant(*init, [](auto& t) { addStateKeys(t, true); });
  f.add(KeySpec::table("init", init, "the initial data").required());

  io::addPhysicsSection(s, "solid");
  s.addRule({"solid-material",
             "solid.material names an elastic-plastic-solid [[material]]; a riemann init needs [riemann] with "
             "that material on both sides",
             [](io::RuleContext& c) {
               io::checkSinglePhaseMaterial(
                   c, "solid", [](const std::string& m) { return m == "elastic-plastic-solid"; },
                   [](const std::string& m) { return fmt::format("is not an elastic-plastic-solid (model = \"{}\")", m); },
                   " (two materials or vacuum need the coupled phases)");
             }});
  s.addRule({"solid-flattening-thresholds", "solid.flattening_z0 < solid.flattening_z1 (eq. 77)",
             [](io::RuleContext& c) {
               const double z0 = c.real("solid.flattening_z0").value_or(0.01);
               const double z1 = c.real("solid.flattening_z1").value_or(0.05);
               if (!(z0 < z1))
                 c.error(c.node("solid.flattening_z1") ? "solid.flattening_z1" : "solid.flattening_z0",
                         fmt::format("solid.flattening_z0 = {} must be below solid.flattening_z1 = {} (eq. 77)", z0, z1));
             }});
  s.addRule({"solid-init-states", "solid states give rho or g (not both) and Fp of product 1; wave and normal "
                                  "vectors lie in the grid's directions",
             [](io::RuleContext& c) {
               if (!c.node("solid.init")) return;
               const std::string kind = c.string("solid.init.kind").value_or("");
               if (kind == "wave" || kind == "regions") checkState(c, "solid.init");
               if (kind == "regions")
                 for (std::size_t r = 0; r < c.count("solid.init.region"); ++r)
                   checkState(c, fmt::format("solid.init.region[{}]", r));
               if (kind == "wave") io::checkVectorInGrid(c, "solid.init.wavevector");
               if (kind == "riemann" && c.node("solid.init.normal")) io::checkVectorInGrid(c, "solid.init.normal");
               if (kind == "riemann" && !c.node("solid.init.normal")) {
                 const std::string ax = c.string("solid.init.axis").value_or("x");
                 const int a = ax == "x" ? 0 : ax == "y" ? 1 : 2;
                 if (c.dim() > 0 && a >= c.dim())
                   c.error("solid.init.axis", fmt::format("solid.init.axis = \"{}\" needs run.dim > {}", ax, a));
               }
             }});
}

}  // namespace cesf::solid
