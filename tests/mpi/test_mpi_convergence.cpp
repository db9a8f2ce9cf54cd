// The error norms of convergence/ are bitwise the same on any number of ranks and for
// any box size: on 1 and 2 ranks a distributed level gives exactly the norms of the same
// values summed on one rank from a plain array.
#include <catch2/catch.hpp>

#include "../unit/grid_test_helpers.hpp"

#include <cmath>
#include <vector>

#include "convergence/Norms.hpp"
#include "parallel/Mpi.hpp"

using namespace cesf;
using cesf::testing::iv;
using cesf::testing::makeDomain;

namespace {

// Reproducible per-cell values (the same bits on every rank).
Real uAt(int i, int j) { return std::sin(0.3 * i) * std::cos(0.17 * j) + 0.01 * i; }
Real refAt(int i, int j) { return std::sin(0.3 * i) * std::cos(0.17 * j); }
Real wAt(int i, int j) { return ((i + 2 * j) % 5) / 4.0; }

}  // namespace

TEST_CASE("MPI: error norms do not depend on the number of ranks or the box size", "[mpi][convergence]") {
  const ProblemDomain<2> dom = makeDomain<2>(iv<2>(40, 36, 0), {false, false});
  std::vector<double> u, ref, vol, w;
  for (int j = 0; j < 36; ++j)
    for (int i = 0; i < 40; ++i) {
      u.push_back(uAt(i, j));
      ref.push_back(refAt(i, j));
      vol.push_back(dom.cellVolume());
      w.push_back(wAt(i, j));
    }
  const convergence::ErrorNorms serial = convergence::errorNorms(u, ref, vol, &w);
  for (int maxBox : {8, 16}) {
    const BoxLayout<2> layout(dom, maxBox, mpi::size());
    LevelData<2> U(layout, 1, 0), R(layout, 1, 0), W(layout, 1, 0);
    for (int l = 0; l < U.numLocal(); ++l) {
      auto a = U[l].view(), b = R[l].view(), c = W[l].view();
      forEachCell(U.validBox(l), [&](int i, int j, int k) {
        a(i, j, k) = uAt(i, j);
        b(i, j, k) = refAt(i, j);
        c(i, j, k) = wAt(i, j);
      });
    }
    const convergence::ErrorNorms n = convergence::errorNorms<2>(U, 0, R, 0, &W, 0);
    CHECK(n.L1 == serial.L1);
    CHECK(n.L2 == serial.L2);
    CHECK(n.Linf == serial.Linf);
    CHECK(n.volume == serial.volume);
  }
}
