// Exact gas wave curves (reference/GasCurve, reference/ReactingGasCurve): Toro's five
// Riemann tests, mirror symmetry, Rankine–Hugoniot and isentrope checks on every wave,
// vacuum (gas–vacuum both ways and generated vacuum), the reacting gas in the
// instantaneous-reaction (Chapman–Jouguet) limit, and exact cell averages.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "GasCurve.hpp"
#include "PointState.hpp"
#include "ReactingGasCurve.hpp"
#include "Riemann.hpp"
#include "Sampling.hpp"
#include "core/Error.hpp"
#include "materials/Detonation.hpp"
#include "materials/IdealGas.hpp"
#include "materials/Presets.hpp"

using namespace cesf;
using namespace cesf::reference;

namespace {

using Kind = MaterialSpec::Kind;

// γ = 1.4 and no reaction; units arbitrary (Toro's), MW only scales T, which is unused.
materials::GasParams toroGas() {
  materials::GasParams p;
  p.gamma = 1.4;
  p.Qdot0 = 0.0;
  p.MW = 28.96;
  return p;
}

MaterialSpec gasSpec(const materials::GasParams& p, const std::string& name) {
  MaterialSpec m;
  m.kind = Kind::Gas;
  m.name = name;
  m.gas = p;
  return m;
}

MaterialSpec vacuumSpec() {
  MaterialSpec m;
  m.kind = Kind::Vacuum;
  m.name = "vacuum";
  return m;
}

PointState gs(const materials::GasParams& p, Real rho, Real u, Real P, Real Q = 0, Real vy = 0) {
  return gasState(p, rho, Vec3(u, vy, 0.0), P, Q);
}

Real soundSpeed(Real gamma, const PointState& s) {
  return s.rho > 0 ? std::sqrt(gamma * s.pressure() / s.rho) : 0.0;
}

std::vector<WaveKind> kinds(const std::vector<Wave>& waves) {
  std::vector<WaveKind> k;
  for (const Wave& w : waves) k.push_back(w.kind);
  return k;
}

bool isFront(WaveKind k) {
  return k == WaveKind::Shock || k == WaveKind::CJDetonation || k == WaveKind::OverdrivenDetonation;
}

// Largest relative Rankine–Hugoniot residual |[F] − S [U]| over mass, momentum (x, y, z)
// and total energy E = 𝓔 + ½v² + Q (the chemical energy included, eq. 92).
Real rhResidual(const Wave& w) {
  const Conserved ua = conserved(w.ahead), ub = conserved(w.behind);
  const Conserved fa = flux(w.ahead), fb = flux(w.behind);
  const Real S = w.head;
  Real worst = 0;
  for (int k = 0; k < 5; ++k) {
    const Real scale = std::max({std::fabs(fa[k]), std::fabs(fb[k]), std::fabs(S * ua[k]),
                                 std::fabs(S * ub[k])});
    if (scale == 0) continue;  // a component that vanishes on both sides (e.g. v_z = 0)
    worst = std::max(worst, std::fabs((fb[k] - fa[k]) - S * (ub[k] - ua[k])) / scale);
  }
  return worst;
}

// A rarefaction of family ±1 (ξ = u ± c inside): the isentrope P/ρ^γ and the Riemann
// invariant u ∓ 2c/(γ−1) are the ahead values at the tail and inside the fan.
void checkRarefaction(const Wave& w, Real gamma, const RiemannSolution& sol) {
  const Real f = w.family;
  const Real ca = soundSpeed(gamma, w.ahead);
  const Real entropyA = w.ahead.pressure() / std::pow(w.ahead.rho, gamma);
  const Real invA = w.ahead.u() - f * 2.0 * ca / (gamma - 1.0);
  const Real scaleU = std::fabs(w.ahead.u()) + 2.0 * ca / (gamma - 1.0);
  // Round-off of pow/expm1 in the closed forms, a few ulps amplified by γ: 1e-13.
  const Real tol = 1e-13;
  CHECK(std::fabs(w.head - (w.ahead.u() + f * ca)) <= tol * scaleU);
  CHECK(std::fabs(w.tail - (w.behind.u() + f * soundSpeed(gamma, w.behind))) <= tol * scaleU);
  auto check = [&](const PointState& s) {
    CHECK(std::fabs(s.u() - f * 2.0 * soundSpeed(gamma, s) / (gamma - 1.0) - invA) <= tol * scaleU);
    if (s.rho > 0)
      CHECK(std::fabs(s.pressure() / std::pow(s.rho, gamma) - entropyA) <= tol * entropyA);
    CHECK(s.v(1) == w.ahead.v(1));  // transverse velocity carried unchanged
  };
  check(w.behind);
  for (int i = 1; i < 8; ++i) {
    const Real xi = w.tail + (w.head - w.tail) * i / 8.0;
    const PointState s = sol.sample(xi);
    check(s);
    CHECK(std::fabs(s.u() + f * soundSpeed(gamma, s) - xi) <= tol * scaleU);  // ξ = u ± c
  }
}

// RH residuals of every front and the isentropic checks of every rarefaction.
void checkAllWaves(const RiemannSolution& sol, Real gamma) {
  for (const Wave& w : sol.waves()) {
    INFO(toString(w.kind) << " family " << w.family << " at " << w.head);
    // Closed-form states: residuals are round-off, ~1e-15; 1e-10 as the issue asks.
    if (isFront(w.kind)) CHECK(rhResidual(w) <= 1e-10);
    if (w.kind == WaveKind::Rarefaction) checkRarefaction(w, gamma, sol);
  }
}

// ∫ U dx over [a, b] from exact cell averages equals the initial integral plus
// t (F(left) − F(right)) for mass, momentum and total energy.
void checkConservation(const RiemannSolution& sol, const PointState& L, const PointState& R,
                       Real a, Real b, Real t, int cells) {
  const auto avg = cellAverages(sol, a, b, cells, t);
  const Real dx = (b - a) / cells;
  const Conserved uL = conserved(L), uR = conserved(R), fL = flux(L), fR = flux(R);
  for (int k = 0; k < 5; ++k) {
    Real total = 0;
    for (const CellAverage& c : avg) total += c.U[k] * dx;
    const Real expected = uL[k] * (sol.x0() - a) + uR[k] * (b - sol.x0()) + t * (fL[k] - fR[k]);
    const Real scale = std::max({std::fabs(uL[k]) * (sol.x0() - a), std::fabs(uR[k]) * (b - sol.x0()),
                                 t * std::fabs(fL[k]), t * std::fabs(fR[k]), 1e-300});
    INFO(conservedNames()[static_cast<size_t>(k)] << ": " << total << " vs " << expected);
    // Each cell's quadrature is converged to 1e-13 of its magnitude: 1e-10 overall.
    CHECK(std::fabs(total - expected) <= 1e-10 * scale);
  }
}

// |x − printed| within half a unit of the last printed digit (the table's rounding).
bool printed(Real x, Real value, Real lastDigit) { return std::fabs(x - value) <= 0.5 * lastDigit; }

struct ToroCase {
  Real rL, uL, pL, rR, uR, pR;
  Real p, u, rhoL, rhoR;   // printed exact solution
  Real dp, du, dr;         // unit of the last printed digit
  std::vector<WaveKind> waves;
};

}  // namespace

