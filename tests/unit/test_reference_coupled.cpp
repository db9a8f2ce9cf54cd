// Coupled exact Riemann problems (reference/Riemann.hpp): solid–fluid either way round
// (the Table II problem, reacting and inert), solid–vacuum either side, fluid–fluid,
// solid–solid stick and separation, and the deck route. Checked against what must hold
// whatever the materials: v_n and σ_nn continuous at the contact, mirror symmetry,
// conservation of the exact cell averages, and the solved tolerance of the interface.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "GasCurve.hpp"
#include "Problem.hpp"
#include "Riemann.hpp"
#include "Sampling.hpp"
#include "SolidCurve.hpp"
#include "core/Error.hpp"
#include "io/Deck.hpp"
#include "materials/Presets.hpp"

using namespace cesf;
using namespace cesf::reference;

namespace {

MaterialSpec copper() {
  MaterialSpec m;
  m.kind = MaterialSpec::Kind::Solid;
  m.name = "copper";
  m.solid = materials::copperSolid();
  return m;
}

MaterialSpec gas(bool reacting) {
  MaterialSpec m;
  m.kind = MaterialSpec::Kind::Gas;
  m.name = reacting ? "PBX-9404-like" : "PBX-9404-like (inert)";
  m.gas = materials::pbx9404LikeGas();
  if (!reacting) m.gas.Qdot0 = 0.0;
  return m;
}

MaterialSpec vacuum() { return MaterialSpec{}; }

PointState copperState(Real gScale, Real u) {
  return solidStateZeroThermal(materials::copperSolid(), Vec3(u, 0, 0), gScale * Mat3::Identity(),
                               Mat3::Identity(), 0.0);
}

// Table II gas: ρ = 1.84, 𝓔 = 2.938e-5 (P = (γ−1)ρ𝓔, eq. 103), Q = 5.543, at rest.
PointState tableIIGas() {
  const auto p = materials::pbx9404LikeGas();
  return gasState(p, 1.84, Vec3::Zero(), (p.gamma - 1.0) * 1.84 * 2.938e-5, 5.543);
}

// The contact's two sides carry the same normal velocity and normal stress. The interface
// is solved to 1e-12 relative (RiemannOptions::tolerance); both sides are evaluated at the
// same σ*, so σ_nn agrees to round-off of the two fans (1e-13 of |σ*|).
void checkContact(const RiemannSolution& sol) {
  int contacts = 0;
  for (const Wave& w : sol.waves()) {
    if (w.kind != WaveKind::Contact) continue;
    ++contacts;
    const Real uScale = std::max({std::fabs(w.ahead.u()), std::fabs(w.behind.u()), 1e-3});
    CHECK(std::fabs(w.ahead.u() - w.behind.u()) <= 1e-12 * uScale);
    CHECK(std::fabs(w.ahead.sigmaN() - w.behind.sigmaN()) <= 1e-13 * std::fabs(sol.interfaceStress()) + 1e-15);
    CHECK(std::fabs(w.ahead.sigmaN() - sol.interfaceStress()) <= 1e-13 * std::fabs(sol.interfaceStress()) + 1e-15);
  }
  CHECK(contacts == 1);
}

// Exact averages over [x0 − L, x0 + L] at t conserve mass, momentum and energy: the
// integral equals the initial one plus t times the boundary flux difference (the waves stay
// inside). The quadrature converges to 1e-13 per component, so 1e-10 relative is ample.
void checkConservation(const RiemannSolution& sol, Real L, Real t, int cells) {
  const Real x0 = sol.x0();
  const auto avg = cellAverages(sol, x0 - L, x0 + L, cells, t);
  const PointState a = sol.at(x0 - L, 0.0), b = sol.at(x0 + L, 0.0);
  const Conserved ua = conserved(a), ub = conserved(b), fa = flux(a), fb = flux(b);
  for (int k : {0, 1, 4}) {
    Real total = 0;
    for (const auto& c : avg) total += c.U[static_cast<size_t>(k)] * (c.xHi - c.xLo);
    const Real expect = L * (ua[static_cast<size_t>(k)] + ub[static_cast<size_t>(k)]) +
                        t * (fa[static_cast<size_t>(k)] - fb[static_cast<size_t>(k)]);
    const Real scale = L * (std::fabs(ua[static_cast<size_t>(k)]) + std::fabs(ub[static_cast<size_t>(k)])) +
                       t * (std::fabs(fa[static_cast<size_t>(k)]) + std::fabs(fb[static_cast<size_t>(k)]));
    INFO("component " << conservedNames()[static_cast<size_t>(k)] << ": " << total << " vs " << expect);
    CHECK(std::fabs(total - expect) <= 1e-10 * scale);
  }
}

bool hasKind(const RiemannSolution& s, WaveKind k) {
  for (const Wave& w : s.waves())
    if (w.kind == k) return true;
  return false;
}

}  // namespace

