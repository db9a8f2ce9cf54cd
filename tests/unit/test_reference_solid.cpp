// Tests of the exact solid wave curve (reference/SolidCurve.hpp): complete states, the
// small-strain limits of copper, Rankine–Hugoniot and rarefaction consistency, the
// Table III solid–vacuum problem, solid–solid stick, and exact cell averages.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "Riemann.hpp"
#include "Sampling.hpp"
#include "SolidCurve.hpp"
#include "core/Error.hpp"
#include "materials/ElasticSolid.hpp"
#include "materials/Presets.hpp"

using namespace cesf;
using namespace cesf::reference;
using materials::ElasticPlasticSolid;
using materials::SolidParams;

namespace {

materials::SolidState toSolid(const PointState& s) { return toSolidState(s); }

MaterialSpec copperSpec() {
  MaterialSpec m;
  m.kind = MaterialSpec::Kind::Solid;
  m.name = "copper";
  m.solid = materials::copperSolid();
  return m;
}

PointState copperAt(Real gScale, Real u) {
  return solidStateZeroThermal(materials::copperSolid(), Vec3(u, 0, 0), gScale * Mat3::Identity(),
                               Mat3::Identity(), 0.0);
}

// Rankine–Hugoniot residuals of a shock (mass, momentum, energy fluxes in the shock frame,
// eq. 93), each relative to the largest term it balances, and the Hugoniot energy equation
// relative to the energy jump.
struct Residuals {
  Real mass, momentum, energy, hugoniot;
};
Residuals shockResiduals(const Wave& w) {
  const PointState &a = w.ahead, &b = w.behind;
  const Real s = w.head;
  auto E = [](const PointState& q) { return q.e + 0.5 * q.v.squaredNorm(); };
  const Real ma = a.rho * (a.u() - s), mb = b.rho * (b.u() - s);
  Residuals r;
  r.mass = std::fabs(ma - mb) / std::fabs(ma);
  const Real pa = ma * a.u() - a.sigmaN(), pb = mb * b.u() - b.sigmaN();
  r.momentum = std::fabs(pa - pb) / (std::fabs(ma * a.u()) + std::fabs(mb * b.u()) +
                                     std::fabs(a.sigmaN()) + std::fabs(b.sigmaN()));
  const Real ea = ma * E(a) - a.sigmaN() * a.u(), eb = mb * E(b) - b.sigmaN() * b.u();
  r.energy = std::fabs(ea - eb) / (std::fabs(ma * E(a)) + std::fabs(mb * E(b)) +
                                   std::fabs(a.sigmaN() * a.u()) + std::fabs(b.sigmaN() * b.u()));
  const Real de = b.e - a.e;
  r.hugoniot = std::fabs(de - 0.5 * (a.sigmaN() + b.sigmaN()) * (1 / b.rho - 1 / a.rho)) / std::fabs(de);
  return r;
}

// Plastic end state checks: f = 0, det Fᵖ = 1, κ grown, and agreement with the model's
// closest-point return (eq. 120) of the elastic trial state (g_b, Fᵖ_a, κ_a).
void checkPlasticEnd(const ElasticPlasticSolid& m, const PointState& a, const PointState& b) {
  const materials::SolidState sb = toSolid(b);
  const Real Y = m.flowStress(b.kappa);
  CHECK(std::fabs(m.yieldFunction(sb)) <= 1e-12 * Y);  // solved to round-off (issue: 1e-12)
  CHECK(b.Fp.determinant() == Approx(1.0).margin(1e-14));  // exp of a traceless step: round-off
  CHECK(b.kappa > a.kappa);
}

}  // namespace

