#pragma once
/// \file RunSolidImpl.hpp
/// \brief The single-phase solid run: deck → material, domain, layout, initial data; the
/// time loop of §4.2 with the solid's Physics (§5.2–5.3.3, §6.2.3); plotfiles with the
/// stress; the constraints of §6.2.3–6.2.4 measured after every step (summary.json).

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "app/Run.hpp"
#include "app/RunSetup.hpp"
#include "app/TimeLoop.hpp"
#include "hydro/LevelIntegrator.hpp"
#include "materials/ElasticSolid.hpp"
#include "parallel/Mpi.hpp"
#include "solid/CurlCorrection.hpp"
#include "solid/SolidDiagnostics.hpp"
#include "solid/SolidInit.hpp"
#include "solid/SolidPhysics.hpp"

namespace cesf::app {

/// The solid options of a validated deck's [solid] section.
solid::SolidOptions solidOptions(const io::Deck& deck);
/// The model of the deck's solid.material.
std::shared_ptr<const materials::ElasticPlasticSolid> solidModel(const io::Deck& deck);

template <int D>
RunSummary runSolid(const io::Deck& deck, const RunOptions& opts) {
  // Step 1. Material, options, geometry, boundary conditions and the box layout.
  const auto model = solidModel(deck);
  const solid::SolidPhysics phys(model, solidOptions(deck));
  const PhysBC<D> bc = makePhysBC<D>(deck, solid::SolidPhysics::parities());
  const ProblemDomain<D> domain = makeDomain<D>(deck, bc);
  const BoxLayout<D> layout(domain, static_cast<int>(deck.getInt("grid.max_box_size")), mpi::size());
  hydro::LevelIntegrator<D, solid::SolidPhysics> integrator(phys, bc);
  const Real curlNu = deck.getReal("solid.curl_diffusion");

  // Step 2. Initial data (cell averages) and the plot fields.
  LevelData<D> U(layout, solid::kNumCons, solid::SolidPhysics::kGhost);
  solid::fillSolidInit(U, deck, *model);
  const std::vector<std::string> names = solid::conservedNames();
  std::vector<std::string> plotNames = names;
  for (const std::string& n : solid::derivedNames()) plotNames.push_back(n);
  LevelData<D> plot(layout, static_cast<int>(plotNames.size()), 0);

  // Step 3. Outputs.
  RunSummary sum = startSummary(layout);
  OutputSchedule out(deck, opts.outDir);
  auto writeOutputs = [&](long step, Real t, Real dt) {
    mpi::collectively([&] { solid::fillPlotFields(U, plot, *model); });  // fails on every rank, or on none
    writeStepOutputs(out, plot, plotNames, step, t, dt, sum);
  };
  io::RunLog log(out.path("run.log"), opts.echoLog);
  log.header(fmt::format("cesf solid, dim {}, {} cells in {} boxes on {} ranks, {}{}, material {}", D, sum.cells,
                         layout.size(), sum.ranks, deck.getString("solid.reconstruction"),
                         deck.getBool("solid.flattening") ? " with flattening" : "",
                         deck.getString("solid.material")));
  if (deck.getString("solid.init.kind") == "wave") {
    const solid::SolidWave w = solid::solidWave<D>(*model, deck, domain);
    log.header(fmt::format("{} wave: speed {:.17g} km/s, polarization ({:.6g}, {:.6g}, {:.6g}), period {:.17g} us",
                           deck.getString("solid.init.wave"), w.c, w.p(0), w.p(1), w.p(2), w.period()));
  }

  // Step 4. The constraints after every step (ghosts filled for ∇×gᵀ): their history in
  // summary.json's "series", their maxima over the run in "metrics".
  std::vector<double> hDetg, hCurl, hDetFp;
  auto measure = [&] {
    integrator.fillGhosts(U);
    const solid::SolidConstraints c = solid::solidConstraints(U, *model);
    hDetg.push_back(c.detgError);
    hCurl.push_back(c.curlL1);
    hDetFp.push_back(c.detFpError);
  };
  measure();

  // Step 5. The time loop: CFL step (§5.4), the unsplit step (eqs. 53–63) with the plastic
  // return and constraint corrections; a non-finite value or ρ ≤ 0 stops the run.
  runTimeLoop(
      deck, opts, out, log, sum, names, [&] { return integrator.stableDt(U, 1.0); },
      [&](Real dt) {
        integrator.advance(U, dt);
        // The ∇×gᵀ correction (§6.2.3): a level pass with fresh ghosts after the step;
        // then det g relaxed again, since the correction changed g.
        if (curlNu > 0) {
          integrator.fillGhosts(U);
          solid::curlCorrection(U, curlNu);
          for (int l = 0; l < U.numLocal(); ++l) phys.relaxDetG(U.validBox(l), U[l].view());
        }
      },
      [&](long step, Real t) {
        checkFinite(U, names, step, t);
        checkPositive(U, solid::URHO, "density", step, t);
        measure();
      },
      writeOutputs, [&] { return integrator.totals(U); },
      [&] {
        addTimers(sum, integrator.timers());
        auto maxOf = [](const std::vector<double>& h) { return *std::max_element(h.begin(), h.end()); };
        sum.metrics.push_back({"constraint.detg_error_max", maxOf(hDetg)});
        sum.metrics.push_back({"constraint.curl_g_L1_max", maxOf(hCurl)});
        sum.metrics.push_back({"constraint.detFp_error_max", maxOf(hDetFp)});
        sum.metrics.push_back({"constraint.detg_error_final", hDetg.back()});
        sum.metrics.push_back({"constraint.curl_g_L1_final", hCurl.back()});
        sum.metrics.push_back({"constraint.detFp_error_final", hDetFp.back()});
        sum.series.push_back({"constraint.detg_error", hDetg});
        sum.series.push_back({"constraint.curl_g_L1", hCurl});
        sum.series.push_back({"constraint.detFp_error", hDetFp});
      });
  return sum;
}

}  // namespace cesf::app
