#pragma once
/// \file Apertures.hpp
/// \brief Space–time apertures of §3.3: the time-integrated open area of each face for one
/// phase (eqs. 42–46), from the reconstructed planes of the cells on either side at tⁿ
/// and tⁿ⁺¹, and the interface aperture A^B of eq. (47).
///
/// References: G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, §3.3, §6.2.2;
/// R. B. Pember et al. (the paper's [32]) for eq. (47).
///
/// One cell's estimate of one of its faces (`cellFaceAperture`): the planes
/// n·x = α of the cell (local coordinates [0, h]^D, the phase on n·x ≤ α, as
/// interface/PlaneCell.hpp) at tⁿ and tⁿ⁺¹ are interpolated linearly in time,
/// coefficient by coefficient (eqs. 44–45; n(τ) is not normalized). On the face
/// x_d = 0 or h_d the plane restricted to the face gives the open fraction a(τ) of the
/// face; it changes form where the interpolated plane passes a corner of the face, at
/// times found from one linear equation per corner, sorted. Between consecutive
/// breakpoints a(τ) is integrated by the 2-point Gauss rule instead of the paper's
/// trapezoid (eq. 46): the same breakpoints, but exact for polynomials of degree ≤ 3, so
/// for a plane translating across a face (a(τ) linear in 2D, quadratic in 3D between
/// crossings) and for the jump of a face parallel to the plane (1D always: the face is a
/// point), where the trapezoid evaluates a(τ) on the jump itself and errs by half of it.
///
/// Readings (docs/method.md, "Space–time apertures"):
///  - a cell with an interface at one time only gets the other by translating the plane
///    along its normal with the tⁿ interface velocity (§3.3, last paragraph):
///    α ± Δt (n·v) (n not unit: n·v carries |n|);
///  - a cell without an interface at either time is full (Λ ≥ ½) or empty;
///  - on a non-periodic domain boundary the inside cell's fraction, the mean of tⁿ and
///    tⁿ⁺¹, times Δt × area: the ghost's fractions are a boundary condition's fill, not
///    an interface, and averaging their planes' estimate in closed the face to a phase
///    leaving through it (an interface crossing an outflow boundary: the gas trapped in
///    the last column was crushed until its density went negative);
///  - the face's aperture is the mean of its two cells' estimates (eq. 42), except when
///    one of the two cells is empty of the phase at both times without an interface: the
///    face is then (part of) the phase's boundary for the whole step and the aperture is
///    0 — the paper's "interface stationary and coincident with the face", where neither
///    phase's flux crosses;
///  - A^B (eq. 47): ñ_d A^B = A_{−d} − A_{+d}, with |ñ| = 1, so A^B is the length of the
///    vector of these differences; ñ is returned too (the normal of the surface that
///    closes the apertures, §6.2.2).

#include <array>
#include <vector>

#include "core/Real.hpp"
#include "grid/Box.hpp"
#include "grid/FArray.hpp"
#include "interface/PlaneCell.hpp"

namespace cesf::coupling {

/// A cell's plane (n, α) in local coordinates, or none.
template <int D>
struct CellPlane {
  interface::RVec<D> n{};  ///< outward normal of the phase (need not be unit)
  Real alpha = 0;          ///< the phase is n·x ≤ α
  bool exists = false;     ///< false: no interface in the cell at that time
};

/// The open fraction of face `side` (0 low, 1 high) of direction d of the cell [0, h]^D
/// under the plane (n, α): the fraction of the face on the phase's side. 1D: 1 or 0.
template <int D>
Real faceOpenFraction(const interface::RVec<D>& n, Real alpha, int d, int side, const interface::RVec<D>& h);

/// One cell's estimate ∫ a(τ) dτ over [0, 1] of the open fraction of one of its faces,
/// from its planes at tⁿ and tⁿ⁺¹ (both existing; see the file comment). Multiply by
/// Δt × face area for the aperture of eq. (6).
template <int D>
Real cellFaceAperture(const CellPlane<D>& p0, const CellPlane<D>& p1, int d, int side, const interface::RVec<D>& h);

/// The missing plane of a cell that has an interface at one time only: `known` moved
/// by ±Δt along its normal with velocity v (forward: from tⁿ to tⁿ⁺¹).
template <int D>
CellPlane<D> translatedPlane(const CellPlane<D>& known, const std::array<Real, 3>& v, Real dt, bool forward);

/// What the box function reads: the planes at tⁿ and tⁿ⁺¹ (D + 1 components: n, α; n = 0
/// where the cell has no interface, as VofAdvection::Planes), the fractions at both times,
/// the tⁿ interface velocity (3 components, for the missing planes), Δt and Δx.
template <int D>
struct ApertureInputs {
  ConstView planes0, planes1;
  ConstView frac0, frac1;
  ConstView velocity0;
  Real dt = 0;
  std::array<Real, D> dx{};
  /// The cells of the domain and its periodic directions: a face on a non-periodic
  /// boundary takes its inside cell's fraction (a ghost cell beyond it holds filled
  /// fractions whose planes describe no interface; averaging their estimate in would
  /// close the face to a phase that is leaving through it). Empty: no boundary to respect.
  Box<D> domain{};
  std::array<bool, D> periodic{};
};

/// Eqs. (42)–(46) on the faces of `cells` (face c of direction d: the low face of cell c,
/// on surroundingNodes(cells, d)) into A[d] [time × area], and eq. (47) on the cells into
/// AB [time × area] and nTilde (3 components; 0 where A^B = 0). Reads the inputs on the
/// cells grown by 1.
/// Δt × the area of a face normal to d: the aperture of an open face (eq. 6).
template <int D>
Real fullAperture(int d, Real dt, const std::array<Real, D>& dx) {
  Real area = 1;
  for (int e = 0; e < D; ++e)
    if (e != d) area *= dx[e];
  return dt * area;
}

template <int D>
void spaceTimeApertures(const Box<D>& cells, const ApertureInputs<D>& in, const std::array<View, D>& A, View AB,
                        View nTilde);

/// Eq. (47) alone: A^B and ñ of `cells` from face apertures A[d] (time × area) on
/// surroundingNodes(cells, d).
template <int D>
void interfaceAperture(const Box<D>& cells, const std::array<View, D>& A, View AB, View nTilde);

/// The renormalization of §3.3 where more than two phases meet: on every face of
/// `cells` where the phases' apertures A[a][d] (each phase's from its own planes) sum to
/// more than Δt × area, they are scaled to sum to it, so that no face passes more of the
/// phases than it has room for. Where they sum to less the shortfall is left closed: each
/// phase's eq. (47) then gives it that much more interface aperture, which its F^B
/// covers conservatively. With two phases the sum is Δt × area (or 0 on a stationary
/// face) by construction and nothing changes. Returns the number of faces scaled.
template <int D>
long renormalizeApertures(const Box<D>& cells, const std::vector<std::array<View, D>>& A, Real dt,
                          const std::array<Real, D>& dx);

}  // namespace cesf::coupling
