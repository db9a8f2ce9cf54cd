#include "setup/RiemannDeck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "core/Error.hpp"
#include "io/DeckSchema.hpp"

namespace cesf::setup {
namespace {

using io::KeySpec;
using io::Length;
using io::NumRange;
using io::TableSpec;

}  // namespace

void addSideStateKeys(TableSpec& t) {
  t.add(KeySpec::reals("v", "velocity [km/s]").byDefaultEach(0.0).withLength(Length::point()));
  t.add(KeySpec::real("rho", "density [g/cc]; for a solid, sets g = (rho/rho0)^(1/3) I")
             .optional()
             .in(NumRange::greaterThan(0)));
  t.add(KeySpec::real("p", "pressure [GPa] (fluids; give p or e)").optional().in(NumRange::atLeast(0)));
  t.add(KeySpec::real("e", "specific internal energy [kJ/g]; a solid without it has the thermal "
                            "energy of eq. (111) zero (eq. 121)")
             .optional());
  t.add(KeySpec::real("Q", "chemical energy still to be released [kJ/g] (fluids), eq. (92)")
             .byDefault(0.0)
             .in(NumRange::atLeast(0)));
  t.add(KeySpec::reals("g", "diagonal of the inverse deformation g (solids, uniaxial strain)")
             .optional()
             .withLength(Length::exactly(3))
             .in(NumRange::greaterThan(0)));
  t.add(KeySpec::reals("Fp", "diagonal of the plastic deformation Fp (solids; product 1)")
             .byDefaultEach(1.0)
             .withLength(Length::exactly(3))
             .in(NumRange::greaterThan(0)));
  t.add(KeySpec::real("kappa", "work-hardening parameter kappa (solids), eq. (119b)")
             .byDefault(0.0)
             .in(NumRange::atLeast(0)));
}

namespace {

std::shared_ptr<TableSpec> sideSpec(const char* which) {
  auto t = TableSpec::make(fmt::format("The initial state on the {} of x0.", which));
  t->add(KeySpec::string("material", "a [[material]] name, or \"vacuum\"").required());
  addSideStateKeys(*t);
  return t;
}

}  // namespace

void checkSideState(io::RuleContext& c, const std::string& path, const std::optional<std::string>& mat) {
  if (!mat) return;
  std::set<std::string> gases, solids;
  for (std::size_t i = 0; i < c.count("material"); ++i) {
    const std::string p = fmt::format("material[{}]", i);
    auto name = c.string(p + ".name");
    auto model = c.string(p + ".model");
    if (!name || !model) continue;
    (*model == "elastic-plastic-solid" ? solids : gases).insert(*name);
  }
  // "rigid" (a wall at rest) is a phase of the coupled solver only: the exact oracle has
  // no wall side (its solution is the mirror problem's).
  const bool rigid = *mat == "rigid" && c.string("run.physics").value_or("") == "coupled";
  const bool vac = *mat == "vacuum" || rigid, gas = gases.count(*mat) > 0, solid = solids.count(*mat) > 0;
  if (!vac && !gas && !solid) {
    c.error(c.node(path + ".material") ? path + ".material" : path,
            fmt::format("{}.material = \"{}\" names no [[material]] (and is not \"vacuum\"{})", path, *mat,
                        *mat == "rigid" ? "; \"rigid\" needs run.physics = \"coupled\"" : ""));
    return;
  }
  auto forbid = [&](const char* key, const char* why) {
    if (c.node(path + "." + key)) c.error(path + "." + key, fmt::format("{}.{} is not used {}", path, key, why));
  };
  if (vac) {
    for (const char* k : {"rho", "p", "e", "g"}) forbid(k, rigid ? "for a rigid wall" : "for vacuum");
    return;
  }
  if (gas) {
    forbid("g", "for a fluid");
    if (!c.node(path + ".rho")) c.error(path, fmt::format("{}.rho is required for the fluid \"{}\"", path, *mat));
    const bool hp = c.node(path + ".p") != nullptr, he = c.node(path + ".e") != nullptr;
    if (hp == he)
      c.error(path, fmt::format("{}: give exactly one of p and e for the fluid \"{}\"", path, *mat));
    return;
  }
  forbid("p", "for a solid (its stress follows from g, Fp, kappa and e)");
  if (c.node(path + ".rho") && c.node(path + ".g"))
    c.error(path + ".g", fmt::format("{}: give rho or g, not both", path));
  if (auto fp = c.reals(path + ".Fp"); fp && fp->size() == 3) {
    const double det = (*fp)[0] * (*fp)[1] * (*fp)[2];
    if (std::abs(det - 1.0) > 1e-12)  // det Fᵖ = 1 (plastic flow is isochoric, §5.2.2)
      c.error(path + ".Fp", fmt::format("{}.Fp has product {} but det Fp = 1 is required", path, det));
  }
}

namespace {
void checkSide(io::RuleContext& c, const std::string& side) {
  checkSideState(c, "riemann." + side, c.string("riemann." + side + ".material"));
}
}  // namespace

void registerRiemannKeys(io::Schema& s) {
  TableSpec& r = s.addSection("riemann", "A planar Riemann problem along x (Tables II, III): two states "
                                         "meeting at x0. Evaluated exactly by cesf-exact.",
                              io::Presence::Optional);
  r.add(KeySpec::real("x0", "initial interface position [length]").required());
  r.add(KeySpec::boolean("stick", "two solids stick (carry tension) across the interface").byDefault(true));
  r.add(KeySpec::table("left", sideSpec("left"), "state on x < x0").required());
  r.add(KeySpec::table("right", sideSpec("right"), "state on x > x0").required());
  s.allowValue("run.physics", "riemann");
  s.addRule({"riemann-materials", "riemann.left/right.material name declared [[material]]s or \"vacuum\", "
                                  "with the state keys their model needs",
             [](io::RuleContext& c) {
               if (!c.node("riemann")) return;
               checkSide(c, "left");
               checkSide(c, "right");
               if (c.string("riemann.left.material").value_or("") == "vacuum" &&
                   c.string("riemann.right.material").value_or("") == "vacuum")
                 c.error("riemann", "riemann: both sides are vacuum");
             }});
  s.addRule({"riemann-x0-in-domain", "riemann.x0 lies inside the domain along the problem's axis (x; for "
                                     "a fluid or solid run, its init's axis): grid.lo < x0 < grid.hi",
             [](io::RuleContext& c) {
               const auto x0 = c.real("riemann.x0");
               if (!x0) return;
               const std::string physics = c.string("run.physics").value_or("");
               // The domain's extent along direction d (grid.lo and grid.hi default to 0 and 1).
               const auto lo = c.reals("grid.lo"), hi = c.reals("grid.hi");
               auto bound = [&](const std::optional<std::vector<double>>& v, int d, double dflt) {
                 return v && d < static_cast<int>(v->size()) ? (*v)[d] : dflt;
               };
               // An oblique plane n.x = x0 (n unit) must cut the domain: x0 between the
               // smallest and the largest n.x over its corners.
               std::optional<std::vector<double>> nv;
               if (physics == "coupled") nv = c.reals("coupled.normal");
               if (physics == "solid" && c.string("solid.init.kind").value_or("") == "riemann")
                 nv = c.reals("solid.init.normal");
               if (nv) {
                 double n2 = 0;
                 for (double x : *nv) n2 += x * x;
                 if (!(n2 > 0)) return;  // the normal's own rule reports it
                 double mn = 0, mx = 0;
                 for (int d = 0; d < c.dim() && d < static_cast<int>(nv->size()); ++d) {
                   const double nd = (*nv)[d] / std::sqrt(n2), a = nd * bound(lo, d, 0.0), b = nd * bound(hi, d, 1.0);
                   mn += std::min(a, b);
                   mx += std::max(a, b);
                 }
                 if (!(*x0 > mn && *x0 < mx))
                   c.error("riemann.x0", fmt::format("riemann.x0 = {} puts the plane n.x = x0 outside the domain: "
                                                     "allowed {} < x0 < {} for this normal",
                                                     *x0, mn, mx));
                 return;
               }
               std::string axis = "x";
               if ((physics == "fluid" || physics == "solid") &&
                   c.string(physics + ".init.kind").value_or("") == "riemann")
                 axis = c.string(physics + ".init.axis").value_or("x");
               const int d = axis[0] - 'x';
               if (d >= c.dim()) return;  // the axis rule reports it
               const double a = bound(lo, d, 0.0), b = bound(hi, d, 1.0);
               if (!(*x0 > a && *x0 < b))
                 c.error("riemann.x0", fmt::format("riemann.x0 = {} is outside the domain along {}: allowed {} < x0 < {} "
                                                   "(grid.lo and grid.hi), so that both states are in it",
                                                   *x0, axis, a, b));
             }});
  s.addRule({"riemann-physics", "run.physics = \"riemann\" needs a [riemann] section",
             [](io::RuleContext& c) {
               if (c.string("run.physics").value_or("") == "riemann" && !c.node("riemann"))
                 c.error("run.physics", "run.physics = \"riemann\" needs a [riemann] section");
             }});
}

RiemannSetup readRiemann(const io::Deck& deck) {
  if (!deck.has("riemann")) throw InputError(deck.sourceName() + ": the deck has no [riemann] section");
  RiemannSetup r;
  r.x0 = deck.getReal("riemann.x0");
  r.stick = deck.getBool("riemann.stick");
  r.left = readSideState(deck, "riemann.left", deck.getString("riemann.left.material"));
  r.right = readSideState(deck, "riemann.right", deck.getString("riemann.right.material"));
  return r;
}

RiemannSide readSideState(const io::Deck& deck, const std::string& path, const std::string& material) {
    const std::string p = path + ".";
    RiemannSide s;
    s.material = material;
    const auto v = deck.getReals(p + "v");
    s.v = materials::Vec3(v[0], v[1], v[2]);
    if (deck.has(p + "rho")) s.rho = deck.getReal(p + "rho");
    if (deck.has(p + "p")) s.p = deck.getReal(p + "p");
    if (deck.has(p + "e")) s.e = deck.getReal(p + "e");
    s.Q = deck.getReal(p + "Q");
    if (deck.has(p + "g")) {
      const auto g = deck.getReals(p + "g");
      s.g = materials::Vec3(g[0], g[1], g[2]);
    }
    const auto fp = deck.getReals(p + "Fp");
    s.Fp = materials::Vec3(fp[0], fp[1], fp[2]);
    s.kappa = deck.getReal(p + "kappa");
    return s;
}

}  // namespace cesf::setup
