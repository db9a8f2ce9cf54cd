#pragma once
/// \file InitialScalarsImpl.hpp
/// \brief Definitions of the initial-scalar templates (instantiated by the run drivers).
#include <cmath>
#include <memory>
#include <numbers>

#include "setup/InitialScalars.hpp"
#include "setup/Shape.hpp"

namespace cesf::setup {

template <int D>
Real cellAverage(const Profile& f, const std::array<Real, 3>& lo, const std::array<Real, 3>& h) {
  // Three-point Gauss–Legendre on [0, 1]: nodes 1/2 ∓ sqrt(3/5)/2, weights 5/18, 8/18, 5/18.
  static constexpr Real r = 0.3872983346207416885;  // sqrt(3/5)/2
  static constexpr Real xg[3] = {0.5 - r, 0.5, 0.5 + r};
  static constexpr Real wg[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  Real sum = 0;
  const int n1 = 3, n2 = D >= 2 ? 3 : 1, n3 = D >= 3 ? 3 : 1;
  for (int c = 0; c < n3; ++c)
    for (int b = 0; b < n2; ++b)
      for (int a = 0; a < n1; ++a) {
        std::array<Real, 3> x = lo;
        Real w = wg[a];
        x[0] += xg[a] * h[0];
        if (D >= 2) { x[1] += xg[b] * h[1]; w *= wg[b]; }
        if (D >= 3) { x[2] += xg[c] * h[2]; w *= wg[c]; }
        sum += w * f(x);
      }
  return sum;
}

template <int D>
void fillInitialScalars(LevelData<D>& phi, const io::Deck& deck) {
  const ProblemDomain<D>& dom = phi.domain();
  const std::size_t ns = deck.count("scalar");
  CESF_REQUIRE(static_cast<int>(ns) == phi.nComp(), "fillInitialScalars: one component per scalar");
  // Step 1. Profiles as cell averages.
  std::vector<Profile> prof;
  for (std::size_t s = 0; s < ns; ++s) prof.push_back(makeProfile(deck, s));
  // Step 2. Regions: shape, target scalar, value.
  struct Region { std::unique_ptr<Shape> shape; int comp; Real value; };
  std::vector<Region> regions;
  std::vector<std::string> names;
  for (std::size_t s = 0; s < ns; ++s) names.push_back(deck.getString("scalar[" + std::to_string(s) + "].name"));
  for (std::size_t r = 0; r < deck.count("region"); ++r) {
    const std::string p = "region[" + std::to_string(r) + "]";
    const std::string target = deck.getString(p + ".scalar");
    int comp = -1;
    for (std::size_t s = 0; s < ns; ++s)
      if (names[s] == target) comp = static_cast<int>(s);
    CESF_REQUIRE(comp >= 0, "region names an undeclared scalar (the deck validation should have caught it)");
    regions.push_back({makeShape(deck, p + ".shape"), comp, deck.getReal(p + ".value")});
  }
  std::array<Real, 3> h{0, 0, 0};
  for (int d = 0; d < D; ++d) h[d] = dom.dx(d);
  for (int l = 0; l < phi.numLocal(); ++l) {
    View v = phi[l].view();
    forEachCell(phi.validBox(l), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      std::array<Real, 3> lo{0, 0, 0}, hi{0, 0, 0};
      for (int d = 0; d < D; ++d) {
        lo[d] = dom.faceCoord(d, idx[d]);
        hi[d] = lo[d] + h[d];
      }
      for (std::size_t s = 0; s < ns; ++s) v(i, j, k, static_cast<int>(s)) = cellAverage<D>(prof[s], lo, h);
      for (const auto& reg : regions) {
        const Real f = reg.shape->exactFraction(lo, hi, D);
        if (f > 0) v(i, j, k, reg.comp) = (1 - f) * v(i, j, k, reg.comp) + f * reg.value;
      }
    });
  }
}

}  // namespace cesf::setup
