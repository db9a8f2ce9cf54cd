// Face Riemann solvers of the fluid phase on one core: solves per second of the
// Colella–Glaz two-shock solver (the paper's, §4.2.1 [12]), HLLC and the exact
// polytropic solver, each over four sets of 256 face problems: smooth near-equal states
// (relative jumps ≤ 10⁻³, as PPM traces them in smooth flow), shocks (colliding flows),
// rarefactions (separating flows) and a mix with contacts and strong waves.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fluid/riemann/ColellaGlaz.hpp"
#include "fluid/riemann/ExactIdealGas.hpp"
#include "fluid/riemann/HLLC.hpp"
#include "fluid/riemann/RiemannSolvers.hpp"

using namespace cesf;
using namespace cesf::fluid;

namespace {

/// A polytropic-gas face state: ρ𝓔 = P/(γ−1) (eq. 103), ρc² = γP.
FaceState gas(Real gamma, Real rho, Real u, Real p, Real ut1, Real ut2, Real Q) {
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

using Problems = std::vector<std::pair<FaceState, FaceState>>;

/// 256 problems of one kind: 0 smooth, 1 shocks, 2 rarefactions, 3 mixed (see the file
/// comment). γ = 1.4 or the paper's 2.85; deterministic.
Problems problems(int kind) {
  std::mt19937 gen(1234 + kind);
  std::uniform_real_distribution<Real> U(-1, 1);
  Problems v;
  for (int k = 0; k < 256; ++k) {
    const Real g = k % 2 ? 1.4 : 2.85;
    const Real rho = 1 + 0.5 * U(gen), p = 1 + 0.5 * U(gen), c = std::sqrt(g * p / rho);
    const Real u = c * U(gen), vt = U(gen), wt = U(gen), Q = 2 + U(gen);
    const FaceState L = gas(g, rho, u, p, vt, wt, Q);
    FaceState R;
    switch (kind) {
      case 0:  // smooth: relative jumps ≤ 1e-3
        R = gas(g, rho * (1 + 1e-3 * U(gen)), u + 1e-3 * c * U(gen), p * (1 + 1e-3 * U(gen)), vt, wt, Q);
        break;
      case 1:  // shocks: the flows collide at up to 2c
        R = gas(g, rho * (1 + 0.5 * U(gen)), u - c * (1 + U(gen)), p * (1 + 0.5 * U(gen)), -vt, wt, Q);
        break;
      case 2:  // rarefactions: the flows separate at up to 2c
        R = gas(g, rho * (1 + 0.5 * U(gen)), u + c * (1 + U(gen)), p * (1 + 0.5 * U(gen)), -vt, wt, Q);
        break;
      default:  // mixed: pressure ratios up to e⁶, contacts, every wave pattern
        if (k % 8 == 0)
          R = gas(g, rho * std::exp(2 * U(gen)), u, p, -vt, wt, 0);
        else
          R = gas(g, rho * std::exp(2 * U(gen)), u + 2 * c * U(gen), p * std::exp(3 * U(gen)), -vt, wt, 0);
        break;
    }
    v.emplace_back(L, R);
  }
  return v;
}

/// Solves per second of the registered solver `name` over the problem set
/// state.range(0), through its registry entry (one indirect call per face, as the driver
/// makes for a solver without a row kernel); the mean iteration count of the iterative
/// solvers as a counter.
void runRiemann(benchmark::State& state, const char* name) {
  const RiemannSolverEntry& S = riemannSolver(name);
  const Problems v = problems(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [L, R] = v[i++ & 255];
    benchmark::DoNotOptimize(solveFace(S, L, R));
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
  const std::string n = name;
  if (n == "colella-glaz" || n == "exact") {
    double its = 0;
    for (const auto& [L, R] : v)
      its += n == "colella-glaz" ? colellaGlazStar(L, R).iterations : exactIdealGasStar(L, R).iterations;
    state.counters["iters"] = its / static_cast<double>(v.size());
  }
}

/// Colella–Glaz (two-shock secant iteration, fan sampling, flux).
void BM_RiemannColellaGlaz(benchmark::State& state) { runRiemann(state, "colella-glaz"); }
/// HLLC with Einfeldt wave speeds.
void BM_RiemannHLLC(benchmark::State& state) { runRiemann(state, "hllc"); }
/// Exact polytropic solver (Newton to round-off, sampling at ξ = 0).
void BM_RiemannExact(benchmark::State& state) { runRiemann(state, "exact"); }
/// Rusanov (one wave speed, no iteration).
void BM_RiemannRusanov(benchmark::State& state) { runRiemann(state, "rusanov"); }

/// Faces per second of the row solvers (colellaGlazRow, hllcRow: SIMD lanes, the same
/// bits as the face solvers) over the 256 problems of a set laid out as one row.
void runRow(benchmark::State& state, bool hllc) {
  const Problems v = problems(static_cast<int>(state.range(0)));
  const int n = static_cast<int>(v.size());
  std::vector<Real> l(8 * n), r(8 * n), f(6 * n), scratch(9 * n);
  for (int i = 0; i < n; ++i) {
    const FaceState& a = v[i].first;
    const FaceState& b = v[i].second;
    const Real lv[8] = {a.rho, a.un, a.ut1, a.ut2, a.rhoe, a.p, a.Q, a.ks};
    const Real rv[8] = {b.rho, b.un, b.ut1, b.ut2, b.rhoe, b.p, b.Q, b.ks};
    for (int m = 0; m < 8; ++m) {
      l[m * n + i] = lv[m];
      r[m * n + i] = rv[m];
    }
  }
  auto rows = [n](const std::vector<Real>& c) {
    const Real* b = c.data();
    return FaceStateRows{b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n, b + 6 * n, b + 7 * n};
  };
  FaceFluxRows F;
  for (int m = 0; m < 6; ++m) F.f[m] = f.data() + m * n;
  for (auto _ : state) {
    if (hllc)
      hllcRow(n, rows(l), rows(r), F);
    else
      colellaGlazRow(n, rows(l), rows(r), F, scratch.data());
    benchmark::DoNotOptimize(f.data());
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()) * n);
}

void BM_RiemannColellaGlazRow(benchmark::State& state) { runRow(state, false); }
void BM_RiemannHLLCRow(benchmark::State& state) { runRow(state, true); }

// mix: 0 smooth, 1 shocks, 2 rarefactions, 3 mixed.
BENCHMARK(BM_RiemannColellaGlazRow)->ArgName("mix")->DenseRange(0, 3);
BENCHMARK(BM_RiemannHLLCRow)->ArgName("mix")->DenseRange(0, 3);
BENCHMARK(BM_RiemannColellaGlaz)->ArgName("mix")->DenseRange(0, 3);
BENCHMARK(BM_RiemannHLLC)->ArgName("mix")->DenseRange(0, 3);
BENCHMARK(BM_RiemannExact)->ArgName("mix")->DenseRange(0, 3);
BENCHMARK(BM_RiemannRusanov)->ArgName("mix")->DenseRange(0, 3);

}  // namespace
