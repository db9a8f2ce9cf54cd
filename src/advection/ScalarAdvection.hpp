#pragma once
/// \file ScalarAdvection.hpp
/// \brief ScalarAdvection<D>: conservative advection of passive scalars (cell
/// averages) by a prescribed velocity field, donor cell or unsplit CTU.

#include <string>
#include <vector>

#include "advection/AdvectionKernels.hpp"
#include "advection/FaceVelocityCache.hpp"
#include "advection/VelocityField.hpp"
#include "grid/LevelData.hpp"
#include "grid/PhysBC.hpp"

namespace cesf::advection {

/// The integration scheme.
enum class Scheme {
  Upwind,  ///< first-order unsplit donor cell
  CTU      ///< second-order unsplit corner-transport upwind (Colella 1990)
};

/// Parses "upwind" (or "donor-cell") and "ctu"; throws InputError otherwise.
Scheme parseScheme(const std::string& s);
/// Parses "van-leer" (or "vanleer") and "none"; throws InputError otherwise.
Limiter parseLimiter(const std::string& s);
const char* toString(Scheme s);
const char* toString(Limiter l);

/// Choices of the scalar advection integrator.
struct AdvectionOptions {
  Scheme scheme = Scheme::CTU;
  Limiter limiter = Limiter::VanLeer;
};

/// The CFL number at which `scheme` is stable in D directions, in the measure that
/// `ScalarAdvection::stableDt` uses (always 1):
/// - Upwind: the unsplit donor cell is monotone (hence L-infinity stable) when
///   sum_d |u_d| dt/dx_d <= 1, so stableDt measures the sum over directions.
/// - CTU: with the transverse corrections (one in 2D; the full 12-flux corner
///   coupling in 3D) the domain of dependence is the whole upwind cell stencil and
///   the scheme is stable for max_d |u_d| dt/dx_d <= 1 (Colella 1990 in 2D; Saltzman
///   1994 in 3D), so stableDt measures the maximum over directions.
Real stabilityLimit(Scheme scheme, int D);

/// Advances the nScalars components of a LevelData<D> of cell averages phi by
///   phi_t + div(v phi) = 0
/// with the velocity `field`, as phi^{n+1} = phi^n - dt/V sum_faces (A F), F the
/// face-normal velocity at t^{n+1/2} times the face state (eq. 53 of the paper).
///
/// Physical boundaries use the ghost values `bc` fills; at a wall where the
/// prescribed u.n vanishes the flux is zero by construction (F = u.n phi). Periodic
/// directions need a field periodic over the domain for conservation.
///
/// Results depend on the cell's neighbourhood only, not on how the level is cut
/// into boxes or spread over ranks (bitwise).
template <int D>
class ScalarAdvection {
 public:
  /// Keeps references to `field` and `bc`: both must outlive this object.
  ScalarAdvection(const VelocityField& field, AdvectionOptions opt, const PhysBC<D>& bc);

  /// Ghost cells phi needs: 1 for donor cell, 2 for CTU (slopes of the cells next to
  /// the box, which the transverse predictors of those cells need).
  int ghostWidth() const { return opt_.scheme == Scheme::CTU ? 2 : 1; }
  const AdvectionOptions& options() const { return opt_; }

  /// The largest stable step times `cfl`, from the face velocities at time t:
  /// cfl * stabilityLimit / max over cells of rate(c), where rate is
  /// sum_d (CTU: max_d) of max(|u_lo|, |u_hi|)/dx_d over the cell's two d-faces.
  /// A global, deterministic minimum (mpi::allMin). Returns the largest finite Real
  /// when the velocity vanishes everywhere.
  Real stableDt(const LevelData<D>& phi, Real t, Real cfl) const;

  /// One step from t to t + dt: exchanges ghosts and fills physical boundaries, then
  /// updates the valid cells of every local box. phi must have ghostWidth() ghosts.
  void advance(LevelData<D>& phi, Real t, Real dt);

  /// The face velocities used for local box `l` of `phi` at time t (faces of the
  /// valid box grown by ghostWidth() - 1): cached for steady fields.
  const FaceVelocity<D>& faceVelocity(const LevelData<D>& phi, int l, Real t);

 private:
  const VelocityField& field_;
  AdvectionOptions opt_;
  const PhysBC<D>& bc_;
  AdvectionWorkspace ws_;
  mutable FaceVelocityCache<D> cache_;  ///< (stableDt's look-ahead fills it too)
};

}  // namespace cesf::advection
