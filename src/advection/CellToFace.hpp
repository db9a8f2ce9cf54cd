#pragma once
/// \file CellToFace.hpp
/// \brief Face-normal velocities from a cell-centred velocity field by averaging the two
/// neighbours (paper eq. 28): the face velocities of the volume-of-fluid advection when
/// the interface velocity comes from the phases (§5.3.4) instead of a prescribed field.

#include "advection/FaceVelocity.hpp"
#include "core/Error.hpp"

namespace cesf::advection {

/// Fills every face of `fv` (the faces of fv.cells()) with eq. 28,
///   v_{d, face} = ½ (v_d(cell below) + v_d(cell above)),
/// from components comp0 .. comp0 + D − 1 of the cell-centred velocity `v` (component
/// comp0 + d is v_d), which must hold fv.cells() grown by one cell in every direction
/// (ghost cells filled).
template <int D>
void averageToFaces(const FArray<D>& v, int comp0, FaceVelocity<D>& fv) {
  CESF_REQUIRE(v.box().contains(grow(fv.cells(), 1)), "averageToFaces: the cell velocities must cover the faces' cells");
  CESF_REQUIRE(comp0 >= 0 && comp0 + D <= v.nComp(), "averageToFaces: velocity components out of range");
  const ConstView c = v.view();
  for (int d = 0; d < D; ++d) {
    const View f = fv.u[d].view();
    forEachCell(fv.u[d].box(), [&](int i, int j, int k) {
      const int b[3] = {i - (d == 0), j - (d == 1), k - (d == 2)};
      f(i, j, k) = Real(0.5) * (c(b[0], b[1], b[2], comp0 + d) + c(i, j, k, comp0 + d));  // eq. 28
    });
  }
}

}  // namespace cesf::advection
