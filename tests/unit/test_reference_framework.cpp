// The oracle framework on its own: GSL wrappers, mirroring, sampling and exact cell
// averages of a synthetic self-similar solution whose integrals are known in closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "Gsl.hpp"
#include "Riemann.hpp"
#include "Sampling.hpp"
#include "core/Error.hpp"

using namespace cesf::reference;
using cesf::Real;

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

PointState gasLike(Real rho, Real u, Real p, int material) {
  PointState s;
  s.material = material;
  s.rho = rho;
  s.v = Vec3(u, 0.0, 0.0);
  s.e = p / (0.4 * rho);
  s.sigma = -p * Mat3::Identity();
  s.T = 300.0;
  return s;
}

// Constant (ρ=1) on ξ < −1, a linear fan ρ = 2 + ξ, u = ξ on [−1, 1], constant (ρ=3) beyond.
RiemannSolution synthetic(Real x0) {
  std::vector<Segment> segs(3);
  segs[0].xiLo = -kInf;
  segs[0].xiHi = -1.0;
  segs[0].value = gasLike(1.0, -1.0, 1.0, 0);
  segs[1].xiLo = -1.0;
  segs[1].xiHi = 1.0;
  segs[1].constant = false;
  segs[1].fan = [](Real xi) { return gasLike(2.0 + xi, xi, 1.0, 0); };
  segs[2].xiLo = 1.0;
  segs[2].xiHi = kInf;
  segs[2].value = gasLike(3.0, 1.0, 1.0, 1);
  return RiemannSolution(std::move(segs), {}, x0, 0.0, -1.0);
}

}  // namespace

TEST_CASE("reference: GSL root finding, ODE integration and Gauss-Legendre", "[reference][framework]") {
  // Brent to 1e-15 relative: the root of x³ − 2 is 2^(1/3); a few ulps of slack.
  const Real r = gsl::brent([](Real x) { return x * x * x - 2.0; }, 0.0, 2.0, "cube root");
  CHECK(std::fabs(r - std::cbrt(2.0)) <= 4e-15);
  CHECK_THROWS_AS(gsl::brent([](Real x) { return x * x + 1.0; }, -1.0, 1.0, "no root"), cesf::RunError);
  // y' = y from 0 to 1 at rtol 1e-13: e to ~1e-12 (the error accumulates over ~10 steps).
  const auto y = gsl::integrate([](Real, const Real* yy, Real* d) { d[0] = yy[0]; }, {1.0}, 0.0, 1.0, "exp");
  CHECK(std::fabs(y[0] - std::exp(1.0)) <= 1e-12 * std::exp(1.0));
  // 16-point Gauss–Legendre integrates degree ≤ 31 exactly: ∫₀² x³¹ dx = 2³²/32.
  std::vector<Real> x, w;
  gsl::gaussLegendre(16, 0.0, 2.0, x, w);
  Real s = 0;
  for (size_t i = 0; i < x.size(); ++i) s += w[i] * std::pow(x[i], 31);
  CHECK(std::fabs(s - std::pow(2.0, 32) / 32.0) <= 1e-13 * std::pow(2.0, 27));
}

TEST_CASE("reference: mirror is an involution that flips the normal velocity", "[reference][framework]") {
  PointState s = gasLike(2.0, 1.5, 3.0, 0);
  s.v = Vec3(1.5, -0.5, 0.25);
  s.sigma(0, 1) = s.sigma(1, 0) = 0.7;
  s.g(0, 1) = 0.1;
  const PointState m = mirror(s);
  CHECK(m.u() == -1.5);
  CHECK(m.v(1) == -0.5);
  CHECK(m.sigma(0, 1) == -0.7);  // the shear traction on the x-plane changes sign
  CHECK(m.sigma(0, 0) == s.sigma(0, 0));
  CHECK(m.g(0, 1) == -0.1);
  const PointState mm = mirror(m);
  CHECK((mm.sigma - s.sigma).norm() == 0.0);
  CHECK((mm.v - s.v).norm() == 0.0);
  CHECK((mm.g - s.g).norm() == 0.0);
}

TEST_CASE("reference: sampling takes right limits and cell averages are exact", "[reference][framework]") {
  const Real x0 = 5.0, t = 2.0;
  const RiemannSolution sol = synthetic(x0);
  CHECK(sol.at(x0 - 10.0, t).rho == 1.0);
  CHECK(sol.at(x0, t).rho == 2.0);               // ξ = 0 inside the fan
  CHECK(sol.sample(1.0).rho == 3.0);             // right limit at the fan's tail
  CHECK(sol.at(x0 - 1.0, 0.0).rho == 1.0);       // t = 0: the initial data
  CHECK(sol.at(x0 + 1.0, 0.0).rho == 3.0);
  REQUIRE(sol.breakpoints() == std::vector<Real>{-1.0, 1.0});
  // A cell over ξ ∈ [−2, 2] (x ∈ [1, 9]): ∫ρ dξ = 1 + ∫₋₁¹ (2 + ξ) dξ + 3 = 8, mean 2;
  // ∫ρu dξ = −1 + ∫₋₁¹ (2 + ξ)ξ dξ + 3 = 2 + 2/3, mean 2/3. The fan is a polynomial of
  // degree 2, integrated exactly by the Gauss rule: round-off only (1e-14).
  const CellAverage a = cellAverage(sol, x0 - 2 * t, x0 + 2 * t, t);
  CHECK(std::fabs(a.U[0] - 2.0) <= 1e-14);
  CHECK(std::fabs(a.U[1] - (2.0 + 2.0 / 3.0) / 4.0) <= 1e-14);
  CHECK(std::fabs(a.fraction[0] - 0.75) <= 1e-14);
  CHECK(std::fabs(a.fraction[1] - 0.25) <= 1e-14);
  CHECK(std::fabs(a.sigma(0, 0) + 1.0) <= 1e-14);
  // Averages over many cells add up to the average over their union (exact splitting).
  const auto cells = cellAverages(sol, x0 - 2 * t, x0 + 2 * t, 7, t);
  Real mass = 0;
  for (const auto& c : cells) mass += c.U[0] * (c.xHi - c.xLo);
  CHECK(std::fabs(mass - 8.0 * t) <= 1e-13 * 8.0 * t);
  // Primitive columns of an average: u = ρu/ρ.
  const auto prim = a.primitiveValues();
  CHECK(std::fabs(prim[2] - a.U[1] / a.U[0]) <= 1e-15);
}

TEST_CASE("reference: a Riemann problem needs at least one material", "[reference][framework]") {
  MaterialSpec vac;
  CHECK_THROWS_AS(solveRiemann(vac, PointState{}, vac, PointState{}), cesf::InputError);
}
