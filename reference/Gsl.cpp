#include "Gsl.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <fmt/format.h>
#include <memory>

#include "core/Error.hpp"

namespace cesf::reference::gsl {
namespace {

// GSL's default handler aborts the process; every call here checks status instead.
struct HandlerOff {
  HandlerOff() { gsl_set_error_handler_off(); }
};
const HandlerOff kHandlerOff;

double callScalar(double x, void* p) {
  return (*static_cast<const std::function<Real(Real)>*>(p))(x);
}

struct OdeCall {
  const OdeRhs* f;
  size_t n;
};

int callOde(double t, const double y[], double dydt[], void* p) {
  const auto* c = static_cast<const OdeCall*>(p);
  (*c->f)(t, y, dydt);
  for (size_t i = 0; i < c->n; ++i)
    if (!std::isfinite(dydt[i])) return GSL_EBADFUNC;  // stops the driver with a diagnosis
  return GSL_SUCCESS;
}

}  // namespace

Real brent(const std::function<Real(Real)>& f, Real a, Real b, const std::string& what,
           Real xtolRel, Real xtolAbs, int maxIter) {
  const Real fa = f(a), fb = f(b);
  if (fa == 0) return a;
  if (fb == 0) return b;
  if (!(std::isfinite(fa) && std::isfinite(fb)) || (fa > 0) == (fb > 0))
    throw RunError(fmt::format("{}: root not bracketed in [{:.17g}, {:.17g}] (f = {:.6g}, {:.6g})",
                               what, a, b, fa, fb));
  gsl_function F{&callScalar, const_cast<std::function<Real(Real)>*>(&f)};
  std::unique_ptr<gsl_root_fsolver, void (*)(gsl_root_fsolver*)> s(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  gsl_root_fsolver_set(s.get(), &F, std::min(a, b), std::max(a, b));
  for (int it = 0; it < maxIter; ++it) {
    if (gsl_root_fsolver_iterate(s.get()) != GSL_SUCCESS)
      throw RunError(fmt::format("{}: Brent iteration failed (non-finite function value)", what));
    const Real lo = gsl_root_fsolver_x_lower(s.get()), hi = gsl_root_fsolver_x_upper(s.get());
    const Real x = gsl_root_fsolver_root(s.get());
    if (f(x) == 0) return x;
    if (hi - lo <= xtolAbs + xtolRel * std::fabs(x) ||
        gsl_root_test_interval(lo, hi, xtolAbs, xtolRel) == GSL_SUCCESS)
      return x;
  }
  throw RunError(fmt::format("{}: Brent did not converge in {} iterations", what, maxIter));
}

Real bracket(const std::function<Real(Real)>& f, Real a, Real b, const std::string& what,
             Real grow, int maxSteps) {
  const Real fa = f(a);
  for (int k = 0; k < maxSteps; ++k) {
    const Real fb = f(b);
    if (std::isfinite(fb) && (fb == 0 || (fa > 0) != (fb > 0))) return b;
    b = a + grow * (b - a);
  }
  throw RunError(fmt::format("{}: no sign change found from {:.17g} (last {:.17g})", what, a, b));
}

std::vector<std::vector<Real>> integrateTo(const OdeRhs& f, std::vector<Real> y0,
                                           const std::vector<Real>& ts, const std::string& what,
                                           Real epsRel, Real epsAbs) {
  std::vector<std::vector<Real>> out;
  if (ts.empty()) return out;
  out.push_back(y0);
  if (ts.size() == 1) return out;
  const size_t n = y0.size();
  OdeCall call{&f, n};
  gsl_odeiv2_system sys{&callOde, nullptr, n, &call};
  const Real h0 = (ts.back() - ts.front()) * 1e-3;
  std::unique_ptr<gsl_odeiv2_driver, void (*)(gsl_odeiv2_driver*)> d(
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, h0, epsAbs, epsRel),
      &gsl_odeiv2_driver_free);
  double t = ts.front();
  for (size_t k = 1; k < ts.size(); ++k) {
    if (ts[k] != t) {
      const int status = gsl_odeiv2_driver_apply(d.get(), &t, ts[k], y0.data());
      if (status != GSL_SUCCESS)
        throw RunError(fmt::format("{}: ODE integration failed at t = {:.17g} ({})", what, t,
                                   gsl_strerror(status)));
    }
    out.push_back(y0);
  }
  return out;
}

std::vector<Real> integrate(const OdeRhs& f, std::vector<Real> y0, Real t0, Real t1,
                            const std::string& what, Real epsRel, Real epsAbs) {
  return integrateTo(f, std::move(y0), {t0, t1}, what, epsRel, epsAbs).back();
}

void gaussLegendre(int n, Real a, Real b, std::vector<Real>& x, std::vector<Real>& w) {
  std::unique_ptr<gsl_integration_glfixed_table, void (*)(gsl_integration_glfixed_table*)> t(
      gsl_integration_glfixed_table_alloc(static_cast<size_t>(n)),
      &gsl_integration_glfixed_table_free);
  x.resize(static_cast<size_t>(n));
  w.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    double xi, wi;
    gsl_integration_glfixed_point(a, b, static_cast<size_t>(i), &xi, &wi, t.get());
    x[static_cast<size_t>(i)] = xi;
    w[static_cast<size_t>(i)] = wi;
  }
}

}  // namespace cesf::reference::gsl
