#pragma once
/// \file Gsl.hpp
/// \brief Thin C++ wrappers over the GSL solvers the exact solutions use: Brent root
/// finding, an adaptive Runge–Kutta–Prince–Dormand (8,9) ODE driver, and fixed
/// Gauss–Legendre rules. GSL's own error handler is switched off; failures come back
/// as cesf::RunError with a message naming what was being solved.

#include <functional>
#include <string>
#include <vector>

#include "core/Real.hpp"

namespace cesf::reference::gsl {

/// A root of f on [a, b], where f(a) and f(b) have opposite signs (or one is zero), by
/// Brent's method (gsl_root_fsolver_brent) until the bracket is narrower than
/// xtolAbs + xtolRel |x|. `what` names the equation in error messages.
Real brent(const std::function<Real(Real)>& f, Real a, Real b, const std::string& what,
           Real xtolRel = 1e-15, Real xtolAbs = 0.0, int maxIter = 500);

/// Widens [a, b] by moving the endpoint `b` away from `a` (b ← a + grow (b − a)) until
/// f changes sign, at most `maxSteps` times; returns the new b. RunError if it never does.
Real bracket(const std::function<Real(Real)>& f, Real a, Real b, const std::string& what,
             Real grow = 2.0, int maxSteps = 200);

/// Right-hand side of y' = f(t, y): writes dy/dt for the n components of y.
using OdeRhs = std::function<void(Real t, const Real* y, Real* dydt)>;

/// Integrates y' = f(t, y) from t0 to t1 (either direction) with the adaptive
/// rk8pd stepper (gsl_odeiv2_driver), local error ≤ epsAbs + epsRel |y|. Returns y(t1).
std::vector<Real> integrate(const OdeRhs& f, std::vector<Real> y0, Real t0, Real t1,
                            const std::string& what, Real epsRel = 1e-13,
                            Real epsAbs = 1e-15);

/// Dense output of an ODE solution: y at the given increasing (or decreasing) times
/// ts[0] = t0, ts[1], …, each reached by the same adaptive driver.
std::vector<std::vector<Real>> integrateTo(const OdeRhs& f, std::vector<Real> y0,
                                           const std::vector<Real>& ts, const std::string& what,
                                           Real epsRel = 1e-13, Real epsAbs = 1e-15);

/// Nodes and weights of the n-point Gauss–Legendre rule on [a, b]
/// (gsl_integration_glfixed_table); exact for polynomials of degree 2n − 1.
void gaussLegendre(int n, Real a, Real b, std::vector<Real>& x, std::vector<Real>& w);

}  // namespace cesf::reference::gsl
