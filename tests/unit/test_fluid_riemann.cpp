// The face Riemann solvers of the fluid phase (src/fluid/riemann/): the exact
// polytropic solver against the reference oracle (reference::solveRiemann), the
// Colella–Glaz two-shock solver against an independent two-shock root and the exact
// solution, and properties every solver must have: consistency F(q, q) = F(q), mirror
// symmetry, exact contacts, bounded iterations in strong cases, and bad-state errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "GasCurve.hpp"
#include "PointState.hpp"
#include "Riemann.hpp"
#include "core/Error.hpp"
#include "fluid/riemann/ColellaGlaz.hpp"
#include "fluid/riemann/ExactIdealGas.hpp"
#include "fluid/riemann/HLLC.hpp"
#include "fluid/riemann/RiemannSolvers.hpp"
#include "fluid/riemann/Rusanov.hpp"
#include "materials/IdealGas.hpp"

using namespace cesf;
using namespace cesf::fluid;
namespace ref = cesf::reference;

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
constexpr Real kInf = std::numeric_limits<Real>::infinity();
/// Every registered solver: the shared tests below run on each, so that a new solver is
/// tested by registering it (its entry's flags excuse what it need not do).
const std::deque<RiemannSolverEntry>& all() { return riemannSolvers().entries(); }

/// A polytropic-gas face state: ρ𝓔 = P/(γ−1) (eq. 103), ρc² = γP.
FaceState gas(Real gamma, Real rho, Real u, Real p, Real ut1 = 0, Real ut2 = 0, Real Q = 0) {
  FaceState s;
  s.rho = rho;
  s.un = u;
  s.ut1 = ut1;
  s.ut2 = ut2;
  s.p = p;
  s.rhoe = p / (gamma - 1);
  s.Q = Q;
  s.ks = gamma * p;
  return s;
}

/// A stiffened-gas face state, P = (γ−1)ρ𝓔 − γπ: ρ𝓔 = (P + γπ)/(γ−1), ρc² = γ(P + π).
FaceState stiffened(Real gamma, Real pinf, Real rho, Real u, Real p, Real ut1 = 0, Real ut2 = 0, Real Q = 0) {
  FaceState s = gas(gamma, rho, u, p, ut1, ut2, Q);
  s.rhoe = (p + gamma * pinf) / (gamma - 1);
  s.ks = gamma * (p + pinf);
  return s;
}

/// x → −x: only the normal velocity changes sign.
FaceState mirrored(FaceState s) {
  s.un = -s.un;
  return s;
}

materials::GasParams gasParams(Real gamma) {
  materials::GasParams p;
  p.gamma = gamma;
  p.Qdot0 = 0.0;  // inert: Q is a passive scalar
  return p;
}

ref::MaterialSpec gasSpec(Real gamma) {
  ref::MaterialSpec m;
  m.kind = ref::MaterialSpec::Kind::Gas;
  m.name = "gas";
  m.gas = gasParams(gamma);
  return m;
}

ref::RiemannSolution exactSolution(Real gL, const FaceState& L, Real gR, const FaceState& R) {
  return ref::solveRiemann(gasSpec(gL), ref::gasState(gasParams(gL), L.rho, ref::Vec3(L.un, L.ut1, L.ut2), L.p, L.Q),
                           gasSpec(gR), ref::gasState(gasParams(gR), R.rho, ref::Vec3(R.un, R.ut1, R.ut2), R.p, R.Q));
}

/// The reference Godunov flux: the oracle's state at ξ = 0 and its flux (eq. 91).
std::array<Real, kNumCons> referenceFlux(const ref::RiemannSolution& s) {
  const ref::Conserved c = ref::flux(s.sample(0.0));
  return {c[0], c[1], c[2], c[3], c[4], c[5]};
}

/// Dimensionally consistent flux scales of a problem: with ρ₀ = max ρ and w = the
/// largest speed (c, |u|, |v_t|): ρ₀w for mass, ρ₀w² for momenta, ρ₀w(w² + Q) for energy
/// and ρQ.
std::array<Real, kNumCons> fluxScale(const FaceState& L, const FaceState& R) {
  const Real rho = std::max(L.rho, R.rho);
  Real w = 0, q = 0;
  for (const FaceState* s : {&L, &R}) {
    w = std::max({w, std::sqrt(s->ks / s->rho), std::abs(s->un), std::abs(s->ut1), std::abs(s->ut2)});
    q = std::max(q, std::abs(s->Q));
  }
  return {rho * w, rho * w * w, rho * w * w, rho * w * w, rho * w * (w * w + q), rho * w * (w * w + q)};
}

