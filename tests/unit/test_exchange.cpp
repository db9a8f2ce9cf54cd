// Unit tests of the ghost exchange on one rank with many boxes, and of the Copier
// plan (against the brute-force double loop on random layouts).
#include <catch2/catch.hpp>

#include "grid_test_helpers.hpp"

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "grid/Copier.hpp"
#include "grid/LevelData.hpp"

using namespace cesf;
using cesf::testing::iv;
using cesf::testing::makeDomain;

namespace {

/// The test field: distinct for every (cell, component), exactly representable.
template <int D>
Real field(const IntVect<D>& p, int n) {
  Real v = 1e6 * (n + 1);
  int scale = 1;
  for (int d = 0; d < D; ++d) {
    v += scale * p[d];
    scale *= 100;
  }
  return v;
}

constexpr Real kSentinel = -12345.0;

/// Wraps p into the domain along periodic directions; false if it stays outside.
template <int D>
bool wrap(const ProblemDomain<D>& dom, IntVect<D>& p) {
  const Box<D>& b = dom.box();
  for (int d = 0; d < D; ++d) {
    if (dom.isPeriodic(d)) {
      const int L = b.size(d);
      p[d] = b.lo(d) + ((p[d] - b.lo(d)) % L + L) % L;
    } else if (p[d] < b.lo(d) || p[d] > b.hi(d)) {
      return false;
    }
  }
  return true;
}

/// True when some box of the layout covers p.
template <int D>
bool covered(const BoxLayout<D>& L, const IntVect<D>& p) {
  for (const auto& b : L.boxes())
    if (b.contains(p)) return true;
  return false;
}

/// Fills valid cells of components [0, nc) with `field`, ghosts with the sentinel,
/// exchanges components [c0, c0+ne), and checks every cell of every box: valid cells
/// unchanged; ghost cells of exchanged components equal to the field at the wrapped
/// index when a box covers it, else untouched; other components' ghosts untouched.
/// Returns the number of mismatching cells.
template <int D>
long exchangeMismatches(const BoxLayout<D>& L, const IntVect<D>& ghost, int nc, int c0, int ne) {
  LevelData<D> ld(L, nc, ghost, kSentinel);
  for (int l = 0; l < ld.numLocal(); ++l) {
    FArray<D>& f = ld[l];
    forEachCell(ld.validBox(l), [&](int i, int j, int k) {
      for (int n = 0; n < nc; ++n) f(iv<D>(i, j, k), n) = field<D>(iv<D>(i, j, k), n);
    });
  }
  ld.exchange(c0, ne);
  long bad = 0;
  for (int l = 0; l < ld.numLocal(); ++l) {
    const FArray<D>& f = ld[l];
    const Box<D> valid = ld.validBox(l);
    forEachCell(f.box(), [&](int i, int j, int k) {
      const IntVect<D> p = iv<D>(i, j, k);
      IntVect<D> q = p;
      const bool isValid = valid.contains(p);
      const bool fillable = !isValid && wrap(L.domain(), q) && covered(L, q);
      for (int n = 0; n < nc; ++n) {
        Real expect = kSentinel;
        if (isValid) expect = field<D>(p, n);
        else if (fillable && n >= c0 && n < c0 + ne) expect = field<D>(q, n);
        if (f(p, n) != expect) ++bad;
      }
    });
  }
  return bad;
}

template <int D>
void exchangeAllCases(const IntVect<D>& n, int maxBox) {
  for (int pm = 0; pm < (1 << D); ++pm) {
    std::array<bool, D> per{};
    for (int d = 0; d < D; ++d) per[d] = (pm >> d) & 1;
    const BoxLayout<D> L(makeDomain<D>(n, per), maxBox, 1);
    for (int g = 1; g <= 3; ++g) {
      INFO("D = " << D << ", periodic mask = " << pm << ", ghost = " << g << ", boxes = " << L.size());
      CHECK(exchangeMismatches<D>(L, IntVect<D>::uniform(g), 2, 0, 2) == 0);
    }
  }
}

}  // namespace

TEST_CASE("exchange: ghosts equal the (periodically wrapped) field, D = 1, 2, 3", "[grid][exchange]") {
  // Box widths 2..3 with ghosts up to 3: the widest ghosts reach two boxes away.
  SECTION("1D") { exchangeAllCases<1>(IntVect<1>{11}, 3); }
  SECTION("2D") { exchangeAllCases<2>(IntVect<2>{10, 7}, 3); }
  SECTION("3D") { exchangeAllCases<3>(IntVect<3>{8, 7, 5}, 3); }
  SECTION("2D, boxes of one cell, ghost 3") { exchangeAllCases<2>(IntVect<2>{5, 4}, 1); }
}

