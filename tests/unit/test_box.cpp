// Unit tests of the box calculus (IntVect, Box) and of FArray views.
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "grid/Box.hpp"
#include "grid/FArray.hpp"

using namespace cesf;

TEST_CASE("Box: size, contains, intersect", "[grid][box]") {
  Box<2> a({0, 0}, {7, 3});
  CHECK(a.numPts() == 32);
  CHECK(a.size(0) == 8);
  CHECK(a.contains(IntVect<2>{7, 3}));
  CHECK_FALSE(a.contains(IntVect<2>{8, 0}));
  Box<2> b({4, 2}, {10, 10});
  const Box<2> c = a & b;
  CHECK(c == Box<2>({4, 2}, {7, 3}));
  CHECK(a.intersects(b));
  CHECK_FALSE(a.intersects(Box<2>({8, 0}, {9, 3})));
  CHECK(Box<2>().empty());
  CHECK((a & Box<2>({20, 20}, {21, 21})).empty());
  CHECK((a & Box<2>({20, 20}, {21, 21})).numPts() == 0);
}

TEST_CASE("Box: grow and shift", "[grid][box]") {
  Box<3> a({0, 0, 0}, {3, 3, 3});
  CHECK(grow(a, 2) == Box<3>({-2, -2, -2}, {5, 5, 5}));
  CHECK(grow(grow(a, 2), -2) == a);
  Box<3> b = a;
  b.grow(1, 3);
  CHECK(b == Box<3>({0, -3, 0}, {3, 6, 3}));
  CHECK(shift(a, IntVect<3>{1, -1, 2}) == Box<3>({1, -1, 2}, {4, 2, 5}));
  CHECK(a.adjCellLo(0, 2) == Box<3>({-2, 0, 0}, {-1, 3, 3}));
  CHECK(a.adjCellHi(2, 1) == Box<3>({0, 0, 4}, {3, 3, 4}));
}

TEST_CASE("Box: refine and coarsen, negative indices included", "[grid][box]") {
  Box<2> a({-3, -1}, {2, 4});
  const Box<2> f = refine(a, 4);
  CHECK(f == Box<2>({-12, -4}, {11, 19}));
  CHECK(coarsen(f, 4) == a);
  // Coarsening covers: any fine box lies inside the refinement of its coarsening.
  Box<2> odd({-5, 3}, {6, 7});
  CHECK(refine(coarsen(odd, 2), 2).contains(odd));
  CHECK(coarsen(odd, 2) == Box<2>({-3, 1}, {3, 3}));
  CHECK(floorDiv(-1, 2) == -1);
  CHECK(floorDiv(-2, 2) == -1);
  CHECK(floorDiv(-3, 2) == -2);
}

TEST_CASE("Box: face boxes", "[grid][box]") {
  Box<2> a({0, 0}, {3, 1});
  const Box<2> fx = surroundingNodes(a, 0);
  CHECK(fx.numPts() == 5 * 2);
  CHECK(fx.isNode(0));
  CHECK_FALSE(fx.isNode(1));
  CHECK(enclosedCells(fx, 0) == a);
  // Faces refine onto the coincident fine faces: 4 coarse faces -> 4*2+1 fine ones.
  CHECK(refine(fx, 2).size(0) == 9);
  CHECK(coarsen(refine(fx, 2), 2) == fx);
}

namespace {
// How many of boxShell's boxes hold each cell of b, against the definition (a cell within
// width[d] of a face normal to d, for some d).
template <int D>
void checkShell(const Box<D>& b, const IntVect<D>& width) {
  const std::vector<Box<D>> shell = boxShell(b, width);
  long wrong = 0;
  forEachCell(b, [&](int i, int j, int k) {
    const IntVect<D> p = IntVect<D>::fromIJK(i, j, k);
    bool near = false;
    for (int d = 0; d < D; ++d) near = near || p[d] - b.lo(d) < width[d] || b.hi(d) - p[d] < width[d];
    int held = 0;
    for (const Box<D>& s : shell) held += s.contains(p);
    const bool whole = shell.size() == 1 && shell[0] == b;  // the slabs would cover b
    wrong += whole ? held != 1 : held != (near ? 1 : 0);
  });
  for (const Box<D>& s : shell) wrong += !b.contains(s);
  CHECK(wrong == 0);
}
}  // namespace

