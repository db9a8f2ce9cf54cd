// The coupled step keeps its tⁿ⁺¹ planes as the next step's tⁿ planes
// (CoupledLevel::nextPlanes_): a 2D level of three phases — a compressed gas, a copper
// plate and vacuum, the two interfaces oblique to the grid — advanced with the planes
// kept must give bitwise the state of the same level whose planes are reconstructed in
// every step (forced by the fractions' access for writing before each step, which
// forgets the kept planes). And what the run's per-step checks rely on where boxes are
// filled by one phase (the absent state kept, the skipped sums exact).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <initializer_list>
#include <cmath>
#include <limits>
#include <memory>
#include <tuple>
#include <vector>

#include "GasCurve.hpp"
#include "PointState.hpp"
#include "coupling/CoupledLevel.hpp"
#include "coupling/Phases.hpp"
#include "materials/IdealGas.hpp"
#include "materials/Presets.hpp"
#include "solid_test_helpers.hpp"

using namespace cesf;
using namespace cesf::coupling;
namespace ref = cesf::reference;

namespace {

using SolidPhase2 = PhysicsPhase<2, solid::SolidPhysics>;
using GasPhase2 = PhysicsPhase<2, fluid::FluidPhysics>;
using Kinds2 = std::array<std::array<BCKind, 2>, 2>;

/// Outflow on every side.
Kinds2 outflowKinds() { return {{{BCKind::Outflow, BCKind::Outflow}, {BCKind::Outflow, BCKind::Outflow}}}; }

/// A phase of the inert PBX-like gas.
std::unique_ptr<GasPhase2> inertGasPhase(const BoxLayout<2>& layout) {
  materials::GasParams gp = materials::pbx9404LikeGas();
  gp.Qdot0 = 0;
  auto fp = std::make_shared<const fluid::FluidPhysics>(std::make_shared<materials::ReactingIdealGas>(gp),
                                                        fluid::FluidOptions{});
  return std::make_unique<GasPhase2>(layout, fp, outflowKinds());
}

/// The inert gas at 10 GPa (density 1.84 g/cm³), at rest, as conserved values.
void compressedGas(const GasPhase2& gas, Real* u) {
  const ref::PointState gs = ref::gasState(testing::inertGasSpec().gas, 1.84, Vec3::Zero(), 10.0);
  const Real q[fluid::kNumPrim] = {gs.rho, 0, 0, 0, gs.rho * gs.e, gs.pressure(), 0};
  gas.physics().primToCons(q, u);
}

/// Gas (x·n < 0.3), copper (0.3 ≤ x·n < 0.55) and vacuum on an n × n grid of the unit
/// square (mm) in boxes of `boxSize` cells (32 × 32 in 16-cell boxes unless given), n =
/// (cos 20°, sin 20°); the fractions by 8 × 8 sub-samples of each cell (exact enough:
/// only the runs' agreement is tested).
struct ThreePhases {
  int n;
  ProblemDomain<2> domain;
  BoxLayout<2> layout;
  std::unique_ptr<CoupledLevel<2>> level;
  SolidPhase2* copper = nullptr;
  GasPhase2* gas = nullptr;