TEST_CASE("exchange: anisotropic ghosts, ghosts wider than a periodic domain", "[grid][exchange]") {
  {
    const BoxLayout<3> L(makeDomain<3>(IntVect<3>{6, 5, 4}, {true, false, true}), 2, 1);
    CHECK(exchangeMismatches<3>(L, IntVect<3>{1, 3, 2}, 1, 0, 1) == 0);
    CHECK(exchangeMismatches<3>(L, IntVect<3>{0, 2, 0}, 1, 0, 1) == 0);
  }
  {
    // Two cells, periodic, ghost 5: sources lie up to three domain lengths away.
    const BoxLayout<1> L(makeDomain<1>(IntVect<1>{2}, {true}), 1, 1);
    CHECK(exchangeMismatches<1>(L, IntVect<1>{5}, 1, 0, 1) == 0);
    const BoxLayout<2> L2(makeDomain<2>(IntVect<2>{3, 2}, {true, true}), 2, 1);
    CHECK(exchangeMismatches<2>(L2, IntVect<2>{4, 3}, 1, 0, 1) == 0);
  }
}

TEST_CASE("exchange: a layout with holes leaves uncovered ghosts alone", "[grid][exchange]") {
  using B = Box<2>;
  const auto dom = makeDomain<2>(IntVect<2>{8, 8}, {true, false});
  const BoxLayout<2> L(dom, {B({0, 0}, {2, 3}), B({3, 0}, {3, 0}), B({5, 2}, {7, 7}), B({0, 6}, {1, 7})}, {0, 0, 0, 0});
  CHECK(exchangeMismatches<2>(L, IntVect<2>{2, 2}, 2, 0, 2) == 0);
}

TEST_CASE("exchange: partial components leave the others untouched", "[grid][exchange]") {
  const BoxLayout<3> L(makeDomain<3>(IntVect<3>{6, 6, 6}, {true, true, false}), 3, 1);
  CHECK(exchangeMismatches<3>(L, IntVect<3>::uniform(2), 4, 1, 2) == 0);
  CHECK(exchangeMismatches<3>(L, IntVect<3>::uniform(2), 4, 3, 1) == 0);
  CHECK(exchangeMismatches<3>(L, IntVect<3>::uniform(2), 4, 0, 0) == 0);
  LevelData<3> ld(L, 4, 2);
  CHECK_THROWS_AS(ld.exchange(3, 2), LogicError);
  CHECK_THROWS_AS(ld.exchange(-1, 1), LogicError);
}

// ---------------------------------------------------------------------------------
// The Copier against the plain O(boxes^2) double loop.

