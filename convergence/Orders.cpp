/// \file Orders.cpp
/// \brief Observed orders of convergence and Richardson extrapolation.

#include "convergence/Orders.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/Error.hpp"

namespace cesf::convergence {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// InputError unless h and e form a usable sweep (see pairwiseOrders).
void checkSweep(const char* who, const std::vector<double>& h, const std::vector<double>& e) {
  if (h.size() != e.size())
    throw InputError(fmt::format("{}: {} mesh sizes but {} errors", who, h.size(), e.size()));
  if (h.size() < 2) throw InputError(fmt::format("{}: needs at least 2 points, got {}", who, h.size()));
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (!(h[k] > 0.0) || !std::isfinite(h[k]))
      throw InputError(fmt::format("{}: mesh size h[{}] = {} must be finite and > 0", who, k, h[k]));
    if (!(e[k] >= 0.0) || !std::isfinite(e[k]))
      throw InputError(fmt::format("{}: error e[{}] = {} must be finite and >= 0", who, k, e[k]));
  }
}

}  // namespace

std::vector<double> pairwiseOrders(const std::vector<double>& h, const std::vector<double>& e) {
  checkSweep("pairwiseOrders", h, e);
  std::vector<double> p;
  for (std::size_t k = 0; k + 1 < h.size(); ++k) {
    if (!(h[k + 1] < h[k]))
      throw InputError(fmt::format("pairwiseOrders: mesh sizes must decrease (coarse to fine), h[{}] = {} "
                                   "but h[{}] = {}",
                                   k, h[k], k + 1, h[k + 1]));
    // Step 1. A vanished error has no order.
    if (e[k] == 0.0 || e[k + 1] == 0.0) {
      p.push_back(kNaN);
      continue;
    }
    p.push_back(std::log(e[k] / e[k + 1]) / std::log(h[k] / h[k + 1]));
  }
  return p;
}

OrderFit leastSquaresOrder(const std::vector<double>& h, const std::vector<double>& e) {
  checkSweep("leastSquaresOrder", h, e);
  const std::size_t n = h.size();
  for (std::size_t k = 0; k < n; ++k)
    if (e[k] == 0.0)
      throw InputError(fmt::format("leastSquaresOrder: error e[{}] = 0 has no logarithm; drop the point "
                                   "(exact or round-off level)",
                                   k));
  // Step 1. Means of x = log h and y = log e.
  std::vector<double> x(n), y(n);
  double xm = 0.0, ym = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = std::log(h[k]);
    y[k] = std::log(e[k]);
    xm += x[k];
    ym += y[k];
  }
  xm /= n;
  ym /= n;
  // Step 2. Centred sums: p = Sxy / Sxx, log C = ym - p xm.
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - xm) * (x[k] - xm);
    sxy += (x[k] - xm) * (y[k] - ym);
    syy += (y[k] - ym) * (y[k] - ym);
  }
  if (!(sxx > 0.0)) throw InputError("leastSquaresOrder: all mesh sizes are equal; no order can be fitted");
  OrderFit f;
  f.order = sxy / sxx;
  f.constant = std::exp(ym - f.order * xm);
  // Step 3. Coefficient of determination from the residuals.
  double ssres = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = y[k] - (ym + f.order * (x[k] - xm));
    ssres += r * r;
  }
  f.r2 = syy > 0.0 ? 1.0 - ssres / syy : 1.0;
  return f;
}

Richardson richardson(double fCoarse, double fMedium, double fFine, double r) {
  if (!(r > 1.0) || !std::isfinite(r))
    throw InputError(fmt::format("richardson: refinement ratio {} must be finite and > 1", r));
  if (!std::isfinite(fCoarse) || !std::isfinite(fMedium) || !std::isfinite(fFine))
    throw InputError(fmt::format("richardson: values must be finite (coarse {}, medium {}, fine {})", fCoarse,
                                 fMedium, fFine));
  Richardson out;
  // Step 1. Successive differences.
  const double d1 = fCoarse - fMedium, d2 = fMedium - fFine;
  if (d1 == 0.0 && d2 == 0.0) return {kNaN, fFine, 0.0};
  if (!(d1 * d2 > 0.0) || d2 == 0.0 || d1 == 0.0) return {kNaN, kNaN, kNaN};
  // Step 2. Observed order; d1/d2 = r^p.
  const double q = d1 / d2;
  out.order = std::log(q) / std::log(r);
  if (!(q > 1.0)) return {out.order, kNaN, kNaN};
  // Step 3. f0 = fF - d2 / (r^p - 1) = fF - d2² / (d1 - d2).
  const double corr = d2 * d2 / (d1 - d2);
  out.extrapolated = fFine - corr;
  out.errorEstimate = std::fabs(corr);
  return out;
}

double selfConvergenceOrder(double dCoarseMedium, double dMediumFine, double r) {
  if (!(r > 1.0) || !std::isfinite(r))
    throw InputError(fmt::format("selfConvergenceOrder: refinement ratio {} must be finite and > 1", r));
  if (!(dCoarseMedium >= 0.0) || !std::isfinite(dCoarseMedium) || !(dMediumFine >= 0.0) ||
      !std::isfinite(dMediumFine))
    throw InputError(fmt::format("selfConvergenceOrder: differences must be finite and >= 0 (got {} and {})",
                                 dCoarseMedium, dMediumFine));
  if (dCoarseMedium == 0.0 || dMediumFine == 0.0) return kNaN;
  return std::log(dCoarseMedium / dMediumFine) / std::log(r);
}

}  // namespace cesf::convergence
