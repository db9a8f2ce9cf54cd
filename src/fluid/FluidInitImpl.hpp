#pragma once
/// \file FluidInitImpl.hpp
/// \brief Definitions of the fluid initial data.

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <vector>

#include "core/Error.hpp"
#include "fluid/FluidInit.hpp"
#include "fluid/FluidVars.hpp"
#include "setup/RiemannDeck.hpp"
#include "setup/Shape.hpp"

namespace cesf::fluid {

template <int D, class F>
void fillCellAverages(LevelData<D>& U, const materials::FluidEos& eos, F&& stateAt, int nGauss) {
  // Gauss–Legendre nodes and weights on [0, 1] for n = 1..3.
  static const double x3[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  static const double w3[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  static const double x2[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  static const double w2[2] = {0.5, 0.5};
  static const double x1[1] = {0.5};
  static const double w1[1] = {1.0};
  const double* xg = nGauss == 3 ? x3 : nGauss == 2 ? x2 : x1;
  const double* wg = nGauss == 3 ? w3 : nGauss == 2 ? w2 : w1;
  const int ng = nGauss >= 3 ? 3 : (nGauss == 2 ? 2 : 1);
  const ProblemDomain<D>& dom = U.domain();
  for (int l = 0; l < U.numLocal(); ++l) {
    const auto u = U[l].view();
    forEachCell(U.validBox(l), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      Real acc[kNumCons] = {0, 0, 0, 0, 0, 0};
      const int n1 = D > 1 ? ng : 1, n2 = D > 2 ? ng : 1;
      for (int c = 0; c < n2; ++c)
        for (int b = 0; b < n1; ++b)
          for (int a = 0; a < ng; ++a) {
            const int g[3] = {a, b, c};
            materials::Vec3 x = materials::Vec3::Zero();
            Real w = 1;
            for (int d = 0; d < D; ++d) {
              x(d) = dom.xlo(d) + (idx[d] + xg[g[d]]) * dom.dx(d);
              w *= wg[g[d]];
            }
            Real Uq[kNumCons];
            conservedOf(eos, stateAt(x), Uq);
            for (int n = 0; n < kNumCons; ++n) acc[n] += w * Uq[n];
          }
      for (int n = 0; n < kNumCons; ++n) u(i, j, k, n) = acc[n];
    });
  }
}

template <int D>
void fillFluidInit(LevelData<D>& U, const io::Deck& deck, const materials::FluidEos& eos) {
  const std::string kind = deck.getString("fluid.init.kind");
  const ProblemDomain<D>& dom = U.domain();
  auto stateOf = [&](const std::string& p) {
    GasState s;
    s.rho = deck.getReal(p + ".rho");
    s.p = deck.getReal(p + ".p");
    s.Q = deck.getReal(p + ".Q");
    const auto v = deck.getReals(p + ".v");
    s.v = materials::Vec3(v[0], v[1], v[2]);
    return s;
  };
  if (kind == "riemann") {
    // Step 1. A planar interface at x0 normal to `axis`: the left fraction of each cell is
    // linear in its position, so the averages are exact.
    const setup::RiemannSetup r = setup::readRiemann(deck);
    const std::string ax = deck.getString("fluid.init.axis");
    const int a = ax == "x" ? 0 : ax == "y" ? 1 : 2;
    if (a >= D) throw InputError(fmt::format("fluid.init.axis = \"{}\" needs run.dim > {}", ax, a));
    auto gas = [&](const setup::RiemannSide& s) {
      GasState g;
      g.rho = *s.rho;
      g.p = s.p ? *s.p : eos.pressure(*s.rho, *s.e);
      g.Q = s.Q;
      // The deck's velocity is given along the tube: component 0 is the normal one.
      g.v = materials::Vec3::Zero();
      for (int c = 0; c < 3; ++c) g.v((a + c) % 3) = s.v(c);
      return g;
    };
    Real UL[kNumCons], UR[kNumCons];
    conservedOf(eos, gas(r.left), UL);
    conservedOf(eos, gas(r.right), UR);
    for (int l = 0; l < U.numLocal(); ++l) {
      const auto u = U[l].view();
      forEachCell(U.validBox(l), [&](int i, int j, int k) {
        const int idx[3] = {i, j, k};
        const Real lo = dom.xlo(a) + idx[a] * dom.dx(a);
        const Real f = std::clamp((r.x0 - lo) / dom.dx(a), 0.0, 1.0);
        for (int n = 0; n < kNumCons; ++n) u(i, j, k, n) = f * UL[n] + (1 - f) * UR[n];
      });
    }
    return;
  }
  if (kind == "wave") {
    const LinearWave w = linearWave(deck, eos);
    fillCellAverages<D>(U, eos, [&](const materials::Vec3& x) { return w.at(x, 0.0); });
    return;
  }
  // Step 2. Regions: the background, then each shape's state mixed in by volume fraction.
  const GasState bg = stateOf("fluid.init");
  Real Ub[kNumCons];
  conservedOf(eos, bg, Ub);
  for (int l = 0; l < U.numLocal(); ++l) {
    const auto u = U[l].view();
    forEachCell(U.validBox(l), [&](int i, int j, int k) {
      for (int n = 0; n < kNumCons; ++n) u(i, j, k, n) = Ub[n];
    });
  }
  const std::size_t nr = deck.count("fluid.init.region");
  for (std::size_t r = 0; r < nr; ++r) {
    const std::string p = fmt::format("fluid.init.region[{}]", r);
    const auto shape = setup::makeShape(deck, p + ".shape");
    Real Ur[kNumCons];
    conservedOf(eos, stateOf(p), Ur);
    for (int l = 0; l < U.numLocal(); ++l) {
      const auto u = U[l].view();
      forEachCell(U.validBox(l), [&](int i, int j, int k) {
        const int idx[3] = {i, j, k};
        setup::Point lo{0, 0, 0}, hi{0, 0, 0};
        for (int d = 0; d < D; ++d) {
          lo[d] = dom.xlo(d) + idx[d] * dom.dx(d);
          hi[d] = lo[d] + dom.dx(d);
        }
        const Real f = shape->exactFraction(lo, hi, D);
        if (f <= 0) return;
        for (int n = 0; n < kNumCons; ++n) u(i, j, k, n) = (1 - f) * u(i, j, k, n) + f * Ur[n];
      });
    }
  }
}

}  // namespace cesf::fluid
