#pragma once
/// \file RunFluidImpl.hpp
/// \brief The single-phase fluid run: deck → material, domain, layout, initial data; the
/// time loop of §4.2 with the CFL step of §5.4; plotfiles with the primitive fields.

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "app/Progress.hpp"
#include "app/Run.hpp"
#include "app/RunSetup.hpp"
#include "app/TimeLoop.hpp"
#include "fluid/FluidInitImpl.hpp"
#include "fluid/FluidIntegratorImpl.hpp"
#include "io/AtomicFile.hpp"
#include "io/LineOut.hpp"
#include "io/Plotfile.hpp"
#include "io/RunLog.hpp"
#include "materials/MaterialsSchema.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::app {

/// The fluid options of a validated deck's [fluid] section.
fluid::FluidOptions fluidOptions(const io::Deck& deck);
/// The EOS of the deck's fluid.material.
std::shared_ptr<const materials::FluidEos> fluidEos(const io::Deck& deck);

/// Conserved fields followed by velocity and pressure, for plotfiles and line-outs.
template <int D>
void fillPlotFields(const LevelData<D>& U, LevelData<D>& plot, const materials::FluidEos& eos) {
  using namespace fluid;
  for (int l = 0; l < U.numLocal(); ++l) {
    const auto u = U[l].constView();
    const auto p = plot[l].view();
    forEachCell(U.validBox(l), [&](int i, int j, int k) {
      for (int n = 0; n < kNumCons; ++n) p(i, j, k, n) = u(i, j, k, n);
      const Real rho = u(i, j, k, URHO);
      Real v2 = 0;
      for (int c = 0; c < 3; ++c) {
        const Real v = u(i, j, k, UMX + c) / rho;
        p(i, j, k, kNumCons + c) = v;
        v2 += v * v;
      }
      const Real e = u(i, j, k, UENER) / rho - 0.5 * v2 - u(i, j, k, URHOQ) / rho;
      // A state without a pressure (ρ ≤ 0 or 𝓔 < 0: the state of a failed step) is
      // plotted with P = NaN; the next step's primitives stop the run there.
      try {
        p(i, j, k, kNumCons + 3) = eos.pressure(rho, e);
      } catch (const RunError&) {
        p(i, j, k, kNumCons + 3) = std::numeric_limits<Real>::quiet_NaN();
      }
    });
  }
}

template <int D>
RunSummary runFluid(const io::Deck& deck, const RunOptions& opts) {
  // Step 1. Material, options, geometry, boundary conditions and the box layout.
  const auto eos = fluidEos(deck);
  const fluid::FluidPhysics phys(eos, fluidOptions(deck));
  const PhysBC<D> bc = makePhysBC<D>(deck, fluid::fluidParities());
  const ProblemDomain<D> domain = makeDomain<D>(deck, bc);
  const BoxLayout<D> layout(domain, static_cast<int>(deck.getInt("grid.max_box_size")), mpi::size());
  fluid::FluidIntegrator<D> integrator(phys, bc);

  // Step 2. Initial data (cell averages).
  LevelData<D> U(layout, fluid::kNumCons, fluid::FluidIntegrator<D>::ghostWidth());
  fluid::fillFluidInit(U, deck, *eos);
  std::vector<std::string> names = fluid::conservedNames();
  std::vector<std::string> plotNames = names;
  for (const char* n : {"velocity_x", "velocity_y", "velocity_z", "pressure"}) plotNames.push_back(n);
  LevelData<D> plot(layout, static_cast<int>(plotNames.size()), 0);

  // Step 3. Outputs.
  RunSummary sum = startSummary(layout);
  OutputSchedule out(deck, opts.outDir);
  auto writeOutputs = [&](long step, Real t, Real dt) {
    mpi::collectively([&] { fillPlotFields(U, plot, *eos); });  // fails on every rank, or on none
    writeStepOutputs(out, plot, plotNames, step, t, dt, sum);
  };
  io::RunLog log(out.path("run.log"), opts.echoLog);
  log.header(fmt::format("cesf fluid, dim {}, {} cells in {} boxes on {} ranks, {} + {}, material {}", D, sum.cells,
                         layout.size(), sum.ranks, deck.getString("fluid.reconstruction"),
                         deck.getString("fluid.riemann_solver"), deck.getString("fluid.material")));

  // Step 4. The time loop: CFL step (§5.4), the unsplit step (eqs. 53–63); the summary
  // with the conservation drift of mass, momentum, energy and ρQ.
  runTimeLoop(
      deck, opts, out, log, sum, names, [&] { return integrator.stableDt(U, 1.0); },
      [&](Real dt) { integrator.advance(U, dt); }, [&](long step, Real t) { checkFinite(U, names, step, t); },
      writeOutputs, [&] { return integrator.totals(U); },
      [&] { addTimers(sum, integrator.timers()); });
  return sum;
}

}  // namespace cesf::app