  explicit ThreePhases(int cells = 32, int boxSize = 16, CoupledOptions options = {})
      : n(cells),
        domain(Box<2>(IntVect<2>::zero(), IntVect<2>::uniform(n - 1)), {false, false}, {0.0, 0.0}, {1.0 / n, 1.0 / n}),
        layout(domain, boxSize, 1) {
    const Kinds2 kinds = outflowKinds();
    auto sp = std::make_shared<const solid::SolidPhysics>(
        std::make_shared<materials::ElasticPlasticSolid>(materials::copperSolid()), solid::SolidOptions{});
    auto cu = std::make_unique<SolidPhase2>(layout, sp, kinds);
    copper = cu.get();
    auto g = inertGasPhase(layout);
    gas = g.get();
    std::vector<CoupledPhase<2>> phases(3);
    phases[0] = {"gas", std::move(g)};
    phases[1] = {"copper", std::move(cu)};
    phases[2] = {"vacuum", nullptr};
    level = std::make_unique<CoupledLevel<2>>(layout, std::move(phases), kinds, options);

    const Real c = std::cos(20 * M_PI / 180), s = std::sin(20 * M_PI / 180);
    Real ucu[solid::kNumCons], absentCu[solid::kNumCons], ugas[fluid::kNumCons], absentGas[fluid::kNumCons];
    solid::storeConserved(materials::toConserved(ref::toSolidState(testing::copperAt(1.0, Vec3::Zero()))), ucu);
    copper->absentConserved(absentCu);
    compressedGas(*gas, ugas);
    gas->absentConserved(absentGas);
    for (int l = 0; l < level->fractions().numLocal(); ++l) {
      const View L = level->fractions()[l].view(), C = copper->U()[l].view(), G = gas->U()[l].view();
      forEachCell(level->fractions().validBox(l), [&](int i, int j, int) {
        Real a[3] = {0, 0, 0};
        for (int si = 0; si < 8; ++si)
          for (int sj = 0; sj < 8; ++sj) {
            const Real x = (i + (si + 0.5) / 8) / n, y = (j + (sj + 0.5) / 8) / n, d = c * x + s * y;
            a[d < 0.3 ? 0 : (d < 0.55 ? 1 : 2)] += 1.0 / 64;
          }
        for (int p = 0; p < 3; ++p) L(i, j, 0, p) = a[p];
        for (int m = 0; m < solid::kNumCons; ++m) C(i, j, 0, m) = a[1] > 0 ? ucu[m] : absentCu[m];
        for (int m = 0; m < fluid::kNumCons; ++m) G(i, j, 0, m) = a[0] > 0 ? ugas[m] : absentGas[m];
      });
    }
  }

  /// Every valid value of the fractions and of both phases' states.
  std::vector<Real> state() const {
    std::vector<Real> out;
    const LevelData<2>& F = std::as_const(*level).fractions();
    for (const LevelData<2>* U : std::initializer_list<const LevelData<2>*>{&F, &copper->U(), &gas->U()})
      for (int l = 0; l < U->numLocal(); ++l) {
        const ConstView v = (*U)[l].constView();
        forEachCell(U->validBox(l), [&](int i, int j, int) {
          for (int m = 0; m < v.ncomp; ++m) out.push_back(v(i, j, 0, m));
        });
      }
    return out;
  }
};

}  // namespace

TEST_CASE("coupled 2D: the kept tⁿ⁺¹ planes give the step of planes reconstructed anew", "[coupling][coupled]") {
  ThreePhases kept, fresh;
  REQUIRE(kept.state() == fresh.state());
  const Real dt = 0.5 * std::min(kept.level->stableDt(0.5), fresh.level->stableDt(0.5));
  for (int step = 0; step < 6; ++step) {
    kept.level->advance(dt);
    (void)fresh.level->fractions();  // the access for writing: the planes are reconstructed
    fresh.level->advance(dt);
  }
  const std::vector<Real> a = kept.state(), b = fresh.state();
  REQUIRE(a.size() == b.size());
  std::size_t differ = 0;
  for (std::size_t m = 0; m < a.size(); ++m) differ += !(a[m] == b[m]) && !(std::isnan(a[m]) && std::isnan(b[m]));
  CHECK(differ == 0);
  // The interfaces moved (the comparison is not of two unchanged states).
  const ThreePhases start;
  const std::vector<Real> s = start.state();
  std::size_t moved = 0;
  for (std::size_t m = 0; m < std::min(s.size(), a.size()); ++m) moved += s[m] != a[m];
  CHECK(moved > 100);
}

