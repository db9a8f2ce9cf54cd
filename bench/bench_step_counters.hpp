#pragma once
/// \file bench_step_counters.hpp
/// \brief The counters of a whole-step benchmark: seconds per step of each part
/// (hydro::StepTimers, counters s_*) and cell-updates per second.

#include <benchmark/benchmark.h>

#include <string>

#include "hydro/StepTimers.hpp"

namespace cesf::bench {

/// Sets the s_<part> counters (seconds per step) and cell_updates_per_s of `state` after
/// its steps of a level of `cells` cells, timed by `timers`.
inline void stepCounters(benchmark::State& state, const hydro::StepTimers& timers, double cells) {
  for (const auto& [name, sec] : timers.named())
    state.counters["s_" + name] = sec / static_cast<double>(state.iterations());
  state.counters["cell_updates_per_s"] = benchmark::Counter(cells * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["cells"] = cells;
}

}  // namespace cesf::bench
