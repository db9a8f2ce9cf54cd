#pragma once
/// \file FaceVelocity.hpp
/// \brief FaceVelocity<D>: the face-normal velocities of a box of cells, one FArray
/// per direction on the face box `surroundingNodes(cells, d)`.

#include <array>

#include "advection/VelocityField.hpp"
#include "grid/FArray.hpp"
#include "grid/ProblemDomain.hpp"

namespace cesf::advection {

/// Face-normal velocities on the faces of a box of cells: `u[d]` holds, on the face
/// box `surroundingNodes(cells(), d)`, the average over each face normal to d of the
/// velocity component d (one component). Face index i in direction d is the low face
/// of cell i. The prescribed-velocity schemes (scalar advection here, the VOF
/// advection later) consume these, never the field itself, inside their loops.
template <int D>
struct FaceVelocity {
  std::array<FArray<D>, D> u;

  /// Allocates the face arrays of `cells` (values 0).
  void define(const Box<D>& cells) {
    for (int d = 0; d < D; ++d) u[d].define(surroundingNodes(cells, d), 1);
    cells_ = cells;
  }
  /// The cell box whose faces are held.
  const Box<D>& cells() const { return cells_; }
  /// Read-only views of the D face arrays.
  std::array<ConstView, D> views() const {
    std::array<ConstView, D> v;
    for (int d = 0; d < D; ++d) v[d] = u[d].view();
    return v;
  }

 private:
  Box<D> cells_;
};

/// Fills every face of `fv` with `field.faceNormal` at time t (face geometry from
/// `dom`: lower corner `dom.faceCoord`, sizes `dom.dx`). The value of a face depends
/// only on its global index, so neighbouring boxes see bitwise equal velocities.
/// In a periodic direction a face or cell index is first mapped to its periodic
/// image inside the domain: the velocity is the periodic extension of the field's
/// restriction to the domain, the seam face (domain lo = hi + 1) has one value for
/// both sides, and the ghost cells' faces match the ghost data (periodic images).
/// So transport is conservative on a periodic domain even for a field that is not
/// periodic (e.g. a rotation), which is then discretely divergent in the seam
/// cells only.
template <int D>
void fillFaceVelocity(FaceVelocity<D>& fv, const VelocityField& field, const ProblemDomain<D>& dom, Real t);

/// The discrete divergence sum_d (u[d](c + e_d) - u[d](c)) / dx_d of the face
/// velocities in every cell of `region` (must lie inside `fv.cells()`), as an FArray.
/// For tests and diagnostics.
template <int D>
FArray<D> faceDivergence(const FaceVelocity<D>& fv, const ProblemDomain<D>& dom, const Box<D>& region);

}  // namespace cesf::advection
