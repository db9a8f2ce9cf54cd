// The grid templates for D = 1, 2 and 3 link and run side by side in one binary:
// a tiny periodic exchange followed by a wall fill in each dimension.
#include <catch2/catch.hpp>

#include "grid/PhysBC.hpp"

using namespace cesf;

namespace {

/// A 4^D periodic-in-x level of 2^D boxes with one ghost: after exchange and an
/// outflow fill, the low-x ghost of the first row holds the high-x valid value and
/// every ghost beyond a wall copies its face cell. Returns the number of mismatches.
template <int D>
long tinyExchange() {
  std::array<bool, D> per{};
  per[0] = true;
  std::array<Real, D> xlo{}, dx{};
  for (int d = 0; d < D; ++d) dx[d] = 0.25;
  const ProblemDomain<D> dom(Box<D>(IntVect<D>::zero(), IntVect<D>::uniform(3)), per, xlo, dx);
  const BoxLayout<D> L(dom, 2, 1);
  LevelData<D> ld(L, 1, 1, -1.0);
  // The value of a cell is its linear index in the domain.
  auto value = [](const int idx[3]) { return Real(idx[0] + 4 * idx[1] + 16 * idx[2]); };
  for (int l = 0; l < ld.numLocal(); ++l) {
    View v = ld[l].view();
    forEachCell(ld.validBox(l), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      v(i, j, k) = value(idx);
    });
  }
  ld.exchange();
  std::array<std::array<BCKind, 2>, D> kinds;
  for (int d = 0; d < D; ++d) kinds[d] = {BCKind::Outflow, BCKind::Outflow};
  kinds[0] = {BCKind::Periodic, BCKind::Periodic};
  PhysBC<D>(kinds, {}).fill(ld);
  long bad = 0;
  for (int l = 0; l < ld.numLocal(); ++l) {
    ConstView v = ld[l].constView();
    forEachCell(ld[l].box(), [&](int i, int j, int k) {
      int idx[3] = {i, j, k};
      idx[0] = (idx[0] + 4) % 4;                                            // periodic in x
      for (int d = 1; d < D; ++d) idx[d] = std::min(3, std::max(0, idx[d]));  // outflow
      if (v(i, j, k) != value(idx)) ++bad;
    });
  }
  return bad;
}

}  // namespace

TEST_CASE("instantiation: D = 1, 2, 3 exchange in one binary", "[grid][instantiation]") {
  CHECK(tinyExchange<1>() == 0);
  CHECK(tinyExchange<2>() == 0);
  CHECK(tinyExchange<3>() == 0);
}
