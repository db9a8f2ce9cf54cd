#pragma once
/// \file AdvectionKernels.hpp
/// \brief The per-box kernels of passive scalar advection by prescribed face
/// velocities: first-order donor cell and second-order unsplit corner-transport
/// upwind (CTU). Free functions over views, so that benchmarks and other schemes can
/// call them without a LevelData.

#include <array>
#include <cstddef>
#include <vector>

#include "core/Real.hpp"
#include "grid/FArray.hpp"

namespace cesf::advection {

/// Spatial reconstruction of the CTU predictor.
enum class Limiter {
  VanLeer,  ///< monotonized-central van Leer slopes (van Leer 1977; Colella 1985)
  None      ///< unlimited central slopes (for order-of-accuracy studies)
};

/// Scratch memory of one box kernel, reused from box to box and step to step (it is
/// re-allocated only when a larger box comes). All arrays share one index space: the
/// valid box grown by 2 and extended by one more point at the high end of every
/// direction (room for the faces), i fastest, so that a neighbour in direction d is
/// always `+ off[d]` in every array.
struct AdvectionWorkspace {
  int lo[3] = {0, 0, 0};  ///< lower corner of the common index space
  int n[3] = {1, 1, 1};   ///< its extent
  std::ptrdiff_t off[3] = {1, 0, 0};
  std::vector<Real> phi;                    ///< one component of phi^n
  std::array<std::vector<Real>, 3> u;       ///< face velocities u_d at t^{n+1/2}
  std::array<std::vector<Real>, 3> sm, sp;  ///< predictor states at the low / high face of each cell
  std::array<std::vector<Real>, 3> ft;      ///< predictor fluxes F~^d (eq. 54); the donor-cell fluxes
  std::array<std::vector<Real>, 6> ft2;     ///< secondary fluxes F~^{d|e} (eq. 55), 3D only
  std::array<std::vector<Real>, 3> fl;      ///< final CTU fluxes F^d (eq. 57)

  /// Sets the index space for `valid` (lo/hi of D directions padded to 3) and the
  /// number of arrays the scheme needs.
  void define(const int vlo[3], const int vhi[3], int D, bool ctu);
  /// Linear index of point (i, j, k).
  std::ptrdiff_t index(int i, int j, int k) const {
    return (i - lo[0]) + (j - lo[1]) * off[1] + (k - lo[2]) * off[2];
  }
};

/// Advances components [0, nComp) of `phi` (cell averages on at least `valid` grown
/// by 1, ghost cells filled) by one donor-cell step of length dt on `valid`:
/// F = u_face * phi_upwind, phi -= dt/dx_d (F(hi) - F(lo)) summed over d.
/// `u[d]` holds the face velocities (t^{n+1/2}) on at least the faces of `valid`.
/// When `flux` is given, the face fluxes F of each component are stored there (face
/// boxes of `valid`, nComp components).
template <int D>
void upwindAdvanceBox(const Box<D>& valid, View phi, int nComp, const std::array<ConstView, D>& u,
                      const std::array<Real, D>& dx, Real dt, AdvectionWorkspace& ws,
                      const std::array<View, D>* flux = nullptr);

/// Advances components [0, nComp) of `phi` (cell averages on at least `valid` grown
/// by 2, ghost cells filled) by one unsplit CTU step of length dt on `valid`
/// (Colella 1990; the structure of eqs. (53)-(58) of the paper with the scalar flux
/// F = u phi). `u[d]` holds the face velocities at t^{n+1/2} on at least the faces
/// of `valid` grown by 1. Fluxes are stored in `flux` when given, as for upwind.
template <int D>
void ctuAdvanceBox(const Box<D>& valid, View phi, int nComp, const std::array<ConstView, D>& u,
                   const std::array<Real, D>& dx, Real dt, Limiter limiter, AdvectionWorkspace& ws,
                   const std::array<View, D>* flux = nullptr);

}  // namespace cesf::advection
