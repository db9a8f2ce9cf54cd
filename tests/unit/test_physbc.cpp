// Unit tests of the physical boundary conditions (PhysBC) after a ghost exchange:
// outflow, reflecting and symmetry faces with scalar, vector and tensor parities, in
// 1D/2D/3D, with edges and corners between walls and between a wall and a periodic face.
#include <catch2/catch.hpp>

#include "grid_test_helpers.hpp"

#include <vector>

#include "core/Error.hpp"
#include "grid/PhysBC.hpp"

using namespace cesf;
using cesf::testing::iv;

namespace {

/// What a test component is, described independently of `Parity`.
struct Comp {
  int a = -1, b = -1;  // scalar: both -1; vector component a: b = -1; tensor (a, b)
  /// The sign under the mirror normal to d, from the definition: a vector component
  /// is odd along itself, a tensor component when exactly one index is the normal.
  int sign(int d) const {
    if (a < 0) return 1;
    if (b < 0) return a == d ? -1 : 1;
    return ((a == d) != (b == d)) ? -1 : 1;
  }
  Parity parity() const {
    if (a < 0) return Parity::scalar();
    if (b < 0) return Parity::vector(a);
    return Parity::tensor(a, b);
  }
};

const std::vector<Comp> kComps = {{-1, -1}, {0, -1}, {1, -1}, {2, -1}, {0, 0}, {0, 1}, {1, 0}, {1, 2}, {2, 2}};

/// A smooth-free, distinct value per (cell, component), exactly representable.
template <int D>
Real field(const IntVect<D>& p, int n) {
  Real v = 1000.0 * (n + 1);
  int scale = 1;
  for (int d = 0; d < D; ++d) {
    v += scale * (p[d] + 5);
    scale *= 20;
  }
  return v;
}

using Kinds2 = std::array<BCKind, 2>;

/// The analytic ghost value: map each direction independently (wrap, clamp to the
/// face, or mirror with the component's sign), then evaluate the field.
template <int D>
Real expected(const std::array<Kinds2, D>& kinds, const Box<D>& dom, IntVect<D> p, int n) {
  Real sgn = 1;
  for (int d = 0; d < D; ++d) {
    const int lo = dom.lo(d), hi = dom.hi(d), L = dom.size(d);
    if (p[d] >= lo && p[d] <= hi) continue;
    const int side = p[d] < lo ? 0 : 1;
    switch (kinds[d][side]) {
      case BCKind::Periodic: p[d] = lo + ((p[d] - lo) % L + L) % L; break;
      case BCKind::Outflow: p[d] = side == 0 ? lo : hi; break;
      case BCKind::Reflecting:
      case BCKind::Symmetry:
        p[d] = side == 0 ? 2 * lo - 1 - p[d] : 2 * hi + 1 - p[d];
        sgn *= kComps[n].sign(d);
        break;
    }
  }
  return sgn * field<D>(p, n);
}

template <int D>
ProblemDomain<D> makeDomain(const IntVect<D>& lo, const IntVect<D>& hi, const std::array<bool, D>& per) {
  std::array<Real, D> xlo{}, dx{};
  for (int d = 0; d < D; ++d) dx[d] = 0.1;
  return ProblemDomain<D>(Box<D>(lo, hi), per, xlo, dx);
}

/// Exchange then fill; returns the number of cells (of all components) that differ
/// from the analytic value.
template <int D>
long fillMismatches(const std::array<Kinds2, D>& kinds, const IntVect<D>& lo, const IntVect<D>& hi, int maxBox,
                    int g) {
  std::vector<Parity> par;
  for (const auto& c : kComps) par.push_back(c.parity());
  const PhysBC<D> bc(kinds, par);
  const BoxLayout<D> L(makeDomain<D>(lo, hi, bc.periodicity()), maxBox, 1);
  const int nc = static_cast<int>(kComps.size());
  LevelData<D> ld(L, nc, g, -777.0);
  for (int l = 0; l < ld.numLocal(); ++l)
    forEachCell(ld.validBox(l), [&](int i, int j, int k) {
      for (int n = 0; n < nc; ++n) ld[l](iv<D>(i, j, k), n) = field<D>(iv<D>(i, j, k), n);
    });
  ld.exchange();
  bc.fill(ld);
  long bad = 0;
  for (int l = 0; l < ld.numLocal(); ++l)
    forEachCell(ld[l].box(), [&](int i, int j, int k) {
      for (int n = 0; n < nc; ++n)
        if (ld[l](iv<D>(i, j, k), n) != expected<D>(kinds, L.domain().box(), iv<D>(i, j, k), n)) ++bad;
    });
  return bad;
}

constexpr BCKind P = BCKind::Periodic, O = BCKind::Outflow, R = BCKind::Reflecting, S = BCKind::Symmetry;

}  // namespace