TEST_CASE("solid reference: complete states and input errors", "[reference][solid]") {
  const SolidParams p = materials::copperSolid();
  const ElasticPlasticSolid m(p);
  // The reference state: 𝓔 = 0, σ = 0, T = T₀ (energy offset convention 𝓔_h(ρ₀) = 0).
  const PointState r = copperAt(1.0, 0.0);
  CHECK(r.rho == p.rho0);
  CHECK(std::fabs(r.e) <= 1e-15);                // cold energy at ρ₀ vanishes to round-off
  CHECK(r.sigma.norm() <= 1e-12);                // σ(ρ₀, 𝓔 = 0): round-off of O(K₀S) terms
  CHECK(r.T == Approx(p.T0).epsilon(1e-14));
  // Table III: ρ = 1.05³ ρ₀; 𝓔_t = 0 gives T = T₀ exp((γ₀ − γ)/q) (eq. 122).
  const PointState t3 = copperAt(1.05, 0.0);
  CHECK(t3.rho == Approx(p.rho0 * std::pow(1.05, 3)).epsilon(1e-15));
  CHECK(m.thermalEnergyFromTotal(toSolid(t3)) == Approx(0.0).margin(1e-15));
  const Real gamma = p.gamma0 * std::pow(1.05, -3.0 * p.q);
  CHECK(t3.T == Approx(p.T0 * std::exp((p.gamma0 - gamma) / p.q)).epsilon(1e-13));
  CHECK(t3.sigma(0, 0) == Approx(t3.sigma(1, 1)).epsilon(1e-14));  // hydrostatic
  // Input errors name the value.
  Mat3 Fp = Mat3::Identity();
  Fp(0, 0) = 1.01;
  CHECK_THROWS_AS(solidState(p, Vec3::Zero(), Mat3::Identity(), Fp, 0, 0), InputError);
  CHECK_THROWS_WITH(solidState(p, Vec3::Zero(), Mat3::Identity(), Fp, 0, 0), Catch::Contains("det Fp"));
  CHECK_THROWS_AS(solidState(p, Vec3::Zero(), -Mat3::Identity(), Mat3::Identity(), 0, 0), InputError);
  CHECK_THROWS_AS(solidState(p, Vec3::Zero(), Mat3::Identity(), Mat3::Identity(), -1, 0), InputError);
  CHECK_THROWS_WITH(solidState(p, Vec3::Zero(), Mat3::Identity(), Mat3::Identity(), 0, -1.0),
                    Catch::Contains("e = -1"));  // below the cold curve: T < 0
  // The wave curve needs a diagonal, transversely isotropic state inside the yield surface.
  PointState bad = r;
  bad.g(0, 1) = 1e-3;
  CHECK_THROWS_WITH(SolidCurve(p, bad), Catch::Contains("diagonal"));
  bad = solidStateZeroThermal(p, Vec3::Zero(), Vec3(1.0, 1.001, 1.0).asDiagonal(), Mat3::Identity(), 0);
  CHECK_THROWS_WITH(SolidCurve(p, bad), Catch::Contains("transversely isotropic"));
  bad = solidStateZeroThermal(p, Vec3::Zero(), Vec3(1.01, 1.0, 1.0).asDiagonal(), Mat3::Identity(), 0);
  CHECK_THROWS_WITH(SolidCurve(p, bad), Catch::Contains("outside the yield surface"));
  const SolidCurve c(p, r);
  CHECK_THROWS_AS(c.velocity(c.maxNormalStress() * 1.001), InputError);
  CHECK_THROWS_AS(c.velocity(std::nan("")), InputError);
}

