/// \file RiemannSolvers.cpp
/// \brief The built-in face Riemann solvers of the fluid phase, one registration line
/// each (in the order of the deck reference; the first is fluid.riemann_solver's default).

#include "fluid/riemann/RiemannSolvers.hpp"

#include "fluid/riemann/ColellaGlaz.hpp"
#include "fluid/riemann/ExactIdealGas.hpp"
#include "fluid/riemann/HLLC.hpp"
#include "fluid/riemann/Rusanov.hpp"

namespace cesf::fluid {

namespace {
void hllcRowScratch(int n, const FaceStateRows& L, const FaceStateRows& R, const FaceFluxRows& F, Real*) {
  hllcRow(n, L, R, F);
}
FaceFlux exactFace(const FaceState& L, const FaceState& R) { return exactIdealGasFlux(L, R); }
}  // namespace

Registry<RiemannSolverEntry>& riemannSolvers() {
  static Registry<RiemannSolverEntry> r(
      "Riemann solver",
      {
          // name, description, face, row, keepsContact, admitsTension, exactForGas
          {"colella-glaz", "Colella-Glaz two-shock solver (general EOS by a local stiffened-gas fit; the paper's)",
           &colellaGlazFlux, &colellaGlazRow, true, true, false},
          {"hllc", "HLLC with Einfeldt's wave speeds", &hllcFlux, &hllcRowScratch, true, true, false},
          {"exact", "exact polytropic-gas solution, gamma = 1 + P/(rho e) per side (needs P >= 0)", &exactFace, nullptr,
           true, false, true},
          {"rusanov", "Rusanov (local Lax-Friedrichs): one wave speed, diffusive", &rusanovFlux, nullptr, false, true,
           false},
      });
  return r;
}

}  // namespace cesf::fluid