TEST_CASE("Parity: scalars even, vectors odd along themselves, tensors odd with one normal index",
          "[grid][physbc]") {
  for (int d = 0; d < 3; ++d) {
    CHECK(Parity::scalar().sign(d) == 1);
    for (int a = 0; a < 3; ++a) {
      CHECK(Parity::vector(a).sign(d) == (a == d ? -1 : 1));
      for (int b = 0; b < 3; ++b) CHECK(Parity::tensor(a, b).sign(d) == (((a == d) != (b == d)) ? -1 : 1));
    }
  }
  CHECK(Parity::tensor(0, 0).sign(0) == 1);   // normal-normal: even
  CHECK(Parity::tensor(0, 1).sign(0) == -1);  // normal-tangential: odd
  CHECK(Parity::tensor(1, 2).sign(0) == 1);   // tangential-tangential: even
}

TEST_CASE("PhysBC: every ghost equals its analytic image, D = 1", "[grid][physbc]") {
  using K = std::array<Kinds2, 1>;
  for (const K& k : {K{{{O, O}}}, K{{{R, S}}}, K{{{S, O}}}, K{{{P, P}}}})
    for (int g = 1; g <= 3; ++g) {
      INFO("ghost " << g << ", kinds " << toString(k[0][0]) << "/" << toString(k[0][1]));
      CHECK(fillMismatches<1>(k, IntVect<1>{-2}, IntVect<1>{6}, 2, g) == 0);
    }
}

TEST_CASE("PhysBC: edges where walls meet and where a periodic face meets a wall, D = 2", "[grid][physbc]") {
  using K = std::array<Kinds2, 2>;
  const K cases[] = {
      K{{{O, O}, {O, O}}},  // outflow corners
      K{{{R, R}, {R, R}}},  // reflecting box: corners flip both normal components
      K{{{R, O}, {S, R}}},  // mixed walls
      K{{{P, P}, {R, O}}},  // periodic x meets walls in y
      K{{{S, R}, {P, P}}},  // walls in x meet periodic y
  };
  for (const K& k : cases)
    for (int g = 1; g <= 3; ++g) {
      INFO("ghost " << g << ", x " << toString(k[0][0]) << "/" << toString(k[0][1]) << ", y " << toString(k[1][0])
                    << "/" << toString(k[1][1]));
      // Boxes of width 2-3: the widest ghosts reach past a face from boxes that do
      // not touch it.
      CHECK(fillMismatches<2>(k, IntVect<2>{0, -3}, IntVect<2>{6, 2}, 3, g) == 0);
      CHECK(fillMismatches<2>(k, IntVect<2>{0, 0}, IntVect<2>{4, 3}, 2, g) == 0);
    }
}