TEST_CASE("solid reference: small-strain limits of copper (HEL, longitudinal and bulk speeds)",
          "[reference][solid]") {
  const SolidParams p = materials::copperSolid();
  const Real cL = std::sqrt((p.K0S + 4 * p.G0 / 3) / p.rho0), cB = std::sqrt(p.K0S / p.rho0);
  CHECK(cL == Approx(4.7388).epsilon(1e-5));
  CHECK(cB == Approx(3.9311).epsilon(1e-4));
  // Measured relative gaps (finite model vs small-strain formula) for yield stress σ_Y·scale.
  struct Gaps {
    Real hel, precursor, plastic, head, plasticHead;
  };
  auto gaps = [&](Real scale) {
    SolidParams q = p;
    q.sigmaY *= scale;
    q.theta0 *= scale;
    const SolidCurve c(q, solidStateZeroThermal(q, Vec3::Zero(), Mat3::Identity(), Mat3::Identity(), 0));
    const Real hel = -(q.K0S + 4 * q.G0 / 3) / (2 * q.G0) * q.sigmaY;  // reading notes
    // A weak compression just past the HEL: precursor + a plastic shock of 1e-6 GPa, whose
    // speed is the plastic characteristic at the HEL state to ~1e-8 (weak-shock bias
    // ≈ (K'₀S+1)/4 · 1e-6/K₀S; round-off of σ ≈ 4e-14 GPa over a 1e-6 GPa jump).
    const Real sHel = c.compressiveYieldStress();
    const SideFan f = c.fan(sHel - 1e-6);
    REQUIRE(f.waves.size() == 2);
    CHECK(f.waves[0].kind == WaveKind::PlasticShock);
    CHECK(f.waves[1].kind == WaveKind::ElasticShock);
    CHECK(f.waves[1].behind.sigmaN() == Approx(sHel).epsilon(1e-14));
    // A weak tension past the tensile yield point: elastic + plastic rarefaction heads.
    const SideFan r = c.fan(c.tensileYieldStress() * (1 + 1e-7));
    REQUIRE(r.waves.size() == 2);
    CHECK(r.waves[0].kind == WaveKind::PlasticRarefaction);
    CHECK(r.waves[1].kind == WaveKind::ElasticRarefaction);
    return Gaps{sHel / hel - 1, f.waves[1].head / cL - 1, f.waves[0].head / cB - 1,
                r.waves[1].head / cL - 1, r.waves[0].head / cB - 1};
  };
  const Gaps g = gaps(1.0), gw = gaps(1e-3);
  const Real eps = p.sigmaY / (2 * p.G0);  // elastic strain at yield ≈ 2.45e-3
  INFO("HEL gap " << g.hel << ", precursor speed gap " << g.precursor << ", plastic speed gap "
                  << g.plastic << ", plastic rarefaction head gap " << g.plasticHead);
  // The elastic rarefaction head at the reference state is the exact longitudinal speed
  // (eq. 139 at ρ₀): the model's acoustic tensor to round-off.
  CHECK(std::fabs(g.head) <= 1e-13);
  CHECK(std::fabs(gw.head) <= 1e-13);
  // Finite-amplitude corrections are first order in ε with O(K'₀S) coefficients (the
  // moduli change by K'₀S ε at the yield strain; Vinet shock slope (K'₀S + 1)/4).
  for (Real gap : {g.hel, g.precursor, g.plastic, g.plasticHead}) CHECK(std::fabs(gap) <= p.K0Sprime * eps);
  // First order: with σ_Y/1000 every gap shrinks 1000× (to 5 %: the next order is O(ε)
  // relative, and the dissipation term of the plastic speed is also ∝ σ_Y).
  CHECK(gw.hel / g.hel == Approx(1e-3).epsilon(0.05));
  CHECK(gw.precursor / g.precursor == Approx(1e-3).epsilon(0.05));
  CHECK(gw.plastic / g.plastic == Approx(1e-3).epsilon(0.05));
  CHECK(gw.plasticHead / g.plasticHead == Approx(1e-3).epsilon(0.05));
}