TEST_CASE("Toro's five Riemann tests to the printed digits", "[reference][gas]") {
  const auto g = toroGas();
  const MaterialSpec m = gasSpec(g, "toro-gas");
  using W = WaveKind;
  // Toro, Riemann Solvers and Numerical Methods, 3rd ed., §4.3.3: data and exact p*, u*,
  // ρ*L, ρ*R (re-derived independently by Newton on Toro's pressure function).
  const std::vector<ToroCase> cases = {
      {1, 0, 1, 0.125, 0, 0.1, 0.30313, 0.92745, 0.42632, 0.26557, 1e-5, 1e-5, 1e-5,
       {W::Rarefaction, W::Contact, W::Shock}},
      {1, -2, 0.4, 1, 2, 0.4, 0.00189, 0.0, 0.02185, 0.02185, 1e-5, 1e-5, 1e-5,
       {W::Rarefaction, W::Contact, W::Rarefaction}},
      {1, 0, 1000, 1, 0, 0.01, 460.894, 19.5975, 0.57506, 5.99924, 1e-3, 1e-4, 1e-5,
       {W::Rarefaction, W::Contact, W::Shock}},
      {1, 0, 0.01, 1, 0, 100, 46.0950, -6.19633, 5.99242, 0.57511, 1e-4, 1e-5, 1e-5,
       {W::Shock, W::Contact, W::Rarefaction}},
  };
  std::vector<RiemannSolution> sols;
  for (size_t i = 0; i < cases.size(); ++i) {
    const ToroCase& c = cases[i];
    INFO("Toro test " << i + 1);
    sols.push_back(solveRiemann(m, gs(g, c.rL, c.uL, c.pL), m, gs(g, c.rR, c.uR, c.pR)));
    const RiemannSolution& s = sols.back();
    CHECK(kinds(s.waves()) == c.waves);
    const Wave& contact = s.waves()[1];
    CHECK(printed(-s.interfaceStress(), c.p, c.dp));
    CHECK(printed(s.interfaceVelocity(), c.u, c.du));
    CHECK(printed(contact.ahead.rho, c.rhoL, c.dr));
    CHECK(printed(contact.behind.rho, c.rhoR, c.dr));
    checkAllWaves(s, g.gamma);
  }
  // Test 5 is the collision of the right star state of test 3 with the left star state
  // of test 4. Toro's printed results (1691.64, 8.68975, 14.2823, 31.0426) are those of
  // the unrounded star states; his rounded data (5.99924, 19.5975, 460.894 | 5.99242,
  // −6.19633, 46.0950) give p* = 1691.647, u* = 8.68977, off by the data's rounding.
  const PointState l5 = sols[2].waves()[1].behind, r5 = sols[3].waves()[1].ahead;
  const RiemannSolution s5 = solveRiemann(m, gs(g, l5.rho, l5.u(), l5.pressure()), m,
                                          gs(g, r5.rho, r5.u(), r5.pressure()));
  CHECK(kinds(s5.waves()) == std::vector<WaveKind>{W::Shock, W::Contact, W::Shock});
  CHECK(printed(-s5.interfaceStress(), 1691.64, 1e-2));
  CHECK(printed(s5.interfaceVelocity(), 8.68975, 1e-5));
  CHECK(printed(s5.waves()[1].ahead.rho, 14.2823, 1e-4));
  CHECK(printed(s5.waves()[1].behind.rho, 31.0426, 1e-4));
  checkAllWaves(s5, g.gamma);
}

