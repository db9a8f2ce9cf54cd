#pragma once
/// \file Run.hpp
/// \brief Running a validated deck: the output folder, the time loop, logs and summary.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/Deck.hpp"

namespace cesf::app {

/// How a run is carried out (from the command line, not the deck).
struct RunOptions {
  std::string outDir;     ///< the run's own output folder (created; existing files are replaced)
  bool progress = true;   ///< draw a progress bar when stdout is a terminal
  bool echoLog = true;    ///< also print the per-step log lines on stdout when it is not a terminal
};

/// Totals of one conserved quantity at the start and the end of a run.
struct ConservedTotal {
  std::string name;
  double initial = 0, final = 0;
  /// (final − initial) / |initial|: the relative drift; NaN (null in summary.json)
  /// when the initial total is 0.
  double drift() const;
};

/// What a run reports at its end (also written as summary.json).
/// Where and when a run failed: written as "failure" in summary.json and at the end of
/// run.log. The cell and position are those of the code that found the failure (a
/// state that is not admissible, a face whose Riemann problem has no solution, a value
/// that is not finite); a failure of the whole level (a ledger that does not balance)
/// has none.
struct FailureRecord {
  long step = 0;          ///< the step that failed (1 = the first)
  double t = 0, dt = 0;   ///< its start time and length (dt 0 if it failed before its length was known)
  std::string message;    ///< the diagnosis, as on the terminal
  std::string phase;      ///< "fluid", "solid", … ("" if not known)
  bool hasCell = false;
  std::array<int, 3> cell{0, 0, 0};             ///< global index (unused directions 0)
  std::array<double, 3> position{0, 0, 0};      ///< the cell's centre [length]
  std::string state;      ///< the cell's state in words
  std::string plotfile;   ///< the plotfile of the failing state ("" if it could not be written)
  std::string json() const;
};

struct RunSummary {
  /// "ok"; "stopped" when run.max_steps ended the run before run.t_end; "failed" (with
  /// `failure`) when a step went wrong.
  std::string status = "ok";
  std::optional<FailureRecord> failure;
  long steps = 0;
  double tFinal = 0, wallSeconds = 0;
  long long cells = 0;
  double cellUpdates = 0;
  int ranks = 1, dim = 0;
  std::vector<ConservedTotal> totals;
  std::vector<std::string> files;  ///< outputs written, relative to the run folder
  /// Results of the integrator's own (e.g. the interface errors of a vof run), written
  /// as "metrics" in summary.json in this order.
  std::vector<std::pair<std::string, double>> metrics;
  /// Seconds per part of the steps (the slowest rank's), written as "timers" in
  /// summary.json and at the end of run.log; empty for a run without them.
  std::vector<std::pair<std::string, double>> timers;
  /// Per-step histories of the integrator's own (e.g. the solid's constraint errors),
  /// value 0 at t = 0 and one value after each step; written as "series".
  std::vector<std::pair<std::string, std::vector<double>>> series;
  double cellUpdatesPerSecond() const { return wallSeconds > 0 ? cellUpdates / wallSeconds : 0; }
  /// As JSON text.
  std::string json() const;
};

/// Runs the deck: dispatches on run.dim and run.physics. Collective over all ranks.
/// Throws cesf::RunError when the computation goes wrong (the last good outputs stay).
RunSummary runDeck(const io::Deck& deck, const RunOptions& opts);

/// The scalar-advection run for dimension D (explicitly instantiated for 1, 2, 3).
template <int D>
RunSummary runAdvection(const io::Deck& deck, const RunOptions& opts);

/// The single-phase fluid run for dimension D (explicitly instantiated for 1, 2, 3).
template <int D>
RunSummary runFluid(const io::Deck& deck, const RunOptions& opts);

/// The single-phase elastic-plastic solid run for dimension D (explicitly instantiated
/// for 1, 2, 3).
template <int D>
RunSummary runSolid(const io::Deck& deck, const RunOptions& opts);

/// The coupled run of two phases (run.physics = "coupled", §2) for dimension D
/// (explicitly instantiated for 1, 2, 3).
template <int D>
RunSummary runCoupled(const io::Deck& deck, const RunOptions& opts);

/// The volume-of-fluid run (phases carried by a prescribed velocity, §3.2) for
/// dimension D (explicitly instantiated for 1, 2, 3).
template <int D>
RunSummary runVof(const io::Deck& deck, const RunOptions& opts);

}  // namespace cesf::app
