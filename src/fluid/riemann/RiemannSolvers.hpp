#pragma once
/// \file RiemannSolvers.hpp
/// \brief The registry of the fluid phase's face Riemann solvers (eqs. 54, 55, 57: the
/// fluxes F(R(q_L, q_R))): one entry per solver, read by the deck schema, the parser,
/// the generated reference, the driver and the shared tests. A new solver is one file
/// with its face function (see Rusanov.hpp) and one line in RiemannSolvers.cpp.
///
/// References:
///  - G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, §4.2.1.
///  - P. Colella, H. M. Glaz, J. Comput. Phys. 59 (1985) 264-289.
///  - E. F. Toro, M. Spruce, W. Speares, Shock Waves 4 (1994) 25-34.
///  - E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
///    ch. 4 and ch. 10.

#include <string>
#include <string_view>

#include "core/Registry.hpp"
#include "fluid/FluidVars.hpp"
#include "fluid/riemann/RiemannCommon.hpp"

namespace cesf::fluid {

/// A face Riemann solver: what the registry holds, and what a solver owes its callers.
struct RiemannSolverEntry {
  std::string name;         ///< deck name (fluid.riemann_solver)
  std::string description;  ///< one line for the deck reference
  /// The Godunov flux of one face in the face frame (FaceFlux::f), with the solver's
  /// estimate of the face's normal velocity u* and pressure P* in FaceFlux::un, p (the
  /// tests and diagnostics read them). RunError naming both states when one is not
  /// admissible for the solver (RiemannCommon.hpp's checkFaceStates).
  FaceFlux (*face)(const FaceState& L, const FaceState& R) = nullptr;
  /// The fluxes of a row of n faces, the same bits as `face` on each; `scratch` has 9n
  /// reals. nullptr: the driver calls `face` face by face (an iterative solver whose
  /// faces take different numbers of iterations gains nothing from rows).
  void (*row)(int n, const FaceStateRows& L, const FaceStateRows& R, const FaceFluxRows& F, Real* scratch) = nullptr;
  /// What the shared tests (tests/unit/test_fluid_riemann.cpp) may ask of it:
  bool keepsContact = true;   ///< an isolated contact stays exact (false: a diffusive solver, e.g. Rusanov)
  bool admitsTension = true;  ///< states with P < 0 and ρ𝓔 + P > 0 are admitted (false: it needs P ≥ 0)
  bool exactForGas = false;   ///< the exact solution for a polytropic gas (the star state to round-off)
};

/// Every registered face Riemann solver, the built-in ones first (RiemannSolvers.cpp).
Registry<RiemannSolverEntry>& riemannSolvers();

/// The solver named `name`; InputError naming the value and the allowed names otherwise.
inline const RiemannSolverEntry& riemannSolver(std::string_view name) { return riemannSolvers().get(name); }

/// The Godunov flux of the face problem R(L, R) with solver `s`, in the face frame.
inline FaceFlux solveFace(const RiemannSolverEntry& s, const FaceState& L, const FaceState& R) { return s.face(L, R); }

}  // namespace cesf::fluid
