// Unit tests of PlaneRingArray: scratch arrays whose planes along the last direction repeat
// in memory every R planes (the 3D plane pipeline's workspace).
#include <catch2/catch.hpp>

#include <cmath>

#include "grid/Box.hpp"
#include "grid/PlaneRing.hpp"

using namespace cesf;

namespace {
Box<3> box3(int x0, int y0, int z0, int x1, int y1, int z1) {
  return Box<3>(IntVect<3>::fromIJK(x0, y0, z0), IntVect<3>::fromIJK(x1, y1, z1));
}
// A value that differs for every point, component and plane.
Real tag(int i, int j, int k, int n) { return 1000.0 * k + 100.0 * n + 10.0 * j + i + 0.5; }
}  // namespace

TEST_CASE("PlaneRingArray: planes R apart share memory, planes closer do not", "[grid][ring]") {
  // 7 x 5 x 12 points (a plane of 35 points and 3 components: less than a page, padded),
  // the planes repeating every 4; a view with negative lower corners.
  const Box<3> b = box3(-2, -1, -3, 4, 3, 8);
  PlaneRingArray<3> a;
  a.reshapeScratch(b, 3, 4);
  REQUIRE(a.ring() == 4);
  REQUIRE(a.repeats());  // memory files (Linux)
  CHECK(a.residentBytes() == 4 * ring_detail::pageSize());  // 4 planes of one page each
  const View v = a.view();
  CHECK(v.sk % static_cast<std::ptrdiff_t>(ring_detail::pageSize() / sizeof(Real)) == 0);
  // Zero at creation.
  bool zero = true;
  forEachCell(b, [&](int i, int j, int k) {
    for (int n = 0; n < 3; ++n) zero = zero && v(i, j, k, n) == 0.0;
  });
  CHECK(zero);
  // Written plane by plane, as a pipeline does: the last 4 planes written read back as
  // written, every earlier plane reads as the plane a multiple of 4 above it.
  for (int k = b.lo(2); k <= b.hi(2); ++k) {
    for (int j = b.lo(1); j <= b.hi(1); ++j)
      for (int i = b.lo(0); i <= b.hi(0); ++i)
        for (int n = 0; n < 3; ++n) v(i, j, k, n) = tag(i, j, k, n);
    int wrong = 0;
    for (int kk = std::max(b.lo(2), k - 3); kk <= k; ++kk)  // the live planes
      forEachCell(box3(b.lo(0), b.lo(1), kk, b.hi(0), b.hi(1), kk), [&](int i, int j, int l) {
        for (int n = 0; n < 3; ++n) wrong += v(i, j, l, n) != tag(i, j, l, n);
      });
    CHECK(wrong == 0);
  }
  const int top = b.hi(2);
  int wrong = 0;
  forEachCell(b, [&](int i, int j, int k) {
    const int writer = k + (top - k) / 4 * 4;  // the last plane written over plane k
    for (int n = 0; n < 3; ++n) wrong += v(i, j, k, n) != tag(i, j, writer, n);
  });
  CHECK(wrong == 0);
}

TEST_CASE("PlaneRingArray: a ring of the box's height or more, and 2D, do not repeat", "[grid][ring]") {
  const Box<3> b = box3(0, 0, 0, 5, 4, 6);
  for (int ring : {7, 8, 100}) {
    PlaneRingArray<3> a;
    a.reshapeScratch(b, 2, ring);
    CHECK_FALSE(a.repeats());
    CHECK(a.ring() == 7);
    CHECK(a.residentBytes() == 6 * 5 * 7 * 2 * sizeof(Real));
    const View v = a.view();
    CHECK(v.sj == 6 * 2);  // FArrayLayout::Rows, no padding
    CHECK(v.sk == 6 * 5 * 2);
    forEachCell(b, [&](int i, int j, int k) {
      for (int n = 0; n < 2; ++n) v(i, j, k, n) = tag(i, j, k, n);
    });
    int wrong = 0;
    forEachCell(b, [&](int i, int j, int k) {
      for (int n = 0; n < 2; ++n) wrong += v(i, j, k, n) != tag(i, j, k, n);
    });
    CHECK(wrong == 0);
  }
  PlaneRingArray<2> a2;
  a2.reshapeScratch(Box<2>(IntVect<2>{0, 0}, IntVect<2>{9, 9}), 4, 1);
  CHECK_FALSE(a2.repeats());
  CHECK(a2.ring() == 1);  // a 2D box has one plane
  CHECK_THROWS_AS(a2.reshapeScratch(Box<2>(IntVect<2>{0, 0}, IntVect<2>{9, 9}), 4, 0), std::exception);
}

TEST_CASE("PlaneRingArray: keeps the storage of the shapes it had lately", "[grid][ring]") {
  PlaneRingArray<3> a;
  a.reshapeScratch(box3(0, 0, 0, 9, 9, 19), 2, 5);
  const View v0 = a.view();
  v0(3, 4, 2, 1) = 42.0;
  // The same shape elsewhere: the same memory, the values moved with the box.
  a.reshapeScratch(box3(10, 0, -20, 19, 9, -1), 2, 5);
  const View v1 = a.view();
  CHECK(v1.p == v0.p);
  CHECK(v1(13, 4, -18, 1) == 42.0);
  CHECK(v1(13, 4, -13, 1) == 42.0);  // 5 planes up: the same memory
  // Another shape: new storage, repeating still, every value writable and kept.
  a.reshapeScratch(box3(0, 0, 0, 30, 2, 9), 2, 3);
  CHECK(a.repeats());
  const View v2 = a.view();
  for (int k = 7; k <= 9; ++k)
    for (int i = 0; i <= 30; ++i) v2(i, 2, k, 0) = k + 0.25 * i;
  int wrong = 0;
  for (int k = 7; k <= 9; ++k)
    for (int i = 0; i <= 30; ++i) wrong += v2(i, 2, k, 0) != k + 0.25 * i;
  CHECK(wrong == 0);
  // Back to the first shape: its storage was kept, values and all (no new mapping).
  a.reshapeScratch(box3(0, 0, 0, 9, 9, 19), 2, 5);
  CHECK(a.view().p == v0.p);
  CHECK(a.view()(3, 4, 7, 1) == 42.0);
  // Beyond kKeptShapes other shapes, the first one's storage is given up: new, at 0.
  for (int s = 1; s <= static_cast<int>(PlaneRingArray<3>::kKeptShapes); ++s)
    a.reshapeScratch(box3(0, 0, 0, 9 + s, 9, 19), 2, 5);
  a.reshapeScratch(box3(0, 0, 0, 9, 9, 19), 2, 5);
  CHECK(a.view()(3, 4, 2, 1) == 0.0);
  // Moved: the storage goes with it (and is unmapped once).
  const View v3 = a.view();
  v3(0, 2, 9, 0) = 9.0;
  PlaneRingArray<3> b = std::move(a);
  CHECK(b.view().p == v3.p);
  CHECK(b.view()(0, 2, 9, 0) == 9.0);
}
