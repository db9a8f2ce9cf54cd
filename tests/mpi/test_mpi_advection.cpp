// Advection on 1 and 2 ranks gives bitwise the values of a serial run.
#include <catch2/catch.hpp>

#include "../unit/test_advection_helpers.hpp"

using namespace advtest;

namespace {

/// phi after `steps` CTU (van Leer) steps on n^D cells in boxes of at most 8 cells,
/// periodic except for walls (reflecting low, outflow high) in the last direction,
/// with the boxes spread over `nRanks` ranks; gathered on rank 0.
template <int D>
FArray<D> run(int n, int nRanks, const VelocityField& field, int steps, Scheme scheme) {
  std::array<bool, D> per = allPeriodic<D>();
  per[D - 1] = false;
  const auto dom = unitDomain<D>(cube<D>(n), per);
  BoxLayout<D> lay(dom, 8, nRanks);
  LevelData<D> phi(lay, 2, 2);
  setAverages(phi, gaussAverage<D>([](const std::array<Real, 3>& x) {
    return std::exp(-20 * ((x[0] - 0.4) * (x[0] - 0.4) + (x[1] - 0.6) * (x[1] - 0.6) + (x[2] - 0.5) * (x[2] - 0.5)));
  }));
  for (int l = 0; l < phi.numLocal(); ++l) {
    View v = phi[l].view();
    forEachCell(phi.validBox(l), [&](int i, int j, int k) { v(i, j, k, 1) = (i + 2 * j + 3 * k) % 7 < 3 ? 1.0 : 0.0; });
  }
  std::array<std::array<BCKind, 2>, D> kinds;
  for (auto& s : kinds) s = {BCKind::Periodic, BCKind::Periodic};
  kinds[D - 1] = {BCKind::Reflecting, BCKind::Outflow};
  const PhysBC<D> bc(kinds, {});
  ScalarAdvection<D> adv(field, {scheme, Limiter::VanLeer}, bc);
  Real t = 0;
  for (int s = 0; s < steps; ++s) {
    // The step comes from a global minimum: the same on every rank count.
    const Real dt = adv.stableDt(phi, t, 0.9);
    adv.advance(phi, t, dt);
    t += dt;
  }
  return gatherToRoot(phi);
}

template <int D>
bool same(const FArray<D>& a, const FArray<D>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t c = 0; c < a.size(); ++c)
    if (a.data()[c] != b.data()[c]) return false;
  return true;
}

}  // namespace

TEST_CASE("MPI advection: distributed runs equal the serial run bitwise", "[advection][mpi]") {
  // The reference: every box on rank 0 (the other ranks hold nothing but take part
  // in the collective calls).
  SECTION("2D rotation, CTU and donor cell") {
    auto f = makeVelocityField({"rotation", {}, {0.45, 0.5, 0}, {0, 0, 2 * kPi}, "", 1});
    for (Scheme s : {Scheme::CTU, Scheme::Upwind}) {
      const FArray<2> ref = run<2>(48, 1, *f, 10, s);
      const FArray<2> par = run<2>(48, mpi::size(), *f, 10, s);
      if (mpi::rank() == 0) CHECK(same(ref, par));
    }
  }
  SECTION("3D deformation, CTU") {
    auto f = makeVelocityField({"analytic", {}, {}, {}, "deformation", 1});
    const FArray<3> ref = run<3>(16, 1, *f, 5, Scheme::CTU);
    const FArray<3> par = run<3>(16, mpi::size(), *f, 5, Scheme::CTU);
    if (mpi::rank() == 0) CHECK(same(ref, par));
  }
}
