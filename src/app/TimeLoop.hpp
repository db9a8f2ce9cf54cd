#pragma once
/// \file TimeLoop.hpp
/// \brief The time loop every run shares: CFL step, advance, checks, log, outputs, summary.

#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "app/Progress.hpp"
#include "app/Run.hpp"
#include "app/RunSetup.hpp"
#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/LineOut.hpp"
#include "io/Plotfile.hpp"
#include "io/RunLog.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::app {

/// Writes the plotfile of `level` (fields `names`) for `step`, and the line-out when the
/// deck asks for one, and lists both in `sum.files`.
template <int D>
void writeStepOutputs(const OutputSchedule& out, const LevelData<D>& level, const std::vector<std::string>& names,
                      long step, Real t, Real dt, RunSummary& sum) {
  const std::string plt = out.plotName(step);
  io::writePlotfile<D>(out.path(plt), {io::PlotLevel<D>{&level, dt, 1}}, names, t, step);
  sum.files.push_back(plt);
  if (out.hasLineOut()) {
    const std::string lo = out.lineOutName(step);
    io::writeLineOut<D>(out.path(lo), level, names, out.lineStart(), out.lineEnd(), out.linePoints(), t);
    sum.files.push_back(lo);
  }
}

/// The failure record of a step that failed (collective: every rank holds the same
/// error, mpi::shareFailure): the site's cell centre from the deck's grid, the plotfile
/// of the failing state (`writeFailing`, named `<prefix><step>_failed.h5`, so that the
/// outputs of good steps stay intact; the state in memory when the step stopped, boxes
/// already advanced holding tⁿ⁺¹), `summary.json` with "status": "failed", and the record
/// at the end of run.log.
/// Returns the diagnosis for the terminal: the message with the site's position.
template <class WriteFailing>
std::string recordFailure(const io::Deck& deck, OutputSchedule& out, io::RunLog& log, RunSummary& sum, const RunError& e,
                   long step, Real t, Real dt, std::chrono::steady_clock::time_point wallStart,
                   WriteFailing&& writeFailing) {
  FailureRecord f;
  f.step = step;
  f.t = t;
  f.dt = dt;
  f.message = e.what();
  const FailureSite& site = e.site();
  const std::string physics = deck.getString("run.physics");
  f.phase = !site.phase.empty() ? site.phase : (physics == "coupled" ? std::string() : physics);
  f.hasCell = site.hasCell;
  f.cell = site.cell;
  f.state = site.state;
  if (f.hasCell) {
    const auto cells = deck.getInts("grid.cells");
    const auto lo = deck.getReals("grid.lo"), hi = deck.getReals("grid.hi");
    for (std::size_t d = 0; d < cells.size() && d < 3; ++d)
      f.position[d] = lo[d] + (f.cell[d] + 0.5) * (hi[d] - lo[d]) / static_cast<double>(cells[d]);
  }
  // The failing state's plotfile, if the state can be written at all (a state the plot
  // fields cannot be evaluated on fails on every rank, and the record says so).
  out.markFailed();
  const std::size_t before = sum.files.size();
  std::string unwritten;
  try {
    writeFailing();
  } catch (const RunError& w) {
    unwritten = w.what();
  }
  if (sum.files.size() > before) f.plotfile = sum.files[before];
  sum.status = "failed";
  sum.steps = step - 1;
  sum.tFinal = t;
  sum.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  const std::string siteText =
      f.hasCell ? fmt::format("{}cell ({}, {}, {}) at x = ({:.6g}, {:.6g}, {:.6g}){}{}",
                              f.phase.empty() ? "" : "phase " + f.phase + ", ", f.cell[0], f.cell[1], f.cell[2],
                              f.position[0], f.position[1], f.position[2], f.state.empty() ? "" : ", state: ", f.state)
                : std::string();
  const std::string outcome = f.plotfile.empty() ? "the failing state could not be written: " + unwritten
                                                 : "the failing state is in " + f.plotfile + "; earlier outputs are intact";
  log.footer("failed: " + f.message);
  if (!siteText.empty()) log.footer("failure site: " + siteText);
  log.footer(outcome);
  sum.failure = std::move(f);
  if (mpi::isRoot()) io::writeFileAtomic(out.path("summary.json"), sum.json());
  return sum.failure->message + (siteText.empty() ? "" : "\nfailure site: " + siteText) + "\n" + outcome +
         " (summary.json has the failure record)";
}