TEST_CASE("coupled: Table II, copper at 2 km/s on the gas, reacting and inert", "[reference][coupled]") {
  const RiemannSolution r = solveRiemann(copper(), copperState(1.0, 2.0), gas(true), tableIIGas(), 50.0);
  const RiemannSolution i = solveRiemann(copper(), copperState(1.0, 2.0), gas(false), tableIIGas(), 50.0);
  std::cout << "Table II (instantaneous-reaction limit):\n" << r.describeWaves()
            << "Table II, inert variant:\n" << i.describeWaves();
  checkContact(r);
  checkContact(i);
  // The reacting gas detonates (CJ front + Taylor wave); the stiffer response drives a single
  // overdriven plastic shock into the copper. Inert: elastic precursor + plastic shock + gas shock.
  CHECK(hasKind(r, WaveKind::CJDetonation));
  CHECK(hasKind(r, WaveKind::PlasticShock));
  CHECK_FALSE(hasKind(r, WaveKind::ElasticShock));
  CHECK(hasKind(i, WaveKind::ElasticShock));
  CHECK(hasKind(i, WaveKind::PlasticShock));
  CHECK(hasKind(i, WaveKind::Shock));
  // Burning gas pushes back harder: higher interface pressure, slower interface.
  CHECK(r.interfaceStress() < i.interfaceStress());
  CHECK(r.interfaceVelocity() < i.interfaceVelocity());
  // Waves stay inside ±L = 100 mm for t = 10 µs (fastest: the CJ front at 8.89 km/s).
  checkConservation(r, 100.0, 10.0, 400);
  checkConservation(i, 100.0, 10.0, 400);
}

TEST_CASE("coupled: swapping the sides mirrors the solution", "[reference][coupled]") {
  // The inert Table II problem seen in a mirror: gas on the left, copper moving at −2 km/s on
  // the right. The solution must be the mirror image, ξ → −ξ, u → −u, σ_xx unchanged; the two
  // are solved by different code paths (left/right roles swapped), each to 1e-12 in σ*, u*.
  const RiemannSolution a = solveRiemann(copper(), copperState(1.0, 2.0), gas(false), tableIIGas(), 0.0);
  const RiemannSolution b = solveRiemann(gas(false), mirror(tableIIGas()), copper(), mirror(copperState(1.0, 2.0)), 0.0);
  checkContact(b);
  CHECK(std::fabs(a.interfaceVelocity() + b.interfaceVelocity()) <= 1e-12 * std::fabs(a.interfaceVelocity()));
  CHECK(std::fabs(a.interfaceStress() - b.interfaceStress()) <= 1e-12 * std::fabs(a.interfaceStress()));
  for (Real xi : {-3.0, -2.5, -1.0, 0.5, 1.6, 2.0, 3.2, 5.0}) {
    const PointState p = a.sample(xi), q = b.sample(-xi);
    CHECK(std::fabs(p.rho - q.rho) <= 1e-11 * p.rho);
    CHECK(std::fabs(p.u() + q.u()) <= 1e-11 * (std::fabs(p.u()) + 1.0));
    CHECK(std::fabs(p.sigmaN() - q.sigmaN()) <= 1e-11 * (std::fabs(p.sigmaN()) + 1e-3));
  }
}

