// Multidimensional accuracy: a spherical blast in 2D and 3D stays round. The shock
// radius is measured along rays in many directions; its spread over directions is
// reported and must be smaller with the unsplit CTU than with split sweeps (§4.2.1:
// "an expanding circle in 2D will develop an octagonal profile with split operators").
#include <catch2/catch.hpp>

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <vector>

#include "fluid_test_helpers.hpp"

using namespace cesf;
using cesf::testing::FluidRun;
using materials::Vec3;

namespace {

// A blast at the origin of the positive quadrant/octant, symmetry planes at 0, n cells of
// width 1/n: pressure 10 inside r < 0.2 (2D) or 0.25 (3D), 0.1 outside, density 1.
template <int D>
std::string blastDeck(int n, bool split) {
  return cesf::testing::gasDeck(D, cesf::testing::unitGrid(D, n, "reflecting", "outflow"),
                                split ? "split = true" : "split = false",
                                fmt::format(R"([fluid.init]
kind = "regions"
rho = 1.0
p = 0.1
[[fluid.init.region]]
rho = 1.0
p = 10.0
shape = {{ type = "sphere", center = [0, 0, 0], radius = {} }}
)",
                                            D == 2 ? 0.2 : 0.25));
}

// Shock radius along the unit direction e: the outermost r where the pressure, multilinearly
// interpolated between cell centres, crosses twice the ambient value (0.2), located to a
// fraction of a cell by linear interpolation between samples a tenth of a cell apart.
template <int D>
Real shockRadius(const std::vector<Real>& p, int n, const Vec3& e) {
  auto cell = [&](int i, int j, int k) {
    auto cl = [&](int a) { return std::max(0, std::min(n - 1, a)); };
    std::size_t idx = static_cast<std::size_t>(cl(i));
    if (D > 1) idx += static_cast<std::size_t>(n) * static_cast<std::size_t>(cl(j));
    if (D > 2) idx += static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * static_cast<std::size_t>(cl(k));
    return p[idx];
  };
  auto at = [&](Real r) {
    int i0[3] = {0, 0, 0};
    Real w[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) {
      const Real s = r * e(d) * n - 0.5;  // position in cell-centre units
      i0[d] = static_cast<int>(std::floor(s));
      w[d] = s - i0[d];
    }
    Real v = 0;
    for (int c = 0; c < (1 << D); ++c) {
      Real wt = 1;
      int ii[3] = {0, 0, 0};
      for (int d = 0; d < D; ++d) {
        const int b = (c >> d) & 1;
        ii[d] = i0[d] + b;
        wt *= b ? w[d] : 1 - w[d];
      }
      v += wt * cell(ii[0], ii[1], ii[2]);
    }
    return v;
  };
  const Real h = 0.1 / n, thr = 0.2;
  Real last = 0;
  for (Real r = h; r < 0.95; r += h) {
    const Real a = at(r - h), b = at(r);
    if (a > thr && b <= thr) last = r - h + h * (a - thr) / (a - b);
  }
  return last;
}

template <int D>
Real spread(bool split, int n, Real t, std::vector<Real>* radii) {
  FluidRun<D> run(blastDeck<D>(n, split));
  run.runTo(t);
  std::vector<Real> p(static_cast<std::size_t>(std::pow(n, D)));
  run.forCells([&](const Vec3&, const Real* u, const int* idx) {
    const Real rho = u[fluid::URHO];
    Real v2 = 0;
    for (int c = 0; c < 3; ++c) v2 += u[fluid::UMX + c] * u[fluid::UMX + c] / (rho * rho);
    std::size_t k = static_cast<std::size_t>(idx[0]);
    if (D > 1) k += static_cast<std::size_t>(n) * static_cast<std::size_t>(idx[1]);
    if (D > 2) k += static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * static_cast<std::size_t>(idx[2]);
    p[k] = 0.4 * (u[fluid::UENER] - 0.5 * rho * v2);
  });
  // Directions: 17 angles over the quadrant in 2D; in 3D a 9 × 9 grid of directions
  // over the octant (polar and azimuthal angles in [0, π/2]).
  radii->clear();
  if (D == 2) {
    for (int k = 0; k <= 16; ++k) {
      const Real th = 0.5 * M_PI * k / 16;
      radii->push_back(shockRadius<D>(p, n, Vec3(std::cos(th), std::sin(th), 0)));
    }
  } else {
    for (int a = 0; a <= 8; ++a)
      for (int b = 0; b <= 8; ++b) {
        const Real th = 0.5 * M_PI * a / 8, ph = 0.5 * M_PI * b / 8;
        radii->push_back(shockRadius<D>(p, n, Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                                   std::cos(th))));
      }
  }
  Real lo = 1e300, hi = 0, mean = 0;
  for (Real r : *radii) {
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    mean += r / static_cast<Real>(radii->size());
  }
  return (hi - lo) / mean;
}

}  // namespace

TEST_CASE("fluid: a 2D and a 3D spherical blast stay round, rounder unsplit than split", "[fluid][blast]") {
  std::vector<Real> r;
  const Real s2u = spread<2>(false, 96, 0.25, &r);
  const Real mean2 = [&] { Real m = 0; for (Real x : r) m += x / r.size(); return m; }();
  const Real s2s = spread<2>(true, 96, 0.25, &r);
  const Real s3u = spread<3>(false, 40, 0.2, &r);
  const Real s3s = spread<3>(true, 40, 0.2, &r);
  std::cout << fmt::format("blast shock-radius spread over directions: 2D (96², r ≈ {:.3f}) unsplit {:.4f}, split "
                           "{:.4f}; 3D (40³) unsplit {:.4f}, split {:.4f}\n",
                           mean2, s2u, s2s, s3u, s3s);
  // Unsplit is rounder than split (the point of §4.2.1).
  CHECK(s2u < s2s);
  CHECK(s3u < s3s);
  // And round to within two cells of the mean radius in 2D (the radius is read off the
  // grid with a quarter-cell step, and a captured shock spans two to three cells).
  CHECK(s2u * mean2 <= 2.0 / 96);
}
