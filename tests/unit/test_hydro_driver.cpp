// The CTU driver of hydro/ and its contract: the concept, a mock phase run through the
// level integrator (reproducing the scalar CTU kernel), the parts of a step called apart,
// and the masks a coupled update sets.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "advection/AdvectionKernels.hpp"
#include "fluid_test_helpers.hpp"
#include "hydro/LevelIntegratorImpl.hpp"
#include "hydro_mock_physics.hpp"

using namespace cesf;
using hydrotest::PassiveAdvection;

namespace {

/// PassiveAdvection without its flux hook, and without kNumCarried.
struct NoFluxRow : PassiveAdvection {
  void fluxRow() = delete;
};
struct NoCarried {
  static constexpr int kNumCons = 3, kNumPrim = 3, kNumAux = 0, kGhost = 2;
};

template <int D>
ProblemDomain<D> periodicUnit(int n) {
  IntVect<D> hi = IntVect<D>::uniform(n - 1);
  std::array<bool, D> per;
  per.fill(true);
  std::array<Real, D> lo{}, dx;
  dx.fill(Real(1) / n);
  return ProblemDomain<D>(Box<D>(IntVect<D>::zero(), hi), per, lo, dx);
}

template <int D>
PhysBC<D> periodicBC() {
  std::array<std::array<BCKind, 2>, D> k;
  for (auto& s : k) s = {BCKind::Periodic, BCKind::Periodic};
  return PhysBC<D>(k, PassiveAdvection::parities());
}

/// Three smooth periodic profiles (different per component), cell-centre values.
template <int D>
void fillSmooth(LevelData<D>& U) {
  const auto& dom = U.domain();
  for (int l = 0; l < U.numLocal(); ++l) {
    const View u = U[l].view();
    forEachCell(U.validBox(l), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      Real x[3] = {0, 0, 0};
      for (int d = 0; d < D; ++d) x[d] = (idx[d] + 0.5) * dom.dx(d);
      const Real s = std::sin(2 * std::numbers::pi * (x[0] + x[1] + x[2]));
      u(i, j, k, 0) = 1 + 0.5 * s;
      u(i, j, k, 1) = x[0] < 0.5 ? 1.0 : 0.0;  // a step: the limiter matters
      u(i, j, k, 2) = s * s;
    });
  }
}

/// Advances a copy of U with the dedicated scalar CTU kernel of advection/ (van Leer
/// limiter, the mock's constant velocity on every face).
template <int D>
void scalarCTU(LevelData<D>& U, const PhysBC<D>& bc, const PassiveAdvection& p, Real dt, int steps) {
  advection::AdvectionWorkspace ws;
  for (int s = 0; s < steps; ++s) {
    U.exchange();
    bc.fill(U);
    for (int l = 0; l < U.numLocal(); ++l) {
      std::array<FArray<D>, D> uf;
      std::array<ConstView, D> uv;
      for (int d = 0; d < D; ++d) {
        uf[d].define(surroundingNodes(grow(U.validBox(l), 1), d), 1, p.a[d]);
        uv[d] = uf[d].constView();
      }
      advection::ctuAdvanceBox<D>(U.validBox(l), U[l].view(), 3, uv, U.domain().dx(), dt,
                                  advection::Limiter::VanLeer, ws);
    }
  }
}

template <int D>
Real maxDiff(const LevelData<D>& A, const LevelData<D>& B) {
  Real m = 0;
  for (int l = 0; l < A.numLocal(); ++l) {
    const ConstView a = A[l].constView(), b = B[l].constView();
    forEachCell(A.validBox(l), [&](int i, int j, int k) {
      for (int n = 0; n < A.nComp(); ++n) m = std::max(m, std::fabs(a(i, j, k, n) - b(i, j, k, n)));
    });
  }
  return m;
}

