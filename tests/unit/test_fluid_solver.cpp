// The fluid phase end to end (src/fluid/, src/hydro/): shock tubes against the exact
// oracle (reference/), invariance under the tube's orientation, conservation on
// periodic domains, convergence on smooth waves, the Table I detonation speed.
#include <catch2/catch.hpp>

#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "GasCurve.hpp"
#include "Riemann.hpp"
#include "Sampling.hpp"
#include "fluid_test_helpers.hpp"
#include "materials/Presets.hpp"

using namespace cesf;
using cesf::testing::FluidRun;
using materials::Vec3;

namespace {

std::string deckText(int dim, const std::string& cells, const std::string& lo, const std::string& hi,
                     const std::string& bc, const std::string& init, const std::string& recon = "ppm",
                     const std::string& solver = "colella-glaz") {
  const cesf::testing::GridSpec g{cells, lo, hi, bc};
  return cesf::testing::gasDeck(dim, g, fmt::format("reconstruction = \"{}\"\nriemann_solver = \"{}\"", recon, solver),
                                init);
}

std::string tubeInit(const std::string& axis, Real rl, Real ul, Real pl, Real rr, Real ur, Real pr, Real x0) {
  return fmt::format(R"([fluid.init]
kind = "riemann"
axis = "{}"
[riemann]
x0 = {}
left = {{ material = "air", rho = {}, v = [{}, 0, 0], p = {} }}
right = {{ material = "air", rho = {}, v = [{}, 0, 0], p = {} }}
)",
                     axis, x0, rl, ul, pl, rr, ur, pr);
}

reference::MaterialSpec air() {
  reference::MaterialSpec m;
  m.kind = reference::MaterialSpec::Kind::Gas;
  m.name = "air";
  m.gas = materials::pbx9404LikeGas();
  m.gas.gamma = 1.4;
  m.gas.Qdot0 = 0.0;
  return m;
}

struct Tube {
  Real rl, ul, pl, rr, ur, pr, x0, t;
};

// L1 error of density against the exact cell averages, 1D run with n cells on [0, 1].
Real sodLikeError(const Tube& tb, int n, const std::string& recon, bool* positive) {
  FluidRun<1> run(deckText(1, fmt::format("[{}]", n), "[0.0]", "[1.0]", "x_lo = \"outflow\"\nx_hi = \"outflow\"",
                           tubeInit("x", tb.rl, tb.ul, tb.pl, tb.rr, tb.ur, tb.pr, tb.x0), recon));
  run.runTo(tb.t);
  const auto m = air();
  const auto sol = reference::solveRiemann(m, reference::gasState(m.gas, tb.rl, Vec3(tb.ul, 0, 0), tb.pl), m,
                                           reference::gasState(m.gas, tb.rr, Vec3(tb.ur, 0, 0), tb.pr), tb.x0);
  const auto exact = reference::cellAverages(sol, 0.0, 1.0, n, tb.t);
  Real err = 0;
  *positive = true;
  int c = 0;
  run.forCells([&](const Vec3&, const Real* u, const int*) {
    err += std::fabs(u[fluid::URHO] - exact[static_cast<size_t>(c)].U[0]) / n;
    const Real rho = u[fluid::URHO], v = u[fluid::UMX] / rho;
    const Real p = 0.4 * (u[fluid::UENER] - 0.5 * rho * v * v);
    if (!(rho > 0) || !(p > 0)) *positive = false;
    ++c;
  });
  return err;
}

}  // namespace

TEST_CASE("fluid: Sod's tube converges to the exact solution", "[fluid][solver]") {
  const Tube sod{1.0, 0.0, 1.0, 0.125, 0.0, 0.1, 0.5, 0.2};
  bool pos = true;
  std::vector<Real> e;
  for (int n : {100, 200, 400}) {
    e.push_back(sodLikeError(sod, n, "ppm", &pos));
    CHECK(pos);
  }
  const Real order = std::log2(e[0] / e[2]) / 2;
  std::cout << fmt::format("Sod PPM/CTU/CG L1(rho): {:.4e} {:.4e} {:.4e}, order {:.2f}\n", e[0], e[1], e[2], order);
  // A contact smeared by a second-order scheme limits the L1 order to m/(m+1) = 2/3;
  // shocks give 1. Below 0.6 the scheme would be losing accuracy.
  CHECK(order >= 0.6);
  // Godunov (first order) is less accurate on the same grid.
  bool p1 = true;
  CHECK(sodLikeError(sod, 200, "godunov", &p1) > e[1]);
}