TEST_CASE("gas Riemann solutions are mirror symmetric", "[reference][gas]") {
  const auto g = toroGas();
  const MaterialSpec m = gasSpec(g, "toro-gas");
  auto inert = materials::pbx9404LikeGas();
  inert.Qdot0 = 0;
  const MaterialSpec hx = gasSpec(materials::pbx9404LikeGas(), "explosive");
  const MaterialSpec piston = gasSpec(inert, "dense piston");
  struct Problem {
    MaterialSpec mL;
    PointState L;
    MaterialSpec mR;
    PointState R;
  };
  const std::vector<Problem> problems = {
      {m, gs(g, 1, 0, 1, 0, 0.3), m, gs(g, 0.125, 0, 0.1, 0, -0.2)},
      {m, gs(g, 1, 0.5, 1000, 0, 1.0), m, gs(g, 1, -1.5, 0.01)},
      {m, gs(g, 1, -4, 0.4), m, gs(g, 2, 3.5, 0.8)},  // generated vacuum
      // A detonation running left (CJ + Taylor wave) from a piston on the right.
      {hx, gs(inert, 1.84, 0, 1e-4, 5.543), piston, gs(inert, 18400, -1.5, 1e-4)},
  };
  for (const Problem& pr : problems) {
    const RiemannSolution a = solveRiemann(pr.mL, pr.L, pr.mR, pr.R);
    const RiemannSolution b = solveRiemann(pr.mR, mirror(pr.R), pr.mL, mirror(pr.L));
    const auto bp = a.breakpoints();
    const Real span = 1.2 * std::max(std::fabs(bp.front()), std::fabs(bp.back()));
    for (int i = 0; i <= 200; ++i) {
      const Real xi = -span + 2 * span * (i + 0.3183) / 201;  // never on a breakpoint
      const PointState p = a.sample(xi), q = mirror(b.sample(-xi));
      INFO("xi = " << xi << ": " << describe(p) << " | " << describe(q));
      REQUIRE(p.isVacuum() == q.isVacuum());
      if (p.isVacuum()) continue;
      CHECK(p.material == 1 - q.material);
      // The mirrored problem runs through the same arithmetic up to sign flips: the
      // interface function is identical, so only round-off of ±0 can differ.
      const Real tol = 1e-14;
      CHECK(std::fabs(p.rho - q.rho) <= tol * std::max(p.rho, 1.0));
      CHECK(std::fabs(p.u() - q.u()) <= tol * (1 + std::fabs(p.u())));
      CHECK(p.v(1) == q.v(1));
      CHECK(std::fabs(p.pressure() - q.pressure()) <= tol * std::max(p.pressure(), 1.0));
      CHECK(std::fabs(p.e - q.e) <= tol * std::max(p.e, 1.0));
      CHECK(p.Q == q.Q);
    }
  }
}

