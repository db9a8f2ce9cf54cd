// Unit tests of BoxLayout: chopping a domain, Morton order, distribution over ranks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/Error.hpp"
#include "grid/BoxLayout.hpp"
#include "grid/FArray.hpp"

using namespace cesf;

namespace {

template <int D>
ProblemDomain<D> makeDomain(const IntVect<D>& lo, const IntVect<D>& hi) {
  std::array<bool, D> per{};
  std::array<Real, D> xlo{}, dx{};
  for (int d = 0; d < D; ++d) dx[d] = 1.0;
  return ProblemDomain<D>(Box<D>(lo, hi), per, xlo, dx);
}

/// Every box <= maxSize per direction, inside the domain, pairwise disjoint, and the
/// boxes cover every domain cell exactly once.
template <int D>
void checkChop(const BoxLayout<D>& L, int maxSize) {
  const Box<D>& dom = L.domain().box();
  FArray<D> count(dom, 1, 0.0);
  for (int b = 0; b < L.size(); ++b) {
    const Box<D>& bx = L.box(b);
    REQUIRE_FALSE(bx.empty());
    CHECK(dom.contains(bx));
    for (int d = 0; d < D; ++d) CHECK(bx.size(d) <= maxSize);
    forEachCell(bx, [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      IntVect<D> p;
      for (int d = 0; d < D; ++d) p[d] = idx[d];
      count(p) += 1;
    });
  }
  bool once = true;
  forEachCell(dom, [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    IntVect<D> p;
    for (int d = 0; d < D; ++d) p[d] = idx[d];
    once = once && count(p) == 1.0;
  });
  CHECK(once);  // disjoint (no cell twice) and covering (no cell zero times)
  CHECK(L.numCells() == dom.numPts());
}

}  // namespace

TEST_CASE("BoxLayout: chopping by max box size, 1D/2D/3D, sizes not divisible", "[grid][layout]") {
  SECTION("1D, 37 cells by 8") {
    BoxLayout<1> L(makeDomain<1>({-3}, {33}), 8, 1);
    checkChop(L, 8);
    CHECK(L.size() == 5);  // ceil(37/8)
    // As equal as possible: sizes differ by at most one.
    int mn = 1 << 30, mx = 0;
    for (const auto& b : L.boxes()) { mn = std::min(mn, b.size(0)); mx = std::max(mx, b.size(0)); }
    CHECK(mx - mn <= 1);
  }
  SECTION("2D, 13 x 7 by 4") {
    BoxLayout<2> L(makeDomain<2>({0, 0}, {12, 6}), 4, 3);
    checkChop(L, 4);
    CHECK(L.size() == 4 * 2);
  }
  SECTION("3D, 10 x 9 x 5 by 3, negative lower corner") {
    BoxLayout<3> L(makeDomain<3>({-4, 2, -1}, {5, 10, 3}), 3, 2);
    checkChop(L, 3);
    CHECK(L.size() == 4 * 3 * 2);
  }
  SECTION("max box size larger than the domain: one box") {
    BoxLayout<2> L(makeDomain<2>({0, 0}, {5, 2}), 64, 4);
    checkChop(L, 64);
    CHECK(L.size() == 1);
  }
}

TEST_CASE("BoxLayout: Morton key and order of a known example", "[grid][layout]") {
  // x = 3 = 0b011, y = 5 = 0b101 interleave (x in the even bits) to 0b100111 = 39.
  CHECK(mortonKey<2>(IntVect<2>{3, 5}) == 39u);
  CHECK(mortonKey<1>(IntVect<1>{12345}) == 12345u);
  // x = 1, y = 0, z = 1 -> bits 0 and 2 -> 5; (7,7,7) -> all 9 low bits.
  CHECK(mortonKey<3>(IntVect<3>{1, 0, 1}) == 5u);
  CHECK(mortonKey<3>(IntVect<3>{7, 7, 7}) == 511u);

  // A 4 x 4 domain cut into unit boxes comes out in Z order.
  BoxLayout<2> L(makeDomain<2>({0, 0}, {3, 3}), 1, 1);
  const int expect[16][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}, {3, 0}, {2, 1}, {3, 1},
                             {0, 2}, {1, 2}, {0, 3}, {1, 3}, {2, 2}, {3, 2}, {2, 3}, {3, 3}};
  REQUIRE(L.size() == 16);
  for (int b = 0; b < 16; ++b) CHECK(L.box(b).lo() == IntVect<2>{expect[b][0], expect[b][1]});

  // The order is relative to the lowest corner: shifting the domain changes nothing.
  BoxLayout<2> S(makeDomain<2>({-8, 5}, {-5, 8}), 1, 1);
  for (int b = 0; b < 16; ++b) CHECK(S.box(b).lo() == IntVect<2>{expect[b][0] - 8, expect[b][1] + 5});
}

