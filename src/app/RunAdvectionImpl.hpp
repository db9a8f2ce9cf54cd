#pragma once
/// \file RunAdvectionImpl.hpp
/// \brief The scalar-advection run: deck → domain, layout, data, scheme; the time loop.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "advection/ScalarAdvection.hpp"
#include "app/Progress.hpp"
#include "app/Run.hpp"
#include "app/RunSetup.hpp"
#include "io/AtomicFile.hpp"
#include "io/LineOut.hpp"
#include "io/Plotfile.hpp"
#include "io/RunLog.hpp"
#include "parallel/Mpi.hpp"
#include "setup/InitialScalarsImpl.hpp"

namespace cesf::app {

template <int D>
RunSummary runAdvection(const io::Deck& deck, const RunOptions& opts) {
  using clock = std::chrono::steady_clock;
  const auto wallStart = clock::now();
  // Step 1. Geometry, boundary conditions and the box layout.
  const std::size_t ns = deck.count("scalar");
  const PhysBC<D> bc = makePhysBC<D>(deck, std::vector<Parity>(ns, Parity::scalar()));
  const ProblemDomain<D> domain = makeDomain<D>(deck, bc);
  const BoxLayout<D> layout(domain, static_cast<int>(deck.getInt("grid.max_box_size")), mpi::size());

  // Step 2. The scheme and its prescribed velocity.
  const auto velocity = advection::makeVelocityField(velocitySpec(deck));
  advection::ScalarAdvection<D> scheme(*velocity, advectionOptions(deck), bc);

  // Step 3. Initial data.
  std::vector<std::string> names;
  for (std::size_t s = 0; s < ns; ++s) names.push_back(deck.getString("scalar[" + std::to_string(s) + "].name"));
  LevelData<D> phi(layout, static_cast<int>(ns), scheme.ghostWidth());
  setup::fillInitialScalars(phi, deck);

  // Step 4. The run folder's outputs.
  RunSummary sum;
  sum.dim = D;
  sum.ranks = mpi::size();
  sum.cells = layout.numCells();
  OutputSchedule out(deck, opts.outDir);
  long lastOutput = -1;
  auto writeOutputs = [&](long step, Real t, Real dt) {
    lastOutput = step;
    const std::string plt = out.plotName(step);
    io::writePlotfile<D>(out.path(plt), {io::PlotLevel<D>{&phi, dt, 1}}, names, t, step);
    sum.files.push_back(plt);
    if (out.hasLineOut()) {
      const std::string lo = out.lineOutName(step);
      io::writeLineOut<D>(out.path(lo), phi, names, out.lineStart(), out.lineEnd(), out.linePoints(), t);
      sum.files.push_back(lo);
    }
  };
  const std::vector<Real> initial = conservedTotals(phi);

  const Real tEnd = deck.getReal("run.t_end"), cfl = deck.getReal("run.cfl");
  const long maxSteps = deck.getInt("run.max_steps");
  io::RunLog log(out.path("run.log"), opts.echoLog);
  log.header(fmt::format("cesf scalar advection, dim {}, {} cells in {} boxes on {} ranks, scheme {}", D, sum.cells,
                         layout.size(), sum.ranks, deck.getString("advection.scheme")));
  ProgressBar bar(opts.progress && mpi::isRoot());

  // Step 5. The time loop.
  Real t = 0, dt = 0;
  long step = 0;
  writeOutputs(step, t, dt);
  while (t < tEnd * (1 - 1e-14) && step < maxSteps) {
    const auto t0 = clock::now();
    const Real dtStable1 = scheme.stableDt(phi, t, 1.0);  // the step at CFL number 1
    dt = std::min(cfl * dtStable1, tEnd - t);
    scheme.advance(phi, t, dt);
    t = (tEnd - t - dt <= 0) ? tEnd : t + dt;
    ++step;
    sum.cellUpdates += static_cast<double>(sum.cells);
    checkFinite(phi, names, step, t);
    const double wallStep = std::chrono::duration<double>(clock::now() - t0).count();
    log.step(step, t, dt, dt / dtStable1, sum.cells, wallStep);
    if (out.plotDue(step, t)) writeOutputs(step, t, dt);
    bar.update(t / tEnd, t, step);
  }
  bar.finish();
  if (lastOutput != step) writeOutputs(step, t, dt);  // the final state, always

  // Step 6. The summary: steps, wall time, cell-updates per second, conservation drift.
  const std::vector<Real> final = conservedTotals(phi);
  for (std::size_t s = 0; s < ns; ++s) sum.totals.push_back({names[s], initial[s], final[s]});
  sum.steps = step;
  sum.tFinal = t;
  sum.wallSeconds = std::chrono::duration<double>(clock::now() - wallStart).count();
  log.footer(fmt::format("done: {} steps to t = {:.6g} in {}, {:.3g} cell-updates/s", step, t,
                         formatDuration(sum.wallSeconds), sum.cellUpdatesPerSecond()));
  if (mpi::isRoot()) io::writeFileAtomic(out.path("summary.json"), sum.json());
  return sum;
}

}  // namespace cesf::app
