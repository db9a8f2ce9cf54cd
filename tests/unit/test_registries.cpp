// The scheme registries (core/Registry.hpp): one table per kind of scheme that the deck
// schema, the parser, its messages, the generated reference and the driver all read.
// A toy Riemann solver registered by a test alone is found in each of them and is the
// solver the driver runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "advection/VelocityField.hpp"
#include "core/Registry.hpp"
#include "fluid/Reconstruction.hpp"
#include "fluid/riemann/RiemannSolvers.hpp"
#include "fluid_test_helpers.hpp"
#include "interface/InterfaceReconstruction.hpp"
#include "io/Schema.hpp"
#include "materials/MaterialsSchema.hpp"
#include "solid/SolidPhysics.hpp"

using namespace cesf;
using namespace cesf::fluid;

namespace {

/// A toy solver: the HLL flux with Davis's wave speeds S_L = min(u_L − c_L, u_R − c_R),
/// S_R = max(u_L + c_L, u_R + c_R) (Toro eq. 10.21 and 10.48), for this test only.
FaceFlux toyHll(const FaceState& L, const FaceState& R) {
  checkFaceStates("toy HLL", L, R);
  const Real cL = std::sqrt(L.ks / L.rho), cR = std::sqrt(R.ks / R.rho);
  const Real SL = std::min(L.un - cL, R.un - cR), SR = std::max(L.un + cL, R.un + cR);
  const FaceFlux FL = physicalFlux(L), FR = physicalFlux(R);
  if (SL >= 0) return FL;
  if (SR <= 0) return FR;
  auto U = [](const FaceState& s, int k) {
    const Real v2 = s.un * s.un + s.ut1 * s.ut1 + s.ut2 * s.ut2;
    const Real u[kNumCons] = {s.rho, s.rho * s.un, s.rho * s.ut1, s.rho * s.ut2, s.rhoe + 0.5 * s.rho * v2 + s.rho * s.Q,
                              s.rho * s.Q};
    return u[k];
  };
  FaceFlux F;
  for (int k = 0; k < kNumCons; ++k)
    F.f[k] = (SR * FL.f[k] - SL * FR.f[k] + SL * SR * (U(R, k) - U(L, k))) / (SR - SL);
  F.un = F.f[URHO] > 0 ? F.f[URHO] / L.rho : F.f[URHO] / R.rho;
  F.p = 0.5 * (L.p + R.p);
  return F;
}

RiemannSolverEntry toyEntry() {
  RiemannSolverEntry e;
  e.name = "toy-hll";
  e.description = "HLL with Davis's wave speeds (a test's own solver)";
  e.face = &toyHll;
  e.keepsContact = false;
  return e;
}

/// A 1D Sod deck on 20 cells with the given solver, first order (one step is then the
/// conservative difference of the face fluxes of the cell states, nothing else).
std::string sodDeck(const std::string& solver) {
  return testing::gasDeck(1, testing::unitGrid(1, 20, "outflow", "outflow"),
                          "reconstruction = \"godunov\"\nriemann_solver = \"" + solver + "\"",
                          R"([fluid.init]
kind = "riemann"
[riemann]
x0 = 0.5
left = { material = "air", rho = 1.0, v = [0.0, 0, 0], p = 1.0 }
right = { material = "air", rho = 0.125, v = [0.0, 0, 0], p = 0.1 }
)");
}

}  // namespace

TEST_CASE("registry: names are checked, lookups name the allowed ones, scoped entries go away", "[registry]") {
  struct E {
    std::string name, description;
    int v;
  };
  Registry<E> r("widget", {{"a", "the first", 1}, {"b-2", "the second", 2}});
  CHECK(r.names() == std::vector<std::string>{"a", "b-2"});
  CHECK(r.get("b-2").v == 2);
  CHECK(r.find("c") == nullptr);
  CHECK_THROWS_WITH(r.get("c"), Catch::Equals("unknown widget \"c\": allowed \"a\", \"b-2\""));
  CHECK_THROWS_AS(r.add({"a", "again", 3}), LogicError);     // a name is registered once
  CHECK_THROWS_AS(r.add({"Big", "upper case", 3}), LogicError);  // deck names are lower case
  CHECK_THROWS_AS(r.add({"", "empty", 3}), LogicError);
  CHECK(r.choices() == "a: the first; b-2: the second");
  {
    ScopedRegistration<E> s(r, {"c", "the third", 3});
    CHECK(r.get("c").v == 3);
    CHECK(r.names().back() == "c");
  }
  CHECK(r.find("c") == nullptr);
}