TEST_CASE("coupled: vacuum on either side of copper", "[reference][coupled]") {
  const RiemannSolution right = solveRiemann(copper(), copperState(1.05, 0.0), vacuum(), PointState{}, 80.0);
  const RiemannSolution left = solveRiemann(vacuum(), PointState{}, copper(), mirror(copperState(1.05, 0.0)), 80.0);
  CHECK(right.interfaceStress() == 0.0);
  CHECK(std::fabs(right.interfaceVelocity() + left.interfaceVelocity()) <= 1e-12);
  // The free surface carries no normal stress (eq. 130 with no traction): |σ_xx| at round-off
  // of the stresses (≈ 29 GPa × 1e-14).
  CHECK(std::fabs(right.sample(right.interfaceVelocity() - 1e-9).sigmaN()) <= 1e-12);
  CHECK(hasKind(right, WaveKind::ElasticRarefaction));
  CHECK(hasKind(right, WaveKind::PlasticRarefaction));
  CHECK(hasKind(right, WaveKind::VacuumFront));
  checkConservation(right, 70.0, 10.0, 280);
}

TEST_CASE("coupled: fluid-fluid and solid-solid problems", "[reference][coupled]") {
  // Two inert gases (Sod-like at the Table I gas): contact continuity and conservation.
  const auto gp = gas(false).gas;
  const PointState hi = gasState(gp, 2.0, Vec3::Zero(), 10.0), lo = gasState(gp, 1.0, Vec3::Zero(), 1.0);
  const RiemannSolution ff = solveRiemann(gas(false), hi, gas(false), lo, 0.0);
  checkContact(ff);
  CHECK(hasKind(ff, WaveKind::Rarefaction));
  CHECK(hasKind(ff, WaveKind::Shock));
  checkConservation(ff, 60.0, 5.0, 240);
  // Copper on compressed copper: a pressure jump drives waves both ways, contact continuous.
  const RiemannSolution ss = solveRiemann(copper(), copperState(1.02, 0.0), copper(), copperState(1.0, 0.0), 0.0);
  checkContact(ss);
  checkConservation(ss, 60.0, 5.0, 240);
}

TEST_CASE("coupled: separation opens a vacuum gap, stuck solids cannot cavitate", "[reference][coupled]") {
  // Gas pulled apart faster than its escape speeds: two vacuum fronts, no contact.
  const auto gp = gas(false).gas;
  const PointState g1 = gasState(gp, 1.84, Vec3(-20, 0, 0), 1.0), g2 = gasState(gp, 1.84, Vec3(20, 0, 0), 1.0);
  const RiemannSolution sep = solveRiemann(gas(false), g1, gas(false), g2, 0.0);
  CHECK(std::isnan(sep.interfaceVelocity()));
  CHECK(sep.sample(0.0).isVacuum());
  // Copper pulled apart at ±3 km/s would need ~100 GPa of tension: beyond the tensile limit
  // (19.6 GPa), so with stick it is an input error, without stick the sides separate.
  CHECK_THROWS_AS(solveRiemann(copper(), copperState(1.0, -3.0), copper(), copperState(1.0, 3.0)), InputError);
  RiemannOptions loose;
  loose.stick = false;
  const RiemannSolution cs = solveRiemann(copper(), copperState(1.0, -3.0), copper(), copperState(1.0, 3.0), 0.0, loose);
  CHECK(cs.sample(0.0).isVacuum());
  CHECK(cs.interfaceStress() == 0.0);
}

TEST_CASE("coupled: the Table II deck poses the same problem", "[reference][coupled]") {
  const io::Deck deck = io::Deck::fromFile(std::string(CESF_SOURCE_DIR) + "/verification/solid-fluid/table2.toml");
  const ExactProblem p = problemFromDeck(deck);
  const RiemannSolution fromDeck = p.solve();
  const RiemannSolution direct = solveRiemann(copper(), copperState(1.0, 2.0), gas(true), tableIIGas(), 50.0);
  // Same inputs through the deck path: identical up to the round-off of ρ = 8.93 → g = I.
  CHECK(fromDeck.interfaceStress() == Approx(direct.interfaceStress()).epsilon(1e-14));
  CHECK(fromDeck.interfaceVelocity() == Approx(direct.interfaceVelocity()).epsilon(1e-14));
  CHECK(fromDeck.waves().size() == direct.waves().size());
}
