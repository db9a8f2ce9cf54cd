// The interface's cost against a single-phase step (issue #14): Sod's tube on 256 × 256
// cells as one fluid phase (bench/decks/sod-2d-fluid.toml) and as two phases of the same
// gas with the contact tracked at 30° to the grid (bench/decks/sod-2d-coupled.toml, 0.66 %
// of the cells mixed). Each benchmark runs the deck for 40 steps in-process and reports
// the time of the run's time loop per step (summary.json's wall_seconds / steps) as the
// counter ms_per_step; the ratio of the two is the interface's cost (docs/performance.md).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "app/Run.hpp"
#include "io/Deck.hpp"

using namespace cesf;

namespace {

void BM_Sod2DStep(benchmark::State& state, const char* deckName) {
  const std::string path = std::string(CESF_SOURCE_DIR) + "/bench/decks/" + deckName;
  const io::Deck d = io::Deck::fromFile(path, {"run.max_steps=40", "output.plot_interval=0"});
  app::RunOptions opts;
  opts.outDir = (std::filesystem::temp_directory_path() / "cesf-bench-interface-cost").string();
  opts.progress = false;
  opts.echoLog = false;
  double perStep = 0;
  for (auto _ : state) {
    const app::RunSummary s = app::runDeck(d, opts);
    perStep = s.wallSeconds / static_cast<double>(s.steps);
  }
  state.counters["ms_per_step"] = perStep * 1e3;
  std::filesystem::remove_all(opts.outDir);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Sod2DStep, single_phase, "sod-2d-fluid.toml")->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Sod2DStep, coupled_30deg, "sod-2d-coupled.toml")->Unit(benchmark::kSecond)->Iterations(3);