TEST_CASE("coupled 2D: the boxes one phase fills give the cut-cell path's values", "[coupling][coupled]") {
  // The shortcuts of CoupledLevel::findPureBoxes — a filled box's single-phase update
  // without apertures, F^B, deficits, redistribution or VOF, a pure box's CTU without
  // masks — must give bitwise the state that every box taking the cut-cell path gives:
  // gas, a copper plate and vacuum on 96 × 96 cells in 8-cell boxes (boxes of each kind
  // and of each phase), 6 steps each way with one Δt.
  using S = CoupledOptions::BoxShortcuts;
  auto with = [](S s) {
    CoupledOptions o;
    o.boxShortcuts = s;
    return o;
  };
  ThreePhases none(96, 8, with(S::None)), filled(96, 8, with(S::Filled)), both(96, 8, with(S::FilledAndPure));
  REQUIRE(none.state() == both.state());
  const Real dt = 0.5 * std::min({none.level->stableDt(0.5), filled.level->stableDt(0.5), both.level->stableDt(0.5)});
  for (int step = 0; step < 6; ++step)
    for (ThreePhases* p : {&none, &filled, &both}) p->level->advance(dt);
  // Every kind of box took part (the last step's).
  const auto cn = none.level->boxCounts(), cf = filled.level->boxCounts(), cb = both.level->boxCounts();
  CHECK(cn.cut == 144);
  CHECK((cf.cut > 0 && cf.filled > 0 && cf.pure == 0));
  CHECK((cb.cut == cf.cut && cb.filled > 0 && cb.pure > 0 && cb.filled + cb.pure == cf.filled));
  const std::vector<Real> a = none.state();
  for (const ThreePhases* p : {&filled, &both}) {
    const std::vector<Real> b = p->state();
    REQUIRE(a.size() == b.size());
    std::size_t differ = 0;
    for (std::size_t m = 0; m < a.size(); ++m) differ += !(a[m] == b[m]) && !(std::isnan(a[m]) && std::isnan(b[m]));
    CHECK(differ == 0);
  }
  // The interfaces moved (the comparison is not of unchanged states).
  const std::vector<Real> s = ThreePhases(96, 8).state();
  std::size_t moved = 0;
  for (std::size_t m = 0; m < std::min(s.size(), a.size()); ++m) moved += s[m] != a[m];
  CHECK(moved > 1000);
}

namespace {

/// The compressed gas on x < 2.5 mm of a 6 × 1 mm strip (96 × 16 cells in 16-cell boxes),
/// vacuum beyond: box 0 lies farther than the pure margin from the interface (gas only),
/// boxes 4 and 5 too (vacuum only), boxes 1 and 3 farther than the filled margin only
/// (gas, vacuum), box 2 is cut.
struct GasIntoVacuum {
  ProblemDomain<2> domain;
  BoxLayout<2> layout;
  std::unique_ptr<CoupledLevel<2>> level;
  GasPhase2* gas = nullptr;
  Real absent[fluid::kNumCons];

  GasIntoVacuum()
      : domain(Box<2>(IntVect<2>::zero(), IntVect<2>{95, 15}), {false, false}, {0.0, 0.0}, {1.0 / 16, 1.0 / 16}),
        layout(domain, 16, 1) {
    auto g = inertGasPhase(layout);
    gas = g.get();
    std::vector<CoupledPhase<2>> phases(2);
    phases[0] = {"gas", std::move(g)};
    phases[1] = {"vacuum", nullptr};
    level = std::make_unique<CoupledLevel<2>>(layout, std::move(phases), outflowKinds());
    Real u[fluid::kNumCons];
    compressedGas(*gas, u);
    gas->absentConserved(absent);
    for (int l = 0; l < level->fractions().numLocal(); ++l) {
      const View L = level->fractions()[l].view(), G = gas->U()[l].view();
      forEachCell(level->fractions().validBox(l), [&](int i, int j, int) {
        const Real a = std::clamp(2.5 * 16 - i, 0.0, 1.0);  // the cell's part left of x = 2.5
        L(i, j, 0, 0) = a;
        L(i, j, 0, 1) = 1 - a;
        for (int m = 0; m < fluid::kNumCons; ++m) G(i, j, 0, m) = a > 0 ? u[m] : absent[m];
      });
    }
  }
};

}  // namespace

