// MPI tests of the grid layer, run on 1 and 2 ranks: the exchange and the gather give
// the same values on any rank count, ranks without boxes take part without hanging,
// and the reductions are deterministic.
#include <catch2/catch.hpp>

#include "../unit/grid_test_helpers.hpp"

#include <cstring>
#include <functional>
#include <vector>

#include "grid/PhysBC.hpp"
#include "parallel/Mpi.hpp"

using namespace cesf;
using cesf::testing::iv;
using cesf::testing::makeDomain;

namespace {

/// A non-trivial, exactly reproducible field of the global index (the same bits on
/// every rank: only +, * and a division by a constant, evaluated identically).
template <int D>
Real field(const IntVect<D>& p, int n) {
  Real v = 0.1 * (n + 1);
  for (int d = 0; d < D; ++d) v = v * 1.37 + p[d] / 7.0;
  return v;
}

template <int D>
IntVect<D> wrapped(const ProblemDomain<D>& dom, IntVect<D> p) {
  for (int d = 0; d < D; ++d)
    if (dom.isPeriodic(d)) {
      const int L = dom.box().size(d);
      p[d] = ((p[d] - dom.box().lo(d)) % L + L) % L + dom.box().lo(d);
    }
  return p;
}

template <int D>
void fillValid(LevelData<D>& ld) {
  for (int l = 0; l < ld.numLocal(); ++l)
    forEachCell(ld.validBox(l), [&](int i, int j, int k) {
      for (int n = 0; n < ld.nComp(); ++n) ld[l](iv<D>(i, j, k), n) = field<D>(iv<D>(i, j, k), n);
    });
}

/// Exchange, check every in-domain-or-image ghost against the analytic field (counted
/// over all ranks), check gatherToRoot bit for bit against a serially built array,
/// and check a rank-count-independent checksum of all ghost values.
template <int D>
void exchangeAndGather(const BoxLayout<D>& L, int g, int nc, int root) {
  const ProblemDomain<D>& dom = L.domain();
  LevelData<D> ld(L, nc, g, -1.0);
  fillValid(ld);
  ld.exchange();
  ld.exchange();  // the cached plan, a second time: same result
  long bad = 0;
  std::vector<int> ids;
  std::vector<std::vector<Real>> sums;
  for (int l = 0; l < ld.numLocal(); ++l) {
    Real s = 0;
    forEachCell(ld[l].box(), [&](int i, int j, int k) {
      const IntVect<D> p = iv<D>(i, j, k), q = wrapped(dom, p);
      if (!dom.box().contains(q)) return;  // beyond a wall: not the exchange's business
      for (int n = 0; n < nc; ++n) {
        bad += ld[l](p, n) != field<D>(q, n);
        s += ld[l](p, n);
      }
    });
    ids.push_back(ld.globalIndex(l));
    sums.push_back({s});
  }
  CHECK(mpi::allSumInt(bad) == 0);

  // The same checksum computed by every rank alone from the analytic field, box by
  // box in global order, must match the ordered sum over ranks bit for bit.
  Real ref = 0;
  for (int b = 0; b < L.size(); ++b) {
    Real s = 0;
    forEachCell(grow(L.box(b), g), [&](int i, int j, int k) {
      const IntVect<D> q = wrapped(dom, iv<D>(i, j, k));
      if (!dom.box().contains(q)) return;
      for (int n = 0; n < nc; ++n) s += field<D>(q, n);
    });
    ref += s;
  }
  const std::vector<Real> tot = mpi::orderedSum(ids, sums, L.size(), 1);
  CHECK(std::memcmp(&tot[0], &ref, sizeof(Real)) == 0);

  const FArray<D> all = gatherToRoot(ld, root);
  if (mpi::rank() == root) {
    FArray<D> serial(dom.box(), nc);
    forEachCell(dom.box(), [&](int i, int j, int k) {
      for (int n = 0; n < nc; ++n) serial(iv<D>(i, j, k), n) = field<D>(iv<D>(i, j, k), n);
    });
    REQUIRE(all.box() == serial.box());
    REQUIRE(all.size() == serial.size());
    CHECK(std::memcmp(all.data(), serial.data(), serial.size() * sizeof(Real)) == 0);
  } else {
    CHECK(all.size() == 0);
  }
}

}  // namespace