template <int D>
void checkMockAgainstScalarKernel() {
  const ProblemDomain<D> dom = periodicUnit<D>(16);
  const BoxLayout<D> layout(dom, 8, 1);
  const PhysBC<D> bc = periodicBC<D>();
  PassiveAdvection phys;
  hydro::LevelIntegrator<D, PassiveAdvection> integ(phys, bc);
  LevelData<D> U(layout, 3, PassiveAdvection::kGhost), V(layout, 3, PassiveAdvection::kGhost);
  fillSmooth(U);
  fillSmooth(V);
  const std::vector<Real> t0 = integ.totals(U);
  const Real dt = integ.stableDt(U, 0.9);
  const int steps = 20;
  for (int s = 0; s < steps; ++s) integ.advance(U, dt);
  scalarCTU(V, bc, phys, dt, steps);
  const Real diff = maxDiff(U, V);
  // The two codes evaluate the same expressions except for association: the scalar kernel
  // sums the directions' flux differences before subtracting them (eq. 53), the driver
  // subtracts them one by one, and in 3D it forms Δt/(3Δx) where the kernel forms
  // (Δt/Δx)/3. Each is a relative 2⁻⁵² ≈ 2.2e-16 per step on values of O(1); over 20
  // steps, allowing the limited scheme to double a perturbation once, ≤ 2·20·2·2.2e-16
  // ≈ 2e-14.
  INFO(fmt::format("max difference {:.3e}", diff));
  CHECK(diff <= 2e-14);
  // Conservation: Σ U V changes only by round-off (periodic box, ≤ 4096 cells of O(1)).
  const std::vector<Real> t1 = integ.totals(U);
  for (int n = 0; n < 3; ++n) CHECK(std::fabs(t1[n] - t0[n]) <= 1e-13 * std::max(Real(1), std::fabs(t0[n])));
}

}  // namespace

TEST_CASE("hydro: the concept accepts complete Physics and names what is missing", "[hydro]") {
  STATIC_REQUIRE(hydro::GodunovPhysics<PassiveAdvection, 1>);
  STATIC_REQUIRE(hydro::GodunovPhysics<PassiveAdvection, 3>);
  STATIC_REQUIRE(hydro::GodunovPhysics<fluid::FluidPhysics, 2>);
  STATIC_REQUIRE_FALSE(hydro::GodunovPhysics<NoFluxRow, 2>);
  STATIC_REQUIRE_FALSE(hydro::GodunovPhysics<NoCarried, 2>);
  STATIC_REQUIRE_FALSE(hydro::GodunovPhysics<int, 1>);
}

TEST_CASE("hydro: a mock phase through the level integrator reproduces the scalar CTU kernel", "[hydro]") {
  SECTION("1D") { checkMockAgainstScalarKernel<1>(); }
  SECTION("2D") { checkMockAgainstScalarKernel<2>(); }
  SECTION("3D") { checkMockAgainstScalarKernel<3>(); }
}

TEST_CASE("hydro: the mock phase converges at second order", "[hydro]") {
  // One period of the smooth component 0 along the diagonal in 2D; L1 errors against the
  // exact translate at 32² and 64²: the CTU scheme is second order (ratio → 4).
  auto err = [](int n) {
    const ProblemDomain<2> dom = periodicUnit<2>(n);
    const BoxLayout<2> layout(dom, 16, 1);
    const PhysBC<2> bc = periodicBC<2>();
    PassiveAdvection phys;
    phys.a = {1.0, 1.0, 0.0};
    hydro::LevelIntegrator<2, PassiveAdvection> integ(phys, bc);
    LevelData<2> U(layout, 3, 2);
    fillSmooth(U);
    LevelData<2> U0(layout, 3, 0);
    fillSmooth(U0);
    Real t = 0;
    while (t < 1 - 1e-14) {
      const Real dt = std::min(integ.stableDt(U, 0.8), 1 - t);
      integ.advance(U, dt);
      t += dt;
    }
    Real e = 0;
    for (int l = 0; l < U.numLocal(); ++l) {
      const ConstView a = U[l].constView(), b = U0[l].constView();
      forEachCell(U.validBox(l), [&](int i, int j, int k) { e += std::fabs(a(i, j, k, 0) - b(i, j, k, 0)); });
    }
    return e * dom.cellVolume();
  };
  const Real e32 = err(32), e64 = err(64);
  // Van Leer limiting clips the sine's extrema, which costs a little of the order: ≥ 1.8.
  CHECK(std::log2(e32 / e64) >= 1.8);
}

