#pragma once
/// \file StepTimers.hpp
/// \brief Wall time per part of a Godunov step, so that a user sees where a run's time
/// goes (summary.json "timers" and the end of run.log).

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace cesf::hydro {

/// Seconds spent in each part of the steps of one level (this rank).
struct StepTimers {
  double exchange = 0;         ///< ghost exchange and physical boundaries
  double primitives = 0;       ///< U → q, a and the flattening χ (eqs. 74–78)
  double tracing = 0;          ///< the traced face states (eqs. 64–90)
  double predictorSolves = 0;  ///< Riemann solves of the predictor fluxes F̃^d (eq. 54)
  double corrections = 0;      ///< transverse corrections of traced states (eqs. 56, 58)
  double finalSolves = 0;      ///< Riemann solves of corrected states (F̃^{d|e}, F^d: eqs. 55, 57)
  double update = 0;           ///< the conservative update (eq. 53)
  double sources = 0;          ///< the sources (eq. 63)

  /// The parts with their names, in the order of a step.
  std::vector<std::pair<std::string, double>> named() const {
    return {{"exchange", exchange},     {"primitives", primitives},   {"tracing", tracing},
            {"predictor_solves", predictorSolves}, {"corrections", corrections}, {"final_solves", finalSolves},
            {"update", update},         {"sources", sources}};
  }
  double total() const {
    return exchange + primitives + tracing + predictorSolves + corrections + finalSolves + update + sources;
  }
};

/// Laps of a steady clock: `lap()` returns the seconds since the last lap (or start).
class Stopwatch {
 public:
  Stopwatch() : t0_(clock::now()) {}
  double lap() {
    const auto t = clock::now();
    const double s = std::chrono::duration<double>(t - t0_).count();
    t0_ = t;
    return s;
  }

 private:
  using clock = std::chrono::steady_clock;
  clock::time_point t0_;
};

}  // namespace cesf::hydro
