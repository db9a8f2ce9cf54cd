#pragma once
/// \file fluid_test_helpers.hpp
/// \brief A fluid run assembled from a deck text, as `cesf run` would, without files.

#include <fmt/format.h>

#include <memory>
#include <string>

#include "app/RunFluidImpl.hpp"
#include "app/RunSetup.hpp"
#include "io/Deck.hpp"

namespace cesf::testing {

/// The grid and boundary keys of a deck.
struct GridSpec {
  std::string cells, lo, hi, boundary;
};

/// The unit square/cube cut into n cells per direction, with `loBc` on every low face and
/// `hiBc` on every high face.
inline GridSpec unitGrid(int dim, int n, const char* loBc, const char* hiBc) {
  GridSpec g{"[", "[", "[", ""};
  const char* ax[3] = {"x", "y", "z"};
  for (int d = 0; d < dim; ++d) {
    g.cells += fmt::format("{}{}", d ? ", " : "", n);
    g.lo += fmt::format("{}0.0", d ? ", " : "");
    g.hi += fmt::format("{}1.0", d ? ", " : "");
    g.boundary += fmt::format("{0}_lo = \"{1}\"\n{0}_hi = \"{2}\"\n", ax[d], loBc, hiBc);
  }
  g.cells += "]";
  g.lo += "]";
  g.hi += "]";
  return g;
}

/// A fluid deck on `g` with a γ = 1.4 inert gas "air" (the Table I model with γ_p = 1.4
/// and no reaction; P = (γ − 1)ρ𝓔 in any units), extra [fluid] keys and the
/// [fluid.init] (and [riemann]) text `init`.
inline std::string gasDeck(int dim, const GridSpec& g, const std::string& fluidKeys, const std::string& init) {
  return fmt::format(R"(
[run]
dim = {}
t_end = 1.0
cfl = 0.8
physics = "fluid"
[grid]
cells = {}
lo = {}
hi = {}
max_box_size = 32
[boundary]
{}
[[material]]
name = "air"
model = "reacting-ideal-gas"
preset = "PBX-9404-like"
gamma_p = 1.4
Qdot0 = 0.0
[fluid]
material = "air"
{}
{}
)",
                     dim, g.cells, g.lo, g.hi, g.boundary, fluidKeys, init);
}

/// Everything a fluid run needs, in dependency order (the integrator keeps references).
template <int D>
struct FluidRun {
  io::Deck deck;
  std::shared_ptr<const materials::FluidEos> eos;
  fluid::FluidPhysics phys;
  PhysBC<D> bc;
  ProblemDomain<D> domain;
  BoxLayout<D> layout;
  fluid::FluidIntegrator<D> integrator;
  LevelData<D> U;
  Real t = 0;
  long steps = 0;

  explicit FluidRun(const std::string& text, const std::vector<std::string>& sets = {})
      : deck(io::Deck::fromString(text, "test.toml", sets)),
        eos(app::fluidEos(deck)),
        phys(eos, app::fluidOptions(deck)),
        bc(app::makePhysBC<D>(deck, fluid::fluidParities())),
        domain(app::makeDomain<D>(deck, bc)),
        layout(domain, static_cast<int>(deck.getInt("grid.max_box_size")), 1),
        integrator(phys, bc),
        U(layout, fluid::kNumCons, fluid::FluidIntegrator<D>::ghostWidth()) {
    fluid::fillFluidInit(U, deck, *eos);
  }

  /// Steps at the deck's CFL number to tEnd (the last step shortened).
  void runTo(Real tEnd) {
    const Real cfl = deck.getReal("run.cfl");
    while (t < tEnd * (1 - 1e-14)) {
      const Real dt = std::min(integrator.stableDt(U, cfl), tEnd - t);
      integrator.advance(U, dt);
      t = (tEnd - t - dt <= 0) ? tEnd : t + dt;
      ++steps;
    }
  }

  /// Calls f(x, conserved values) for every valid cell, x its centre.
  template <class F>
  void forCells(F&& f) const {
    for (int l = 0; l < U.numLocal(); ++l) {
      const auto u = U[l].constView();
      forEachCell(U.validBox(l), [&](int i, int j, int k) {
        const int idx[3] = {i, j, k};
        materials::Vec3 x = materials::Vec3::Zero();
        for (int d = 0; d < D; ++d) x(d) = domain.xlo(d) + (idx[d] + 0.5) * domain.dx(d);
        Real c[fluid::kNumCons];
        for (int n = 0; n < fluid::kNumCons; ++n) c[n] = u(i, j, k, n);
        f(x, c, idx);
      });
    }
  }
};

}  // namespace cesf::testing
