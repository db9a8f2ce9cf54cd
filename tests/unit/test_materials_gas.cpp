// Reacting ideal gas (eqs. 102–106, 59–60, 92): thermodynamic consistency, the
// Chapman–Jouguet speed from the gas's own Rankine–Hugoniot relations, conversions,
// invalid states and parameters.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "materials/Detonation.hpp"
#include "materials/FluidState.hpp"
#include "materials/IdealGas.hpp"
#include "materials/Presets.hpp"

using namespace cesf;
using namespace cesf::materials;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

bool messageHas(const std::exception& e, const std::string& s) { return std::string(e.what()).find(s) != std::string::npos; }

}  // namespace

TEST_CASE("ideal gas: P = rho^2 dE/drho|_S and T = dE/dS|_rho by central differences", "[materials]") {
  const ReactingIdealGas gas(pbx9404LikeGas());
  const double gm = gas.params().gamma;
  for (double r : {0.5, 1.0, 1.7, 4.0}) {
    for (double dS : {0.0, 1e-3, 4e-3}) {
      const double rho = r * gas.params().rho0;
      const double e = gas.energyFromEntropy(rho, dS);
      // Central difference in ρ: error ≤ h²|𝓔'''|/6 + (round-off) 4ε𝓔/h, with
      // 𝓔''' = (γ−1)(γ−2)(γ−3) 𝓔/ρ³ exactly for eq. (102) at fixed S.
      const double h = 1e-4 * rho;
      const double d3 = std::abs((gm - 1) * (gm - 2) * (gm - 3)) * e / (rho * rho * rho);
      const double tolD = h * h * d3 / 6 + 4 * kEps * e / h;
      const double dEdrho = (gas.energyFromEntropy(rho + h, dS) - gas.energyFromEntropy(rho - h, dS)) / (2 * h);
      CHECK(std::abs(gas.pressure(rho, e) - rho * rho * dEdrho) <= rho * rho * tolD);
      // T = ∂𝓔/∂S: 𝓔 ∝ exp((γ−1)S/R), third derivative ((γ−1)/R)³ 𝓔.
      const double k = (gm - 1) / gas.params().R();
      const double hs = 1e-4 / k;
      const double tolS = hs * hs * k * k * k * e / 6 + 4 * kEps * e / hs;
      const double dEdS = (gas.energyFromEntropy(rho, dS + hs) - gas.energyFromEntropy(rho, dS - hs)) / (2 * hs);
      CHECK(std::abs(gas.temperature(rho, e) - dEdS) <= tolS);
      // Inverse of the fundamental equation.
      CHECK(gas.entropy(rho, e) == Approx(dS).margin(1e-12));
      // c² = ∂P/∂ρ|_S: P ∝ ρ^γ on an isentrope, P''' = γ(γ−1)(γ−2)P/ρ³.
      auto Pis = [&](double rr) { return gas.pressure(rr, gas.energyFromEntropy(rr, dS)); };
      const double P = Pis(rho);
      const double tolC = h * h * std::abs(gm * (gm - 1) * (gm - 2)) * P / (rho * rho * rho) / 6 + 8 * kEps * P / h;
      CHECK(std::abs(gas.soundSpeedSquared(rho, e) - (Pis(rho + h) - Pis(rho - h)) / (2 * h)) <= tolC);
      // K_S = ρc² = ∂P/∂ln ρ|_S (eq. 154).
      CHECK(gas.bulkModulus(rho, e) == Approx(gm * P).epsilon(1e-14));
    }
  }
}