TEST_CASE("solid reference: shocks satisfy Rankine-Hugoniot and end on the yield surface",
          "[reference][solid]") {
  const SolidParams p = materials::copperSolid();
  const ElasticPlasticSolid m(p);
  // Undisturbed states: at rest at ρ₀, compressed (Table III), and yielded in tension and
  // in compression (behind states of earlier waves: reverse yield).
  std::vector<PointState> starts{copperAt(1.0, 0.0), copperAt(1.05, 0.3)};
  {
    const SolidCurve c(p, starts[0]);
    starts.push_back(c.fan(1.0).star);   // on the tensile yield branch
    starts.push_back(c.fan(-5.0).star);  // on the compressive yield branch
  }
  for (const PointState& a : starts) {
    const SolidCurve c(p, a);
    const Real sa = a.sigmaN();
    Real uPrev = c.velocity(sa);
    CHECK(uPrev == Approx(a.u()).margin(1e-15));
    int plasticShocks = 0, twoWave = 0, overdriven = 0;
    for (Real ds : {-0.1, -0.4, -0.6, -1.0, -3.0, -10.0, -22.0, -25.0, -40.0, -80.0}) {
      const Real s = sa + ds;
      const SideFan f = c.fan(s);
      // σ* reached: Brent resolves ln ρ to 1e-15 |ln ρ|, i.e. σ to ~1e-15 · 2.3 · ρc_L² ≈ 6e-13 GPa.
      CHECK(std::fabs(f.star.sigmaN() - s) <= 1e-12);
      CHECK(f.star.u() == Approx(c.velocity(s)).epsilon(1e-15));
      CHECK(f.star.u() > uPrev);  // u*(σ*) decreases with σ*
      uPrev = f.star.u();
      twoWave += f.waves.size() == 2;
      Real sPrev = -1e300;
      for (const Wave& w : f.waves) {
        CHECK(w.head == w.tail);
        CHECK(w.head >= sPrev);  // ordered from the contact outward
        sPrev = w.head;
        const Residuals r = shockResiduals(w);
        CHECK(r.mass <= 1e-12);      // states from one formula: round-off
        CHECK(r.momentum <= 1e-12);  // round-off of the O(σ) terms
        CHECK(r.energy <= 1e-10);    // issue: 1e-10 relative
        CHECK(r.hugoniot <= 1e-10);  // closed-form energy solve polished to round-off
        CHECK(m.entropy(toSolid(w.behind)) >= m.entropy(toSolid(w.ahead)) - 1e-16);  // admissible
        if (w.kind == WaveKind::ElasticShock) {
          // Lax: between the longitudinal characteristics ahead and behind (eq. 139).
          const Real ca = m.acousticModes(toSolid(w.ahead), Vec3::UnitX()).speeds(0);
          const Real cb = m.acousticModes(toSolid(w.behind), Vec3::UnitX()).speeds(0);
          CHECK(w.ahead.u() + ca < w.head);
          CHECK(w.head < w.behind.u() + cb);
        }
        if (w.kind == WaveKind::PlasticShock) {
          ++plasticShocks;
          overdriven += f.waves.size() == 1 && w.ahead.sigmaN() == sa;
          checkPlasticEnd(m, w.ahead, w.behind);
          // The behind state is the closest-point return of the trial (g_b, Fᵖ_a, κ_a).
          materials::SolidState trial = toSolid(w.behind);
          trial.Fp = w.ahead.Fp;
          trial.kappa = w.ahead.kappa;
          const materials::PlasticReturn ret = m.plasticReturn(trial);
          CHECK((ret.state.Fp - w.behind.Fp).norm() <= 1e-12);  // both Newton to round-off
          CHECK(ret.state.kappa == Approx(w.behind.kappa).epsilon(1e-10));
        } else {
          CHECK(w.behind.Fp == w.ahead.Fp);
          CHECK(w.behind.kappa == w.ahead.kappa);
        }
      }
    }
    CHECK(plasticShocks > 0);
    CHECK(overdriven > 0);
    if (c.compressiveYieldStress() != sa) CHECK(twoWave > 0);
  }
  // Continuity of u*(σ*) at the overdrive threshold (two constructions meet there).
  const SolidCurve c(p, starts[0]);
  const Real sOD = c.overdriveStress();
  CHECK(sOD < c.compressiveYieldStress());
  const Real uAbove = c.velocity(sOD * (1 - 1e-9)), uBelow = c.velocity(sOD * (1 + 1e-9));
  const Real slope = (c.velocity(sOD * 1.01) - c.velocity(sOD)) / (0.01 * sOD);
  CHECK(std::fabs(uBelow - uAbove - slope * 2e-9 * sOD) <= 1e-10 * std::fabs(uAbove));  // C⁰, kink only
  CHECK(c.fan(sOD * (1 - 1e-9)).waves.size() == 2);
  CHECK(c.fan(sOD * (1 + 1e-9)).waves.size() == 1);
}

TEST_CASE("solid reference: perfectly plastic copper (theta0 = 0) has plastic shocks at the flow stress",
          "[reference][solid]") {
  // Without hardening the return's upper bound (the strain that reaches f = 0 at κ_a) is
  // the root itself; the solve must take it, not fail to bracket a residual of round-off.
  SolidParams p = materials::copperSolid();
  p.theta0 = 0;
  const ElasticPlasticSolid m(p);
  const PointState a = solidStateZeroThermal(p, Vec3::Zero(), Mat3::Identity(), Mat3::Identity(), 0.0);
  const SolidCurve c(p, a);
  for (Real s : {-5.0, -10.0, -48.0}) {
    const SideFan f = c.fan(s);
    CHECK(std::fabs(f.star.sigmaN() - s) <= 1e-12);  // as for the hardening solid
    const Wave& w = f.waves.front();  // ordered from the contact outward: the plastic shock first
    REQUIRE(w.kind == WaveKind::PlasticShock);
    const Residuals r = shockResiduals(w);
    CHECK(r.mass <= 1e-12);
    CHECK(r.energy <= 1e-10);
    // On the yield surface at the constant flow stress σ_Y: |σ_xx − σ_yy| = σ_Y (eq. 118).
    CHECK(std::fabs(std::fabs(w.behind.sigma(0, 0) - w.behind.sigma(1, 1)) - p.sigmaY) <= 1e-12 * p.sigmaY);
  }
}