/// max over components of |a − b| / scale.
Real fluxError(const Real* a, const Real* b, const std::array<Real, kNumCons>& scale) {
  Real e = 0;
  for (int k = 0; k < kNumCons; ++k) e = std::max(e, std::abs(a[k] - b[k]) / scale[k]);
  return e;
}

/// u*(P) of the two-shock curves with the exact ideal-gas Hugoniot, mass flux
/// W² = ρ(½(γ+1)P + ½(γ−1)P_K) (Toro eq. 4.20); sg = −1 left, +1 right.
Real twoShockVelocity(const FaceState& s, Real gamma, Real p, Real sg) {
  return s.un + sg * (p - s.p) / std::sqrt(s.rho * (0.5 * (gamma + 1) * p + 0.5 * (gamma - 1) * s.p));
}

/// The root P* of the two-shock approximation, found independently of the solver by
/// bisection (geometric, then arithmetic) to 10⁻¹⁵; 0 when the two curves do not meet.
Real twoShockRoot(const FaceState& L, Real gL, const FaceState& R, Real gR) {
  auto g = [&](Real p) { return twoShockVelocity(R, gR, p, 1) - twoShockVelocity(L, gL, p, -1); };
  Real lo = 1e-300, hi = 1e12;
  if (g(lo) >= 0) return 0;
  for (int i = 0; i < 5000 && hi - lo > 1e-15 * hi; ++i) {
    const Real m = hi > 10 * lo ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
    (g(m) > 0 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

struct Problem {
  Real gL;
  FaceState L;
  Real gR;
  FaceState R;
};

/// Toro's five tests (Riemann Solvers, 3rd ed., Table 4.1), γ = 1.4; with `passive`,
/// transverse velocities and Q that differ between the sides.
std::vector<Problem> toroTests(bool passive) {
  const Real t[5][6] = {{1, 0, 1, 0.125, 0, 0.1},
                        {1, -2, 0.4, 1, 2, 0.4},
                        {1, 0, 1000, 1, 0, 0.01},
                        {1, 0, 0.01, 1, 0, 100},
                        {5.99924, 19.5975, 460.894, 5.99242, -6.19633, 46.0950}};
  const Real a = passive ? 1 : 0;
  std::vector<Problem> v;
  for (const auto& c : t)
    v.push_back({1.4, gas(1.4, c[0], c[1], c[2], 0.7 * a, -0.3 * a, 2.0 * a), 1.4,
                 gas(1.4, c[3], c[4], c[5], -1.1 * a, 0.4 * a, 0.5 * a)});
  return v;
}

}  // namespace

TEST_CASE("Exact polytropic solver reproduces the reference oracle's Godunov flux", "[fluid][riemann]") {
  std::vector<Problem> cases = toroTests(false);
  for (const Problem& p : toroTests(true)) cases.push_back(p);
  // Two gases (γ_L ≠ γ_R; 2.85 is the paper's explosive), a cold-side shock and
  // colliding flows, with transverse velocities and Q.
  cases.push_back({1.4, gas(1.4, 1.0, 0.5, 2.0, 0.3, 0.1, 1.0), 2.85, gas(2.85, 1.84, -0.2, 1.0, -0.5, 0.2, 5.5)});
  cases.push_back({2.85, gas(2.85, 1.84, 2.0, 1e-4, 0.0, 0.0, 5.5), 1.4, gas(1.4, 0.1, -1.0, 0.5, 1.0, -1.0, 0.0)});
  cases.push_back({1.4, gas(1.4, 2.0, 3.0, 1.0, 0.2, 0.0, 0.1), 5.0 / 3, gas(5.0 / 3, 0.5, -3.0, 4.0, 0.0, 0.7, 0.0)});
  // A transonic left rarefaction (the face inside the fan) and a generated vacuum.
  cases.push_back({1.4, gas(1.4, 1.0, 0.2, 1.0, 0.1, 0.2, 0.3), 1.4, gas(1.4, 0.1, 0.2, 0.05, 0.0, 0.0, 0.0)});
  cases.push_back({1.4, gas(1.4, 1.0, -6.0, 0.4, 0.5, 0.0, 1.0), 1.4, gas(1.4, 1.0, 6.0, 0.4, -0.5, 0.0, 1.0)});
  for (size_t i = 0; i < cases.size(); ++i) {
    const Problem& c = cases[i];
    INFO("case " << i << ": left {" << describeFaceState(c.L) << "} right {" << describeFaceState(c.R) << "}");
    const ref::RiemannSolution sol = exactSolution(c.gL, c.L, c.gR, c.R);
    const std::array<Real, kNumCons> Fr = referenceFlux(sol);
    const FaceFlux F = exactIdealGasFlux(c.L, c.R);
    const RiemannStar st = exactIdealGasStar(c.L, c.R);
    // The oracle's roots are Brent-refined to 1e-15 and checked to 1e-12; ours are Newton
    // to round-off. Flux differences beyond 1e-10 would be a wrong wave or state.
    CHECK(fluxError(F.f, Fr.data(), fluxScale(c.L, c.R)) <= 1e-10);
    const Real pRef = -sol.interfaceStress();
    if (std::isnan(sol.interfaceVelocity())) {  // vacuum gap between the fronts
      CHECK(st.vacuum);
      CHECK(F.p == 0);
    } else {
      CHECK(!st.vacuum);
      CHECK(std::abs(F.p - pRef) <= 1e-10 * pRef);  // same reason as the flux
      const Real cmax = std::sqrt(std::max(c.L.ks / c.L.rho, c.R.ks / c.R.rho));
      CHECK(std::abs(F.un - sol.interfaceVelocity()) <= 1e-10 * cmax);
      CHECK(st.iterations <= 8);  // Newton from Toro's adaptive guess: quadratic
    }
  }
}

TEST_CASE("Colella-Glaz converges to the two-shock approximation of Toro's tests", "[fluid][riemann]") {
  const std::vector<Problem> cases = toroTests(true);
  for (size_t i = 0; i < cases.size(); ++i) {
    const Problem& c = cases[i];
    INFO("Toro test " << i + 1);
    const RiemannStar cg = colellaGlazStar(c.L, c.R);
    const RiemannStar ex = exactIdealGasStar(c.L, c.R);
    const Real pTS = twoShockRoot(c.L, c.gL, c.R, c.gR);
    CHECK(cg.converged);
    CHECK(cg.iterations <= kColellaGlazMaxIterations);
    if (pTS == 0) {
      // Test 2: the two-shock curves cannot reach u = ∓2 (their escape speed is
      // c·sqrt(2/(γ(γ−1))) ≈ 1.69c against the isentrope's 2c/(γ−1) = 5c): cavitation,
      // P* at the floor, finite and positive.
      CHECK(i == 1);
      CHECK(cg.vacuum);
      CHECK(cg.p > 0);
      CHECK(cg.p <= pressureFloor(c.L, c.R));
      const FaceFlux F = colellaGlazFlux(c.L, c.R);
      for (Real f : F.f) CHECK(std::isfinite(f));
      continue;
    }
    // CG = two-shock root to its iteration tolerance (estimated error 1e-8 P*; ×10 for
    // the asymptotic error estimate).
    CHECK(std::abs(cg.p - pTS) <= 1e-7 * pTS);
    const Real uTS = 0.5 * (twoShockVelocity(c.L, c.gL, pTS, -1) + twoShockVelocity(c.R, c.gR, pTS, 1));
    const Real cmax = std::sqrt(std::max(c.L.ks / c.L.rho, c.R.ks / c.R.rho));
    CHECK(std::abs(cg.u - uTS) <= 1e-7 * (std::abs(uTS) + cmax));  // same reason
    // So CG's error against the exact solution is the two-shock error (plus that
    // tolerance): measured 4.1e-4 (test 1), 1.4e-3 (tests 3, 4) relative in P*, and none
    // for the shock-shock test 5.
    CHECK(std::abs(std::abs(cg.p - ex.p) - std::abs(pTS - ex.p)) <= 1e-7 * pTS);
  }
}

TEST_CASE("Colella-Glaz weak-wave error is third order in the strength (second relative to the jump)",
          "[fluid][riemann]") {
  // Two rarefactions of strength ∝ ε (separating flows, density and pressure jumps;
  // unequal pressures, since for equal ones the leading u* errors of the two sides
  // cancel). The Hugoniot osculates the isentrope to second order, so u*(P) is off by
  // O(ε³) and so is P*; relative to the jump |P − P*| = O(ε) the error is O(ε²).
  const Real eps[] = {0.2, 0.1, 0.05};
  Real eP[3], eJ[3], eU[3];
  for (int k = 0; k < 3; ++k) {
    const FaceState L = gas(1.4, 1.0, 0.0, 1.0), R = gas(1.4, 0.8, 1.18 * eps[k], 1.0 - 0.5 * eps[k]);
    const RiemannStar cg = colellaGlazStar(L, R), ex = exactIdealGasStar(L, R);
    eP[k] = std::abs(cg.p - ex.p);
    eJ[k] = eP[k] / std::abs(L.p - ex.p);
    eU[k] = std::abs(cg.u - ex.u);
  }
  // Observed orders at the two finest pairs; O(ε) corrections to the asymptotic order
  // and an iteration error (< 1e-8 P*, below 1% of eP) allow ±0.3.
  for (int k = 0; k < 2; ++k) {
    INFO("eps " << eps[k] << " -> " << eps[k + 1]);
    CHECK(std::abs(std::log2(eP[k] / eP[k + 1]) - 3) <= 0.3);
    CHECK(std::abs(std::log2(eJ[k] / eJ[k + 1]) - 2) <= 0.3);
    CHECK(std::abs(std::log2(eU[k] / eU[k + 1]) - 3) <= 0.3);
  }
  // The finest error must dominate the iteration tolerance for the orders to mean anything.
  CHECK(eP[2] >= 10 * kColellaGlazTolerance);
}

TEST_CASE("Colella-Glaz is exact for shock-shock problems to the iteration tolerance", "[fluid][riemann]") {
  std::vector<Problem> cases = {
      toroTests(true)[4],  // Toro 5: all waves move right, the face sees the left state
      {1.4, gas(1.4, 1.0, 1.0, 1.0, 0.2, 0.1, 0.5), 1.4, gas(1.4, 1.0, -1.0, 1.0, -0.3, 0.0, 1.5)},
      {1.4, gas(1.4, 1.0, 2.0, 1.0, 0.2, 0.1, 0.5), 1.4, gas(1.4, 0.5, -1.0, 0.5, -0.3, 0.0, 1.5)},
      {1.4, gas(1.4, 0.3, 0.5, 0.2, 0.0, 0.4, 0.0), 1.4, gas(1.4, 2.0, -4.0, 3.0, 1.0, 0.0, 2.0)},
      {2.85, gas(2.85, 1.84, 1.5, 0.2, 0.0, 0.0, 5.5), 2.85, gas(2.85, 1.2, -3.0, 1.0, 0.1, 0.0, 0.0)},
      {2.85, gas(2.85, 1.84, 0.1, 1e-3, 0.0, 0.0, 5.5), 2.85, gas(2.85, 1.84, -2.0, 1e-3, 0.0, 0.0, 5.5)}};
  for (size_t i = 0; i < cases.size(); ++i) {
    const Problem& c = cases[i];
    INFO("case " << i);
    const ref::RiemannSolution sol = exactSolution(c.gL, c.L, c.gR, c.R);
    const Real pRef = -sol.interfaceStress();
    REQUIRE(pRef > c.L.p);  // both waves are shocks
    REQUIRE(pRef > c.R.p);
    const FaceFlux F = colellaGlazFlux(c.L, c.R);
    // Iteration tolerance 1e-8 (×10 for the error estimate); the star states follow from
    // the exact Hugoniot (eq. 143) without further approximation.
    CHECK(std::abs(F.p - pRef) <= 1e-7 * pRef);
    CHECK(std::abs(F.un - sol.interfaceVelocity()) <= 1e-7 * std::sqrt(pRef / std::min(c.L.rho, c.R.rho)));
    CHECK(fluxError(F.f, referenceFlux(sol).data(), fluxScale(c.L, c.R)) <= 1e-7);
  }
}

TEST_CASE("Colella-Glaz on a stiffened gas: exact for shocks, third order for weak rarefactions",
          "[fluid][riemann]") {
  // A stiffened gas is the ideal gas in P + π (same γ, same u, ρ; ρE + P unchanged), so the
  // oracle's solution of the shifted problem is exact, with the normal-momentum flux less π.
  // CG's own closure (γ_e linear in P) would fail here: Γ = ρc²/P ≈ 7 > 2γ_e ≈ 3.9.
  const Real g = 4.4, pinf = 0.6;  // water-like, the StiffenedGas defaults
  auto shifted = [&](FaceState s) { return gas(g, s.rho, s.un, s.p + pinf, s.ut1, s.ut2, s.Q); };
  const Problem shocks[] = {
      {g, stiffened(g, pinf, 1.0, 0.2, 1.0, 0.3, 0.0, 1.0), g, stiffened(g, pinf, 0.9, -0.2, 0.8, 0.0, 0.5, 0.0)},
      {g, stiffened(g, pinf, 1.0, 2.0, 1.0), g, stiffened(g, pinf, 1.0, -2.0, 1.0)},
      {g, stiffened(g, pinf, 1.2, 1.0, 5.0, 0.1, 0.1, 0.0), g, stiffened(g, pinf, 0.8, -3.0, 0.01)}};
  for (const Problem& c : shocks) {
    const ref::RiemannSolution sol = exactSolution(g, shifted(c.L), g, shifted(c.R));
    const Real pRef = -sol.interfaceStress() - pinf;
    REQUIRE(pRef > std::max(c.L.p, c.R.p));  // both waves are shocks
    std::array<Real, kNumCons> Fr = referenceFlux(sol);
    Fr[UMX] -= pinf;
    const FaceFlux F = colellaGlazFlux(c.L, c.R);
    // Iteration tolerance 1e-8 (×10 for the error estimate), as for the ideal gas.
    CHECK(std::abs(F.p - pRef) <= 1e-7 * (pRef + pinf));
    CHECK(std::abs(F.un - sol.interfaceVelocity()) <= 1e-7 * std::sqrt(c.L.ks / c.L.rho));
    CHECK(fluxError(F.f, Fr.data(), fluxScale(c.L, c.R)) <= 1e-7);
  }
  // Separating flows, strength ∝ ε: third order as for the ideal gas.
  const Real eps[] = {0.2, 0.1, 0.05};
  Real e[3];
  for (int k = 0; k < 3; ++k) {
    const FaceState L = stiffened(g, pinf, 1.0, 0.0, 1.0), R = stiffened(g, pinf, 0.9, eps[k], 1.0 - 0.5 * eps[k]);
    const RiemannStar cg = colellaGlazStar(L, R);
    e[k] = std::abs(cg.p - (-exactSolution(g, shifted(L), g, shifted(R)).interfaceStress() - pinf));
  }
  for (int k = 0; k < 2; ++k) CHECK(std::abs(std::log2(e[k] / e[k + 1]) - 3) <= 0.3);  // O(ε) corrections
  CHECK(e[2] >= 10 * kColellaGlazTolerance);  // the error dominates the iteration tolerance
}

TEST_CASE("Colella-Glaz and HLLC admit a stiffened gas in tension, P* reaches down to -P_inf",
          "[fluid][riemann]") {
  // As above, the oracle solves the problem shifted by π, which is defined for P > −π.
  const Real g = 4.4, pinf = 0.6;
  auto shifted = [&](FaceState s) { return gas(g, s.rho, s.un, s.p + pinf, s.ut1, s.ut2, s.Q); };
  auto exactP = [&](const FaceState& L, const FaceState& R) {
    return -exactSolution(g, shifted(L), g, shifted(R)).interfaceStress() - pinf;
  };
  // Step 1. Shocks between states in tension: exact to the iteration tolerance (1e-8, ×10
  // for the error estimate, relative to P* + π).
  const Problem shocks[] = {{g, stiffened(g, pinf, 1.0, 0.05, -0.3), g, stiffened(g, pinf, 1.0, -0.05, -0.4)},
                            {g, stiffened(g, pinf, 1.1, 0.5, -0.5, 0.2), g, stiffened(g, pinf, 0.9, -0.1, 0.3)}};
  for (const Problem& c : shocks) {
    const ref::RiemannSolution sol = exactSolution(g, shifted(c.L), g, shifted(c.R));
    const Real pRef = -sol.interfaceStress() - pinf;
    REQUIRE(pRef > std::max(c.L.p, c.R.p));
    std::array<Real, kNumCons> Fr = referenceFlux(sol);
    Fr[UMX] -= pinf;
    const FaceFlux F = colellaGlazFlux(c.L, c.R);
    CHECK(std::abs(F.p - pRef) <= 1e-7 * (pRef + pinf));
    CHECK(fluxError(F.f, Fr.data(), fluxScale(c.L, c.R)) <= 1e-7);
  }
  // Step 2. Separating flows from P = 0.1 whose star pressure is negative: the two-shock
  // error is third order in the strength ε (u = ±ε, P* from 0.1 down to about −0.2),
  // as in the compressive range.
  const Real eps[] = {0.2, 0.1, 0.05};
  Real e[3];
  for (int k = 0; k < 3; ++k) {
    const FaceState L = stiffened(g, pinf, 1.0, -eps[k], 0.1), R = stiffened(g, pinf, 1.0, eps[k], 0.1);
    const RiemannStar cg = colellaGlazStar(L, R);
    const Real pRef = exactP(L, R);
    if (k == 0) CHECK(pRef < -0.15);  // in tension
    CHECK(cg.converged);
    CHECK(cg.p < 0.1);
    e[k] = std::abs(cg.p - pRef);
  }
  for (int k = 0; k < 2; ++k) CHECK(std::abs(std::log2(e[k] / e[k + 1]) - 3) <= 0.3);
  // Step 3. Cavitation: flows that separate faster than the sum of the two rarefactions'
  // escape speeds 2c/(γ−1) leave P* at the floor just above −P∞, flagged as vacuum, and
  // every flux finite. The exact polytropic solver refuses the states (P < 0).
  const FaceState L = stiffened(g, pinf, 1.0, -3.0, -0.2), R = stiffened(g, pinf, 1.0, 3.0, -0.2);
  const RiemannStar cav = colellaGlazStar(L, R);
  CHECK(cav.vacuum);
  CHECK(cav.p > -pinf);
  CHECK(cav.p < -pinf + 1e-9);  // the floor, 1e-12 of the pressure scale above −π
  for (const char* name : {"colella-glaz", "hllc"}) {
    const FaceFlux F = solveFace(riemannSolver(name), L, R);
    for (Real f : F.f) CHECK(std::isfinite(f));
    CHECK(F.f[URHO] == Approx(0).margin(1e-12));  // symmetric: no mass crosses the face
  }
  CHECK_THROWS_WITH(solveFace(riemannSolver("exact"), L, R), Catch::Contains("P >= 0"));
  // Step 4. HLLC is consistent for a state in tension.
  const FaceState t = stiffened(g, pinf, 1.0, 0.3, -0.4, 0.1, -0.2, 0.5);
  const FaceFlux Fh = hllcFlux(t, t), Fp = physicalFlux(t);
  for (int k = 0; k < kNumCons; ++k) CHECK(Fh.f[k] == Approx(Fp.f[k]).epsilon(1e-14).margin(1e-15));
}

TEST_CASE("Every solver is consistent: F(q, q) is the physical flux", "[fluid][riemann]") {
  const FaceState states[] = {gas(1.4, 1.0, 0.0, 1.0),
                              gas(1.4, 1.3, 0.4, 2.0, 0.5, -0.7, 1.5),
                              gas(1.4, 0.2, -0.9, 0.3, -2.0, 0.1, 0.2),
                              gas(2.85, 1.84, 12.0, 3.0, 1.0, 1.0, 5.5),   // supersonic right
                              gas(2.85, 1.84, -12.0, 3.0, 1.0, 1.0, 5.5),  // supersonic left
                              gas(5.0 / 3, 1e-3, 0.01, 1e-6, 0.0, 0.0, 0.0),
                              stiffened(4.4, 0.6, 1.0, -0.3, 1e-3, 0.2, 0.0, 0.0)};
  for (const RiemannSolverEntry& s : all())
    for (const FaceState& q : states) {
      INFO(s.name << ": {" << describeFaceState(q) << "}");
      const FaceFlux F = solveFace(s, q, q), Fq = physicalFlux(q);
      // Round-off: P*, u*, ρ* are reproduced to a few ulps by O(10) operations each.
      CHECK(fluxError(F.f, Fq.f, fluxScale(q, q)) <= 1e-14);
      CHECK(std::abs(F.p - q.p) <= 1e-14 * q.p);
      CHECK(std::abs(F.un - q.un) <= 1e-14 * (std::abs(q.un) + std::sqrt(q.ks / q.rho)));
    }
}

TEST_CASE("Every solver is mirror symmetric", "[fluid][riemann]") {
  std::vector<Problem> cases = toroTests(true);
  cases.push_back({1.4, gas(1.4, 1.0, 0.2, 1.0, 0.1, 0.2, 0.3), 1.4, gas(1.4, 0.1, 0.2, 0.05, 0.0, 0.0, 0.0)});
  cases.push_back({1.4, gas(1.4, 2.0, 3.0, 1.0, 0.2, 0.0, 0.1), 5.0 / 3, gas(5.0 / 3, 0.5, -3.0, 4.0, 0.0, 0.7, 0.0)});
  cases.push_back({4.4, stiffened(4.4, 0.6, 1.0, 0.5, 2.0, 0.1), 1.4, gas(1.4, 0.01, -0.1, 0.1, 0.0, 0.3, 1.0)});
  for (const RiemannSolverEntry& s : all())
    for (size_t i = 0; i < cases.size(); ++i) {
      const Problem& c = cases[i];
      INFO(s.name << " case " << i);
      const FaceFlux F = solveFace(s, c.L, c.R);
      const FaceFlux M = solveFace(s, mirrored(c.R), mirrored(c.L));
      // x → −x flips the normal velocity and every flux but the normal momentum's.
      const Real Fm[kNumCons] = {-M.f[URHO], M.f[UMX], -M.f[UMY], -M.f[UMZ], -M.f[UENER], -M.f[URHOQ]};
      // Round-off: the formulas are written symmetric in L, R, but not every sum is
      // evaluated in mirrored order.
      CHECK(fluxError(F.f, Fm, fluxScale(c.L, c.R)) <= 1e-14);
      CHECK(std::abs(F.p - M.p) <= 1e-14 * std::max(std::abs(F.p), c.L.p + c.R.p));
      CHECK(std::abs(F.un + M.un) <= 1e-14 * fluxScale(c.L, c.R)[URHO] / std::min(c.L.rho, c.R.rho));
    }
}

TEST_CASE("Every solver resolves an isolated contact exactly", "[fluid][riemann]") {
  for (Real u : {0.7, -0.4, 0.0})
    for (const RiemannSolverEntry& s : all()) {
      INFO(s.name << " u = " << u);
      // Equal P and u; different ρ, γ, transverse velocities and Q.
      const FaceState L = gas(1.4, 1.0, u, 2.0, 0.3, -0.1, 1.0);
      const FaceState R = gas(2.85, 0.125, u, 2.0, -0.5, 0.8, 5.5);
      const FaceFlux F = solveFace(s, L, R);
      const FaceFlux Fup = physicalFlux(u >= 0 ? L : R);
      // Round-off only: P* = P and u* = u to a few ulps. A diffusive solver (keepsContact
      // false, e.g. Rusanov) is excused from the upwind flux, not from P* and u*.
      if (s.keepsContact) CHECK(fluxError(F.f, Fup.f, fluxScale(L, R)) <= 1e-14);
      CHECK(std::abs(F.p - 2.0) <= 1e-14 * 2.0);
      CHECK(std::abs(F.un - u) <= 1e-14 * fluxScale(L, R)[URHO]);
    }
}

TEST_CASE("Strong cases keep P* finite and positive with bounded iterations", "[fluid][riemann]") {
  std::vector<Problem> cases = {
      toroTests(false)[1], toroTests(false)[2], toroTests(false)[3],
      {1.4, gas(1.4, 1.0, 0.0, 1e5, 0.0, 0.0, 0.0), 1.4, gas(1.4, 1.0, 0.0, 1.0)},        // P ratio 1e5
      {1.4, gas(1.4, 1.0, 0.0, 1.0), 1.4, gas(1.4, 1e-3, 0.0, 1e5)},                      // and density 1e3
      {1.4, gas(1.4, 1.0, -3.0, 0.4), 1.4, gas(1.4, 1.0, 3.0, 0.4)},                      // near vacuum
      {1.4, gas(1.4, 1.0, 20.0, 1.0), 1.4, gas(1.4, 1.0, -20.0, 1.0)},                    // hypersonic collision
      {2.85, gas(2.85, 1.84, 0.0, 30.0), 2.85, gas(2.85, 1e-3, 0.0, 1e-4, 0.0, 0.0, 0.0)},
      {4.4, stiffened(4.4, 0.6, 1.0, -1.0, 10.0), 4.4, stiffened(4.4, 0.6, 1.0, 1.0, 1e-3)}};  // water-like
  for (size_t i = 0; i < cases.size(); ++i) {
    const Problem& c = cases[i];
    INFO("case " << i);
    const RiemannStar cg = colellaGlazStar(c.L, c.R), ex = exactIdealGasStar(c.L, c.R);
    CHECK(cg.converged);
    CHECK(cg.iterations <= kColellaGlazMaxIterations);
    CHECK(cg.p > 0);
    CHECK(std::isfinite(cg.p));
    CHECK(std::isfinite(cg.u));
    CHECK(ex.converged);
    CHECK(ex.iterations <= 12);  // quadratic Newton from Toro's adaptive guess
    CHECK((ex.p > 0 || ex.vacuum));
    for (const RiemannSolverEntry& s : all()) {
      const FaceFlux F = solveFace(s, c.L, c.R);
      for (Real f : F.f) CHECK(std::isfinite(f));
    }
  }
  // A deterministic sweep of random states, pressure ratios up to e¹² ≈ 1.6e5: the CG
  // iteration always meets its test within the cap.
  std::mt19937 gen(2024);
  std::uniform_real_distribution<Real> U(-1, 1);
  int worst = 0, failed = 0;
  for (int n = 0; n < 20000; ++n) {
    const Real a = 3.0;
    const FaceState L = gas(1.4, std::exp(a * U(gen)), a * U(gen), std::exp(2 * a * U(gen)));
    const FaceState R = gas(1.4, std::exp(a * U(gen)), a * U(gen), std::exp(2 * a * U(gen)));
    const RiemannStar st = colellaGlazStar(L, R);
    worst = std::max(worst, st.iterations);
    failed += !(st.converged && st.p > 0 && std::isfinite(st.u));
  }
  CHECK(failed == 0);
  CHECK(worst <= kColellaGlazMaxIterations);
}

TEST_CASE("Inadmissible face states are a RunError naming both states", "[fluid][riemann]") {
  const FaceState good = gas(1.4, 1.0, 0.1, 1.0, 0.0, 0.0, 0.0);
  std::vector<FaceState> bad;
  auto with = [&](auto edit) {
    FaceState s = good;
    edit(s);
    bad.push_back(s);
  };
  with([](FaceState& s) { s.rho = 0; });
  with([](FaceState& s) { s.rho = -1; });
  with([](FaceState& s) { s.p = -s.rhoe; });  // ρ𝓔 + P = 0: no local stiffened-gas fit
  with([](FaceState& s) { s.ks = 0; });
  with([](FaceState& s) { s.rhoe = 0; });
  with([](FaceState& s) { s.un = kNaN; });
  with([](FaceState& s) { s.Q = kInf; });
  with([](FaceState& s) { s.ut2 = kNaN; });
  for (const RiemannSolverEntry& s : all())
    for (const FaceState& b : bad) {
      INFO(s.name << ": {" << describeFaceState(b) << "}");
      CHECK_THROWS_AS(solveFace(s, good, b), RunError);
      CHECK_THROWS_AS(solveFace(s, b, good), RunError);
      try {
        solveFace(s, good, b);
      } catch (const RunError& e) {
        const std::string m = e.what();
        CHECK_THAT(m, Catch::Contains("left {rho=1 ") && Catch::Contains("right {rho=") &&
                          Catch::Contains("unphysical face state"));
      }
    }
  // P < 0 with ρ𝓔 + P > 0 (tension) is admissible to Colella–Glaz and HLLC, not to the
  // exact polytropic solver.
  FaceState tense = good;
  tense.p = -1e-3;
  for (const RiemannSolverEntry& s : all()) {
    INFO(s.name);
    if (s.admitsTension) {
      CHECK_NOTHROW(solveFace(s, good, tense));
      CHECK_NOTHROW(solveFace(s, tense, good));
    } else {
      CHECK_THROWS_WITH(solveFace(s, good, tense), Catch::Contains("P >= 0"));
    }
  }
  // P = 0 (cold gas) is admissible.
  FaceState cold = good;
  cold.p = 0;
  for (const RiemannSolverEntry& s : all()) CHECK_NOTHROW(solveFace(s, good, cold));
}

TEST_CASE("Riemann solver names and dispatch", "[fluid][riemann]") {
  for (const RiemannSolverEntry& s : all()) CHECK(&riemannSolver(s.name) == &s);
  CHECK(riemannSolvers().names() == std::vector<std::string>{"colella-glaz", "hllc", "exact", "rusanov"});
  CHECK_THROWS_AS(riemannSolver("roe"), InputError);
  CHECK_THROWS_WITH(riemannSolver("HLLC"), Catch::Contains("unknown Riemann solver \"HLLC\"") &&
                                               Catch::Contains("\"colella-glaz\", \"hllc\", \"exact\", \"rusanov\""));
  const Problem c = toroTests(true)[0];
  const FaceFlux a = solveFace(riemannSolver("colella-glaz"), c.L, c.R), b = colellaGlazFlux(c.L, c.R);
  const FaceFlux h = solveFace(riemannSolver("hllc"), c.L, c.R), hd = hllcFlux(c.L, c.R);
  const FaceFlux e = solveFace(riemannSolver("exact"), c.L, c.R), ed = exactIdealGasFlux(c.L, c.R);
  const FaceFlux r = solveFace(riemannSolver("rusanov"), c.L, c.R), rd = rusanovFlux(c.L, c.R);
  for (int k = 0; k < kNumCons; ++k) {
    CHECK(a.f[k] == b.f[k]);
    CHECK(h.f[k] == hd.f[k]);
    CHECK(e.f[k] == ed.f[k]);
    CHECK(r.f[k] == rd.f[k]);
  }
}
