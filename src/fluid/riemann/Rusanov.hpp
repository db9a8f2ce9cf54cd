#pragma once
/// \file Rusanov.hpp
/// \brief The Rusanov (local Lax–Friedrichs) flux for the fluid phase: the most
/// diffusive of the registered solvers, and the smallest example of one (a face
/// function and a registration line in RiemannSolvers.cpp; docs/adding-a-scheme.md).
///
/// References:
///  - V. V. Rusanov, "The calculation of the interaction of non-stationary shock waves
///    with barriers", Zh. Vychisl. Mat. Mat. Fiz. 1 (1961) 267-279.
///  - E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
///    §10.5.1, eq. (10.56): the single wave speed S⁺ = max(|u_L| + c_L, |u_R| + c_R).
///  - G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, eqs. (91)-(92).
///
/// F = ½ (F_L + F_R) − ½ S⁺ (U_R − U_L). One wave speed for all waves: a contact is
/// smeared (the solver is excused from the isolated-contact test), a shock is captured
/// in a few more cells than by HLLC or Colella–Glaz. No EOS call: c = sqrt(ρc²/ρ).

#include <algorithm>
#include <cmath>

#include "fluid/riemann/RiemannCommon.hpp"

namespace cesf::fluid {

/// The Rusanov flux through a face. `un` and `p` of the result are the acoustic
/// estimates u* = ½(u_L + u_R) − (P_R − P_L)/(2Z), P* = ½(P_L + P_R) − ½Z(u_R − u_L) with
/// Z = ½(ρ_L c_L + ρ_R c_R) (the linearized star state, Toro eq. 9.28): diagnostics, not
/// used by the flux. RunError naming both states when one is inadmissible.
inline FaceFlux rusanovFlux(const FaceState& L, const FaceState& R) {
  // Step 1. Validity and sound speeds from ρc².
  checkFaceStates("Rusanov", L, R);
  const Real cL = std::sqrt(L.ks / L.rho), cR = std::sqrt(R.ks / R.rho);
  // Step 2. The one wave speed (Toro eq. 10.56).
  const Real S = std::max(std::fabs(L.un) + cL, std::fabs(R.un) + cR);
  // Step 3. The average of the physical fluxes (eq. 91) and the dissipation S⁺(U_R − U_L)/2.
  const FaceFlux FL = physicalFlux(L), FR = physicalFlux(R);
  auto conserved = [](const FaceState& s, Real U[kNumCons]) {
    U[URHO] = s.rho;
    U[UMX] = s.rho * s.un;
    U[UMY] = s.rho * s.ut1;
    U[UMZ] = s.rho * s.ut2;
    U[UENER] = s.rhoe + 0.5 * s.rho * (s.un * s.un + s.ut1 * s.ut1 + s.ut2 * s.ut2) + s.rho * s.Q;  // eq. (92)
    U[URHOQ] = s.rho * s.Q;
  };
  Real UL[kNumCons], UR[kNumCons];
  conserved(L, UL);
  conserved(R, UR);
  FaceFlux F;
  for (int k = 0; k < kNumCons; ++k) F.f[k] = 0.5 * (FL.f[k] + FR.f[k]) - 0.5 * S * (UR[k] - UL[k]);
  // Step 4. The star estimates for the callers that report them.
  const Real Z = 0.5 * (L.rho * cL + R.rho * cR);
  F.un = 0.5 * (L.un + R.un) - 0.5 * (R.p - L.p) / Z;
  F.p = 0.5 * (L.p + R.p) - 0.5 * Z * (R.un - L.un);
  return F;
}

}  // namespace cesf::fluid