namespace {
/// Owners non-decreasing along the curve, within [0, nRanks), loads within one
/// largest box of the mean, and every rank non-empty when boxes >= ranks.
template <int D>
void checkDistribution(const BoxLayout<D>& L, int nRanks) {
  std::vector<std::int64_t> load(nRanks, 0);
  std::int64_t maxBox = 0;
  for (int b = 0; b < L.size(); ++b) {
    REQUIRE(L.owner(b) >= 0);
    REQUIRE(L.owner(b) < nRanks);
    if (b > 0) CHECK(L.owner(b) >= L.owner(b - 1));
    load[L.owner(b)] += L.box(b).numPts();
    maxBox = std::max(maxBox, L.box(b).numPts());
  }
  const double mean = double(L.numCells()) / nRanks;
  for (int r = 0; r < nRanks; ++r) {
    CHECK(std::abs(double(load[r]) - mean) < double(maxBox));
    if (L.size() >= nRanks) CHECK(load[r] > 0);
  }
  // boxesOf lists each rank's boxes in increasing order, all boxes exactly once.
  int total = 0;
  for (int r = 0; r < nRanks; ++r) {
    const auto mine = L.boxesOf(r);
    CHECK(std::is_sorted(mine.begin(), mine.end()));
    for (int b : mine) CHECK(L.owner(b) == r);
    total += static_cast<int>(mine.size());
  }
  CHECK(total == L.size());
}
}  // namespace

TEST_CASE("BoxLayout: distribution over ranks", "[grid][layout]") {
  SECTION("3D, 27 unequal boxes on 1..27 ranks") {
    for (int np = 1; np <= 27; ++np) {
      BoxLayout<3> L(makeDomain<3>({0, 0, 0}, {16, 13, 12}), 6, np);
      REQUIRE(L.size() == 27);
      checkDistribution(L, np);
    }
  }
  SECTION("2D, more ranks than boxes: no rank out of range, boxes on distinct ranks") {
    BoxLayout<2> L(makeDomain<2>({0, 0}, {7, 7}), 4, 9);
    checkDistribution(L, 9);
    for (int b = 1; b < L.size(); ++b) CHECK(L.owner(b) > L.owner(b - 1));
  }
  SECTION("a heavy item does not leave a rank empty") {
    // The plain midpoint rule gives 0,0,2,3,3 here: rank 1 would be empty.
    const std::vector<int> o = BoxLayout<1>::distributeWeighted({1, 1, 100, 1, 1}, 4);
    CHECK(o == std::vector<int>{0, 0, 1, 2, 3});
    const std::vector<int> o2 = BoxLayout<1>::distributeWeighted({100, 1, 1}, 3);
    CHECK(o2 == std::vector<int>{0, 1, 2});
  }
  SECTION("weighted distribution balances by weight, not count") {
    const std::vector<int> o = BoxLayout<1>::distributeWeighted({3, 1, 1, 1, 1, 1}, 2);
    CHECK(o == std::vector<int>{0, 0, 1, 1, 1, 1});
  }
}

TEST_CASE("BoxLayout: given boxes are checked", "[grid][layout]") {
  const auto dom = makeDomain<2>({0, 0}, {7, 7});
  using B = Box<2>;
  CHECK_NOTHROW(BoxLayout<2>(dom, {B({0, 0}, {3, 7}), B({4, 0}, {7, 3})}, {0, 1}));
  CHECK_THROWS_AS(BoxLayout<2>(dom, {B({0, 0}, {3, 7}), B({3, 7}, {7, 7})}, {0, 0}), LogicError);
  CHECK_THROWS_AS(BoxLayout<2>(dom, {B({0, 0}, {8, 7})}, {0}), LogicError);
  CHECK_THROWS_AS(BoxLayout<2>(dom, {B({0, 0}, {3, 3})}, {0, 1}), LogicError);
  CHECK_THROWS_AS(BoxLayout<2>(dom, {B({0, 0}, {3, 3})}, {-1}), LogicError);
}