namespace {

/// A 3D fluid box with a blast (strong gradients, flattening active), reaction on.
std::string blastDeck(int dim, const char* qdot) {
  auto g = testing::unitGrid(dim, 12, "outflow", "reflecting");
  std::string text = testing::gasDeck(dim, g, "body_force = [0.3, -0.2, 0.1]", R"([fluid.init]
kind = "regions"
rho = 1.0
p = 0.1
Q = 0.5
[[fluid.init.region]]
rho = 2.0
p = 10.0
Q = 0.5
v = [0.3, 0.1, -0.2]
shape = { type = "sphere", center = [0.4, 0.45, 0.5], radius = 0.25 }
)");
  const std::string from = "Qdot0 = 0.0";
  text.replace(text.find(from), from.size(), std::string("Qdot0 = ") + qdot);
  return text;
}

}  // namespace

TEST_CASE("hydro: the parts of a step called apart reproduce advanceBox bit for bit", "[hydro]") {
  testing::FluidRun<3> run(blastDeck(3, "2.0"), {"grid.max_box_size=6"});
  run.runTo(0.01);  // a few steps: flattening and reaction are active
  LevelData<3> A(run.layout, fluid::kNumCons, 4), B(run.layout, fluid::kNumCons, 4);
  for (int l = 0; l < A.numLocal(); ++l) {
    A[l].copy(run.U[l], A[l].box(), 0, 0, fluid::kNumCons);
    B[l].copy(run.U[l], B[l].box(), 0, 0, fluid::kNumCons);
  }
  A.exchange();
  run.bc.fill(A);
  B.exchange();
  run.bc.fill(B);
  const Real dt = run.integrator.stableDt(A, 0.8);
  hydro::UnsplitGodunov<3, fluid::FluidPhysics> whole(run.phys), parts(run.phys);
  hydro::BoxFluxes<3> F;
  long differ = 0;
  for (int l = 0; l < A.numLocal(); ++l) {
    const auto& dx = A.domain().dx();
    whole.advanceBox(A.validBox(l), A[l].view(), dx, dt);
    FArray<3> U0(A.validBox(l), fluid::kNumCons);
    U0.copy(B[l], U0.box(), 0, 0, fluid::kNumCons);
    parts.computeFluxes(A.validBox(l), B[l].constView(), dx, dt, F);
    parts.update(A.validBox(l), B[l].view(), F, dx, dt);
    parts.sources(A.validBox(l), U0.constView(), B[l].view(), dt);
    for (int d = 0; d < 3; ++d)
      forEachCell(F.f[d].box(), [&](int i, int j, int k) {
        for (int n = 0; n < fluid::kNumCons; ++n)
          differ += F.f[d](IntVect<3>::fromIJK(i, j, k), n) != whole.fluxes().f[d](IntVect<3>::fromIJK(i, j, k), n);
      });
  }
  CHECK(differ == 0);
  CHECK(maxDiff(A, B) == 0);
  // The fluxes live on the face boxes of the cells.
  CHECK(F.f[1].box() == surroundingNodes(A.validBox(A.numLocal() - 1), 1));
}

namespace {

/// The blast of blastDeck (reaction rate qdot) in one 12-cell box run to t, its ghosts
/// filled for a step: the box, its spacing and a stable step at CFL 0.8.
template <int D>
struct OneBoxBlast {
  testing::FluidRun<D> run;
  Box<D> valid;
  std::array<Real, D> dx;
  Real dt;
  OneBoxBlast(const char* qdot, Real t) : run(blastDeck(D, qdot), {"grid.max_box_size=12"}) {
    run.runTo(t);
    REQUIRE(run.U.numLocal() == 1);
    valid = run.U.validBox(0);
    dx = run.U.domain().dx();
    run.U.exchange();
    run.bc.fill(run.U);
    dt = run.integrator.stableDt(run.U, 0.8);
  }
};

/// The number of face values of `a` and `b` that differ (bitwise), over every direction.
template <int D>
long differingFluxes(const hydro::BoxFluxes<D>& a, const hydro::BoxFluxes<D>& b, int nc) {
  long differ = 0;
  for (int d = 0; d < D; ++d) {
    REQUIRE(a.f[d].box() == b.f[d].box());
    forEachCell(a.f[d].box(), [&](int i, int j, int k) {
      const IntVect<D> f = IntVect<D>::fromIJK(i, j, k);
      for (int n = 0; n < nc; ++n) differ += !(a.f[d](f, n) == b.f[d](f, n));
    });
  }
  return differ;
}

}  // namespace

