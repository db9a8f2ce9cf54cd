#pragma once
/// \file FluidIntegratorImpl.hpp
/// \brief Definitions of FluidIntegrator<D>.

#include <limits>
#include <string>

#include "core/Error.hpp"
#include "fluid/FluidIntegrator.hpp"
#include "fluid/FluidPhysicsImpl.hpp"
#include "hydro/UnsplitGodunovImpl.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::fluid {

template <int D>
FluidIntegrator<D>::FluidIntegrator(const FluidPhysics& phys, const PhysBC<D>& bc)
    : phys_(phys), bc_(bc), ctu_(phys) {}

namespace detail {

/// Runs `f` on this rank; if it throws a RunError on any rank, every rank throws one
/// (with this rank's message, or a pointer to the failing rank), so that no rank waits
/// forever in the next collective.
template <class F>
void collectively(F&& f) {
  std::string msg;
  int bad = 0;
  try {
    f();
  } catch (const RunError& e) {
    msg = e.what();
    bad = 1;
  }
  if (mpi::allSumInt(bad) > 0)
    throw RunError(bad ? msg : std::string("another rank failed (see its message)"));
}

}  // namespace detail

template <int D>
Real FluidIntegrator<D>::stableDt(const LevelData<D>& U, Real cfl) const {
  Real rate = 0;
  detail::collectively([&] {
    for (int l = 0; l < U.numLocal(); ++l)
      rate = std::max(rate, phys_.maxRate<D>(U.validBox(l), U[l].constView(), U.domain().dx()));
  });
  const Real dt = rate > 0 ? cfl / rate : std::numeric_limits<Real>::max();
  return mpi::allMin(dt);
}

template <int D>
void FluidIntegrator<D>::advance(LevelData<D>& U, Real dt) {
  CESF_REQUIRE(U.ghost().min() >= ghostWidth(), "FluidIntegrator::advance: U has too few ghost cells");
  CESF_REQUIRE(U.nComp() == FluidPhysics::kNumCons, "FluidIntegrator::advance: U must have the fluid components");
  if (phys_.options().split) {
    // Split sweeps: each direction after its own ghost fill.
    for (int s = 0; s < D; ++s) {
      const int d = (steps_ % 2 == 0) ? s : D - 1 - s;
      U.exchange();
      bc_.fill(U);
      detail::collectively([&] {
        for (int l = 0; l < U.numLocal(); ++l)
          ctu_.sweepBox(d, U.validBox(l), U[l].view(), U.domain().dx(), dt, s == D - 1);
      });
    }
    ++steps_;
    return;
  }
  // Step 1. Ghost cells: neighbours and periodic images, then the physical boundaries.
  U.exchange();
  bc_.fill(U);
  // Step 2. The unsplit step box by box (each box reads only its own ghosted data).
  detail::collectively([&] {
    for (int l = 0; l < U.numLocal(); ++l) ctu_.advanceBox(U.validBox(l), U[l].view(), U.domain().dx(), dt);
  });
  ++steps_;
}

}  // namespace cesf::fluid