TEST_CASE("fluid: the same tube along x, y or z gives the same solution", "[fluid][solver]") {
  const Tube sod{1.0, 0.0, 1.0, 0.125, 0.0, 0.1, 0.5, 0.2};
  FluidRun<1> r1(deckText(1, "[64]", "[0.0]", "[1.0]", "x_lo = \"outflow\"\nx_hi = \"outflow\"",
                          tubeInit("x", sod.rl, sod.ul, sod.pl, sod.rr, sod.ur, sod.pr, sod.x0)));
  r1.runTo(sod.t);
  std::vector<Real> rho1;
  r1.forCells([&](const Vec3&, const Real* u, const int*) { rho1.push_back(u[fluid::URHO]); });
  FluidRun<2> r2(deckText(2, "[4, 64]", "[0.0, 0.0]", "[0.0625, 1.0]",
                          "x_lo = \"periodic\"\nx_hi = \"periodic\"\ny_lo = \"outflow\"\ny_hi = \"outflow\"",
                          tubeInit("y", sod.rl, sod.ul, sod.pl, sod.rr, sod.ur, sod.pr, sod.x0)));
  r2.runTo(sod.t);
  FluidRun<3> r3(deckText(3, "[4, 4, 64]", "[0.0, 0.0, 0.0]", "[0.0625, 0.0625, 1.0]",
                          "x_lo = \"periodic\"\nx_hi = \"periodic\"\ny_lo = \"reflecting\"\ny_hi = \"reflecting\"\n"
                          "z_lo = \"outflow\"\nz_hi = \"outflow\"",
                          tubeInit("z", sod.rl, sod.ul, sod.pl, sod.rr, sod.ur, sod.pr, sod.x0)));
  r3.runTo(sod.t);
  CHECK(r1.steps == r2.steps);
  CHECK(r1.steps == r3.steps);
  // The transverse corrections vanish in exact arithmetic (uniform transverse data); what
  // remains is the round-off of the q → U → q round trip of the traced states: 1e-12.
  Real d2 = 0, d3 = 0, tv = 0;
  r2.forCells([&](const Vec3&, const Real* u, const int* idx) {
    d2 = std::max(d2, std::fabs(u[fluid::URHO] - rho1[static_cast<size_t>(idx[1])]));
    tv = std::max(tv, std::fabs(u[fluid::UMX]));
  });
  r3.forCells([&](const Vec3&, const Real* u, const int* idx) {
    d3 = std::max(d3, std::fabs(u[fluid::URHO] - rho1[static_cast<size_t>(idx[2])]));
    tv = std::max(tv, std::fabs(u[fluid::UMX]) + std::fabs(u[fluid::UMY]));
  });
  CHECK(d2 <= 1e-12);
  CHECK(d3 <= 1e-12);
  CHECK(tv <= 1e-12);
}

TEST_CASE("fluid: Toro's tests and a 1e5 pressure-ratio blast stay positive", "[fluid][solver]") {
  const std::vector<Tube> tubes = {
      {1.0, 0.75, 1.0, 0.125, 0.0, 0.1, 0.3, 0.2},          // Toro 1
      {1.0, -2.0, 0.4, 1.0, 2.0, 0.4, 0.5, 0.15},           // Toro 2 (near vacuum)
      {1.0, 0.0, 1000.0, 1.0, 0.0, 0.01, 0.5, 0.012},       // Toro 3
      {5.99924, 19.5975, 460.894, 5.99242, -6.19633, 46.0950, 0.4, 0.035},  // Toro 5
      {1.0, 0.0, 1e4, 1.0, 0.0, 0.1, 0.5, 0.0035},          // blast, pressure ratio 1e5
  };
  for (const Tube& tb : tubes) {
    bool pos = true;
    const Real e = sodLikeError(tb, 200, "ppm", &pos);
    INFO("tube with pL = " << tb.pl << ", pR = " << tb.pr << ": L1(rho) = " << e);
    CHECK(pos);
    CHECK(std::isfinite(e));
  }
}