TEST_CASE("registry: every kind of scheme has its table, read by the deck schema", "[registry]") {
  // The deck keys' allowed values are the registries' names, in their order.
  const io::Schema& s = io::globalSchema();
  auto allowed = [&](const char* key) { return s.findKey(key)->allowedValues(); };
  CHECK(allowed("fluid.riemann_solver") == riemannSolvers().names());
  CHECK(allowed("fluid.reconstruction") == fluidReconstructions().names());
  CHECK(allowed("solid.reconstruction") == solid::solidReconstructions().names());
  CHECK(allowed("advection.velocity.name") == advection::analyticFields().names());
  CHECK(allowed("vof.reconstruction") == interface::interfaceReconstructions().names());
  CHECK(allowed("coupled.interface_reconstruction") == interface::interfaceReconstructions().names());
  // Material models are the variants of [[material]], one per registered model.
  const std::string md = s.markdown();
  for (const auto& m : materials::materialModels().entries()) {
    INFO(m.name);
    CHECK(md.find("### `material[i].model = \"" + m.name + "\"`") != std::string::npos);
  }
  CHECK(materials::materialModels().names() ==
        std::vector<std::string>{"reacting-ideal-gas", "elastic-plastic-solid", "ideal-gas", "stiffened-gas"});
  CHECK_THROWS_WITH(materials::materialModels().get("water"), Catch::Contains("unknown material model \"water\""));
}

TEST_CASE("registry: a toy Riemann solver registered alone is in the parser, the messages, the schema, the "
          "reference and the driver",
          "[registry][fluid]") {
  const ScopedRegistration<RiemannSolverEntry> toy(riemannSolvers(), toyEntry());
  // Step 1. The parser.
  const RiemannSolverEntry& e = riemannSolver("toy-hll");
  CHECK(e.face == &toyHll);
  // Step 2. The error message of a bad name lists it; so does the deck's.
  CHECK_THROWS_WITH(riemannSolver("toy"), Catch::Contains("\"toy-hll\""));
  try {
    (void)io::Deck::fromString(sodDeck("toy-hl"), "toy.toml");
    FAIL("a misspelt solver name must be an input error");
  } catch (const InputError& err) {
    CHECK_THAT(err.what(), Catch::Contains("fluid.riemann_solver") && Catch::Contains("\"toy-hll\"") &&
                               Catch::Contains("did you mean \"toy-hll\"?"));
  }
  // Step 3. The schema and the generated reference (docs/deck-reference.md's source).
  const io::KeySpec* k = io::globalSchema().findKey("fluid.riemann_solver");
  REQUIRE(k);
  const auto names = k->allowedValues();
  CHECK(std::find(names.begin(), names.end(), "toy-hll") != names.end());
  const std::string md = io::globalSchema().markdown();
  CHECK(md.find("\"toy-hll\"") != std::string::npos);
  CHECK(md.find("toy-hll: HLL with Davis's wave speeds (a test's own solver)") != std::string::npos);
  // Step 4. The driver runs it: one first-order step of Sod is the conservative
  // difference of the toy's fluxes of the cell states (eq. 54 with q_L, q_R the cells).
  testing::FluidRun<1> run(sodDeck("toy-hll"));
  CHECK(run.phys.options().riemann == &e);
  const auto u0 = run.U[0].constView();
  std::vector<std::array<Real, kNumCons>> before(20);
  for (int i = 0; i < 20; ++i)
    for (int n = 0; n < kNumCons; ++n) before[i][n] = u0(i, 0, 0, n);
  const Real dt = run.integrator.stableDt(run.U, 0.5);
  run.integrator.advance(run.U, dt);
  auto faceState = [&](int i) {
    const Real rho = before[i][URHO], u = before[i][UMX] / rho;
    const Real e = before[i][UENER] / rho - 0.5 * u * u - before[i][URHOQ] / rho;
    FaceState s;
    s.rho = rho;
    s.un = u;
    s.rhoe = rho * e;
    s.p = run.eos->pressure(rho, e);
    s.Q = before[i][URHOQ] / rho;
    s.ks = rho * run.eos->soundSpeedSquared(rho, e);
    return s;
  };
  const Real dx = 1.0 / 20;
  Real worst = 0;
  const auto u1 = run.U[0].constView();
  for (int i = 1; i < 19; ++i) {
    const FaceFlux Fl = toyHll(faceState(i - 1), faceState(i)), Fr = toyHll(faceState(i), faceState(i + 1));
    for (int n : {URHO, UMX, UENER}) {
      const Real expect = before[i][n] - dt / dx * (Fr.f[n] - Fl.f[n]);
      // Round-off: the same operations up to the order of the sums (a few ulps of the
      // state's scale, which is at most 2.5 here).
      worst = std::max(worst, std::abs(u1(i, 0, 0, n) - expect));
    }
  }
  CHECK(worst <= 1e-14);
  // And the toy's step differs from another solver's: the driver did not run a default.
  testing::FluidRun<1> other(sodDeck("hllc"));
  other.integrator.advance(other.U, dt);
  CHECK(std::abs(other.U[0].constView()(10, 0, 0, URHO) - u1(10, 0, 0, URHO)) > 1e-6);
}