TEST_CASE("PhysBC: corners of three faces, D = 3", "[grid][physbc]") {
  using K = std::array<Kinds2, 3>;
  const K cases[] = {
      K{{{R, R}, {R, R}, {R, R}}},
      K{{{O, R}, {S, O}, {R, S}}},
      K{{{P, P}, {R, O}, {S, R}}},
      K{{{R, S}, {P, P}, {O, O}}},
      K{{{P, P}, {P, P}, {R, O}}},
  };
  for (const K& k : cases)
    for (int g = 1; g <= 3; g += 2) {
      INFO("ghost " << g << ", kinds " << toString(k[0][0]) << "/" << toString(k[0][1]) << " "
                    << toString(k[1][0]) << "/" << toString(k[1][1]) << " " << toString(k[2][0]) << "/"
                    << toString(k[2][1]));
      CHECK(fillMismatches<3>(k, IntVect<3>{0, 0, 0}, IntVect<3>{3, 4, 2}, 2, g) == 0);
    }
}

TEST_CASE("PhysBC: fill touches only ghost cells beyond a non-periodic face", "[grid][physbc]") {
  // No exchange: interior and periodic ghosts hold a sentinel and must keep it; every
  // cell inside the domain (after periodic wrapping) must be unchanged.
  using K = std::array<Kinds2, 3>;
  const K k{{{P, P}, {R, O}, {S, O}}};
  std::vector<Parity> par(kComps.size());
  for (std::size_t n = 0; n < kComps.size(); ++n) par[n] = kComps[n].parity();
  const PhysBC<3> bc(k, par);
  const BoxLayout<3> L(makeDomain<3>({0, 0, 0}, {5, 4, 3}, bc.periodicity()), 2, 1);
  const int nc = static_cast<int>(kComps.size());
  LevelData<3> ld(L, nc, 2, -777.0);
  for (int l = 0; l < ld.numLocal(); ++l)
    forEachCell(ld.validBox(l), [&](int i, int j, int kk) {
      for (int n = 0; n < nc; ++n) ld[l](iv<3>(i, j, kk), n) = field<3>(iv<3>(i, j, kk), n);
    });
  bc.fill(ld);
  const Box<3>& dom = L.domain().box();
  long changedInside = 0, outside = 0;
  for (int l = 0; l < ld.numLocal(); ++l)
    forEachCell(ld[l].box(), [&](int i, int j, int kk) {
      const IntVect<3> p{i, j, kk};
      bool beyond = false;
      for (int d = 0; d < 3; ++d) beyond = beyond || (!L.domain().isPeriodic(d) && (p[d] < dom.lo(d) || p[d] > dom.hi(d)));
      outside += beyond;
      for (int n = 0; n < nc; ++n) {
        const Real before = ld.validBox(l).contains(p) ? field<3>(p, n) : -777.0;
        if (!beyond && ld[l](p, n) != before) ++changedInside;
      }
    });
  CHECK(changedInside == 0);
  CHECK(outside > 0);  // the test saw cells beyond the walls
}

TEST_CASE("PhysBC: kinds, periodicity and parsing are checked", "[grid][physbc]") {
  using K = std::array<Kinds2, 2>;
  CHECK_THROWS_AS(PhysBC<2>(K{{{P, O}, {R, R}}}, {}), InputError);
  const PhysBC<2> bc(K{{{P, P}, {R, R}}}, {});
  CHECK(bc.periodicity() == std::array<bool, 2>{true, false});
  // A domain whose periodicity disagrees with the kinds is a bug, caught.
  FArray<2> f(Box<2>({-1, -1}, {4, 4}), 1);
  CHECK_THROWS_AS(bc.fill(f, Box<2>({0, 0}, {3, 3}), makeDomain<2>({0, 0}, {3, 3}, {false, false})), LogicError);
  // Reflecting needs a domain at least as wide as the ghost region.
  FArray<2> g(Box<2>({-3, -3}, {4, 4}), 1);
  CHECK_THROWS_AS(bc.fill(g, Box<2>({0, 0}, {1, 1}), makeDomain<2>({0, 0}, {1, 1}, {true, false})), LogicError);

  for (BCKind kk : {P, O, R, S}) CHECK(parseBCKind(toString(kk)) == kk);
  CHECK_THROWS_AS(parseBCKind("wall"), InputError);
}
