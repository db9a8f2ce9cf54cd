#pragma once
/// \file RunCoupledImpl.hpp
/// \brief The coupled run (run.physics = "coupled"): the [riemann] problem's two sides
/// as two phases (fluid, solid or vacuum) of one level, the coupled step of §2
/// (coupling/CoupledLevel.hpp), plotfiles with the fractions, each phase's fields and the
/// mixture's, and a per-phase ledger in summary.json.

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/Run.hpp"
#include "app/RunSetup.hpp"
#include "app/TimeLoop.hpp"
#include "coupling/CoupledLevel.hpp"
#include "coupling/Phases.hpp"
#include "fluid/FluidIntegrator.hpp"
#include "materials/FluidState.hpp"
#include "materials/MaterialsSchema.hpp"
#include "parallel/Mpi.hpp"
#include "setup/RiemannDeck.hpp"
#include "setup/Shape.hpp"
#include "solid/SolidDiagnostics.hpp"
#include "solid/SolidInit.hpp"

namespace cesf::app {

namespace detail {

/// The [[material]] named `name` of a validated deck.
inline materials::MaterialDef coupledMaterial(const io::Deck& deck, const std::string& name) {
  for (auto& m : materials::buildMaterials(deck.resolved()))
    if (m.name == name) return m;
  throw InputError(fmt::format("[riemann] names the material \"{}\", which no [[material]] declares", name));
}

/// One side of the [riemann] problem as a phase of the level, and its conserved state.
template <int D>
coupling::CoupledPhase<D> coupledPhase(const io::Deck& deck, const setup::RiemannSide& side, const BoxLayout<D>& layout,
                                       const std::array<std::array<BCKind, 2>, D>& kinds, std::vector<Real>& U,
                                       const materials::Mat3& R) {
  coupling::CoupledPhase<D> p;
  p.name = side.material;
  p.rigid = side.isRigid();
  if (side.isVacuum() || side.isRigid()) return p;
  const materials::MaterialDef m = coupledMaterial(deck, side.material);
  if (m.solid) {
    auto model = std::dynamic_pointer_cast<const materials::ElasticPlasticSolid>(m.solid);
    if (!model) throw InputError(fmt::format("material \"{}\" is not an elastic-plastic solid", m.name));
    auto phys = std::make_shared<const solid::SolidPhysics>(model, solid::SolidOptions{});
    U.resize(solid::kNumCons);
    solid::storeConserved(materials::toConserved(solid::rotated(solid::sideState(*model, side), R)), U.data());
    p.material = std::make_unique<coupling::PhysicsPhase<D, solid::SolidPhysics>>(layout, phys, kinds);
  } else {
    auto phys = std::make_shared<const fluid::FluidPhysics>(m.fluid, fluid::FluidOptions{});
    materials::FluidPrimitive w;
    w.rho = *side.rho;
    w.v = R * side.v;  // the tube frame's velocity in the grid (eq. 126)
    w.p = side.p ? *side.p : m.fluid->pressure(*side.rho, *side.e);
    w.Q = side.Q;
    const materials::FluidConserved c = materials::toConserved(*m.fluid, w);
    U = {c.rho, c.mom(0), c.mom(1), c.mom(2), c.rhoE, c.rhoQ};
    p.material = std::make_unique<coupling::PhysicsPhase<D, fluid::FluidPhysics>>(layout, phys, kinds);
  }
  return p;
}

}  // namespace detail

template <int D>
RunSummary runCoupled(const io::Deck& deck, const RunOptions& opts) {
  // Step 1. Geometry, boundaries, the [riemann] sides as the two phases.
  const PhysBC<D> bc = makePhysBC<D>(deck, std::vector<Parity>(1, Parity::scalar()));
  const ProblemDomain<D> domain = makeDomain<D>(deck, bc);
  std::array<std::array<BCKind, 2>, D> kinds;
  for (int d = 0; d < D; ++d) kinds[d] = {bc.kind(d, 0), bc.kind(d, 1)};
  const BoxLayout<D> layout(domain, static_cast<int>(deck.getInt("grid.max_box_size")), mpi::size());
  const setup::RiemannSetup r = setup::readRiemann(deck);
  // The tube's frame: along x, or along coupled.normal (the sides' states rotated by R).
  materials::Vec3 normal(1, 0, 0);
  if (deck.has("coupled.normal")) {
    const auto nv = deck.getReals("coupled.normal");
    normal = materials::Vec3(nv[0], nv[1], nv[2]).normalized();
  }
  const bool oblique = deck.has("coupled.normal");
  const materials::Mat3 R = oblique ? solid::tubeRotation(normal) : materials::Mat3::Identity();
  std::array<std::vector<Real>, 2> U0;
  std::array<coupling::CoupledPhase<D>, 2> phases = {detail::coupledPhase<D>(deck, r.left, layout, kinds, U0[0], R),
                                                     detail::coupledPhase<D>(deck, r.right, layout, kinds, U0[1], R)};
  std::array<std::string, 2> names = {phases[0].name, phases[1].name};
  if (names[0] == names[1]) names[1] += "_right";  // one material on both sides: two phases
  coupling::CoupledOptions co;
  co.vof.floor = deck.getReal("coupled.vof_floor");
  co.vof.reconstruction = &interface::interfaceReconstruction(deck.getString("coupled.interface_reconstruction"));
  co.contact = deck.getString("coupled.contact") == "slip" ? coupling::SolidContact::Slip : coupling::SolidContact::Stick;
  co.velocityCorrection = deck.getBool("coupled.velocity_correction");
  co.curlDiffusion = deck.getReal("coupled.curl_diffusion");
  co.interfaceVelocity = deck.getString("coupled.interface_velocity") == "cells" ? coupling::InterfaceVelocityRule::Cells
                                                                                 : coupling::InterfaceVelocityRule::Neighbourhood;
  const interface::VofOptions& vo = co.vof;
  coupling::CoupledLevel<D> level(layout, std::move(phases), kinds, co);

  // Step 2. Initial data: the plane n·x = x0, exact cut fractions (linear in x along x,
  // the half-space's for a normal); each phase's state where it is, its absent state
  // elsewhere.
  const setup::HalfSpace leftSide({normal(0), normal(1), normal(2)}, r.x0);
  for (int l = 0; l < level.fractions().numLocal(); ++l) {
    const View L = level.fractions()[l].view();
    forEachCell(level.fractions().validBox(l), [&](int i, int j, int k) {
      Real a;
      if (oblique) {
        const int idx[3] = {i, j, k};
        setup::Point plo{0, 0, 0}, phi{0, 0, 0};
        for (int d = 0; d < D; ++d) {
          plo[d] = domain.faceCoord(d, idx[d]);
          phi[d] = plo[d] + domain.dx(d);
        }
        a = leftSide.exactFraction(plo, phi, D);
      } else {
        const Real lo = domain.faceCoord(0, i);
        a = std::clamp((r.x0 - lo) / domain.dx(0), 0.0, 1.0);
      }
      if (a <= vo.floor) a = 0;  // eq. (27) on the initial data too: a plane on a face
      if (a >= 1 - vo.floor) a = 1;  // gives 0 and 1, not their roundings
      L(i, j, k, 0) = a;
      L(i, j, k, 1) = 1 - a;
      for (int ph = 0; ph < 2; ++ph) {
        coupling::MaterialPhase<D>* m = level.material(ph);
        if (!m) continue;
        std::vector<Real> absent(m->nComp());
        m->absentConserved(absent.data());
        const bool here = ph == 0 ? a > 0 : a < 1;
        const View u = m->U()[l].view();
        for (int c = 0; c < m->nComp(); ++c) u(i, j, k, c) = here ? U0[ph][c] : absent[c];
      }
    });
  }

  // Step 3. Plot fields: the fractions, the mixture's ρ, v, P, σ_xx (volume-weighted; v
  // mass-weighted), and each material phase's ρ, v_x, P.
  std::vector<std::string> plotNames = {"fraction_" + names[0], "fraction_" + names[1], "density", "velocity_x",
                                        "velocity_y", "velocity_z", "pressure", "sigma_xx"};
  for (int ph = 0; ph < 2; ++ph)
    if (level.material(ph))
      for (const char* f : {"density", "velocity_x", "pressure"}) plotNames.push_back(names[ph] + "_" + f);
  LevelData<D> plot(layout, static_cast<int>(plotNames.size()), 0);
  auto fillPlot = [&] {
    for (int l = 0; l < plot.numLocal(); ++l) {
      const View P = plot[l].view();
      const ConstView L = level.fractions()[l].constView();
      plot[l].setVal(0);
      forEachCell(plot.validBox(l), [&](int i, int j, int k) {
        P(i, j, k, 0) = L(i, j, k, 0);
        P(i, j, k, 1) = L(i, j, k, 1);
      });
      int col = 8;
      for (int ph = 0; ph < 2; ++ph) {
        coupling::MaterialPhase<D>* m = level.material(ph);
        if (!m) continue;
        const ConstView u = m->U()[l].constView();
        forEachCell(plot.validBox(l), [&](int i, int j, int k) {
          const Real a = L(i, j, k, ph);
          Real pressure = 0, sxx = 0;
          const Real rho = u(i, j, k, 0);
          const materials::Vec3 v = m->velocity(l, i, j, k);
          if (a > 0) {
            // A state without a stress (the state of a failed step) is plotted as NaN.
            try {
              const materials::Mat3 sigma = m->stress(l, i, j, k);
              sxx = sigma(0, 0);
              pressure = -sigma.trace() / 3;
            } catch (const RunError&) {
              sxx = pressure = std::numeric_limits<Real>::quiet_NaN();
            }
          }
          // The mixture (cell averages over both phases) and the phase's own fields.
          P(i, j, k, 2) += a * rho;
          for (int c = 0; c < 3; ++c) P(i, j, k, 3 + c) += a * rho * v(c);
          P(i, j, k, 6) += a * pressure;
          P(i, j, k, 7) += a * sxx;
          P(i, j, k, col) = a > 0 ? rho : 0;
          P(i, j, k, col + 1) = a > 0 ? v(0) : 0;
          P(i, j, k, col + 2) = a > 0 ? pressure : 0;
        });
        col += 3;
      }
      forEachCell(plot.validBox(l), [&](int i, int j, int k) {
        const Real rho = P(i, j, k, 2);
        for (int c = 0; c < 3; ++c) P(i, j, k, 3 + c) = rho > 0 ? P(i, j, k, 3 + c) / rho : 0;
      });
    }
  };

  // Step 4. Outputs, the log, the totals of both phases (their names prefixed).
  RunSummary sum = startSummary(layout);
  OutputSchedule out(deck, opts.outDir);
  io::RunLog log(out.path("run.log"), opts.echoLog);
  log.header(fmt::format("cesf coupled, dim {}, {} cells in {} boxes on {} ranks, phases {} | {} at x0 = {}", D,
                         sum.cells, layout.size(), sum.ranks, names[0], names[1], r.x0));
  std::array<std::vector<std::string>, 2> componentNames;  // each phase's conserved components
  std::vector<std::string> totalNames;
  for (int ph = 0; ph < 2; ++ph) {
    if (!level.material(ph)) continue;
    for (const std::string& c : level.material(ph)->kind() == coupling::SideKind::Solid ? solid::conservedNames()
                                                                                        : fluid::conservedNames())
      componentNames[ph].push_back(names[ph] + "." + c);
    for (const std::string& c : componentNames[ph]) totalNames.push_back(c);
  }
  auto totals = [&] {
    std::vector<Real> t;
    for (int ph = 0; ph < 2; ++ph)
      for (Real x : level.totals(ph)) t.push_back(x);
    return t;
  };
  long interfaceCells = 0, separated = 0;
  std::vector<double> hInterface = {0.0};
  // The ledger: per phase, initial totals; after each step the residual
  // max_c |total − (initial − boundary outflow − interface outflow)| / scale_c over ρ, ρv,
  // ρE (scale: |initial| + |outflow| + |interface|, with ρ's for the momentum), into
  // run.log and, with its largest value, summary.json.
  std::array<std::vector<Real>, 2> initial;
  for (int ph = 0; ph < 2; ++ph) initial[ph] = level.totals(ph);
  std::vector<double> hResidual = {0.0};
  // The smallest nonzero fraction a phase had after any step (the cut cells the step
  // handled at the run's CFL number, §2: no step reduction for small cells).
  Real minFraction = 1;
  auto smallestFraction = [&] {
    Real m = 1;
    for (int l = 0; l < level.fractions().numLocal(); ++l) {
      const ConstView L = level.fractions()[l].constView();
      forEachCell(level.fractions().validBox(l), [&](int i, int j, int k) {
        for (int ph = 0; ph < 2; ++ph)
          if (L(i, j, k, ph) > 0) m = std::min(m, L(i, j, k, ph));
      });
    }
    return mpi::allMin(m);
  };
  auto residual = [&] {
    Real worst = 0;
    for (int ph = 0; ph < 2; ++ph) {
      if (!level.material(ph)) continue;
      const std::vector<Real> now = level.totals(ph);
      const std::vector<Real>& o = level.boundaryOutflow(ph);
      const std::vector<Real>& x = level.interfaceOutflow(ph);
      for (int c = 0; c < 5; ++c) {
        const Real scale = std::fabs(initial[ph][c]) + std::fabs(o[c]) + std::fabs(x[c]) + std::fabs(initial[ph][0]);
        worst = std::max(worst, std::fabs(now[c] - (initial[ph][c] - o[c] - x[c])) / scale);
      }
    }
    return worst;
  };

  // Step 5. The time loop (§5.4's step, the coupled step of §2); a deficit the
  // redistribution could not place, or an F^B that could not be estimated, stops the run.
  runTimeLoop(
      deck, opts, out, log, sum, totalNames, [&] { return level.stableDt(1.0); },
      [&](Real dt) {
        const coupling::CoupledStepReport rep = level.advance(dt);
        interfaceCells += rep.interfaceCells;
        separated += rep.separatedCells;
        hInterface.push_back(static_cast<double>(rep.interfaceCells));
        if (rep.unresolvedFB > 0)
          throw RunError(fmt::format("{} cells have an interface aperture A^B but no boundary flux F^B to estimate "
                                     "from (§6.2.2)",
                                     rep.unresolvedFB));
        for (int ph = 0; ph < 2; ++ph)
          for (std::size_t c = 0; c < rep.unplaced[ph].size(); ++c)
            if (rep.unplaced[ph][c] != 0)  // a level-wide sum: the same on every rank
              throw RunError(fmt::format("a mass deficit of {} found no neighbour of its phase to receive it: "
                                         "conservation would be lost",
                                         componentNames[ph][c]));
      },
      [&](long step, Real t) {
        for (int ph = 0; ph < 2; ++ph)
          if (level.material(ph))
            checkFinite(level.material(ph)->U(), componentNames[ph], step, t);
        const Real r = residual();
        hResidual.push_back(r);
        minFraction = std::min(minFraction, smallestFraction());
        log.line(fmt::format("# ledger after step {}: largest relative residual of mass, momentum and energy {:.3e}",
                             step, r));
        // Lost conservation is a failed run: 1e-10 is far above the round-off of the
        // sums (1e-16 per term, a few thousand cells and steps) and far below any real leak.
        if (!(r <= 1e-10))
          throw RunError(fmt::format("the ledger does not balance after step {} (t = {:.6g}): relative residual "
                                     "{:.3e} of mass, momentum or energy",
                                     step, t, r));
      },
      [&](long step, Real t, Real dt) {
        mpi::collectively(fillPlot);  // a state the plot cannot evaluate fails on every rank
        writeStepOutputs(out, plot, plotNames, step, t, dt, sum);
      },
      totals,
      [&] {
        // The ledger: what each phase lost through the domain's ends and through its
        // interfaces, and the largest residual over the run.
        std::size_t idx = 0;
        for (int ph = 0; ph < 2; ++ph) {
          if (!level.material(ph)) continue;
          const std::vector<Real>& o = level.boundaryOutflow(ph);
          const std::vector<Real>& x = level.interfaceOutflow(ph);
          for (std::size_t c = 0; c < o.size(); ++c, ++idx) {
            sum.metrics.push_back({"ledger." + totalNames[idx] + ".boundary_outflow", o[c]});
            sum.metrics.push_back({"ledger." + totalNames[idx] + ".interface_outflow", x[c]});
          }
        }
        sum.metrics.push_back({"ledger.residual_max", *std::max_element(hResidual.begin(), hResidual.end())});
        sum.metrics.push_back({"coupled.smallest_fraction", minFraction});
        sum.series.push_back({"ledger.residual", hResidual});
        sum.metrics.push_back({"coupled.interface_cell_steps", static_cast<double>(interfaceCells)});
        sum.metrics.push_back({"coupled.separated_cell_steps", static_cast<double>(separated)});
        sum.series.push_back({"coupled.interface_cells", hInterface});
      });
  return sum;
}

}  // namespace cesf::app