TEST_CASE("ideal gas: P_E and P_rhoE of eqs. 59-60", "[materials]") {
  const ReactingIdealGas gas(pbx9404LikeGas());
  const double rho = 2.3, e = 3.1;
  CHECK(gas.pE(rho, e) == Approx(0.0).margin(1e-14));                       // eq. (59): 0 for an ideal gas
  CHECK(gas.pRhoE(rho, e) == Approx(gas.params().gamma - 1).epsilon(1e-15));  // eq. (60): γ − 1
  // Check the definitions by differences of P written as a function of (𝓔, ρ𝓔).
  auto P = [&](double ee, double re) { return gas.pressure(re / ee, ee); };
  const double u = rho * e, h = 1e-5;
  // P is linear in ρ𝓔 at fixed 𝓔 and independent of 𝓔 at fixed ρ𝓔: differences are exact to round-off.
  CHECK((P(e + h * e, u) - P(e - h * e, u)) / (2 * h * e) == Approx(0.0).margin(1e-9));
  CHECK((P(e, u + h * u) - P(e, u - h * u)) / (2 * h * u) == Approx(gas.params().gamma - 1).epsilon(1e-9));
}

TEST_CASE("ideal gas: Chapman-Jouguet speed of the Table I gas from its Rankine-Hugoniot relations", "[materials]") {
  const ReactingIdealGas gas(pbx9404LikeGas());
  const double g = gas.params().gamma, Q = kPbx9404HeatOfReaction, rho0 = gas.params().rho0;
  const double paperD = std::sqrt(2 * (g * g - 1) * Q);  // strong-detonation limit: 𝓔₀ = P₀ = 0
  CHECK(paperD == Approx(8.886).epsilon(1e-4));           // reading notes: 8.89 km/s

  SECTION("cold limit: the formula is exact") {
    const double e0 = 1e-12 * Q;
    const ChapmanJouguetState cj = chapmanJouguet(gas, rho0, e0, Q);
    // Bisection to 1e-14 in V; the neglected 𝓔₀ changes D by O(𝓔₀/Q) = 1e-12.
    CHECK(cj.D == Approx(paperD).epsilon(1e-10));
  }
  SECTION("Table I initial state") {
    const double e0 = gas.params().E0;
    const ChapmanJouguetState cj = chapmanJouguet(gas, rho0, e0, Q);
    const double p0 = gas.pressure(rho0, e0);
    // Rankine–Hugoniot residuals and the CJ (sonic) condition with the gas's own c.
    CHECK(rho0 * cj.D == Approx(cj.rho * (cj.D - cj.u)).epsilon(1e-13));
    CHECK(cj.p - p0 == Approx(rho0 * cj.D * cj.u).epsilon(1e-12));
    CHECK(cj.e - e0 - Q == Approx(0.5 * (cj.p + p0) * (1 / rho0 - 1 / cj.rho)).epsilon(1e-12));
    CHECK(cj.D - cj.u == Approx(gas.soundSpeed(cj.rho, cj.e)).epsilon(1e-6));  // sonic point: √ of a 1e-14 bracket
    CHECK(cj.rho == Approx(rho0 * (g + 1) / g).epsilon(1e-6));                // ρ_CJ = ρ₀(γ+1)/γ (strong limit)
    // Same-γ polytropic gas with initial sound speed c₀: D = sqrt(c₀² + H) + sqrt(H),
    // H = (γ²−1)Q/2. The paper's formula omits c₀²: relative gap ≈ c₀²/(2 D sqrt(H)).
    const double H = 0.5 * (g * g - 1) * Q, c02 = gas.soundSpeedSquared(rho0, e0);
    CHECK(cj.D == Approx(std::sqrt(c02 + H) + std::sqrt(H)).epsilon(1e-10));
    const double gap = c02 / (2 * paperD * std::sqrt(H));
    CHECK(std::abs(cj.D / paperD - 1) <= 1.1 * gap);  // 10 %: the next order of c₀²/H
    CHECK(std::abs(cj.D / paperD - 1) >= 0.9 * gap);
  }
}