TEST_CASE("fluid: mass, momentum and energy are conserved on periodic domains", "[fluid][solver]") {
  const std::string init = R"([fluid.init]
kind = "regions"
rho = 1.0
p = 1.0
v = [0.3, -0.2, 0.1]
[[fluid.init.region]]
rho = 3.0
p = 5.0
v = [-0.5, 0.4, 0.2]
shape = { type = "sphere", center = [0.4, 0.55, 0.5], radius = 0.2 }
)";
  FluidRun<3> r(deckText(3, "[24, 24, 24]", "[0.0, 0.0, 0.0]", "[1.0, 1.0, 1.0]",
                         "x_lo = \"periodic\"\nx_hi = \"periodic\"\ny_lo = \"periodic\"\ny_hi = \"periodic\"\n"
                         "z_lo = \"periodic\"\nz_hi = \"periodic\"",
                         init), {"grid.max_box_size=12"});
  const auto before = app::conservedTotals(r.U);
  r.runTo(0.1);
  const auto after = app::conservedTotals(r.U);
  // Flux differencing telescopes exactly: the drift is round-off, ~steps × cells × ulp.
  for (int n : {fluid::URHO, fluid::UMX, fluid::UMY, fluid::UMZ, fluid::UENER}) {
    INFO("component " << n << ": " << before[static_cast<size_t>(n)] << " -> " << after[static_cast<size_t>(n)]);
    CHECK(std::fabs(after[static_cast<size_t>(n)] - before[static_cast<size_t>(n)]) <=
          1e-12 * (std::fabs(before[static_cast<size_t>(fluid::UENER)]) + 1.0));
  }
}

TEST_CASE("fluid: a body force accelerates uniform gas as eq. (63) prescribes", "[fluid][solver]") {
  const std::string init = R"([fluid.init]
kind = "regions"
rho = 2.0
p = 1.0
v = [0.1, 0.0, 0.0]
)";
  FluidRun<2> r(deckText(2, "[8, 8]", "[0.0, 0.0]", "[1.0, 1.0]",
                         "x_lo = \"periodic\"\nx_hi = \"periodic\"\ny_lo = \"periodic\"\ny_hi = \"periodic\"", init),
                {"fluid.body_force=[0.5, -0.25, 0.0]"});
  const Vec3 g(0.5, -0.25, 0.0);
  Real E = 0, t = 0;
  Vec3 v(0.1, 0.0, 0.0);
  r.forCells([&](const Vec3&, const Real* u, const int*) { E = u[fluid::UENER]; });
  for (int s = 0; s < 20; ++s) {
    const Real dt = r.integrator.stableDt(r.U, 0.8);
    r.integrator.advance(r.U, dt);
    // Uniform flow: no flux differences, so the preliminary state of eq. (63a) is Uⁿ:
    // ρv gains ρ g dt, and the work ρ v̄·g dt with v̄ = ½(vⁿ + vⁿ⁺¹) is exactly the gain of
    // kinetic energy (the exact solution keeps the internal energy: 𝓔 is constant).
    const Vec3 vNew = v + dt * g;
    E += 0.5 * 2.0 * (vNew.squaredNorm() - v.squaredNorm());
    v = vNew;
    t += dt;
  }
  r.forCells([&](const Vec3&, const Real* u, const int*) {
    for (int c = 0; c < 3; ++c) CHECK(std::fabs(u[fluid::UMX + c] - 2.0 * v(c)) <= 1e-13);  // round-off of 20 steps
    CHECK(std::fabs(u[fluid::UENER] - E) <= 1e-13 * E);
  });
  CHECK(std::fabs(v(0) - (0.1 + 0.5 * t)) <= 1e-14);
}
