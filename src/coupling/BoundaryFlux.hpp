#pragma once
/// \file BoundaryFlux.hpp
/// \brief The starred solid state of an interface Riemann solution (eq. 140 in the
/// eigenvectors of eq. 138) and the boundary flux F^B of a material interface (eq. 151
/// with v_s = v*_n), in the grid frame, for each phase's conserved layout.
///
/// References: G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, eqs. (138),
/// (140), (149)–(151).
///
/// Eq. (151), general case, is the flux of eq. (93) through a surface of normal n moving
/// at v_s: F_n(U) − v_s U with F_n = (ρv_n, ρv v_n − σn, ρE v_n − (σn)·v, for g_μβ
/// n_β (g v)_μ, ρFᵖ v_n, ρκ v_n). On a material interface v_s = v*_n, the advective
/// parts cancel: what remains is the traction (−σn on the momentum, −(σn)·v* on the
/// energy) and the g rows n_β (g* v*)_μ − v*_n g*_μβ. The traction σ*n is single valued
/// (eq. 150); v* and g* are the side's own (eq. 149). A fluid has σn = −P* n and no g.

#include "core/Real.hpp"
#include "fluid/FluidVars.hpp"
#include "materials/Tensor.hpp"
#include "solid/SolidVars.hpp"

namespace cesf::coupling {

using materials::Mat3;
using materials::Vec3;

/// The starred g of a solid side in the interface frame: by eq. (140) with the rows
/// g e_n of eq. (138) (−g X_ac for each acoustic wave), the normal column becomes
/// g e_n − g X_ac c; the tangential columns are unchanged. c: the side's amplitudes.
inline Mat3 starredG(const Mat3& gFrame, const Mat3& X, const Vec3& c) {
  Mat3 g = gFrame;
  g.col(0) -= gFrame * (X * c);
  return g;
}

/// The starred specific internal energy, 𝓔* = 𝓔 + (σe_n)·X_ac c / ρ (the 𝓔 row of eq. 138).
inline Real starredEnergy(Real e, Real rho, const Vec3& traction, const Mat3& X, const Vec3& c) {
  return e + traction.dot(X * c) / rho;
}

/// F^B of a solid side (eq. 151, v_s = v*_n) in the solid's conserved layout
/// (SolidVars.hpp: ρ, ρv, ρE, g by columns, ρFᵖ, ρκ), grid frame: n the interface
/// normal, t = σ* n the traction (eq. 150), v* and g* the side's starred velocity and g.
inline void solidBoundaryFlux(const Vec3& n, const Vec3& t, const Vec3& v, const Mat3& g, Real* F) {
  const Real vn = n.dot(v);
  const Vec3 gv = g * v;
  F[solid::URHO] = 0;
  for (int a = 0; a < 3; ++a) F[solid::UMX + a] = -t(a);
  F[solid::UENER] = -t.dot(v);
  for (int beta = 0; beta < 3; ++beta)
    for (int mu = 0; mu < 3; ++mu) F[solid::UG + solid::tensorEntry(mu, beta)] = n(beta) * gv(mu) - vn * g(mu, beta);
  for (int c = 0; c < 9; ++c) F[solid::UFP + c] = 0;
  F[solid::URHOK] = 0;
}

/// F^B of a fluid side (eq. 151 for the fluid's eq. 91, v_s = v*_n) in the fluid's
/// conserved layout (ρ, ρv, ρE, ρQ): the traction −P* n, so P* n on the momentum and
/// P* v*_n on the energy.
inline void fluidBoundaryFlux(const Vec3& n, Real pStar, const Vec3& v, Real* F) {
  F[fluid::URHO] = 0;
  for (int a = 0; a < 3; ++a) F[fluid::UMX + a] = pStar * n(a);
  F[fluid::UENER] = pStar * n.dot(v);
  F[fluid::URHOQ] = 0;
}

}  // namespace cesf::coupling
