#pragma once
/// \file LevelIntegratorImpl.hpp
/// \brief Definitions of LevelIntegrator<D, Physics>.

#include <algorithm>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "hydro/LevelIntegrator.hpp"
#include "hydro/UnsplitGodunovImpl.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::hydro {


namespace detail {

/// The carried fields' parities: the Physics' `carriedParities()` when it has one, else
/// every field a scalar.
template <class Physics>
std::vector<Parity> carriedParities() {
  if constexpr (requires { Physics::carriedParities(); })
    return Physics::carriedParities();
  else
    return std::vector<Parity>(Physics::kNumCarried, Parity::scalar());
}

/// The boundary conditions of the carried fields: U's kinds with their parities.
template <int D, class Physics>
PhysBC<D> carriedBC(const PhysBC<D>& bc) {
  std::array<std::array<BCKind, 2>, D> k;
  for (int d = 0; d < D; ++d) k[d] = {bc.kind(d, 0), bc.kind(d, 1)};
  return PhysBC<D>(k, carriedParities<Physics>());
}

}  // namespace detail

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
LevelIntegrator<D, Physics>::LevelIntegrator(const Physics& phys, const PhysBC<D>& bc, bool split)
    : phys_(phys), bc_(bc), carriedBC_(detail::carriedBC<D, Physics>(bc)), split_(split), ctu_(phys) {}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
Real LevelIntegrator<D, Physics>::stableDt(const LevelData<D>& U, Real cfl) const {
  Real rate = 0;
  collectively([&] {
    for (int l = 0; l < U.numLocal(); ++l)
      rate = std::max(rate, phys_.template maxRate<D>(U.validBox(l), U[l].constView(), U.domain().dx()));
  });
  const Real dt = rate > 0 ? cfl / rate : std::numeric_limits<Real>::max();
  return mpi::allMin(dt);
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void LevelIntegrator<D, Physics>::fillGhosts(LevelData<D>& U) {
  Stopwatch sw;
  U.exchange();
  bc_.fill(U);
  if (carried_) {
    carried_->exchange();
    carriedBC_.fill(*carried_);
  }
  ctu_.timers().exchange += sw.lap();
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
LevelData<D>* LevelIntegrator<D, Physics>::carried(const LevelData<D>& U) {
  if constexpr (Physics::kNumCarried == 0) {
    return nullptr;
  } else {
    if (!carried_) carried_ = std::make_unique<LevelData<D>>(U.layout(), Physics::kNumCarried, Physics::kGhost);
    return carried_.get();
  }
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
void LevelIntegrator<D, Physics>::advance(LevelData<D>& U, Real dt) {
  CESF_REQUIRE(U.ghost().min() >= ghostWidth(), "LevelIntegrator::advance: U has too few ghost cells");
  CESF_REQUIRE(U.nComp() == Physics::kNumCons, "LevelIntegrator::advance: U must have the Physics' components");
  LevelData<D>* c = carried(U);
  auto carriedView = [&](int l) { return c ? (*c)[l].view() : View{}; };
  if (split_) {
    // Split sweeps: each direction after its own ghost fill.
    for (int s = 0; s < D; ++s) {
      const int d = (steps_ % 2 == 0) ? s : D - 1 - s;
      fillGhosts(U);
      collectively([&] {
        for (int l = 0; l < U.numLocal(); ++l)
          ctu_.sweepBox(d, U.validBox(l), U[l].view(), U.domain().dx(), dt, s == D - 1, carriedView(l));
      });
    }
    ++steps_;
    return;
  }
  // Step 1. Ghost cells: neighbours and periodic images, then the physical boundaries.
  fillGhosts(U);
  // Step 2. The unsplit step box by box (each box reads only its own ghosted data).
  collectively([&] {
    for (int l = 0; l < U.numLocal(); ++l)
      ctu_.advanceBox(U.validBox(l), U[l].view(), U.domain().dx(), dt, carriedView(l));
  });
  ++steps_;
}

template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
std::vector<Real> LevelIntegrator<D, Physics>::totals(const LevelData<D>& U) const {
  const int nc = U.nComp();
  std::vector<int> ids;
  std::vector<std::vector<Real>> vals;
  for (int l = 0; l < U.numLocal(); ++l) {
    std::vector<Real> s(nc, 0.0);
    const ConstView v = U[l].constView();
    forEachCell(U.validBox(l), [&](int i, int j, int k) {
      for (int n = 0; n < nc; ++n) s[n] += v(i, j, k, n);
    });
    ids.push_back(U.globalIndex(l));
    vals.push_back(std::move(s));
  }
  std::vector<Real> t = mpi::orderedSum(ids, vals, U.layout().size(), nc);
  const Real vol = U.domain().cellVolume();
  for (Real& x : t) x *= vol;
  return t;
}

}  // namespace cesf::hydro