TEST_CASE("solid reference: rarefactions are exact simple waves", "[reference][solid]") {
  const SolidParams p = materials::copperSolid();
  const ElasticPlasticSolid m(p);
  const PointState a = copperAt(1.05, 0.0);
  const SolidCurve c(p, a);
  const SideFan f = c.fan(0.0);
  REQUIRE(f.waves.size() == 2);
  const Wave &pl = f.waves[0], &el = f.waves[1];
  CHECK(el.kind == WaveKind::ElasticRarefaction);
  CHECK(pl.kind == WaveKind::PlasticRarefaction);
  CHECK(el.ahead.sigmaN() == a.sigmaN());
  CHECK(pl.tail < pl.head);
  CHECK(pl.head < el.tail);  // the plastic head is slower than the elastic tail: a plateau
  CHECK(el.tail < el.head);
  // Elastic: same isentrope, Fᵖ and κ; the head and tail speeds are the longitudinal
  // characteristics u + c_L (eq. 139) of the states on either side.
  const Real Sa = m.entropy(toSolid(a));
  CHECK(std::fabs(m.entropy(toSolid(el.behind)) - Sa) <= 1e-10 * p.CV);  // ODE tol 1e-13 on 𝓔
  CHECK(el.behind.Fp == a.Fp);
  CHECK(el.head == Approx(a.u() + m.acousticModes(toSolid(a), Vec3::UnitX()).speeds(0)).epsilon(1e-14));
  CHECK(el.tail == Approx(el.behind.u() + m.acousticModes(toSolid(el.behind), Vec3::UnitX()).speeds(0))
                       .epsilon(1e-14));
  // The elastic leg ends on the tensile yield surface; the plastic leg stays on it.
  CHECK(std::fabs(m.yieldFunction(toSolid(el.behind))) <= 1e-12 * p.sigmaY);
  checkPlasticEnd(m, pl.ahead, pl.behind);
  // Inside each fan: ξ = u + c; c_L from the model for the elastic fan; the plastic c from
  // finite differences of σ_xx along the fan itself, c² = −(1/ρ) dσ_xx/d ln ρ, and the
  // simple-wave relation du/d ln ρ = c; with the dissipation ρT dS = σ_Y |dΔπ|.
  const Segment* elSeg = nullptr;
  const Segment* plSeg = nullptr;
  for (const Segment& sg : f.segments)
    if (!sg.constant) (sg.xiHi > pl.head + 1e-9 ? elSeg : plSeg) = &sg;
  REQUIRE(elSeg);
  REQUIRE(plSeg);
  for (Real th : {0.1, 0.5, 0.9}) {
    const Real xi = el.tail + th * (el.head - el.tail);
    const PointState q = elSeg->fan(xi);
    CHECK(q.material == a.material);
    CHECK(xi == Approx(q.u() + m.acousticModes(toSolid(q), Vec3::UnitX()).speeds(0)).epsilon(1e-13));
    CHECK(std::fabs(m.entropy(toSolid(q)) - Sa) <= 1e-10 * p.CV);  // ODE tolerance, as above
  }
  // Along the plastic fan: f = 0, κ non-decreasing, and the entropy produced equals the
  // plastic dissipation ∫ σ_Y dΔπ/(ρT) with Δπ = ln Fᵖ₁₁ (eqs. 117–119).
  Real kPrev = pl.ahead.kappa, piPrev = std::log(pl.ahead.Fp(0, 0));
  Real wPrev = p.sigmaY / (pl.ahead.rho * pl.ahead.T), dissipation = 0;
  const int n = 400;
  for (int k = 1; k <= n; ++k) {
    const PointState q = plSeg->fan(pl.head - (pl.head - pl.tail) * k / n);
    CHECK(std::fabs(m.yieldFunction(toSolid(q))) <= 1e-12 * m.flowStress(q.kappa));  // round-off
    CHECK(q.kappa >= kPrev);
    const Real pi = std::log(q.Fp(0, 0)), w = p.sigmaY / (q.rho * q.T);
    CHECK(pi >= piPrev);  // tension: Fᵖ₁₁ grows (Kuhn–Tucker, eq. 120)
    dissipation += 0.5 * (w + wPrev) * (pi - piPrev);
    kPrev = q.kappa;
    piPrev = pi;
    wPrev = w;
  }
  const Real dS = m.entropy(toSolid(pl.behind)) - m.entropy(toSolid(pl.ahead));
  CHECK(dS > 0);
  // Trapezoid over 400 panels of a smooth integrand: relative error ~h²/12 · O(10) ≈ 1e-7.
  CHECK(dS == Approx(dissipation).epsilon(1e-6));
  for (Real th : {0.05, 0.5, 0.95}) {
    const Real xi = pl.tail + th * (pl.head - pl.tail), dxi = 1e-4;
    const PointState q0 = plSeg->fan(xi - dxi), q = plSeg->fan(xi), q1 = plSeg->fan(xi + dxi);
    const Real c = xi - q.u();
    const Real dl = std::log(q1.rho) - std::log(q0.rho);
    // Central differences over ξ ± 1e-4: O(dξ²) ≈ 1e-8 relative truncation.
    CHECK(-(q1.sigmaN() - q0.sigmaN()) / dl / q.rho == Approx(c * c).epsilon(1e-6));
    CHECK((q1.u() - q0.u()) / dl == Approx(c).epsilon(1e-6));
  }
}

