// Benchmarks of the scalar advection kernels: the 3D CTU and donor-cell steps on one
// 64^3 box (kernel only, face velocities precomputed) and on a 128^3 level in 32^3
// boxes (the whole advance: ghost exchange, boundary fill, cached face velocities,
// kernels), for 1 and 5 scalars. Reported as cell updates per second (per scalar
// component: cells x scalars x steps / time).
#include <benchmark/benchmark.h>

#include <cmath>

#include "advection/FaceVelocity.hpp"
#include "advection/ScalarAdvection.hpp"
#include "grid/LevelData.hpp"
#include "grid/PhysBC.hpp"
#include "parallel/Mpi.hpp"

using namespace cesf;
using namespace cesf::advection;

namespace {

std::unique_ptr<VelocityField> benchField() {
  VelocitySpec s;
  s.kind = "rotation";
  s.center = {0.5, 0.5, 0.5};
  s.omega = {0.3, -0.5, 1.0};
  return makeVelocityField(s);
}

ProblemDomain<3> unitCube(int n) {
  return ProblemDomain<3>(Box<3>(IntVect<3>::zero(), IntVect<3>::uniform(n - 1)), {true, true, true}, {0, 0, 0},
                          {1.0 / n, 1.0 / n, 1.0 / n});
}

void fillData(FArray<3>& f, const ProblemDomain<3>& dom) {
  View v = f.view();
  for (int c = 0; c < f.nComp(); ++c)
    forEachCell(f.box(), [&](int i, int j, int k) {
      const auto x = dom.cellCentre(i, j, k);
      v(i, j, k, c) = 1 + std::sin(6.28 * (x[0] + c * 0.1)) * std::sin(6.28 * x[1]) * std::sin(6.28 * x[2]);
    });
}

/// One 64^3 box: the kernel alone.
void boxKernel(benchmark::State& state, Scheme scheme) {
  const int n = 64, nc = static_cast<int>(state.range(0));
  const auto dom = unitCube(n);
  const Box<3> valid = dom.box();
  FArray<3> phi(grow(valid, 2), nc);
  fillData(phi, dom);
  auto field = benchField();
  FaceVelocity<3> fv;
  fv.define(grow(valid, 1));
  fillFaceVelocity(fv, *field, dom, 0);
  const auto u = fv.views();
  AdvectionWorkspace ws;
  const Real dt = 0.5 / (n * 1.0);
  for (auto _ : state) {
    if (scheme == Scheme::CTU)
      ctuAdvanceBox<3>(valid, phi.view(), nc, u, dom.dx(), dt, Limiter::VanLeer, ws);
    else
      upwindAdvanceBox<3>(valid, phi.view(), nc, u, dom.dx(), dt, ws);
    benchmark::DoNotOptimize(phi.data());
  }
  state.counters["cell_updates/s"] =
      benchmark::Counter(static_cast<double>(valid.numPts()) * nc * state.iterations(), benchmark::Counter::kIsRate);
}

/// A 128^3 periodic level in 32^3 boxes: the whole advance.
void levelAdvance(benchmark::State& state, Scheme scheme) {
  const int n = 128, nc = static_cast<int>(state.range(0));
  const auto dom = unitCube(n);
  BoxLayout<3> lay(dom, 32, mpi::size());
  LevelData<3> phi(lay, nc, 2);
  for (int l = 0; l < phi.numLocal(); ++l) fillData(phi[l], dom);
  auto field = benchField();
  std::array<std::array<BCKind, 2>, 3> kinds;
  for (auto& s : kinds) s = {BCKind::Periodic, BCKind::Periodic};
  const PhysBC<3> bc(kinds, {});
  ScalarAdvection<3> adv(*field, {scheme, Limiter::VanLeer}, bc);
  const Real dt = adv.stableDt(phi, 0, 0.9);
  adv.advance(phi, 0, dt);  // builds the copier and the face-velocity cache
  for (auto _ : state) adv.advance(phi, 0, dt);
  state.counters["cell_updates/s"] =
      benchmark::Counter(static_cast<double>(lay.numCells()) * nc * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(boxKernel, ctu_box64, Scheme::CTU)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(boxKernel, upwind_box64, Scheme::Upwind)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(levelAdvance, ctu_level128_box32, Scheme::CTU)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(levelAdvance, upwind_level128_box32, Scheme::Upwind)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);