TEST_CASE("Box: the shell of a box's cells near its faces, disjoint", "[grid][box]") {
  checkShell(Box<2>({3, -2}, {12, 9}), IntVect<2>{2, 2});
  checkShell(Box<2>({0, 0}, {31, 31}), IntVect<2>{2, 1});
  checkShell(Box<3>({-4, 0, 5}, {11, 9, 20}), IntVect<3>{2, 3, 1});
  checkShell(Box<3>({0, 0, 0}, {7, 7, 7}), IntVect<3>{2, 2, 2});
  checkShell(Box<1>({5}, {20}), IntVect<1>{3});
  // Slabs that would meet: the whole box, once.
  CHECK(boxShell(Box<2>({0, 0}, {3, 9}), IntVect<2>{2, 2}) == std::vector<Box<2>>{Box<2>({0, 0}, {3, 9})});
  CHECK(boxShell(Box<2>({0, 0}, {9, 9}), IntVect<2>{2, 2}).size() == 4);
}

TEST_CASE("FArray: Fortran order, component-major, views", "[grid][farray]") {
  Box<3> b({1, 2, 3}, {4, 4, 4});
  FArray<3> f(b, 2);
  View v = f.view();
  forEachCell(b, [&](int i, int j, int k) {
    v(i, j, k, 0) = i + 10 * j + 100 * k;
    v(i, j, k, 1) = -(i + 10 * j + 100 * k);
  });
  // i is the unit stride, then j, then k, then the component.
  CHECK(f.data()[0] == 1 + 20 + 300);
  CHECK(f.data()[1] == 2 + 20 + 300);
  CHECK(f.data()[4] == 1 + 30 + 300);
  CHECK(f.data()[4 * 3] == 1 + 20 + 400);
  CHECK(f.data()[4 * 3 * 2] == -(1 + 20 + 300));
  CHECK(f(IntVect<3>{3, 4, 4}, 1) == -(3 + 40 + 400));
  CHECK(&v(2, 3, 4, 1) == &f(IntVect<3>{2, 3, 4}, 1));
  // A 1D view ignores j, k (they are 0).
  FArray<1> g(Box<1>({-2}, {2}), 1);
  g.view()(-2, 0, 0) = 5;
  CHECK(g.data()[0] == 5);
}

TEST_CASE("FArray: the Rows layout keeps a row's components together", "[grid][farray]") {
  const Box<3> b({1, 2, 3}, {4, 4, 4});
  FArray<3> f(b, 2, 0.0, FArrayLayout::Rows);
  CHECK(f.layout() == FArrayLayout::Rows);
  const View v = f.view();
  forEachCell(b, [&](int i, int j, int k) {
    v(i, j, k, 0) = i + 10 * j + 100 * k;
    v(i, j, k, 1) = -(i + 10 * j + 100 * k);
  });
  // i the unit stride, then the component (a row of 4), then j, then k.
  CHECK(v.sn == 4);
  CHECK(v.sj == 8);
  CHECK(v.sk == 24);
  CHECK(f.data()[0] == 1 + 20 + 300);
  CHECK(f.data()[1] == 2 + 20 + 300);
  CHECK(f.data()[4] == -(1 + 20 + 300));
  CHECK(f.data()[8] == 1 + 30 + 300);
  CHECK(f.data()[24] == 1 + 20 + 400);
  // The element accessor and the view agree; every point and component has its own slot.
  std::vector<int> hits(f.size(), 0);
  forEachCell(b, [&](int i, int j, int k) {
    for (int n = 0; n < 2; ++n) {
      CHECK(&v(i, j, k, n) == &f(IntVect<3>{i, j, k}, n));
      ++hits[static_cast<std::size_t>(&v(i, j, k, n) - f.data())];
    }
  });
  CHECK(std::count(hits.begin(), hits.end(), 1) == static_cast<long>(f.size()));
  // A copy between the layouts moves values, not slots; reshape keeps the layout.
  FArray<3> g(b, 2);
  g.copy(f, b, 0, 0, 2);
  forEachCell(b, [&](int i, int j, int k) { CHECK(g.view()(i, j, k, 1) == -(i + 10 * j + 100 * k)); });
  f.reshape(shift(b, IntVect<3>{1, 0, 0}), 2, FArrayLayout::Rows);
  CHECK(f.data()[4] == -(1 + 20 + 300));  // moved, not redefined
  f.reshape(b, 2);
  CHECK(f.layout() == FArrayLayout::Blocks);
}

TEST_CASE("FArray: copy on a region", "[grid][farray]") {
  FArray<2> a(Box<2>({0, 0}, {3, 3}), 2, 1.0), b(Box<2>({2, 2}, {5, 5}), 1, 0.0);
  b.copy(a, Box<2>({0, 0}, {9, 9}), 1, 0, 1);
  CHECK(b(IntVect<2>{3, 3}) == 1.0);
  CHECK(b(IntVect<2>{4, 3}) == 0.0);
}