namespace {

/// Random disjoint boxes: recursive random bisection of the domain down to boxes of
/// at most `maxSize` cells per direction, with about a fifth of them dropped.
template <int D>
void bisect(const Box<D>& b, int maxSize, std::mt19937& rng, std::vector<Box<D>>& out) {
  int dir = 0;
  for (int d = 1; d < D; ++d)
    if (b.size(d) > b.size(dir)) dir = d;
  if (b.size(dir) <= maxSize) {
    if (std::uniform_int_distribution<int>(0, 4)(rng) != 0) out.push_back(b);
    return;
  }
  const int cut = b.lo(dir) + std::uniform_int_distribution<int>(1, b.size(dir) - 1)(rng);
  Box<D> lo = b, hi = b;
  lo.growHi(dir, cut - 1 - b.hi(dir));
  hi.growLo(dir, b.lo(dir) - cut);
  bisect(lo, maxSize, rng, out);
  bisect(hi, maxSize, rng, out);
}

template <int D>
std::vector<CopyOp<D>> bruteForce(const BoxLayout<D>& L, const IntVect<D>& ghost,
                                  const std::vector<IntVect<D>>& shifts) {
  std::vector<CopyOp<D>> ops;
  for (int dst = 0; dst < L.size(); ++dst) {
    const Box<D> grown = grow(L.box(dst), ghost);
    for (int src = 0; src < L.size(); ++src)
      for (const auto& s : shifts) {
        if (src == dst && s == IntVect<D>::zero()) continue;
        const Box<D> r = grown & shift(L.box(src), s);
        if (!r.empty()) ops.push_back(CopyOp<D>{src, dst, r, s});
      }
  }
  return ops;
}

template <int D>
bool sameOp(const CopyOp<D>& a, const CopyOp<D>& b) {
  return a.src == b.src && a.dst == b.dst && a.dstRegion == b.dstRegion && a.shift == b.shift;
}

template <int D>
void checkCopierAgainstBruteForce(const IntVect<D>& n, const std::array<bool, D>& per, const IntVect<D>& ghost,
                                  int maxSize, unsigned seed) {
  std::mt19937 rng(seed);
  const auto dom = makeDomain<D>(n, per);
  std::vector<Box<D>> boxes;
  bisect(dom.box(), maxSize, rng, boxes);
  std::shuffle(boxes.begin(), boxes.end(), rng);
  const int nRanks = 3;
  std::vector<int> owners(boxes.size());
  for (auto& o : owners) o = std::uniform_int_distribution<int>(0, nRanks - 1)(rng);
  const BoxLayout<D> L(dom, boxes, owners);
  INFO("D = " << D << ", boxes = " << L.size() << ", seed = " << seed);

  const Copier<D> c0(L, ghost, 0);
  const auto& ops = c0.allOps();
  const auto ref = bruteForce(L, ghost, Copier<D>::periodicShifts(dom, ghost));
  REQUIRE(ops.size() == ref.size());
  bool same = true;
  for (std::size_t i = 0; i < ops.size(); ++i) same = same && sameOp(ops[i], ref[i]);
  CHECK(same);

  // The image range is enough: images up to four domain lengths away add nothing.
  std::vector<IntVect<D>> wide;
  IntVect<D> span;
  for (int d = 0; d < D; ++d) span[d] = per[d] ? 4 : 0;
  forEachCell(Box<D>(-span, span), [&](int i, int j, int k) { wide.push_back(iv<D>(i, j, k) * dom.box().size()); });
  CHECK(bruteForce(L, ghost, wide).size() == ref.size());

  // Each ghost cell gets at most one op (none lands on valid cells).
  for (int dst = 0; dst < L.size(); ++dst) {
    FArray<D> hits(grow(L.box(dst), ghost), 1, 0.0);
    for (const auto& op : ops)
      if (op.dst == dst) forEachCell(op.dstRegion, [&](int i, int j, int k) { hits(iv<D>(i, j, k)) += 1; });
    bool ok = true;
    forEachCell(hits.box(), [&](int i, int j, int k) {
      const Real h = hits(iv<D>(i, j, k));
      ok = ok && h <= 1 && !(h > 0 && L.box(dst).contains(iv<D>(i, j, k)));
    });
    CHECK(ok);
  }

  // The split by rank: every op is local, sent or received exactly where its owners
  // say, and rank a's sends to b are rank b's receives from a, op for op.
  std::vector<Copier<D>> per_rank;
  for (int r = 0; r < nRanks; ++r) per_rank.emplace_back(L, ghost, r);
  for (int a = 0; a < nRanks; ++a) {
    std::size_t nLocal = 0;
    for (const auto& op : ops) nLocal += (L.owner(op.src) == a && L.owner(op.dst) == a);
    CHECK(per_rank[a].localOps().size() == nLocal);
    for (const auto& sp : per_rank[a].sends()) {
      CHECK(sp.rank != a);
      const auto& rv = per_rank[sp.rank].recvs();
      auto it = std::find_if(rv.begin(), rv.end(), [&](const auto& p) { return p.rank == a; });
      REQUIRE(it != rv.end());
      REQUIRE(it->ops.size() == sp.ops.size());
      CHECK(it->cells == sp.cells);
      bool match = true;
      for (std::size_t i = 0; i < sp.ops.size(); ++i) match = match && sameOp(sp.ops[i], it->ops[i]);
      CHECK(match);
    }
  }
}

}  // namespace

TEST_CASE("Copier: the bucketed build equals the brute-force op list", "[grid][exchange][copier]") {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    checkCopierAgainstBruteForce<1>(IntVect<1>{40}, {true}, IntVect<1>{3}, 4, seed);
    checkCopierAgainstBruteForce<2>(IntVect<2>{30, 21}, {true, false}, IntVect<2>{2, 3}, 6, seed);
    checkCopierAgainstBruteForce<2>(IntVect<2>{9, 7}, {true, true}, IntVect<2>{4, 2}, 2, seed);
    checkCopierAgainstBruteForce<3>(IntVect<3>{16, 12, 10}, {false, true, true}, IntVect<3>{2, 1, 3}, 4, seed);
  }
}
