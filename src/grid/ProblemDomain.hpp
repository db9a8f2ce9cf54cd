#pragma once
/// \file ProblemDomain.hpp
/// \brief ProblemDomain<D>: the index box of a level's whole domain, its periodicity,
/// and the map from indices to physical coordinates.

#include <array>

#include "core/Real.hpp"
#include "grid/Box.hpp"

namespace cesf {

/// The computational domain of one level: a cell box, the directions that are
/// periodic, and the physical geometry (lower corner and uniform cell size).
/// Physical points are always 3-vectors; for D < 3 the unused coordinates are 0.
template <int D>
class ProblemDomain {
 public:
  ProblemDomain() = default;
  /// `lo`, `dx`: physical lower corner and cell size of each of the D directions.
  ProblemDomain(const Box<D>& box, const std::array<bool, D>& periodic, const std::array<Real, D>& lo,
                const std::array<Real, D>& dx)
      : box_(box), periodic_(periodic), xlo_(lo), dx_(dx) {}

  const Box<D>& box() const { return box_; }
  bool isPeriodic(int d) const { return periodic_[d]; }
  const std::array<bool, D>& periodicity() const { return periodic_; }
  Real dx(int d) const { return dx_[d]; }
  const std::array<Real, D>& dx() const { return dx_; }
  Real xlo(int d) const { return xlo_[d]; }
  /// Physical length of the domain in direction d.
  Real length(int d) const { return dx_[d] * box_.size(d); }
  /// Volume of one cell (a length in 1D, an area in 2D).
  Real cellVolume() const {
    Real v = 1;
    for (int d = 0; d < D; ++d) v *= dx_[d];
    return v;
  }
  /// Physical centre of cell (i, j, k) as a 3-vector.
  std::array<Real, 3> cellCentre(int i, int j, int k) const {
    const int idx[3] = {i, j, k};
    std::array<Real, 3> x{0, 0, 0};
    for (int d = 0; d < D; ++d) x[d] = xlo_[d] + (idx[d] - box_.lo(d) + Real(0.5)) * dx_[d];
    return x;
  }
  /// Physical position of the low face of cell index `i` in direction d.
  Real faceCoord(int d, int i) const { return xlo_[d] + (i - box_.lo(d)) * dx_[d]; }

  /// The same domain refined by `r` (cell size divided by r).
  ProblemDomain refined(int r) const {
    std::array<Real, D> dx = dx_;
    for (auto& h : dx) h /= r;
    return ProblemDomain(refine(box_, r), periodic_, xlo_, dx);
  }

 private:
  Box<D> box_;
  std::array<bool, D> periodic_{};
  std::array<Real, D> xlo_{};
  std::array<Real, D> dx_{};
};

}  // namespace cesf