TEST_CASE("gas against vacuum on either side, and generated vacuum", "[reference][gas]") {
  const auto g = toroGas();
  const MaterialSpec m = gasSpec(g, "toro-gas"), vac = vacuumSpec();
  const Real gm1 = g.gamma - 1.0;
  const PointState gas = gs(g, 1.0, 0.2, 1.0, 0.0, 0.4);
  const Real c = std::sqrt(g.gamma * 1.0 / 1.0);
  const Real t = 0.1;
  // Front positions from closed forms: round-off only, 1e-14 relative.
  SECTION("vacuum on the right") {
    const RiemannSolution s = solveRiemann(m, gas, vac, PointState{});
    CHECK(kinds(s.waves()) == std::vector<WaveKind>{WaveKind::Rarefaction, WaveKind::VacuumFront});
    const Real front = 0.2 + 2 * c / gm1;
    CHECK(std::fabs(s.interfaceVelocity() - front) <= 1e-14 * front);
    CHECK(std::fabs(s.waves()[0].head - (0.2 - c)) <= 1e-14 * front);
    CHECK(s.waves()[1].ahead.rho == 0.0);  // the fan ends in ρ = 0
    CHECK(s.sample(front * (1 + 1e-9)).isVacuum());
    CHECK(s.sample(front * (1 - 1e-3)).rho > 0);
    CHECK(s.sample(front * (1 - 1e-3)).material == 0);
    checkAllWaves(s, g.gamma);
    checkConservation(s, gas, PointState{}, -0.5, 1.0, t, 50);
  }
  SECTION("vacuum on the left") {
    const RiemannSolution s = solveRiemann(vac, PointState{}, m, gas);
    CHECK(kinds(s.waves()) == std::vector<WaveKind>{WaveKind::VacuumFront, WaveKind::Rarefaction});
    const Real front = 0.2 - 2 * c / gm1;
    CHECK(std::fabs(s.interfaceVelocity() - front) <= 1e-14 * std::fabs(front));
    CHECK(s.sample(front * (1 + 1e-9)).isVacuum());
    CHECK(s.sample(front * (1 - 1e-3)).material == 1);
    checkAllWaves(s, g.gamma);
    checkConservation(s, PointState{}, gas, -1.0, 0.5, t, 50);
  }
  SECTION("generated vacuum between two fronts at u -+ 2c/(gamma-1)") {
    const PointState L = gs(g, 1, -4, 0.4), R = gs(g, 1, 4, 0.4);
    const Real c0 = std::sqrt(g.gamma * 0.4);
    const RiemannSolution s = solveRiemann(m, L, m, R);
    using W = WaveKind;
    CHECK(kinds(s.waves()) ==
          std::vector<W>{W::Rarefaction, W::VacuumFront, W::VacuumFront, W::Rarefaction});
    CHECK(std::isnan(s.interfaceVelocity()));
    CHECK(std::fabs(s.waves()[1].head - (-4 + 2 * c0 / gm1)) <= 1e-14 * 4);
    CHECK(std::fabs(s.waves()[2].head - (4 - 2 * c0 / gm1)) <= 1e-14 * 4);
    CHECK(s.sample(0.0).isVacuum());
    checkAllWaves(s, g.gamma);
    checkConservation(s, L, R, -1.0, 1.0, t, 40);
  }
  SECTION("Table I gas (gamma = 2.85) releasing to vacuum: cell averages still converge") {
    auto p = materials::pbx9404LikeGas();
    p.Qdot0 = 0;
    const PointState hot = gs(p, 1.84, 0.0, 10.0);  // 10 GPa
    const RiemannSolution s = solveRiemann(gasSpec(p, "table-I"), hot, vac, PointState{});
    checkAllWaves(s, p.gamma);
    checkConservation(s, hot, PointState{}, -10.0, 10.0, 1.0, 40);
  }
}

