#pragma once
/// \file RiemannSolvers.hpp
/// \brief The choice of face Riemann solver of the fluid phase, its deck names, and
/// the dispatch the unsplit integrator calls at every face (eqs. 54, 55, 57: the
/// fluxes F(R(q_L, q_R))).
///
/// References:
///  - G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, §4.2.1.
///  - P. Colella, H. M. Glaz, J. Comput. Phys. 59 (1985) 264-289.
///  - E. F. Toro, M. Spruce, W. Speares, Shock Waves 4 (1994) 25-34.
///  - E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
///    ch. 4 and ch. 10.

#include <string>
#include <string_view>

#include "core/Error.hpp"
#include "fluid/FluidVars.hpp"
#include "fluid/riemann/ColellaGlaz.hpp"
#include "fluid/riemann/ExactIdealGas.hpp"
#include "fluid/riemann/HLLC.hpp"

namespace cesf::fluid {

/// The face Riemann solvers.
enum class RiemannSolver {
  ColellaGlaz,  ///< Colella–Glaz two-shock solver (the paper's choice, [12]), local stiffened-gas closure
  HLLC,         ///< HLLC with Einfeldt wave speeds
  Exact         ///< exact polytropic-gas solution, γ = 1 + P/ρ𝓔 per side
};

/// The deck name of a solver: "colella-glaz", "hllc" or "exact".
inline std::string_view riemannSolverName(RiemannSolver s) {
  switch (s) {
    case RiemannSolver::ColellaGlaz:
      return "colella-glaz";
    case RiemannSolver::HLLC:
      return "hllc";
    case RiemannSolver::Exact:
      return "exact";
  }
  return "unknown";
}

/// The solver of a deck name (exact match, lower case). InputError naming the value
/// and listing the allowed names otherwise.
inline RiemannSolver parseRiemannSolver(std::string_view name) {
  // Step 1. Match each allowed name.
  for (RiemannSolver s : {RiemannSolver::ColellaGlaz, RiemannSolver::HLLC, RiemannSolver::Exact})
    if (name == riemannSolverName(s)) return s;
  // Step 2. None matched.
  throw InputError("unknown Riemann solver \"" + std::string(name) +
                   "\": allowed \"colella-glaz\", \"hllc\", \"exact\"");
}

/// The Godunov flux of the face problem R(L, R) with the chosen solver, in the face
/// frame (FaceFlux::f), with the solver's u* and P*. RunError naming both states when
/// one is inadmissible (ρ ≤ 0, ρ𝓔 ≤ 0, ρc² ≤ 0 or not finite; ρ𝓔 + P ≤ 0 for Colella–Glaz
/// and HLLC, which admit a material in tension; P < 0 for the exact polytropic solver).
inline FaceFlux solveFace(RiemannSolver s, const FaceState& L, const FaceState& R) {
  switch (s) {
    case RiemannSolver::ColellaGlaz:
      return colellaGlazFlux(L, R);
    case RiemannSolver::HLLC:
      return hllcFlux(L, R);
    case RiemannSolver::Exact:
      return exactIdealGasFlux(L, R);
  }
  throw LogicError("solveFace: invalid RiemannSolver value");
}

}  // namespace cesf::fluid
