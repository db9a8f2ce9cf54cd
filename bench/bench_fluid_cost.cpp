// Error against cost of the fluid schemes on a smooth problem: the 2D oblique sound wave
// of verification/sound-wave/sound-2d.toml run for one period at 32², 64², 128² with
// PPM, PLM and first-order Godunov (all unsplit CTU + Colella–Glaz). Each benchmark
// reports the wall time of the whole run and, as a counter, the L1 error of ρ relative
// to the wave amplitude against the exact linear wave.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fmt/format.h>

#include "app/RunFluidImpl.hpp"
#include "app/RunSetup.hpp"
#include "io/Deck.hpp"
#include "../tests/unit/fluid_test_helpers.hpp"

using namespace cesf;

namespace {

void BM_SoundWaveCost(benchmark::State& state, const char* recon) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = testing::gasDeck(2, testing::unitGrid(2, n, "periodic", "periodic"),
                                     fmt::format("reconstruction = \"{}\"", recon), R"([fluid.init]
kind = "wave"
wave = "sound"
amplitude = 1e-5
wavevector = [1, 1, 0]
rho = 1.0
p = 0.7142857142857143
)");
  const io::Deck d = io::Deck::fromString(text, "sound.toml", {"run.t_end=0.7071067811865476"});
  const auto eos = app::fluidEos(d);
  const fluid::FluidPhysics phys(eos, app::fluidOptions(d));
  const PhysBC<2> bc = app::makePhysBC<2>(d, fluid::fluidParities());
  const ProblemDomain<2> dom = app::makeDomain<2>(d, bc);
  const BoxLayout<2> layout(dom, 32, 1);
  fluid::FluidIntegrator<2> integ(phys, bc);
  const fluid::LinearWave w = fluid::linearWave(d, *eos);
  const Real tEnd = d.getReal("run.t_end");
  Real err = 0;
  for (auto _ : state) {
    LevelData<2> U(layout, fluid::kNumCons, fluid::FluidIntegrator<2>::ghostWidth());
    fluid::fillFluidInit(U, d, *eos);
    Real t = 0;
    while (t < tEnd * (1 - 1e-14)) {
      const Real dt = std::min(integ.stableDt(U, 0.8), tEnd - t);
      integ.advance(U, dt);
      t += dt;
    }
    state.PauseTiming();
    LevelData<2> exact(layout, fluid::kNumCons, 0);
    fluid::fillCellAverages<2>(exact, *eos, [&](const materials::Vec3& x) { return w.at(x, tEnd); });
    err = 0;
    for (int l = 0; l < U.numLocal(); ++l) {
      const auto a = U[l].constView(), b = exact[l].constView();
      forEachCell(U.validBox(l), [&](int i, int j, int k) {
        err += std::fabs(a(i, j, k, fluid::URHO) - b(i, j, k, fluid::URHO)) * dom.cellVolume();
      });
    }
    state.ResumeTiming();
  }
  state.counters["L1_rho_over_eps"] = err / w.amplitude;
  state.counters["cells"] = static_cast<double>(n) * n;
}

}  // namespace

BENCHMARK_CAPTURE(BM_SoundWaveCost, ppm, "ppm")->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_SoundWaveCost, plm, "plm")->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_SoundWaveCost, godunov, "godunov")->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->Iterations(1);
