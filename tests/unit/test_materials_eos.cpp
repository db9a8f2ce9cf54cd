// Generic thermodynamic-consistency checks that every FluidEos must pass, applied to
// the reacting ideal gas and to the stiffened gas (the docs/adding-a-scheme.md example).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include "core/Error.hpp"
#include "materials/IdealGas.hpp"
#include "materials/Presets.hpp"
#include "materials/StiffenedGas.hpp"

using namespace cesf;
using namespace cesf::materials;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Central difference of f at x with step h and its error bound: Richardson
/// 2|D(2h) − D(h)|/3 (truncation, with headroom for O(h⁴)) + 16 ε |f|/h (round-off).
void centralDiff(const std::function<double(double)>& f, double x, double h, double& d, double& bound) {
  const double d1 = (f(x + h) - f(x - h)) / (2 * h), d2 = (f(x + 2 * h) - f(x - 2 * h)) / (4 * h);
  d = d1;
  bound = 2 * std::abs(d2 - d1) / 3 + 16 * kEps * (std::abs(f(x)) + 1e-300) / h;
}

/// P = ρ²∂𝓔/∂ρ|_S, T = ∂𝓔/∂S|_ρ, c² = ∂P/∂ρ|_S, P_𝓔 and P_ρ𝓔 (eqs. 59–60), and the
/// inverses, at (ρ, S − S₀).
void checkConsistency(const FluidEos& eos, double rho, double dS) {
  INFO(eos.modelName() << " at rho = " << rho << ", S - S0 = " << dS);
  const double e = eos.energyFromEntropy(rho, dS);
  double d, b;
  centralDiff([&](double r) { return eos.energyFromEntropy(r, dS); }, rho, 1e-4 * rho, d, b);
  CHECK(std::abs(eos.pressure(rho, e) - rho * rho * d) <= rho * rho * b);
  CHECK(rho * rho * b <= 1e-6 * (std::abs(eos.pressure(rho, e)) + 1));
  const double hs = 1e-4 * (std::abs(eos.entropy(rho, e)) + 1e-4);
  centralDiff([&](double s) { return eos.energyFromEntropy(rho, s); }, dS, hs, d, b);
  CHECK(std::abs(eos.temperature(rho, e) - d) <= b);
  centralDiff([&](double r) { return eos.pressure(r, eos.energyFromEntropy(r, dS)); }, rho, 1e-4 * rho, d, b);
  CHECK(std::abs(eos.soundSpeedSquared(rho, e) - d) <= b);
  CHECK(eos.entropy(rho, e) == Approx(dS).margin(1e-12));
  CHECK(eos.energyFromPressure(rho, eos.pressure(rho, e)) == Approx(e).epsilon(1e-13));
  // eqs. (59)–(60) from P written as a function of (𝓔, ρ𝓔).
  const double u = rho * e;
  centralDiff([&](double ee) { return eos.pressure(u / ee, ee); }, e, 1e-5 * e, d, b);
  CHECK(std::abs(eos.pE(rho, e) - d) <= b + 1e-12 * std::abs(eos.dPdE(rho, e)));
  centralDiff([&](double uu) { return eos.pressure(uu / e, e); }, u, 1e-5 * u, d, b);
  CHECK(std::abs(eos.pRhoE(rho, e) - d) <= b + 1e-12);
}

}  // namespace

TEST_CASE("eos: every FluidEos is thermodynamically consistent", "[materials]") {
  const ReactingIdealGas gas(pbx9404LikeGas());
  const StiffenedGas water(StiffenedGasParams{});
  for (double r : {0.6, 1.0, 2.5})
    for (double s : {0.0, 5e-4}) {
      checkConsistency(gas, r * gas.params().rho0, s);
      checkConsistency(water, r * water.params().rho0, s);
    }
}

TEST_CASE("eos: stiffened gas reduces to the ideal gas at p_inf = 0 and rejects bad input", "[materials]") {
  StiffenedGasParams p;
  p.pInf = 0.0;
  p.gamma = 2.85;
  const StiffenedGas sg(p);
  const ReactingIdealGas gas(pbx9404LikeGas());
  for (double rho : {0.5, 1.84, 4.0})
    for (double e : {1e-3, 2.0, 9.0}) {
      CHECK(sg.pressure(rho, e) == Approx(gas.pressure(rho, e)).epsilon(1e-15));
      CHECK(sg.soundSpeedSquared(rho, e) == Approx(gas.soundSpeedSquared(rho, e)).epsilon(1e-14));
    }
  const StiffenedGas water(StiffenedGasParams{});
  CHECK(water.pressure(1.0, 0.6 / 1.0 + 1e-9) == Approx(-0.6).epsilon(1e-6));  // P → −P∞ as T → 0
  CHECK_THROWS_AS(water.pressure(1.0, 0.5), RunError);                          // 𝓔 < P∞/ρ: T < 0
  StiffenedGasParams bad;
  bad.gamma = 0.9;
  CHECK_THROWS_WITH(StiffenedGas(bad), Catch::Contains("gamma = 0.9") && Catch::Contains("> 1"));
  bad = StiffenedGasParams{};
  bad.pInf = -1;
  CHECK_THROWS_WITH(StiffenedGas(bad), Catch::Contains("p_inf = -1") && Catch::Contains(">= 0"));
}