TEST_CASE("coupled 2D: what the per-step checks rely on, with boxes one phase fills", "[coupling][coupled]") {
  // The run's per-step finiteness check looks cell by cell only when the ledger's totals
  // are not finite, and the totals and the smallest fraction skip the boxes another phase
  // fills. That is sound when (a) every cell without the phase holds its finite absent
  // state after a step, in every kind of box, and (b) a state that is not finite in a
  // cell with the phase makes the totals so; and the skips change no sum or minimum.
  GasIntoVacuum p;
  const Real dt = 0.5 * p.level->stableDt(0.5);
  for (int step = 0; step < 8; ++step) p.level->advance(dt);
  const LevelData<2>& F = std::as_const(*p.level).fractions();
  LevelData<2>& U = p.gas->U();
  // (a) The absent state wherever Λ = 0, and the gas has moved into vacuum.
  long wrong = 0, left = 0;
  Real smallest = 1;
  std::vector<Real> brute(fluid::kNumCons, 0.0);
  // (The totals' documented order: per box and component, the cells of each row into
  // eight partial sums by their column from the box's low end, modulo 8, added in lane
  // order at the box's end; the boxes in order, one rank.)
  constexpr int kLanes = 8;
  for (int l = 0; l < F.numLocal(); ++l) {
    const ConstView L = F[l].constView(), u = U[l].constView();
    std::vector<std::array<Real, kLanes>> s(fluid::kNumCons);
    for (auto& x : s) x.fill(0);
    const int i0 = F.validBox(l).lo(0);
    forEachCell(F.validBox(l), [&](int i, int j, int) {
      for (int a = 0; a < 2; ++a)
        if (L(i, j, 0, a) > 0) smallest = std::min(smallest, L(i, j, 0, a));
      if (L(i, j, 0, 0) == 0) {
        ++left;
        for (int m = 0; m < fluid::kNumCons; ++m) wrong += !(u(i, j, 0, m) == p.absent[m]);
        return;
      }
      for (int m = 0; m < fluid::kNumCons; ++m) s[m][(i - i0) % kLanes] += L(i, j, 0, 0) * u(i, j, 0, m);
    });
    for (int m = 0; m < fluid::kNumCons; ++m) {
      Real box = 0;
      for (int q = 0; q < kLanes; ++q) box += s[m][q];
      brute[m] += box;
    }
  }
  for (Real& x : brute) x *= p.domain.cellVolume();
  CHECK(wrong == 0);
  CHECK(left > 16 * 16 * 2);  // the two vacuum boxes at least
  CHECK(left < (96 - 40) * 16);  // the gas has moved into the vacuum (it started on 40 columns)
  // The skips change nothing: the totals and the smallest fraction are the brute force's
  // over every cell of every box, exactly (the same sums in the same order; a minimum).
  const std::vector<Real> t = p.level->totals(0);
  for (int m = 0; m < fluid::kNumCons; ++m) CHECK(t[m] == brute[m]);
  CHECK(p.level->smallestFraction() == smallest);
  CHECK(smallest < 1e-3);  // the expanding gas's front
  // (b) A NaN or an infinity in a cell with the gas, in the box it fills (0) and in a cut
  // box (2), makes the totals non-finite.
  for (const auto& [l, i, bad] : std::vector<std::tuple<int, int, Real>>{
           {0, 5, std::numeric_limits<Real>::quiet_NaN()}, {2, 36, std::numeric_limits<Real>::infinity()}}) {
    const View u = U[l].view();
    REQUIRE(F[l].constView()(i, 7, 0, 0) > 0);
    const Real keep = u(i, 7, 0, fluid::UENER);
    u(i, 7, 0, fluid::UENER) = bad;
    const std::vector<Real> tb = p.level->totals(0);
    CHECK_FALSE(std::isfinite(tb[fluid::UENER]));
    u(i, 7, 0, fluid::UENER) = keep;
  }
  CHECK(p.level->totals(0) == t);
}