TEST_CASE("gasState and the gas curve reject bad input", "[reference][gas]") {
  const auto g = toroGas();
  CHECK_THROWS_AS(gs(g, 0.0, 0, 1), InputError);
  CHECK_THROWS_AS(gs(g, -1.0, 0, 1), InputError);
  CHECK_THROWS_AS(gs(g, std::nan(""), 0, 1), InputError);
  CHECK_THROWS_AS(gs(g, 1.0, 0, -1e-3), InputError);
  CHECK_THROWS_AS(gs(g, 1.0, 0, std::nan("")), InputError);
  CHECK_THROWS_WITH(gs(g, 1.0, 0, -2.5), Catch::Contains("-2.5"));
  const PointState s = gs(g, 2.0, 0.5, 3.0, 0.0, 0.25);
  CHECK(s.material == 0);
  CHECK(std::fabs((g.gamma - 1) * s.rho * s.e - 3.0) <= 4.5e-16 * 3.0);  // eq. (103), 2 ulps
  CHECK(s.sigma == -3.0 * materials::Mat3::Identity());
  CHECK(s.T == materials::ReactingIdealGas(g).temperature(2.0, s.e));
  const GasCurve curve(g, s);
  CHECK(curve.maxNormalStress() == 0.0);
  CHECK_THROWS_AS(curve.velocity(1e-9), InputError);
  CHECK_THROWS_AS(curve.fan(0.5), InputError);
  CHECK_THROWS_AS(GasCurve(g, PointState{}), InputError);
  // Zero-strength wave: P* = P_a is the ahead state itself.
  CHECK(curve.velocity(-3.0) == 0.5);
  CHECK(curve.fan(-3.0).waves.empty());
  // Monotone: u*(σ*) strictly decreases with σ* (WaveCurve.hpp).
  Real prev = std::numeric_limits<Real>::infinity();
  for (Real p : {100.0, 10.0, 3.5, 3.0, 2.5, 1.0, 0.1, 0.0}) {
    const Real u = curve.velocity(-p);
    CHECK(u < prev);
    prev = u;
  }
}

namespace {

// The Table I explosive at rest (§5.2.1): ρ = 1.84, 𝓔 = 2.938e-5, Q = 5.543 kJ/g.
materials::GasParams tableIGas() { return materials::pbx9404LikeGas(); }
constexpr Real kQ = 5.543;

PointState unburnt(const materials::GasParams& p) {
  return gs(p, 1.84, 0.0, (p.gamma - 1.0) * 1.84 * 2.938e-5, kQ);
}

}  // namespace

