#pragma once
/// \file ScalarAdvectionImpl.hpp
/// \brief Definitions of ScalarAdvection<D>.
#include <algorithm>
#include <cmath>
#include <limits>

#include "advection/CTUKernelImpl.hpp"
#include "advection/FaceVelocityCache.hpp"
#include "advection/ScalarAdvection.hpp"
#include "advection/UpwindKernelImpl.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::advection {

template <int D>
ScalarAdvection<D>::ScalarAdvection(const VelocityField& field, AdvectionOptions opt, const PhysBC<D>& bc)
    : field_(field), opt_(opt), bc_(bc), cache_(field) {}

template <int D>
const FaceVelocity<D>& ScalarAdvection<D>::faceVelocity(const LevelData<D>& phi, int l, Real t) {
  return cache_.get(phi, l, ghostWidth() - 1, t);
}

template <int D>
Real ScalarAdvection<D>::stableDt(const LevelData<D>& phi, Real t, Real cfl) const {
  // (The cache: a field separable in time costs a product per face at each τ.)
  auto rateAt = [&](Real tau) {
    Real rate = 0;
    for (int l = 0; l < phi.numLocal(); ++l)
      rate = std::max(rate, maxFaceRate<D>(cache_.get(phi, l, ghostWidth() - 1, tau), phi.validBox(l),
                                           phi.domain().dx(), opt_.scheme != Scheme::CTU));
    return mpi::allMax(rate);
  };
  const Real dt1 = lookAheadStableDt(rateAt, t, field_.timeDependent());
  return dt1 < std::numeric_limits<Real>::max() ? cfl * stabilityLimit(opt_.scheme, D) * dt1
                                                 : std::numeric_limits<Real>::max();
}

template <int D>
void ScalarAdvection<D>::advance(LevelData<D>& phi, Real t, Real dt) {
  CESF_REQUIRE(phi.ghost().min() >= ghostWidth(), "ScalarAdvection::advance: phi has too few ghost cells");
  // Step 1. Ghost cells: neighbours and periodic images, then physical boundaries.
  phi.exchange();
  bc_.fill(phi);
  // Step 2. Box by box: face velocities at the half step, then the kernel.
  const Real th = t + Real(0.5) * dt;
  for (int l = 0; l < phi.numLocal(); ++l) {
    const auto u = faceVelocity(phi, l, th).views();
    if (opt_.scheme == Scheme::CTU)
      ctuAdvanceBox<D>(phi.validBox(l), phi[l].view(), phi.nComp(), u, phi.domain().dx(), dt, opt_.limiter, ws_);
    else
      upwindAdvanceBox<D>(phi.validBox(l), phi[l].view(), phi.nComp(), u, phi.domain().dx(), dt, ws_);
  }
}

}  // namespace cesf::advection