TEST_CASE("solid reference: reverse yield unloads elastically across the elastic range",
          "[reference][solid]") {
  const SolidParams p = materials::copperSolid();
  const ElasticPlasticSolid m(p);
  const PointState y = SolidCurve(p, copperAt(1.0, 0.0)).fan(-5.0).star;  // yielded in compression
  const Real Y = m.flowStress(y.kappa);
  CHECK(y.sigmaN() - y.sigma(1, 1) == Approx(-Y).epsilon(1e-12));
  const SolidCurve c(p, y);
  CHECK(c.compressiveYieldStress() == y.sigmaN());  // already on the surface: no precursor
  // Tension: elastic rarefaction from D = −Y to D = +Y, then plastic rarefaction.
  const SideFan f = c.fan(y.sigmaN() + 3.0);
  REQUIRE(f.waves.size() == 2);
  CHECK(f.waves[1].kind == WaveKind::ElasticRarefaction);
  CHECK(f.waves[0].kind == WaveKind::PlasticRarefaction);
  const PointState& R = f.waves[1].behind;
  CHECK(R.sigmaN() - R.sigma(1, 1) == Approx(Y).epsilon(1e-12));  // κ unchanged elastically
  // Amplitude ≈ 2Y (ρc_L²)/(2G) (uniaxial elastic strain 2Y/(2G)), to first order in Y/G.
  const Real A = y.rho * std::pow(m.acousticModes(toSolid(y), Vec3::UnitX()).speeds(0), 2);
  const Real G = m.shearModulus(y.rho), dSig = R.sigmaN() - y.sigmaN();
  CHECK(std::fabs(dSig / (A * Y / G) - 1) <= p.K0Sprime * Y / G);  // O(K'₀S ε), ε = Y/G
  // From a state yielded in tension, further tension is a single plastic rarefaction.
  const PointState yt = SolidCurve(p, copperAt(1.0, 0.0)).fan(1.0).star;
  const SideFan ft = SolidCurve(p, yt).fan(2.0);
  REQUIRE(ft.waves.size() == 1);
  CHECK(ft.waves[0].kind == WaveKind::PlasticRarefaction);
  // Compression from the yielded state: a single plastic shock.
  const SideFan g = c.fan(y.sigmaN() - 1.0);
  REQUIRE(g.waves.size() == 1);
  CHECK(g.waves[0].kind == WaveKind::PlasticShock);
}

