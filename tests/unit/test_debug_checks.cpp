// Unit tests of the debug-only checks: CESF_ASSERT and the bounds checks of ArrayView
// and FArray. With CESF_DEBUG (`make test-debug`) a misuse throws LogicError; without
// it (Release) CESF_ASSERT must not even evaluate its condition.
#include <catch2/catch.hpp>

#include <string>

#include "core/Error.hpp"
#include "grid/Box.hpp"
#include "grid/FArray.hpp"

using namespace cesf;

namespace {
int evaluations = 0;
bool counted(bool value) {
  ++evaluations;
  return value;
}
}  // namespace

#ifdef CESF_DEBUG

TEST_CASE("CESF_ASSERT: throws LogicError with file:line and the message in the debug build", "[core][debug]") {
  // CESF_ASSERT is a statement: each check runs it in a lambda.
  evaluations = 0;
  CHECK_NOTHROW([] { CESF_ASSERT(counted(true), "never shown"); }());
  CHECK(evaluations == 1);
  CHECK_THROWS_AS([] { CESF_ASSERT(counted(false), "an invariant"); }(), LogicError);
  CHECK(evaluations == 2);
  const int two = 2;
  CHECK_THROWS_WITH([&] { CESF_ASSERT(two + 1 == 4, "arithmetic broke"); }(),
                    Catch::Contains("test_debug_checks.cpp:") && Catch::Contains("arithmetic broke"));
}

TEST_CASE("ArrayView: out-of-bounds index or component throws in the debug build", "[grid][debug]") {
  // A 2D array with ghost-like negative indices: k is 0, two components.
  FArray<2> a(Box<2>({-1, 2}, {3, 5}), 2, 1.0);
  View v = a.view();
  ConstView c = a.constView();

  // Every corner and both components are inside.
  CHECK_NOTHROW(v(-1, 2, 0, 0) = 2.0);
  CHECK_NOTHROW(v(3, 5, 0, 1) = 3.0);
  CHECK(c(-1, 2, 0, 0) == 2.0);
  CHECK(c(3, 5, 0, 1) == 3.0);
  CHECK_NOTHROW(v.row(5, 0, 1));

  // One past each bound, in every index, and the component.
  CHECK_THROWS_AS(v(4, 2, 0, 0), LogicError);
  CHECK_THROWS_AS(v(-2, 2, 0, 0), LogicError);
  CHECK_THROWS_AS(c(0, 6, 0, 0), LogicError);
  CHECK_THROWS_AS(c(0, 1, 0, 0), LogicError);
  CHECK_THROWS_AS(v(0, 2, 1, 0), LogicError);  // k must be 0 in 2D
  CHECK_THROWS_AS(v(0, 2, 0, 2), LogicError);
  CHECK_THROWS_AS(v(0, 2, 0, -1), LogicError);
  // The message names the caller, the index, the component and the bounds.
  CHECK_THROWS_WITH(c(4, 2, 0, 1), Catch::Contains("test_debug_checks.cpp:") && Catch::Contains("(4, 2, 0)") &&
                                       Catch::Contains("component 1") && Catch::Contains("(-1, 2, 0)..(3, 5, 0)") &&
                                       Catch::Contains("2 components"));

  // row() checks (j, k, n) only: its pointer is indexed along i by the caller.
  CHECK_THROWS_AS(v.row(6, 0, 0), LogicError);
  CHECK_THROWS_AS(v.row(2, 1, 0), LogicError);
  CHECK_THROWS_AS(c.row(2, 0, 2), LogicError);

  // A default view holds nothing.
  CHECK_THROWS_AS(ConstView{}(0, 0, 0, 0), LogicError);
}

TEST_CASE("FArray: out-of-bounds element access throws in the debug build", "[grid][debug]") {
  FArray<3> a(Box<3>({0, 0, 0}, {1, 2, 3}), 1, 0.5);
  CHECK(a(IntVect<3>{1, 2, 3}) == 0.5);
  CHECK_NOTHROW(a(IntVect<3>{0, 0, 0}) = 1.5);
  CHECK_THROWS_AS(a(IntVect<3>{2, 0, 0}), LogicError);
  CHECK_THROWS_AS(a(IntVect<3>{0, 0, -1}), LogicError);
  CHECK_THROWS_AS(a(IntVect<3>{0, 0, 0}, 1), LogicError);
  const FArray<3>& ca = a;
  CHECK_THROWS_WITH(ca(IntVect<3>{0, 3, 0}), Catch::Contains("(0, 3, 0)") && Catch::Contains("(0, 0, 0)..(1, 2, 3)"));
}

#else

TEST_CASE("CESF_ASSERT: compiles to nothing without CESF_DEBUG", "[core][debug]") {
  evaluations = 0;
  CESF_ASSERT(counted(false), "not evaluated in Release");
  CESF_ASSERT(counted(true), std::string("nor is the message: ") + std::to_string(counted(true)));
  CHECK(evaluations == 0);
  // The view's accessors are the bare index computations: nothing to check at run time
  // beyond their values.
  FArray<2> a(Box<2>({-1, 2}, {3, 5}), 2, 1.0);
  View v = a.view();
  v(3, 5, 0, 1) = 4.0;
  CHECK(a(IntVect<2>{3, 5}, 1) == 4.0);
  CHECK(v.row(5, 0, 1)[4] == 4.0);
}

#endif
