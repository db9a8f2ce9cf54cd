// The row forms of the fluid's per-state operations against their scalar forms: the
// Colella–Glaz row solver (SIMD lanes and a scalar tail) against colellaGlazFlux, and
// FluidPhysics::correctRow against FluidPhysics::correct, bit for bit on random states
// that exercise every branch (shocks, rarefactions, transonic fans, near-vacuum,
// several iterations, stiffened gases); the EOS's K′_S; the face ρc² and the half-step
// sources of the tracing (eqs. 86, 89).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "fluid/FluidPhysicsImpl.hpp"
#include "fluid/riemann/ColellaGlaz.hpp"
#include "fluid/riemann/HLLC.hpp"
#include "materials/IdealGas.hpp"
#include "materials/Presets.hpp"
#include "materials/StiffenedGas.hpp"

using namespace cesf;
using namespace cesf::fluid;

namespace {

/// A random admissible face state: an ideal gas (γ ∈ [1.1, 3]) or a stiffened gas
/// (P∞ up to 10 |P|, in tension P ∈ (−0.9 P∞, 0) one time in eight), pressures over six
/// decades, velocities up to ±3 sound speeds.
FaceState randomState(std::mt19937& g) {
  std::uniform_real_distribution<Real> u01(0, 1);
  FaceState s;
  const Real gam = 1.1 + 1.9 * u01(g);
  const Real r = u01(g);
  const Real pinf = r < 0.3 ? 10 * u01(g) : 0;
  s.rho = std::pow(10.0, -2 + 4 * u01(g));
  s.p = std::pow(10.0, -3 + 6 * u01(g));
  Real P = pinf * s.p;  // P∞
  if (r < 0.125) {      // tension
    P = s.p;
    s.p = -0.9 * u01(g) * P;
  }
  s.rhoe = (s.p + gam * P) / (gam - 1);
  s.ks = gam * (s.p + P);
  const Real c = std::sqrt(s.ks / s.rho);
  s.un = c * (6 * u01(g) - 3);
  s.ut1 = u01(g) - 0.5;
  s.ut2 = u01(g) - 0.5;
  s.Q = u01(g);
  return s;
}

bool sameBits(Real a, Real b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("fluid rows: the Colella-Glaz and HLLC row solvers are their face solvers bit for bit",
          "[fluid][riemann]") {
  for (const bool hllc : {false, true}) {
  std::mt19937 g(7);
  for (int n : {1, 3, 4, 5, 17, 64}) {  // SIMD lanes and tails of every length
    std::vector<FaceState> L(n), R(n);
    for (int i = 0; i < n; ++i) {
      L[i] = randomState(g);
      R[i] = randomState(g);
      if (i % 5 == 1) R[i] = L[i];  // identical states: F = F(q)
      if (i % 7 == 2) {             // strong expansion: near-vacuum, several iterations
        L[i].un = -3 * std::sqrt(L[i].ks / L[i].rho);
        R[i].un = 3 * std::sqrt(R[i].ks / R[i].rho);
      }
    }
    std::vector<Real> flux(6 * n), scratch(9 * n), lc(8 * n), rc(8 * n);
    for (int i = 0; i < n; ++i) {
      const Real lv[8] = {L[i].rho, L[i].un, L[i].ut1, L[i].ut2, L[i].rhoe, L[i].p, L[i].Q, L[i].ks};
      const Real rv[8] = {R[i].rho, R[i].un, R[i].ut1, R[i].ut2, R[i].rhoe, R[i].p, R[i].Q, R[i].ks};
      for (int m = 0; m < 8; ++m) {
        lc[m * n + i] = lv[m];
        rc[m * n + i] = rv[m];
      }
    }
    auto rows = [n](const std::vector<Real>& c) {
      const Real* b = c.data();
      return FaceStateRows{b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n, b + 6 * n, b + 7 * n};
    };
    FaceFluxRows F;
    for (int m = 0; m < 6; ++m) F.f[m] = flux.data() + m * n;
    if (hllc)
      hllcRow(n, rows(lc), rows(rc), F);
    else
      colellaGlazRow(n, rows(lc), rows(rc), F, scratch.data());
    long differ = 0;
    for (int i = 0; i < n; ++i) {
      const FaceFlux ref = hllc ? hllcFlux(L[i], R[i]) : colellaGlazFlux(L[i], R[i]);
      for (int m = 0; m < 6; ++m) differ += !sameBits(F.f[m][i], ref.f[m]);
    }
    INFO((hllc ? "HLLC" : "Colella-Glaz") << ", row length " << n);
    CHECK(differ == 0);
  }
  }
}

TEST_CASE("fluid rows: an inadmissible face in a row is a RunError naming its states", "[fluid][riemann]") {
  std::mt19937 g(3);
  const int n = 6;
  std::vector<Real> lc(8 * n), rc(8 * n), flux(6 * n), scratch(9 * n);
  for (int i = 0; i < n; ++i) {
    const FaceState a = randomState(g), b = randomState(g);
    const Real lv[8] = {a.rho, a.un, a.ut1, a.ut2, a.rhoe, a.p, a.Q, a.ks};
    const Real rv[8] = {b.rho, b.un, b.ut1, b.ut2, b.rhoe, b.p, b.Q, b.ks};
    for (int m = 0; m < 8; ++m) {
      lc[m * n + i] = lv[m];
      rc[m * n + i] = rv[m];
    }
  }
  rc[0 * n + 4] = -1;  // ρ < 0 at face 4
  auto rows = [n](const std::vector<Real>& c) {
    const Real* b = c.data();
    return FaceStateRows{b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n, b + 6 * n, b + 7 * n};
  };
  FaceFluxRows F;
  for (int m = 0; m < 6; ++m) F.f[m] = flux.data() + m * n;
  CHECK_THROWS_WITH(colellaGlazRow(n, rows(lc), rows(rc), F, scratch.data()),
                    Catch::Contains("Colella-Glaz") && Catch::Contains("rho=-1"));
}

TEST_CASE("fluid rows: correctRow is correct bit for bit, safeguards included", "[fluid]") {
  auto eos = std::make_shared<materials::ReactingIdealGas>(materials::GasParams{});
  const FluidPhysics phys(eos, FluidOptions{});
  std::mt19937 g(11);
  std::uniform_real_distribution<Real> u01(0, 1);
  for (int n : {1, 4, 7, 33}) {
    std::vector<Real> q(kNumPrim * n), a(kNumAux * n), dU(kNumCons * n), out(kNumPrim * n);
    for (int i = 0; i < n; ++i) {
      const Real rho = 0.5 + u01(g), e = 1 + u01(g);
      const Real p = eos->pressure(rho, e);
      const Real qi[kNumPrim] = {rho, u01(g) - 0.5, u01(g) - 0.5, u01(g) - 0.5, rho * e, p, u01(g)};
      for (int m = 0; m < kNumPrim; ++m) q[m * n + i] = qi[m];
      a[APE * n + i] = eos->pE(rho, e);
      a[APRE * n + i] = eos->pRhoE(rho, e);
      // Increments up to ±60 % of the state: some corrections are dropped by the safeguard.
      for (int m = 0; m < kNumCons; ++m) dU[m * n + i] = 1.2 * (u01(g) - 0.5) * (m == URHO ? rho : 1.0);
    }
    hydro::RowsIn<kNumPrim> qr;
    hydro::RowsIn<kNumAux> ar;
    hydro::RowsIn<kNumCons> ur;
    hydro::RowsOut<kNumPrim> orow;
    for (int m = 0; m < kNumPrim; ++m) {
      qr[m] = q.data() + m * n;
      orow[m] = out.data() + m * n;
    }
    for (int m = 0; m < kNumAux; ++m) ar[m] = a.data() + m * n;
    for (int m = 0; m < kNumCons; ++m) ur[m] = dU.data() + m * n;
    phys.correctRow(0, n, qr, ar, ur, orow);
    long differ = 0, kept = 0;
    for (int i = 0; i < n; ++i) {
      Real qi[kNumPrim], ai[kNumAux], di[kNumCons], qo[kNumPrim];
      for (int m = 0; m < kNumPrim; ++m) qi[m] = q[m * n + i];
      for (int m = 0; m < kNumAux; ++m) ai[m] = a[m * n + i];
      for (int m = 0; m < kNumCons; ++m) di[m] = dU[m * n + i];
      phys.correct(0, qi, ai, di, qo);
      bool same = true;
      for (int m = 0; m < kNumPrim; ++m) same = same && sameBits(out[m * n + i], qo[m]);
      differ += !same;
      bool k = true;
      for (int m = 0; m < kNumPrim; ++m) k = k && qo[m] == qi[m];
      kept += k;
    }
    INFO("row length " << n);
    CHECK(differ == 0);
    if (n == 33) CHECK(kept > 0);  // the safeguard branch was exercised
  }
}

TEST_CASE("fluid: K'_S of the EOS and the face rho c^2 of a traced state", "[fluid][materials]") {
  materials::StiffenedGasParams sp;
  sp.gamma = 4.4;
  sp.pInf = 0.6;  // GPa, a water-like liquid
  const materials::StiffenedGas water(sp);
  const materials::ReactingIdealGas air(materials::GasParams{});
  // The models' exact K'_S = γ against the numerical default along the isentrope
  // (central differences at δρ/ρ = 1e-4: truncation O(1e-8), round-off O(1e-12)).
  for (Real rho : {0.5, 1.0, 2.0}) {
    const Real ew = water.energyFromPressure(rho, 0.3), ea = air.energyFromPressure(rho, 0.3);
    CHECK(water.bulkModulusPressureDerivative(rho, ew) == sp.gamma);
    CHECK(water.FluidEos::bulkModulusPressureDerivative(rho, ew) == Approx(sp.gamma).epsilon(1e-7));
    CHECK(air.FluidEos::bulkModulusPressureDerivative(rho, ea) == Approx(air.params().gamma).epsilon(1e-7));
  }
  CHECK(water.minPressure() == -sp.pInf);
  CHECK(air.minPressure() == 0);
  // A traced state of another pressure gets ρc² = γ(P' + P∞) (the former Γ₁P' gave γP'(1 + P∞/P)).
  auto eos = std::make_shared<materials::StiffenedGas>(sp);
  const FluidPhysics phys(eos, FluidOptions{});
  const Box<1> cells(IntVect<1>::zero(), IntVect<1>::zero());
  FArray<1> U(cells, kNumCons), q(cells, kNumPrim), a(cells, kNumAux);
  const Real rho = 1.0, p = 0.2, e = eos->energyFromPressure(rho, p);
  Real qc[kNumPrim] = {rho, 0, 0, 0, rho * e, p, 0}, uc[kNumCons];
  phys.primToCons(qc, uc);
  for (int m = 0; m < kNumCons; ++m) U(IntVect<1>::zero(), m) = uc[m];
  phys.primitives<1>(cells, U.constView(), q.view(), a.view());
  const Real pFace = -0.3;  // in tension, above −P∞
  const Real ks = a(IntVect<1>::zero(), AK0) + a(IntVect<1>::zero(), AKP) * pFace;
  CHECK(ks == Approx(sp.gamma * (pFace + sp.pInf)).epsilon(1e-14));
}

TEST_CASE("fluid: the tracing adds the half-step sources of eq. (86)", "[fluid]") {
  // Uniform gas at rest: every traced state equals the cell state plus Δt/2 s.
  materials::GasParams gp;
  gp.TR = 0;  // react at any temperature
  auto eos = std::make_shared<materials::ReactingIdealGas>(gp);
  FluidOptions opt;
  opt.bodyForce = materials::Vec3(0.5, -1.0, 2.0);
  opt.traceReaction = true;
  const Box<1> cells(IntVect<1>::zero(), IntVect<1>::uniform(3));
  const Box<1> g = grow(cells, 4);
  const Real rho = 1.7, e = 3.0, Q = 0.4, dt = 0.01;
  FArray<1> U(g, kNumCons), q(g, kNumPrim), a(g, kNumAux), chi(cells, 1, 1.0), qm(cells, kNumPrim),
      qp(cells, kNumPrim);
  const Real qc[kNumPrim] = {rho, 0, 0, 0, rho * e, eos->pressure(rho, e), Q};
  for (bool reacting : {false, true}) {
    gp.Qdot0 = reacting ? 50.0 : 0.0;
    auto gas = std::make_shared<materials::ReactingIdealGas>(gp);
    const FluidPhysics phys(gas, opt);
    Real uc[kNumCons];
    phys.primToCons(qc, uc);
    forEachCell(g, [&](int i, int, int) {
      for (int m = 0; m < kNumCons; ++m) U(IntVect<1>::fromIJK(i, 0, 0), m) = uc[m];
    });
    phys.primitives<1>(g, U.constView(), q.view(), a.view());
    phys.trace<1>(0, cells, dt, 0.1, q.constView(), a.constView(), chi.constView(), ConstView{}, qm.view(), qp.view());
    const Real dQ = reacting ? gas->chemicalRelease(rho, e, Q, dt / 2) : 0.0;
    if (reacting) REQUIRE(dQ > 0);
    for (const FArray<1>* s : {&qm, &qp}) {
      const IntVect<1> c = IntVect<1>::uniform(2);
      CHECK((*s)(c, QU) == Approx(0.5 * dt * 0.5).margin(1e-15));
      CHECK((*s)(c, QV) == Approx(-0.5 * dt).margin(1e-15));
      CHECK((*s)(c, QW) == Approx(dt).margin(1e-15));
      CHECK((*s)(c, QQ) == Approx(Q - dQ).epsilon(1e-14));
      CHECK((*s)(c, QREINT) == Approx(rho * (e + dQ)).epsilon(1e-14));
      CHECK((*s)(c, QPRES) == Approx(gas->pressure(rho, e + dQ)).epsilon(1e-14));
    }
  }
}
