#pragma once
/// \file FaceVelocityCache.hpp
/// \brief FaceVelocityCache<D>: the face velocities of every local box of a level, filled
/// from a prescribed field and kept while the field is steady.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "advection/FaceVelocityImpl.hpp"
#include "grid/LevelData.hpp"

namespace cesf::advection {

/// Per local box, the FaceVelocity of the valid box grown by `grow` cells at time t.
/// A steady field is filled once; a time-dependent one again whenever t changes, and one
/// separable in time (VelocityField::separableInTime) from its shape at t = 0, filled
/// once, times timeFactor(t): a product per face instead of the face averages' quadrature
/// (12 evaluations of a trigonometric vector potential per 3D face), which the stable
/// step's look-ahead asks for at three more times each step. The prescribed-velocity
/// schemes (scalar advection, volume-of-fluid advection) share it.
template <int D>
class FaceVelocityCache {
 public:
  /// Keeps a reference to `field`, which must outlive the cache.
  explicit FaceVelocityCache(const VelocityField& field) : field_(field) {}

  /// The face velocities of local box l of `level` (cells: valid box grown by `grow`)
  /// at time t.
  const FaceVelocity<D>& get(const LevelData<D>& level, int l, int grow, Real t) {
    const std::size_t n = static_cast<std::size_t>(level.numLocal());
    if (cache_.size() != n) {
      cache_.assign(n, FaceVelocity<D>());
      shape_.assign(n, FaceVelocity<D>());
      time_.assign(n, 0);
      valid_.assign(n, false);
    }
    const Box<D> cells = cesf::grow(level.validBox(l), grow);
    if (!valid_[l] || cache_[l].cells() != cells || (field_.timeDependent() && time_[l] != t)) {
      if (cache_[l].cells() != cells) cache_[l].define(cells);
      if (field_.separableInTime()) {
        if (shape_[l].cells() != cells) {
          shape_[l].define(cells);
          fillFaceVelocity(shape_[l], field_, level.domain(), Real(0));
        }
        const Real g = field_.timeFactor(t);
        for (int d = 0; d < D; ++d) {
          const ConstView s = shape_[l].u[d].view();
          const View u = cache_[l].u[d].view();
          forEachCell(cache_[l].u[d].box(), [&](int i, int j, int k) { u(i, j, k) = g * s(i, j, k); });
        }
      } else {
        fillFaceVelocity(cache_[l], field_, level.domain(), t);
      }
      time_[l] = t;
      valid_[l] = true;
    }
    return cache_[l];
  }

  /// The field the velocities come from.
  const VelocityField& field() const { return field_; }

 private:
  const VelocityField& field_;
  std::vector<FaceVelocity<D>> cache_;
  std::vector<FaceVelocity<D>> shape_;  ///< a field separable in time: its faces at t = 0
  std::vector<Real> time_;
  std::vector<bool> valid_;
};

/// The largest face-velocity rate over the cells of `region` (inside fv.cells()):
/// max over cells of the sum (sumOverDirections) or the maximum over d of
/// max(|u_lo|, |u_hi|) / dx_d over the cell's two d-faces. The stable step of a scheme
/// whose CFL measure this is, at Courant number 1, is 1 / rate.
template <int D>
Real maxFaceRate(const FaceVelocity<D>& fv, const Box<D>& region, const std::array<Real, D>& dx,
                 bool sumOverDirections) {
  const auto u = fv.views();
  Real rateMax = 0;
  forEachCell(region, [&](int i, int j, int k) {
    Real rate = 0;
    for (int d = 0; d < D; ++d) {
      const int s[3] = {d == 0, d == 1, d == 2};
      const Real r = std::max(std::fabs(u[d](i, j, k)), std::fabs(u[d](i + s[0], j + s[1], k + s[2]))) / dx[d];
      rate = sumOverDirections ? rate + r : std::max(rate, r);
    }
    rateMax = std::max(rateMax, rate);
  });
  return rateMax;
}

/// The stable step at Courant number 1 of a scheme whose global rate (1/time, already
/// reduced over ranks) at time τ is `rateAt(τ)`. For a steady field 1 / rateAt(t). For a
/// time-dependent one the step must also be stable for the velocities it will use (at
/// t + dt/2, and up to t + dt): starting from dt = 1 / rate(t), the rate is taken as the
/// largest of rate(t), rate(t + dt/2) and rate(t + dt), and dt recomputed, three times.
/// Without this a field passing through zero (the reversed vortex at T/2) gives a huge
/// step taken with much larger velocities. Returns the largest finite Real for a zero rate.
template <class RateAt>
Real lookAheadStableDt(RateAt&& rateAt, Real t, bool timeDependent) {
  const Real big = std::numeric_limits<Real>::max();
  Real rate = rateAt(t);
  if (timeDependent) {
    const Real r0 = rate;
    for (int it = 0; it < 3; ++it) {
      if (!(rate > 0)) break;
      const Real dt = 1 / rate;
      rate = std::max({r0, rateAt(t + Real(0.5) * dt), rateAt(t + dt)});
    }
  }
  return rate > 0 ? 1 / rate : big;
}

}  // namespace cesf::advection