/// Runs from t = 0 to run.t_end (or run.max_steps) and fills `sum` (steps, times, cell
/// updates, totals, summary.json):
/// - `stableDt()` is the stable step at CFL number 1, evaluated on each new state right
///   after `check` (so that an inadmissible state fails its own step); the step is run.cfl times it,
///   shortened to land on t_end; with run.steps the step is t_end / run.steps and a
///   step above run.cfl times the stable one stops the run (RunError);
/// - `advance(dt)` takes one step; `check(step, t)` stops the run with a RunError
///   diagnosis (the outputs already written stay intact);
/// - `write(step, t, dt)` writes the outputs, at t = 0, when `out` says, and at the end;
/// - `totals()` are the conserved totals (named `names`) compared at start and end.
/// - `finish()` runs after the last step, before summary.json is written (module
///   results go into `sum.metrics`).
/// A run that run.max_steps stops before t_end has `sum.status` = "stopped" (and a line
/// at the end of run.log); a step that fails (a RunError from `stableDt`, `advance` or
/// `check`, thrown on every rank) leaves the failure record (recordFailure) and the
/// error goes on to the caller; otherwise "ok".
template <class StableDt, class Advance, class Check, class Write, class Totals, class Finish>
void runTimeLoop(const io::Deck& deck, const RunOptions& opts, OutputSchedule& out, io::RunLog& log,
                 RunSummary& sum, const std::vector<std::string>& names, StableDt&& stableDt, Advance&& advance,
                 Check&& check, Write&& write, Totals&& totals, Finish&& finish) {
  using clock = std::chrono::steady_clock;
  const auto wallStart = clock::now();
  const std::vector<Real> initial = totals();
  const Real tEnd = deck.getReal("run.t_end"), cfl = deck.getReal("run.cfl");
  const long maxSteps = deck.getInt("run.max_steps");
  const long fixedSteps = deck.has("run.steps") ? deck.getInt("run.steps") : 0;
  ProgressBar bar(opts.progress && mpi::isRoot());
  Real t = 0, dt = 0;
  long step = 0, lastOutput = 0;
  std::optional<Real> nextStable;  // the stable step of the state after the last step
  write(step, t, dt);
  while (t < tEnd * (1 - 1e-14) && step < maxSteps) {
    const auto t0 = clock::now();
    const Real tStart = t;
    const long n = step + 1;  // this step
    Real dtStable1 = 0;       // the step at CFL number 1
    dt = 0;
    try {
      try {
        dtStable1 = nextStable ? *nextStable : stableDt();
      } catch (const RunError& e) {
        throw e.withPrefix(fmt::format("before step {} (t = {:.6g}): ", n, t));
      }
      if (fixedSteps > 0) {
        dt = n == fixedSteps ? tEnd - t : tEnd / static_cast<Real>(fixedSteps);
        if (dt > cfl * dtStable1 * (1 + 1e-12))
          throw RunError(fmt::format("run.steps = {}: step {} has dt = {:.6g}, above run.cfl = {} times the stable "
                                     "step {:.6g}; take at least {} steps or raise run.cfl",
                                     fixedSteps, n, dt, cfl, dtStable1,
                                     static_cast<long>(std::ceil(tEnd / (cfl * dtStable1)))));
      } else {
        dt = std::min(cfl * dtStable1, tEnd - t);
      }
      // Land on the next of output.plot_times (within a step of it).
      const std::optional<double> tPlot = fixedSteps > 0 ? std::nullopt : out.nextPlotTime(t);
      if (tPlot && *tPlot < tEnd) dt = std::min(dt, static_cast<Real>(*tPlot) - t);
      try {
        advance(dt);
      } catch (const RunError& e) {
        // The step, the time and the step length belong in every diagnosis of a step.
        throw e.withPrefix(fmt::format("in step {} (t = {:.6g}, dt = {:.6g}): ", n, t, dt));
      }
      t = (tEnd - t - dt <= 0) ? tEnd : (tPlot && *tPlot - t - dt <= 0 ? static_cast<Real>(*tPlot) : t + dt);
      sum.cellUpdates += static_cast<double>(sum.cells);
      check(n, t);
      // The next step's stable step, now: it checks every cell's state (a state that
      // is not admissible fails this step, before its outputs are written).
      try {
        nextStable = stableDt();
      } catch (const RunError& e) {
        throw e.withPrefix(fmt::format("after step {} (t = {:.6g}): ", n, t));
      }
      const double wallStep = std::chrono::duration<double>(clock::now() - t0).count();
      log.step(n, t, dt, dt / dtStable1, sum.cells, wallStep);
      if (out.plotDue(n, t)) {
        try {
          write(n, t, dt);
        } catch (const RunError& e) {
          throw e.withPrefix(fmt::format("writing the outputs after step {} (t = {:.6g}): ", n, t));
        }
        lastOutput = n;
      }
    } catch (const RunError& e) {
      // The failure record: summary.json, run.log and the plotfile of the failing state.
      bar.finish();
      const std::string text =
          recordFailure(deck, out, log, sum, e, n, tStart, dt, wallStart, [&] { write(n, t, dt); });
      throw RunError(text, e.site(), true);
    }
    step = n;
    bar.update(t / tEnd, t, step);
  }
  bar.finish();
  if (lastOutput != step) write(step, t, dt);  // the final state, always
  if (t < tEnd * (1 - 1e-14)) {
    // Stopped by run.max_steps before t_end: say so, in the summary and the log.
    sum.status = "stopped";
    log.footer(fmt::format("stopped by run.max_steps = {} at t = {:.6g}, before run.t_end = {:.6g}", maxSteps, t,
                           tEnd));
  }
  const std::vector<Real> final = totals();
  for (std::size_t s = 0; s < names.size(); ++s) sum.totals.push_back({names[s], initial[s], final[s]});
  sum.steps = step;
  sum.tFinal = t;
  sum.wallSeconds = std::chrono::duration<double>(clock::now() - wallStart).count();
  finish();
  if (!sum.timers.empty()) {
    std::string t = "time per part of the step (slowest rank):";
    double all = 0;
    for (const auto& [name, sec] : sum.timers) all += sec;
    for (const auto& [name, sec] : sum.timers)
      t += fmt::format(" {} {:.3g} s ({:.0f} %);", name, sec, all > 0 ? 100 * sec / all : 0.0);
    log.footer(t);
  }
  log.footer(fmt::format("done: {} steps to t = {:.6g} in {}, {:.3g} cell-updates/s", step, t,
                         formatDuration(sum.wallSeconds), sum.cellUpdatesPerSecond()));
  if (mpi::isRoot()) io::writeFileAtomic(out.path("summary.json"), sum.json());
}

}  // namespace cesf::app
