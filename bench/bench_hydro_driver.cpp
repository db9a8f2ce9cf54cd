// The generic CTU driver against the dedicated scalar CTU kernel of advection/: three
// passive components advected by a constant velocity on one 64³ box, once through
// hydro::UnsplitGodunov with the mock Physics of the unit tests (traced states in box
// arrays, row kernels, 12 corrected solves per cell) and once through
// advection::ctuAdvanceBox (one component at a time in a compact workspace). The ratio is
// the measured reason the scalar advection keeps its own kernel (docs/architecture.md).
#include <benchmark/benchmark.h>

#include <cmath>

#include "advection/AdvectionKernels.hpp"
#include "hydro/UnsplitGodunovImpl.hpp"
#include "../tests/unit/hydro_mock_physics.hpp"

using namespace cesf;

namespace {

constexpr int kN = 64;

FArray<3> smoothData(const Box<3>& valid, int ghost) {
  FArray<3> f(grow(valid, ghost), 3);
  View v = f.view();
  for (int c = 0; c < 3; ++c)
    forEachCell(f.box(), [&](int i, int j, int k) {
      v(i, j, k, c) = 1 + std::sin(0.1 * (i + c)) * std::sin(0.1 * j) * std::sin(0.1 * k);
    });
  return f;
}

void driverBox(benchmark::State& state) {
  const Box<3> valid(IntVect<3>::zero(), IntVect<3>::uniform(kN - 1));
  FArray<3> U = smoothData(valid, hydrotest::PassiveAdvection::kGhost);
  hydrotest::PassiveAdvection phys;
  hydro::UnsplitGodunov<3, hydrotest::PassiveAdvection> ctu(phys);
  const std::array<Real, 3> dx{1.0 / kN, 1.0 / kN, 1.0 / kN};
  const Real dt = 0.5 * dx[0];
  for (auto _ : state) {
    ctu.advanceBox(valid, U.view(), dx, dt);
    benchmark::DoNotOptimize(U.data());
  }
  state.counters["cell_updates/s"] =
      benchmark::Counter(static_cast<double>(valid.numPts()) * 3 * state.iterations(), benchmark::Counter::kIsRate);
}

void scalarKernelBox(benchmark::State& state) {
  const Box<3> valid(IntVect<3>::zero(), IntVect<3>::uniform(kN - 1));
  FArray<3> U = smoothData(valid, 2);
  hydrotest::PassiveAdvection phys;
  std::array<FArray<3>, 3> uf;
  std::array<ConstView, 3> uv;
  for (int d = 0; d < 3; ++d) {
    uf[d].define(surroundingNodes(grow(valid, 1), d), 1, phys.a[d]);
    uv[d] = uf[d].constView();
  }
  advection::AdvectionWorkspace ws;
  const std::array<Real, 3> dx{1.0 / kN, 1.0 / kN, 1.0 / kN};
  const Real dt = 0.5 * dx[0];
  for (auto _ : state) {
    advection::ctuAdvanceBox<3>(valid, U.view(), 3, uv, dx, dt, advection::Limiter::VanLeer, ws);
    benchmark::DoNotOptimize(U.data());
  }
  state.counters["cell_updates/s"] =
      benchmark::Counter(static_cast<double>(valid.numPts()) * 3 * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(driverBox)->Name("hydro_driver/passive3_box64")->Unit(benchmark::kMillisecond);
BENCHMARK(scalarKernelBox)->Name("advection_ctu/passive3_box64")->Unit(benchmark::kMillisecond);
