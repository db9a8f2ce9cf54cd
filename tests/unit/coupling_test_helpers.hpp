#pragma once
/// \file coupling_test_helpers.hpp
/// \brief A 1D cut-cell problem of one fluid phase (the arrays of CutCellUpdate.hpp on
/// cells 0..n−1 with two ghost cells) and the Euler state and flux of a uniform gas, for
/// the coupling tests.

#include "coupling/CutCellUpdate.hpp"
#include "fluid/FluidVars.hpp"
#include "grid/FArray.hpp"

namespace cesf::testing {

/// The arrays of a 1D cut-cell problem on cells 0..n−1 (data on the cells grown by 2).
struct CutCell1D {
  static constexpr int NC = fluid::kNumCons;
  Box<1> cells, data, faces;
  FArray<1> U0, F, A, FB, AB, l0, l1, Uref, dM, U1;
  Real dt, dx;
  Real unplaced[NC] = {};
  CutCell1D(int n, Real dt_, Real dx_)
      : cells(IntVect<1>::zero(), IntVect<1>::uniform(n - 1)),
        data(grow(cells, 2)),
        faces(surroundingNodes(grow(cells, 1), 0)),
        U0(data, NC, 0.0), F(faces, NC, 0.0), A(faces, 1, 0.0), FB(data, NC, 0.0), AB(data, 1, 0.0),
        l0(data, 1, 0.0), l1(data, 1, 0.0), Uref(data, NC, 0.0), dM(data, NC, 0.0), U1(data, NC, 0.0),
        dt(dt_), dx(dx_) {}
  /// Eqs. (11)–(17) on the cells (outside them is the domain boundary: no deficits).
  void run() {
    hybrid();
    coupling::redistribute<1>(cells, NC, l1.view(), Uref.view(), dM.view(), fluid::URHO, {dx}, U1.view(), unplaced);
  }
  /// Eqs. (11), (13)–(15) alone: U^ref and the deficits.
  void hybrid() {
    coupling::CutCellInputs<1> in;
    in.ncomp = NC;
    in.U0 = U0.view();
    in.flux = {F.view()};
    in.aperture = {A.view()};
    in.boundaryFlux = FB.view();
    in.boundaryAperture = AB.view();
    in.frac0 = l0.view();
    in.frac1 = l1.view();
    in.dt = dt;
    in.dx = {dx};
    coupling::hybridUpdate<1>(cells, in, Uref.view(), dM.view());
  }
};

/// The conserved state U and the Euler flux F (eq. 91) of a uniform ideal gas (ρ, u, P)
/// moving along x.
inline void eulerState(Real rho, Real u, Real p, Real gamma, Real* U, Real* F) {
  constexpr int NC = fluid::kNumCons;
  const Real E = p / ((gamma - 1) * rho) + 0.5 * u * u;
  const Real Uv[NC] = {rho, rho * u, 0, 0, rho * E, 0};
  const Real Fv[NC] = {rho * u, rho * u * u + p, 0, 0, (rho * E + p) * u, 0};
  for (int n = 0; n < NC; ++n) {
    U[n] = Uv[n];
    F[n] = Fv[n];
  }
}

}  // namespace cesf::testing