TEST_CASE("hydro 3D: the plane pipeline's fluxes do not depend on its slab, bit for bit", "[hydro]") {
  // The stages of the 3D step run as a pipeline along z (computeFluxes3D), each a fixed
  // number of planes behind the one it reads. A lag one plane too short reads a plane not
  // yet computed (zeros: a new driver each time) and changes the fluxes (the secondaries'
  // and the primitives' lags shortened by one fail here), and so does a workspace array
  // whose planes repeat one plane too soon (Workspace::define's rings: each of the five
  // shortened by one fails here, the solid's test likewise); a slab at least
  // the box's height runs the stages one after the other over the whole box, the
  // reference. The blast with reaction exercises the flattening (eqs. 74–78, reach 3) and
  // the tracing's source; the masks the restricted spans and the first-order switch.
  OneBoxBlast<3> blast("2.0", 0.01);
  auto& run = blast.run;
  const Box<3> valid = blast.valid;
  // A new driver for each: its workspace starts at zero, not at the last call's values.
  using CTU = hydro::UnsplitGodunov<3, fluid::FluidPhysics>;
  auto fluxes = [&](int slab, ConstView U, const hydro::CellMasks& masks) {
    CTU ctu(run.phys);
    REQUIRE(ctu.planeSlab() == CTU::kDefaultPlaneSlab);
    ctu.setPlaneSlab(slab);
    hydro::BoxFluxes<3> F;
    ctu.computeFluxes(valid, U, blast.dx, blast.dt, F, masks);
    return F;
  };
  const int whole = valid.size(2) + 2 * fluid::FluidPhysics::kGhost + 16;
  SECTION("without masks") {
    const hydro::BoxFluxes<3> ref = fluxes(whole, run.U[0].constView(), {});
    for (int slab : {1, 2, 3, 5})
      CHECK(differingFluxes(fluxes(slab, run.U[0].constView(), {}), ref, fluid::kNumCons) == 0);
  }
  SECTION("with a presence mask and first-order cells") {
    // Absent: the corner i + k >= 17 (poisoned), first order within 2 cells of it.
    FArray<3> present(grow(valid, 4), 1, 1.0), first(grow(valid, 1), 1, 0.0);
    FArray<3> poisoned(run.U[0].box(), fluid::kNumCons);
    poisoned.copy(run.U[0], poisoned.box(), 0, 0, fluid::kNumCons);
    forEachCell(present.box(), [&](int i, int j, int k) {
      if (i + k >= 17) {
        present(IntVect<3>::fromIJK(i, j, k)) = 0;
        poisoned(IntVect<3>::fromIJK(i, j, k), fluid::URHO) = -1;  // would stop primitives
      }
    });
    forEachCell(first.box(), [&](int i, int j, int k) {
      if (i + k >= 15 && i + k < 17) first(IntVect<3>::fromIJK(i, j, k)) = 1;
    });
    const hydro::CellMasks masks{present.constView(), first.constView()};
    const hydro::BoxFluxes<3> ref = fluxes(whole, poisoned.constView(), masks);
    for (int slab : {1, 2, 4})
      CHECK(differingFluxes(fluxes(slab, poisoned.constView(), masks), ref, fluid::kNumCons) == 0);
  }
  CTU ctu(run.phys);
  CHECK_THROWS_AS(ctu.setPlaneSlab(0), std::exception);
}

