#pragma once
/// \file grid_test_helpers.hpp
/// \brief Small builders shared by the grid tests (serial and MPI).

#include <array>

#include "grid/ProblemDomain.hpp"

namespace cesf::testing {

/// The first D of (i, j, k) as an IntVect<D>.
template <int D>
IntVect<D> iv(int i, int j, int k) {
  return IntVect<D>::fromIJK(i, j, k);
}

/// The unit cube cut into n cells, periodic where `per` says, lower corner 0.
template <int D>
ProblemDomain<D> makeDomain(const IntVect<D>& n, const std::array<bool, D>& per) {
  std::array<Real, D> xlo{}, dx{};
  for (int d = 0; d < D; ++d) dx[d] = 1.0 / n[d];
  return ProblemDomain<D>(Box<D>(IntVect<D>::zero(), n - IntVect<D>::unit()), per, xlo, dx);
}

}  // namespace cesf::testing