TEST_CASE("ideal gas: reaction rate threshold (eq. 106)", "[materials]") {
  const ReactingIdealGas gas(pbx9404LikeGas());
  const double CV = gas.params().CV(), TR = gas.params().TR, rho = 2.0;
  CHECK(CV == Approx(3.3256e-4 / 1.85).epsilon(1e-12));  // eq. (105), R = 8.314/25 J/(g K)
  CHECK(gas.reactionRate(rho, CV * TR * (1 - 1e-12)) == 0.0);
  CHECK(gas.reactionRate(rho, CV * TR * (1 + 1e-12)) == 100.0);
  CHECK(gas.chemicalRelease(rho, 2 * CV * TR, 5.543, 0.01) == Approx(1.0).epsilon(1e-15));
  CHECK(gas.chemicalRelease(rho, 2 * CV * TR, 0.3, 0.01) == 0.3);  // capped at the Q available
  CHECK(gas.chemicalRelease(rho, 0.5 * CV * TR, 0.3, 0.01) == 0.0);
}

TEST_CASE("ideal gas: primitive <-> conserved (eq. 92)", "[materials]") {
  const ReactingIdealGas gas(pbx9404LikeGas());
  FluidPrimitive w;
  w.rho = 2.1;
  w.v = Vec3(1.5, -0.3, 0.2);
  w.p = 17.0;
  w.Q = 5.543;
  const FluidConserved u = toConserved(gas, w);
  const double e = w.p / ((gas.params().gamma - 1) * w.rho);
  CHECK(u.rhoE == Approx(w.rho * (e + 0.5 * w.v.squaredNorm() + w.Q)).epsilon(1e-15));
  CHECK(internalEnergy(u) == Approx(e).epsilon(1e-14));
  const FluidPrimitive w2 = toPrimitive(gas, u);
  CHECK(w2.rho == w.rho);
  CHECK((w2.v - w.v).norm() <= 4 * kEps * w.v.norm());
  CHECK(w2.p == Approx(w.p).epsilon(1e-14));
  CHECK(w2.Q == Approx(w.Q).epsilon(1e-15));
}

TEST_CASE("ideal gas: invalid states throw RunError naming the state", "[materials]") {
  const ReactingIdealGas gas(pbx9404LikeGas());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double rho : {0.0, -1.0, nan}) {
    try {
      (void)gas.pressure(rho, 1.0);
      FAIL("no exception for rho = " << rho);
    } catch (const RunError& e) {
      CHECK(messageHas(e, "rho = "));
      CHECK(messageHas(e, "reacting-ideal-gas"));
    }
  }
  CHECK_THROWS_AS(gas.pressure(1.0, nan), RunError);
  CHECK_THROWS_AS(gas.soundSpeedSquared(1.0, -1.0), RunError);
  FluidConserved u;
  u.rho = 1.0;
  u.mom = Vec3(2.0, 0.0, 0.0);
  u.rhoE = 1.0;  // 𝓔 = 1 − 2 = −1 < 0
  try {
    (void)toPrimitive(gas, u);
    FAIL("negative internal energy accepted");
  } catch (const RunError& e) {
    CHECK(messageHas(e, "rho E = 1"));
    CHECK(messageHas(e, "e = -1"));
  }
  u.rho = nan;
  CHECK_THROWS_AS(toPrimitive(gas, u), RunError);
}

TEST_CASE("ideal gas: invalid parameters throw InputError naming parameter, value and range", "[materials]") {
  auto expectBad = [](GasParams p, const std::string& name, const std::string& value, const std::string& range) {
    try {
      ReactingIdealGas g(p);
      FAIL("accepted " << name);
    } catch (const InputError& e) {
      CHECK(messageHas(e, name + " = " + value));
      CHECK(messageHas(e, range));
    }
  };
  GasParams p = pbx9404LikeGas();
  p.gamma = 1.0;
  expectBad(p, "gamma_p", "1", "> 1");
  p = pbx9404LikeGas();
  p.rho0 = -2.0;
  expectBad(p, "rho0", "-2", "> 0");
  p = pbx9404LikeGas();
  p.MW = 0.0;
  expectBad(p, "MW", "0", "> 0");
  p = pbx9404LikeGas();
  p.Qdot0 = -1.0;
  expectBad(p, "Qdot0", "-1", ">= 0");
  CHECK_THROWS_AS(gasPreset("tnt"), InputError);
  CHECK(gasPreset("PBX-9404-like").gamma == 2.85);
}