TEST_CASE("reacting gas: the Chapman-Jouguet detonation and its Taylor wave", "[reference][gas]") {
  const auto p = tableIGas();
  const PointState a = unburnt(p);
  const GasCurve curve(p, a);
  REQUIRE(curve.reacting());
  const Real g = p.gamma;
  const Real K = std::sqrt(2 * (g * g - 1) * kQ);
  const Real D = curve.chapmanJouguetSpeed();
  const Real c0 = std::sqrt(g * a.pressure() / a.rho);
  // D_CJ = sqrt(2(γ²−1)Q) = 8.8859 km/s for a cold gas; the exact closed form adds the
  // unburnt sound speed, D = (K + sqrt(K² + 4c₀²))/2 ≈ K + c₀²/K (here +1.7e-5 km/s).
  CHECK(printed(K, 8.8859, 1e-4));
  CHECK(std::fabs(D - 0.5 * (K + std::sqrt(K * K + 4 * c0 * c0))) <= 1e-14 * D);  // round-off
  CHECK(std::fabs(D - K - c0 * c0 / K) <= 2 * std::pow(c0 / K, 4) * K + 1e-14 * K);  // series
  const materials::ReactingIdealGas eos(p);
  const auto ref = materials::chapmanJouguet(eos, a.rho, a.e, kQ);
  const PointState& cj = curve.chapmanJouguetState();
  // materials::chapmanJouguet bisects the burnt volume to 1e-14; D is stationary there.
  CHECK(std::fabs(ref.D - D) <= 1e-10 * D);
  CHECK(std::fabs(ref.rho - cj.rho) <= 1e-10 * cj.rho);
  CHECK(std::fabs(ref.p - cj.pressure()) <= 1e-10 * cj.pressure());
  CHECK(std::fabs(ref.u - cj.u()) <= 1e-10 * cj.u());
  CHECK(cj.Q == 0.0);
  // Sonic at the CJ point: D − u_CJ = c_CJ (round-off of the closed forms).
  CHECK(std::fabs(D - cj.u() - soundSpeed(g, cj)) <= 1e-13 * D);

  // Between the top of the ignition gap and P_CJ: CJ front + Taylor rarefaction.
  const Real pCJ = cj.pressure();
  REQUIRE(curve.detonationThreshold() < pCJ);
  const Real pStar = 0.5 * (curve.detonationThreshold() + pCJ);
  const SideFan f = curve.fan(-pStar);
  REQUIRE(kinds(f.waves) == std::vector<WaveKind>{WaveKind::Rarefaction, WaveKind::CJDetonation});
  const Wave& taylor = f.waves[0];
  const Wave& det = f.waves[1];
  CHECK(det.head == D);
  CHECK(std::fabs(taylor.head - D) <= 1e-13 * D);  // Taylor head sonic at the CJ point
  CHECK(taylor.ahead.Q == 0.0);
  CHECK(f.star.Q == 0.0);
  CHECK(det.ahead.Q == kQ);
  CHECK(f.star.u() == curve.velocity(-pStar));
  CHECK(std::fabs(f.star.pressure() - pStar) <= 1e-14 * pStar);
  CHECK(rhResidual(det) <= 1e-10);  // reactive RH with Q in E: round-off (see above)
  // Energy across the front: 𝓔 + ½u² + ... jumps only through the released Q (eq. 92).
  CHECK(std::fabs(det.behind.e - det.ahead.e - kQ -
                  0.5 * (det.behind.pressure() + a.pressure()) * (1 / a.rho - 1 / det.behind.rho)) <=
        1e-13 * det.behind.e);
  for (const PointState& s : {taylor.ahead, taylor.behind}) CHECK(s.material == a.material);
  // The segments tile [u*, ∞) in increasing ξ, the last the ahead state.
  for (size_t k = 1; k < f.segments.size(); ++k) CHECK(f.segments[k].xiLo == f.segments[k - 1].xiHi);
  CHECK(f.segments.front().xiLo == f.star.u());
  CHECK(std::isinf(f.segments.back().xiHi));
  CHECK(f.segments.back().value.Q == kQ);
}