TEST_CASE("hydro: masks: nothing is computed where a phase is absent, first order where asked", "[hydro]") {
  OneBoxBlast<2> blast("0.0", 0.005);
  auto& run = blast.run;
  const Box<2> valid = blast.valid;
  const auto dx = blast.dx;
  const Real dt = blast.dt;
  hydro::UnsplitGodunov<2, fluid::FluidPhysics> ctu(run.phys);
  hydro::BoxFluxes<2> clean, masked;
  ctu.computeFluxes(valid, run.U[0].constView(), dx, dt, clean);

  // The phase is absent in the columns i ≥ 9 (and their ghosts): poison U there.
  FArray<2> present(grow(valid, 4), 1, 1.0), first(grow(valid, 1), 1, 0.0);
  FArray<2> poisoned(run.U[0].box(), fluid::kNumCons);
  poisoned.copy(run.U[0], poisoned.box(), 0, 0, fluid::kNumCons);
  forEachCell(present.box(), [&](int i, int j, int) {
    if (i >= 9) {
      present(IntVect<2>::fromIJK(i, j, 0)) = 0;
      poisoned(IntVect<2>::fromIJK(i, j, 0), fluid::URHO) = -1;  // would stop primitives
    }
  });
  SECTION("without the mask the poisoned state stops the step") {
    CHECK_THROWS_AS(ctu.computeFluxes(valid, poisoned.constView(), dx, dt, masked), RunError);
  }
  SECTION("with it, fluxes far from the absent cells are unchanged and none crosses into them") {
    ctu.computeFluxes(valid, poisoned.constView(), dx, dt, masked, hydro::CellMasks{present.constView(), {}});
    long same = 0, far = 0, zero = 0, into = 0;
    for (int d = 0; d < 2; ++d)
      forEachCell(masked.f[d].box(), [&](int i, int j, int) {
        const IntVect<2> f = IntVect<2>::fromIJK(i, j, 0);
        // A face whose stencil (tracing ±4 cells, transverse ±1, in either direction)
        // stays left of i = 9 - 5 sees no absent-cell state.
        if (i + 5 < 9) {
          ++far;
          bool eq = true;
          for (int n = 0; n < fluid::kNumCons; ++n) eq = eq && masked.f[d](f, n) == clean.f[d](f, n);
          same += eq;
        }
        const int left = d == 0 ? i - 1 : i;
        if (left >= 9 || i >= 9) {
          ++into;
          bool z = true;
          for (int n = 0; n < fluid::kNumCons; ++n) z = z && masked.f[d](f, n) == 0;
          zero += z;
        }
      });
    CHECK(far > 0);
    CHECK(same == far);
    CHECK(into > 0);
    CHECK(zero == into);
  }
  SECTION("first order everywhere gives the fluxes of the Godunov reconstruction") {
    forEachCell(first.box(), [&](int i, int j, int) { first(IntVect<2>::fromIJK(i, j, 0)) = 1; });
    ctu.computeFluxes(valid, run.U[0].constView(), dx, dt, masked, hydro::CellMasks{{}, first.constView()});
    fluid::FluidOptions o = run.phys.options();
    // First order is the cell value at every face plus the tracing's half-step source
    // (here the body force, eq. 86): the Godunov reconstruction's face states, bitwise.
    o.reconstruction = fluid::Reconstruction::Godunov;
    const fluid::FluidPhysics godunov(run.eos, o);
    hydro::UnsplitGodunov<2, fluid::FluidPhysics> ctu1(godunov);
    hydro::BoxFluxes<2> ref;
    ctu1.computeFluxes(valid, run.U[0].constView(), dx, dt, ref);
    long differ = 0;
    for (int d = 0; d < 2; ++d)
      forEachCell(ref.f[d].box(), [&](int i, int j, int) {
        for (int n = 0; n < fluid::kNumCons; ++n)
          differ += masked.f[d](IntVect<2>::fromIJK(i, j, 0), n) != ref.f[d](IntVect<2>::fromIJK(i, j, 0), n);
      });
    CHECK(differ == 0);
  }
}

TEST_CASE("hydro: the step's timers account for its parts", "[hydro]") {
  testing::FluidRun<3> run(blastDeck(3, "1.0"), {"grid.max_box_size=6"});
  run.runTo(0.005);
  const hydro::StepTimers& t = run.integrator.timers();
  CHECK(run.steps > 0);
  for (const auto& [name, s] : t.named()) {
    INFO(name);
    CHECK(s > 0);
  }
}
