#pragma once
/// \file FaceVelocityImpl.hpp
/// \brief Definitions of the FaceVelocity<D> helpers.
#include "advection/FaceVelocity.hpp"
#include "core/Error.hpp"

namespace cesf::advection {

template <int D>
void fillFaceVelocity(FaceVelocity<D>& fv, const VelocityField& field, const ProblemDomain<D>& dom, Real t) {
  std::array<Real, 3> h{1, 1, 1};
  for (int a = 0; a < D; ++a) h[a] = dom.dx(a);
  for (int d = 0; d < D; ++d) {
    View u = fv.u[d].view();
    forEachCell(fv.u[d].box(), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      std::array<Real, 3> lo{0, 0, 0};
      for (int a = 0; a < D; ++a) {
        int ia = idx[a];
        if (dom.isPeriodic(a)) {
          // The periodic image inside the domain (faces lo..hi; hi + 1 is lo).
          const int n = dom.box().size(a), o = dom.box().lo(a);
          ia = o + ((ia - o) % n + n) % n;
        }
        lo[a] = dom.faceCoord(a, ia);
      }
      u(i, j, k) = field.faceNormal(d, lo, h, D, t);
    });
  }
}

template <int D>
FArray<D> faceDivergence(const FaceVelocity<D>& fv, const ProblemDomain<D>& dom, const Box<D>& region) {
  CESF_REQUIRE(fv.cells().contains(region), "faceDivergence: region outside the face velocities' cells");
  FArray<D> div(region, 1);
  View o = div.view();
  for (int d = 0; d < D; ++d) {
    ConstView u = fv.u[d].view();
    const int s[3] = {d == 0, d == 1, d == 2};
    const Real inv = 1 / dom.dx(d);
    forEachCell(region, [&](int i, int j, int k) {
      o(i, j, k) += (u(i + s[0], j + s[1], k + s[2]) - u(i, j, k)) * inv;
    });
  }
  return div;
}

}  // namespace cesf::advection
