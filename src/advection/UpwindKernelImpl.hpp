#pragma once
/// \file UpwindKernelImpl.hpp
/// \brief The first-order donor-cell kernel (unsplit): F = u_face phi_upwind.
#include "advection/KernelCommon.hpp"

namespace cesf::advection {

template <int D>
void upwindAdvanceBox(const Box<D>& valid, View phi, int nComp, const std::array<ConstView, D>& u,
                      const std::array<Real, D>& dx, Real dt, AdvectionWorkspace& ws,
                      const std::array<View, D>* flux) {
  using namespace detail;
  int vlo[3], vhi[3];
  boxBounds3(valid, vlo, vhi);
  ws.define(vlo, vhi, D, false);
  const Region cells1 = region(valid, (1u << D) - 1);
  CESF_REQUIRE(holds(ConstView(phi), cells1), "upwindAdvanceBox: phi must hold the valid box grown by 1");
  std::array<Real, D> a;
  for (int d = 0; d < D; ++d) {
    a[d] = dt / dx[d];
    const Region f = region(valid, 0u, 1, d);
    CESF_REQUIRE(holds(u[d], f), "upwindAdvanceBox: face velocities must cover the faces of the valid box");
    copyIn(ws, u[d], 0, f, ws.u[d].data());
  }
  for (int n = 0; n < nComp; ++n) {
    copyIn(ws, phi, n, cells1, ws.phi.data());
    // Step 1. The donor-cell flux on every face of the valid box.
    for (int d = 0; d < D; ++d) {
      const std::ptrdiff_t o = ws.off[d];
      const Real* __restrict q = ws.phi.data();
      const Real* __restrict ud = ws.u[d].data();
      Real* __restrict f = ws.ft[d].data();
      forRows(ws, region(valid, 0u, 1, d), [&](std::ptrdiff_t b, int ni, int, int) {
        for (int i = 0; i < ni; ++i) {
          const std::ptrdiff_t c = b + i;
          f[c] = upwindFlux(ud[c], q[c - o], q[c]);
        }
      });
    }
    // Step 2. The conservative update, eq. (53).
    conservativeUpdate<D>(valid, phi, n, a, ws, ws.ft, flux);
  }
}

}  // namespace cesf::advection