TEST_CASE("MPI exchange: ghosts and gather independent of the rank count", "[mpi][grid]") {
  const int np = mpi::size();
  SECTION("2D, periodic in x, ghost 3 over boxes of width 2-3") {
    const BoxLayout<2> L(makeDomain<2>(IntVect<2>{11, 8}, {true, false}), 3, np);
    if (np > 1) CHECK_FALSE(L.boxesOf(1).empty());
    // On more than one rank the plan really sends messages.
    const Copier<2> c(L, IntVect<2>::uniform(3), mpi::rank());
    if (np > 1) CHECK_FALSE(c.sends().empty());
    exchangeAndGather<2>(L, 3, 2, 0);
    exchangeAndGather<2>(L, 3, 2, np - 1);
  }
  SECTION("3D, fully periodic, ghost 2") {
    const BoxLayout<3> L(makeDomain<3>(IntVect<3>{8, 6, 5}, {true, true, true}), 3, np);
    exchangeAndGather<3>(L, 2, 3, 0);
  }
  SECTION("1D, ghost wider than a box") {
    const BoxLayout<1> L(makeDomain<1>(IntVect<1>{9}, {true}), 1, np);
    exchangeAndGather<1>(L, 3, 1, 0);
  }
}

TEST_CASE("MPI exchange: ranks that own no box neither hang nor crash", "[mpi][grid]") {
  const int np = mpi::size();
  SECTION("one box, on rank 0") {
    const BoxLayout<2> L(makeDomain<2>(IntVect<2>{6, 5}, {true, true}), 8, 1);
    REQUIRE(L.size() == 1);
    exchangeAndGather<2>(L, 2, 2, 0);
    exchangeAndGather<2>(L, 2, 2, np - 1);  // the root owns nothing when np > 1
  }
  SECTION("every box on the last rank, walls filled too") {
    const auto dom = makeDomain<3>(IntVect<3>{6, 4, 4}, {true, false, false});
    BoxLayout<3> chopped(dom, 2, 1);
    const BoxLayout<3> L(dom, chopped.boxes(), std::vector<int>(chopped.size(), np - 1));
    exchangeAndGather<3>(L, 2, 1, 0);
    LevelData<3> ld(L, 1, 2, 0.0);
    fillValid(ld);
    ld.exchange();
    using K = std::array<BCKind, 2>;
    PhysBC<3>({K{BCKind::Periodic, BCKind::Periodic}, K{BCKind::Reflecting, BCKind::Outflow},
               K{BCKind::Symmetry, BCKind::Reflecting}},
              {})
        .fill(ld);
    CHECK(ld.numLocal() == (mpi::rank() == np - 1 ? L.size() : 0));
    CHECK(mpi::allSumInt(ld.numLocal()) == L.size());
  }
}

TEST_CASE("MPI orderedSum: bitwise the same for any distribution of the items", "[mpi][reduce]") {
  const int np = mpi::size(), me = mpi::rank();
  // Values spanning many magnitudes, so that the order of additions matters.
  const int nItems = 37;
  auto value = [](int i, int w) {
    const Real big = (i % 3 == 0) ? 1e16 : (i % 3 == 1 ? -1e16 : 1.0);
    return big * (1 + 0.1 * w) + 1.0 / (i + 1) + 1e-7 * w;
  };
  std::vector<Real> serial(2, 0.0);
  for (int i = 0; i < nItems; ++i)
    for (int w = 0; w < 2; ++w) serial[w] += value(i, w);
  // Three distributions: round robin, contiguous blocks, reversed blocks.
  const std::vector<std::function<int(int)>> owner = {
      [&](int i) { return i % np; },
      [&](int i) { return (i * np) / nItems; },
      [&](int i) { return np - 1 - (i * np) / nItems; },
  };
  for (const auto& own : owner) {
    std::vector<int> ids;
    std::vector<std::vector<Real>> vals;
    for (int i = nItems - 1; i >= 0; --i)  // given out of order on purpose
      if (own(i) == me) {
        ids.push_back(i);
        vals.push_back({value(i, 0), value(i, 1)});
      }
    const std::vector<Real> tot = mpi::orderedSum(ids, vals, nItems, 2);
    REQUIRE(tot.size() == 2);
    CHECK(std::memcmp(tot.data(), serial.data(), 2 * sizeof(Real)) == 0);
  }
  // A rank with no items at all.
  std::vector<int> ids;
  std::vector<std::vector<Real>> vals;
  if (me == 0)
    for (int i = 0; i < nItems; ++i) {
      ids.push_back(i);
      vals.push_back({value(i, 0), value(i, 1)});
    }
  const std::vector<Real> tot = mpi::orderedSum(ids, vals, nItems, 2);
  CHECK(std::memcmp(tot.data(), serial.data(), 2 * sizeof(Real)) == 0);
}

TEST_CASE("MPI allMin, allMax, allSumInt", "[mpi][reduce]") {
  const int np = mpi::size(), me = mpi::rank();
  CHECK(mpi::allMin(10.5 - me) == 10.5 - (np - 1));
  CHECK(mpi::allMax(-2.25 * me) == 0.0);
  CHECK(mpi::allMax(3.0 + me) == 3.0 + (np - 1));
  CHECK(mpi::allMin(-3.0 - me) == -3.0 - (np - 1));
  CHECK(mpi::allSumInt(me + 1) == long(np) * (np + 1) / 2);
}
