#pragma once
/// \file FluidVars.hpp
/// \brief Component layout of the fluid phase: conserved variables (eq. 91), the
/// primitive vector q of the PPM tracing (§4.2.3), per-cell auxiliaries from the
/// equation of state, and the face states and fluxes the Riemann solvers exchange.

#include "core/Real.hpp"

namespace cesf::fluid {

/// Conserved components U (eq. 91): ρ, ρv, ρE with E = 𝓔 + ½v·v + Q (eq. 92), ρQ.
enum Cons : int { URHO = 0, UMX = 1, UMY = 2, UMZ = 3, UENER = 4, URHOQ = 5 };
inline constexpr int kNumCons = 6;

/// Primitive components q = (ρ, v_x, v_y, v_z, ρ𝓔, P, Q) of §4.2.3.
enum Prim : int { QRHO = 0, QU = 1, QV = 2, QW = 3, QREINT = 4, QPRES = 5, QQ = 6 };
inline constexpr int kNumPrim = 7;

/// Per-cell auxiliaries evaluated with the EOS at tⁿ (§4.2.1): the sound speed c, the
/// isentropic bulk modulus K_S = ρc² (eq. 76), P_𝓔 and P_ρ𝓔 of eqs. (59)–(60), and the
/// linear model of K_S in P along the isentrope, K_S(P') = AK0 + AKP·P' with
/// AKP = K′_S = (∂K_S/∂P)_S and AK0 = K_S − K′_S P (exact for the ideal and stiffened
/// gases), which gives a traced state of pressure P' its ρc² at the face.
enum Aux : int { ACS = 0, AKS = 1, APE = 2, APRE = 3, AK0 = 4, AKP = 5 };
inline constexpr int kNumAux = 6;

/// One side of a face Riemann problem, in the face frame: `un` is the velocity along the
/// face normal (direction d), `ut1`, `ut2` the two tangential components in cyclic order
/// (d+1, d+2 mod 3). `ks` = ρc² of the cell the state was traced from (the solvers use it
/// for wave speeds; they never call the EOS).
struct FaceState {
  Real rho = 0;   ///< density
  Real un = 0;    ///< normal velocity
  Real ut1 = 0;   ///< first tangential velocity
  Real ut2 = 0;   ///< second tangential velocity
  Real rhoe = 0;  ///< ρ𝓔, internal energy per unit volume
  Real p = 0;     ///< pressure
  Real Q = 0;     ///< advected chemical energy per unit mass
  Real ks = 0;    ///< ρc²
};

/// The Godunov flux through a face, in the face frame: mass, normal, tangential-1 and
/// tangential-2 momentum, total energy, ρQ; and the face (star) normal velocity and
/// pressure, for diagnostics and the interface machinery of later stages.
struct FaceFlux {
  Real f[kNumCons] = {0, 0, 0, 0, 0, 0};
  Real un = 0;  ///< u* at the face
  Real p = 0;   ///< P* at the face
};

}  // namespace cesf::fluid
