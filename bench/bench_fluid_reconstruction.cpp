// Benchmarks of the fluid reconstruction kernels on one 64^3 box: the flattening
// coefficient (eqs. 74–78) and the traced face states of one direction (PLM, eq. 86;
// PPM, eqs. 66–73 and 89–90), reported as time per cell (per direction for the
// tracing: "s/cell" below is the time of one traceDirection call over the box's cells).
#include <benchmark/benchmark.h>

#include <cmath>

#include "fluid/Reconstruction.hpp"

using namespace cesf;
using namespace cesf::fluid;

namespace {

constexpr int kN = 64;

/// A 64^3 box with 3 ghosts of smooth gas data (γ = 1.4) plus a plane shock, so that
/// limiters and flattening take both branches.
struct BenchData {
  Box<3> cells{IntVect<3>::zero(), IntVect<3>::uniform(kN - 1)};
  FArray<3> q, aux, chi, qm, qp;
  BenchData()
      : q(grow(cells, 3), kNumPrim),
        aux(grow(cells, 3), kNumAux),
        chi(cells, 1, 1.0),
        qm(cells, kNumPrim),
        qp(cells, kNumPrim) {
    View v = q.view(), a = aux.view();
    forEachCell(q.box(), [&](int i, int j, int k) {
      const Real x = (i + 0.5) / kN, y = (j + 0.5) / kN, z = (k + 0.5) / kN;
      const bool post = x + 0.3 * y < 0.4;
      const Real rho = (post ? 2.0 : 1.0) + 0.2 * std::sin(6.28 * (x + y)) * std::cos(6.28 * z);
      const Real p = (post ? 5.0 : 1.0) + 0.1 * std::cos(6.28 * (y - z));
      v(i, j, k, QRHO) = rho;
      v(i, j, k, QU) = (post ? 1.0 : 0.0) + 0.1 * std::sin(6.28 * y);
      v(i, j, k, QV) = 0.2 * std::cos(6.28 * x);
      v(i, j, k, QW) = -0.1 + 0.05 * std::sin(6.28 * z);
      v(i, j, k, QREINT) = p / 0.4;
      v(i, j, k, QPRES) = p;
      v(i, j, k, QQ) = post ? 0.0 : 1.0;
      a(i, j, k, ACS) = std::sqrt(1.4 * p / rho);
      a(i, j, k, AKS) = 1.4 * p;
    });
    flattening<3>(cells, q.view(), aux.view(), chi.view(), FlatteningParams{});
  }
};

BenchData& data() {
  static BenchData d;
  return d;
}

void perCell(benchmark::State& state, const Box<3>& cells) {
  state.counters["s/cell"] = benchmark::Counter(
      static_cast<double>(cells.numPts()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// The flattening coefficient χ on the 64^3 box (all three directions).
void BM_FluidReconstructionFlattening(benchmark::State& state) {
  BenchData& d = data();
  for (auto _ : state) {
    flattening<3>(d.cells, d.q.view(), d.aux.view(), d.chi.view(), FlatteningParams{});
    benchmark::DoNotOptimize(d.chi.data());
  }
  perCell(state, d.cells);
}
BENCHMARK(BM_FluidReconstructionFlattening)->Unit(benchmark::kMillisecond);

/// traceDirection for kind range(0) (1 = PLM, 2 = PPM) and direction range(1).
void BM_FluidReconstructionTrace(benchmark::State& state) {
  BenchData& d = data();
  const auto kind = static_cast<Reconstruction>(state.range(0));
  const int dir = static_cast<int>(state.range(1));
  const Real dx = 1.0 / kN, dt = 0.4 * dx / 3.5;
  for (auto _ : state) {
    traceDirection<3>(dir, d.cells, dt, dx, kind, d.q.constView(), d.aux.constView(), d.chi.constView(), d.qm.view(),
                      d.qp.view());
    benchmark::DoNotOptimize(d.qp.data());
  }
  state.SetLabel(std::string(reconstructionName(kind)) + " dir " + std::to_string(dir));
  perCell(state, d.cells);
}
BENCHMARK(BM_FluidReconstructionTrace)
    ->ArgsProduct({{static_cast<long>(Reconstruction::PLM), static_cast<long>(Reconstruction::PPM)}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