TEST_CASE("solid reference: Table III solid-vacuum release", "[reference][solid]") {
  const SolidParams p = materials::copperSolid();
  const ElasticPlasticSolid m(p);
  const PointState a = copperAt(1.05, 0.0);  // ρ = 1.05³ ρ₀, g = 1.05 I, Fᵖ = I, κ = 0, 𝓔_t = 0
  const RiemannSolution sol = solveRiemann(copperSpec(), a, MaterialSpec{}, PointState{}, 80.0);
  std::cout << "Table III (copper | vacuum, x0 = 80 mm), t = 10 us:\n" << sol.describeWaves();
  const auto& w = sol.waves();
  REQUIRE(w.size() == 3);
  CHECK(w[0].kind == WaveKind::ElasticRarefaction);  // the weak elastic precursor fan
  CHECK(w[1].kind == WaveKind::PlasticRarefaction);  // then the larger plastic fan
  CHECK(w[2].kind == WaveKind::VacuumFront);
  CHECK(w[0].family == -1);
  CHECK(w[1].family == -1);
  CHECK(w[0].head < w[0].tail);
  CHECK(w[0].tail < w[1].head);
  CHECK(w[1].tail < sol.interfaceVelocity());
  // Free surface: σ_xx = 0 (Brent on ln ρ: ≤ 6e-13 GPa, as above), on the tensile yield
  // surface, moving out at u_fs > 0.
  const PointState fs = w[2].ahead;
  CHECK(sol.interfaceStress() == 0.0);
  CHECK(std::fabs(fs.sigmaN()) <= 1e-12);
  CHECK(std::fabs(m.yieldFunction(toSolid(fs))) <= 1e-12 * m.flowStress(fs.kappa));
  const Real ufs = sol.interfaceVelocity();
  CHECK(ufs > 0);
  // The free-surface velocity is the Riemann invariant ∫ dσ/(ρc) over the release; the
  // acoustic bounds with the fastest and slowest characteristic speeds of the fan bracket it.
  const Real cMax = -w[0].head, cMin = ufs - w[1].tail;  // c at the head and at the free surface
  CHECK(ufs > -a.sigmaN() / (a.rho * cMax));
  CHECK(ufs < -a.sigmaN() / (fs.rho * cMin));
  std::cout << "  free-surface velocity " << ufs << " km/s; elastic release "
            << w[0].behind.sigmaN() - a.sigmaN() << " GPa\n";
  // The exact solution at t = 10 µs at the interface and in the undisturbed region.
  CHECK(sol.at(10.0, 10.0).sigmaN() == a.sigmaN());
  CHECK(sol.at(99.0, 10.0).isVacuum());
}

TEST_CASE("solid reference: copper|copper stick is symmetric", "[reference][solid]") {
  const MaterialSpec cu = copperSpec();
  for (Real u : {0.2, -0.05}) {  // colliding (shocks) and separating (rarefactions, tension)
    const RiemannSolution sol = solveRiemann(cu, copperAt(1.0, u), cu, copperAt(1.0, -u), 0.0);
    INFO(sol.describeWaves());
    CHECK(std::fabs(sol.interfaceVelocity()) <= 1e-12 * std::fabs(u));  // interface tolerance
    const auto& w = sol.waves();
    REQUIRE(w.size() == 5);  // two waves each side and the contact
    CHECK(w[2].kind == WaveKind::Contact);
    for (size_t k = 0; k < w.size(); ++k) {
      const Wave &l = w[k], &r = w[w.size() - 1 - k];
      CHECK(l.kind == r.kind);
      CHECK(l.head == Approx(-r.head).epsilon(1e-12));  // σ* and u* to 1e-12
      CHECK(l.behind.sigmaN() == Approx(r.behind.sigmaN()).epsilon(1e-12));
    }
    if (u > 0) {
      CHECK(w[4].kind == WaveKind::ElasticShock);
      CHECK(w[3].kind == WaveKind::PlasticShock);
      CHECK(sol.interfaceStress() < 0);
    } else {
      CHECK(w[4].kind == WaveKind::ElasticRarefaction);
      CHECK(w[3].kind == WaveKind::PlasticRarefaction);
      CHECK(sol.interfaceStress() > 0);  // the stuck interface carries tension
    }
  }
  // Without stick the separating pair opens a gap bounded by two free surfaces.
  RiemannOptions o;
  o.stick = false;
  const RiemannSolution gap = solveRiemann(cu, copperAt(1.0, -0.05), cu, copperAt(1.0, 0.05), 0.0, o);
  CHECK(gap.interfaceStress() == 0.0);
  CHECK(gap.sample(0.0).isVacuum());
}

