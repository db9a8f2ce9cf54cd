#pragma once
/// \file ScalarAdvectionImpl.hpp
/// \brief Definitions of ScalarAdvection<D>.
#include <algorithm>
#include <cmath>
#include <limits>

#include "advection/CTUKernelImpl.hpp"
#include "advection/FaceVelocityImpl.hpp"
#include "advection/ScalarAdvection.hpp"
#include "advection/UpwindKernelImpl.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::advection {

template <int D>
ScalarAdvection<D>::ScalarAdvection(const VelocityField& field, AdvectionOptions opt, const PhysBC<D>& bc)
    : field_(field), opt_(opt), bc_(bc) {}

template <int D>
const FaceVelocity<D>& ScalarAdvection<D>::faceVelocity(const LevelData<D>& phi, int l, Real t) {
  const std::size_t n = static_cast<std::size_t>(phi.numLocal());
  if (cache_.size() != n) {
    cache_.assign(n, FaceVelocity<D>());
    cacheTime_.assign(n, 0);
    cacheValid_.assign(n, false);
  }
  const Box<D> cells = grow(phi.validBox(l), ghostWidth() - 1);
  const bool steady = !field_.timeDependent();
  if (!cacheValid_[l] || cache_[l].cells() != cells || (!steady && cacheTime_[l] != t)) {
    if (cache_[l].cells() != cells) cache_[l].define(cells);
    fillFaceVelocity(cache_[l], field_, phi.domain(), t);
    cacheTime_[l] = t;
    cacheValid_[l] = true;
  }
  return cache_[l];
}

template <int D>
Real ScalarAdvection<D>::stableDt(const LevelData<D>& phi, Real t, Real cfl) const {
  const ProblemDomain<D>& dom = phi.domain();
  Real rateMax = 0;
  FaceVelocity<D> fv;
  for (int l = 0; l < phi.numLocal(); ++l) {
    const Box<D>& vb = phi.validBox(l);
    fv.define(vb);
    fillFaceVelocity(fv, field_, dom, t);
    const auto u = fv.views();
    forEachCell(vb, [&](int i, int j, int k) {
      Real rate = 0;
      for (int d = 0; d < D; ++d) {
        const int s[3] = {d == 0, d == 1, d == 2};
        const Real r = std::max(std::fabs(u[d](i, j, k)), std::fabs(u[d](i + s[0], j + s[1], k + s[2]))) / dom.dx(d);
        rate = opt_.scheme == Scheme::CTU ? std::max(rate, r) : rate + r;
      }
      rateMax = std::max(rateMax, rate);
    });
  }
  const Real dtLocal = rateMax > 0 ? cfl * stabilityLimit(opt_.scheme, D) / rateMax : std::numeric_limits<Real>::max();
  return mpi::allMin(dtLocal);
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
