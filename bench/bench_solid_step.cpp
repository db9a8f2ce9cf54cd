// One unsplit CTU step of the solid phase on one core (§4.2 with the solid's equations):
// a 3D periodic copper level of 32³ cells in one box with a small oblique longitudinal
// wave (elastic), characteristic PLM and the stick Riemann solver; reported as
// cell-updates per second with the seconds per step of each part (hydro::StepTimers), and
// the seconds of the stable time step a run computes before each step (s_time_step).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "grid/BoxLayout.hpp"
#include "grid/LevelData.hpp"
#include "hydro/LevelIntegrator.hpp"
#include "materials/Presets.hpp"
#include "solid/SolidPhysics.hpp"
#include "bench_step_counters.hpp"

using namespace cesf;
using namespace cesf::solid;

namespace {

void BM_SolidStep3D(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::array<Real, 3> dx;
  dx.fill(1.0 / n);
  const ProblemDomain<3> dom(Box<3>(IntVect<3>::zero(), IntVect<3>::uniform(n - 1)), {true, true, true},
                             {0.0, 0.0, 0.0}, dx);
  const BoxLayout<3> layout(dom, 32, 1);
  std::array<std::array<BCKind, 2>, 3> k;
  for (auto& s : k) s = {BCKind::Periodic, BCKind::Periodic};
  const PhysBC<3> bc(k, SolidPhysics::parities());
  const auto model = std::make_shared<materials::ElasticPlasticSolid>(materials::copperSolid());
  const SolidPhysics phys(model, SolidOptions{});
  hydro::LevelIntegrator<3, SolidPhysics> integ(phys, bc);
  LevelData<3> U(layout, kNumCons, SolidPhysics::kGhost);
  // A longitudinal wave along (1, 1, 1): g = I − ε n nᵀ sin θ, v = −ε c n sin θ.
  const Vec3 nrm = Vec3(1, 1, 1).normalized();
  const Real eps = 1e-4, c = 4.7;
  for (int l = 0; l < U.numLocal(); ++l) {
    const View w = U[l].view();
    forEachCell(U.validBox(l), [&](int i, int j, int kk) {
      const Real sn = std::sin(2 * M_PI * ((i + 0.5) + (j + 0.5) + (kk + 0.5)) / n);
      materials::SolidState s;
      s.g = Mat3::Identity() - eps * sn * nrm * nrm.transpose();
      s.rho = model->referenceDensity() * s.g.determinant();
      s.v = -eps * c * sn * nrm;
      s.e = model->energyWithZeroThermal(s.g, s.Fp, 0.0);
      Real q[kNumPrim], u[kNumCons];
      storePrimitive(s, Vec3::Zero(), q);
      phys.primToCons(q, u);
      for (int m = 0; m < kNumCons; ++m) w(i, j, kk, m) = u[m];
    });
  }
  const Real dt = integ.stableDt(U, 0.5);
  // One step untimed: the box's work arrays are allocated and first touched in the first
  // step of a run only (with one box, half of a two-step measurement), not in the steps
  // after it, which are what a run's rate is made of.
  integ.advance(U, dt);
  integ.driver().timers() = hydro::StepTimers{};
  for (auto _ : state) integ.advance(U, dt);
  // Where a step's time goes: seconds per step in each part (StepTimers).
  bench::stepCounters(state, integ.timers(), static_cast<double>(layout.numCells()));
  // And the time step a run computes before each step (the stable Δt: every cell's
  // acoustic speeds, eq. 139), outside the timed steps: seconds per call, three calls.
  const auto t0 = std::chrono::steady_clock::now();
  Real sink = 0;
  for (int r = 0; r < 3; ++r) sink += integ.stableDt(U, 0.5);
  benchmark::DoNotOptimize(sink);
  state.counters["s_time_step"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 3;
}

}  // namespace

BENCHMARK(BM_SolidStep3D)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(3);