TEST_CASE("reacting gas: overdriven, inert, gap and monotonicity", "[reference][gas]") {
  const auto p = tableIGas();
  const PointState a = unburnt(p);
  const GasCurve curve(p, a);
  const Real D = curve.chapmanJouguetSpeed();
  const Real pCJ = curve.chapmanJouguetState().pressure();
  const Real pIgn = curve.ignitionPressure(), pDet = curve.detonationThreshold();
  const Real uIgn = curve.ignitionVelocity();
  REQUIRE(pIgn > a.pressure());
  REQUIRE(pDet > pIgn);

  SECTION("overdriven above P_CJ on the strong branch") {
    const Real pStar = 1.5 * pCJ;
    const SideFan f = curve.fan(-pStar);
    REQUIRE(kinds(f.waves) == std::vector<WaveKind>{WaveKind::OverdrivenDetonation});
    const Wave& w = f.waves[0];
    CHECK(w.head > D);
    CHECK(w.head - f.star.u() < soundSpeed(p.gamma, f.star));  // subsonic behind: strong branch
    CHECK(rhResidual(w) <= 1e-10);
    CHECK(f.star.Q == 0.0);
    CHECK(f.star.u() == curve.velocity(-pStar));
    const ReactiveHugoniot h(p.gamma, a.rho, 0.0, a.pressure(), kQ);
    // The inverse of the strong branch: a quadratic's root, round-off only.
    CHECK(std::fabs(h.strongBranchPressure(f.star.u()) - pStar) <= 1e-13 * pStar);
    CHECK(std::fabs(h.strongBranch(pCJ).D - D) <= 1e-13 * D);  // the branch starts at CJ
    // Inert when Qdot0 = 0: the same P* is a plain shock and keeps Q.
    auto inert = p;
    inert.Qdot0 = 0;
    const GasCurve ic(inert, a);
    CHECK_FALSE(ic.reacting());
    const SideFan fi = ic.fan(-pStar);
    REQUIRE(kinds(fi.waves) == std::vector<WaveKind>{WaveKind::Shock});
    CHECK(fi.star.Q == kQ);
    CHECK(rhResidual(fi.waves[0]) <= 1e-10);
    CHECK(fi.star.u() > f.star.u());  // the burning gas is stiffer: less velocity per pressure
  }
  SECTION("inert shock below the ignition threshold, T_R reached at P_ign") {
    const SideFan f = curve.fan(-0.5 * pIgn);
    REQUIRE(kinds(f.waves) == std::vector<WaveKind>{WaveKind::Shock});
    CHECK(f.star.Q == kQ);
    CHECK(f.star.T < p.TR);
    CHECK(rhResidual(f.waves[0]) <= 1e-10);
    auto inert = p;
    inert.Qdot0 = 0;
    const SideFan fi = GasCurve(inert, a).fan(-pIgn);
    CHECK(std::fabs(fi.star.T - p.TR) <= 1e-12 * p.TR);  // closed-form threshold, round-off
    CHECK(std::fabs(fi.star.u() - uIgn) <= 1e-14 * uIgn);
    // Rarefactions are inert too.
    const SideFan fr = curve.fan(-0.5 * a.pressure());
    REQUIRE(kinds(fr.waves) == std::vector<WaveKind>{WaveKind::Rarefaction});
    CHECK(fr.star.Q == kQ);
  }
  SECTION("the ignition gap: u* held at u_ign, fan() names the gap") {
    const Real pMid = 0.5 * (pIgn + pDet);
    CHECK(curve.velocity(-pMid) == uIgn);
    CHECK(curve.velocity(-pIgn) == uIgn);
    // Continuous at the top of the gap (the Taylor-wave inverse, round-off).
    CHECK(std::fabs(curve.velocity(-pDet) - uIgn) <= 1e-13 * uIgn);
    CHECK_THROWS_AS(curve.fan(-pMid), InputError);
    CHECK_THROWS_WITH(curve.fan(-pMid), Catch::Contains("ignition gap"));
    // A driver whose curve crosses the gap: solveRiemann reports it.
    auto inert = p;
    inert.Qdot0 = 0;
    const Real push = GasCurve(inert, gs(inert, 1.84, 0, a.pressure())).velocity(-pMid);
    const PointState driver = gs(inert, 1.84, uIgn + push, a.pressure());
    CHECK_THROWS_WITH(solveRiemann(gasSpec(inert, "driver"), driver, gasSpec(p, "explosive"), a),
                      Catch::Contains("ignition gap"));
  }
  SECTION("u*(sigma*) is monotone across every branch") {
    // P* grows with i, so σ* decreases and u* must grow (strictly outside the gap).
    Real prev = -std::numeric_limits<Real>::infinity();
    const Real top = 3 * pCJ;
    for (int i = 0; i <= 400; ++i) {
      const Real pStar = top * std::pow(i / 400.0, 3);
      const Real u = curve.velocity(-pStar);
      INFO("P* = " << pStar);
      const bool flat = pStar >= pIgn && pStar <= pDet;
      if (flat)
        CHECK(u >= prev);
      else
        CHECK(u > prev);
      prev = u;
    }
  }
  SECTION("an unburnt ahead state above T_R is rejected") {
    auto hot = p;
    hot.TR = 0.1;  // below the ahead temperature (0.16 K)
    CHECK_THROWS_AS(GasCurve(hot, a), InputError);
  }
}