TEST_CASE("solid reference: exact cell averages conserve and converge to point values",
          "[reference][solid]") {
  const PointState a = copperAt(1.05, 0.0);
  const RiemannSolution sol = solveRiemann(copperSpec(), a, MaterialSpec{}, PointState{}, 80.0);
  const Real t = 10.0;
  // Domain [0, 100]: ∫U(t) = ∫U(0) + t (F(0) − F(100)); x = 0 is still undisturbed and
  // x = 100 is vacuum (zero flux).
  const std::vector<CellAverage> cells = cellAverages(sol, 0.0, 100.0, 200, t);
  const Conserved U0 = conserved(a), F0 = flux(a);
  for (int k : {0, 1, 4}) {
    Real total = 0;
    for (const CellAverage& c : cells) total += c.U[static_cast<size_t>(k)] * (c.xHi - c.xLo);
    const Real expected = U0[static_cast<size_t>(k)] * 80.0 + t * F0[static_cast<size_t>(k)];
    INFO("component " << conservedNames()[static_cast<size_t>(k)] << ": " << total << " vs " << expected);
    // Issue: 1e-10 relative; fan quadrature converged to 1e-13, table ODE to 1e-13.
    CHECK(std::fabs(total - expected) <= 1e-10 * std::fabs(expected));
  }
  // Averages over [x − h, x + h] converge to the point value at second order, at points
  // inside the elastic and the plastic fan.
  const auto& w = sol.waves();
  for (int k : {0, 1}) {
    const Real xi = 0.5 * (w[k].head + w[k].tail), width = (w[k].tail - w[k].head) * t;
    const Real x = 80.0 + xi * t;
    const PointState q = sol.at(x, t);
    std::vector<Real> err;
    for (Real h : {0.1 * width, 0.01 * width, 0.001 * width}) {
      const CellAverage c = cellAverage(sol, x - h, x + h, t);
      err.push_back(std::fabs(c.U[1] - q.rho * q.u()) / std::fabs(q.rho * q.u()));
    }
    INFO("xi = " << xi << ": relative errors " << err[0] << ", " << err[1] << ", " << err[2]);
    CHECK(err[1] / err[0] == Approx(1e-2).epsilon(0.05));  // O(h²): ratio 100 per decade
    CHECK(err[2] / err[1] == Approx(1e-2).epsilon(0.05));
  }
}

TEST_CASE("solid reference: the tension branch ends where hyperbolicity is lost", "[reference][solid]") {
  const SolidParams p = materials::copperSolid();
  const ElasticPlasticSolid m(p);
  // The hydrostat's tension peak, min over ρ of P_h (eq. 109), by a fine scan.
  Real pMin = 0;
  for (Real r = 0.6; r < 0.8; r += 1e-5) pMin = std::min(pMin, m.hydrostaticPressure(r * p.rho0));
  for (Real g : {1.0, 1.05}) {
    const SolidCurve c(p, copperAt(g, 0.0));
    const Real sMax = c.maxNormalStress();
    // σ_xx peaks near −min P_h: the deviator (2/3)Y ≈ 0.17 GPa and the thermal pressure of
    // the cooled (≈140 K) state shift it by well under 1 %.
    CHECK(std::fabs(sMax / -pMin - 1) <= 0.01);
    // u*(σ*) decreases strictly up to the limit, where c = 0 at the star state.
    Real uPrev = c.velocity(c.ahead().sigmaN());
    for (int k = 1; k <= 50; ++k) {
      // (the last point is the limit itself: a + (b − a)·50/50 may round above b)
      const Real s = k == 50 ? sMax : c.ahead().sigmaN() + (sMax - c.ahead().sigmaN()) * k / 50;
      const Real u = c.velocity(s);
      CHECK(u < uPrev);
      uPrev = u;
    }
    const SideFan f = c.fan(sMax);
    CHECK(f.waves[0].tail - f.star.u() <= 1e-5);  // c² located to ~1e-10 of c_B²: c ≲ 1e-5 c_B
    CHECK_THROWS_AS(c.fan(sMax + 1e-6), InputError);
  }
}