TEST_CASE("reacting gas driven by a dense piston gas through solveRiemann", "[reference][gas]") {
  const auto p = tableIGas();
  auto pistonGas = p;
  pistonGas.Qdot0 = 0;
  const MaterialSpec piston = gasSpec(pistonGas, "dense piston"), hx = gasSpec(p, "explosive");
  const PointState a = unburnt(p);
  using W = WaveKind;
  struct Case {
    Real up;
    std::vector<W> waves;
  };
  for (const Case& c : {Case{0.5, {W::Shock, W::Contact, W::Shock}},
                        Case{1.5, {W::Shock, W::Contact, W::Rarefaction, W::CJDetonation}},
                        Case{4.0, {W::Shock, W::Contact, W::OverdrivenDetonation}}}) {
    INFO("piston at " << c.up << " km/s");
    // 10⁴ times denser than the explosive: nearly rigid (u* within 0.1 km/s of u_p).
    const PointState L = gs(pistonGas, 18400.0, c.up, a.pressure());
    const RiemannSolution s = solveRiemann(piston, L, hx, a);
    INFO(s.describeWaves());
    CHECK(kinds(s.waves()) == c.waves);
    CHECK(std::fabs(s.interfaceVelocity() - c.up) < 0.1);
    checkAllWaves(s, p.gamma);
    const Wave& lead = s.waves().back();
    if (lead.kind == W::CJDetonation) {
      CHECK(lead.head == GasCurve(p, a).chapmanJouguetSpeed());
      CHECK(s.interfaceVelocity() < GasCurve(p, a).chapmanJouguetState().u());
    }
    // Mass, momentum and total energy (with Q) balance over [−1, 12] mm at 1 µs.
    checkConservation(s, L, a, -1.0, 12.0, 1.0, 52);
  }
}

TEST_CASE("cell averages of a rarefaction converge to point values", "[reference][gas]") {
  const auto g = toroGas();
  const MaterialSpec m = gasSpec(g, "toro-gas");
  const PointState L = gs(g, 1, 0, 1), R = gs(g, 0.125, 0, 0.1);
  const RiemannSolution s = solveRiemann(m, L, m, R, 0.5);
  const Real t = 0.2;
  const Real x = 0.5 + t * 0.5 * (s.waves()[0].head + s.waves()[0].tail);  // mid-fan
  const PointState exact = s.at(x, t);
  const Conserved ue = conserved(exact);
  std::vector<Real> err;
  for (Real h : {0.04, 0.02, 0.01, 0.005}) {
    const CellAverage c = cellAverage(s, x - 0.5 * h, x + 0.5 * h, t);
    Real e = 0;
    for (int k : {0, 1, 4}) e = std::max(e, std::fabs(c.U[k] - ue[k]) / std::fabs(ue[k]));
    err.push_back(e);
  }
  for (size_t k = 1; k < err.size(); ++k) {
    INFO("errors " << err[k - 1] << " -> " << err[k]);
    // Midpoint error h²/24 U'' + O(h⁴): the ratio tends to 4; the h⁴ term moves it by
    // (h/L)² with the fan width L ≈ 0.3 here, i.e. by < 2% at h = 0.04.
    CHECK(err[k - 1] / err[k] > 3.9);
    CHECK(err[k - 1] / err[k] < 4.1);
  }
  checkConservation(s, L, R, 0.0, 1.0, t, 100);
}
