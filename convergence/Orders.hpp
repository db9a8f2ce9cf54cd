#pragma once
/// \file Orders.hpp
/// \brief Observed orders of convergence: pairwise orders and a least-squares fit of
/// errors against mesh size, and Richardson extrapolation for self-convergence.
///
/// Conventions. Mesh sizes h are given coarse to fine (strictly decreasing, > 0).
/// An order p > 0 means the error falls as h^p; p < 0 means it grows under
/// refinement, and is reported as such (never clipped). A quantity that cannot be
/// defined from the data (a vanished error, an oscillating sequence) is NaN with the
/// meaning stated at each function; malformed input is an InputError.

#include <vector>

namespace cesf::convergence {

/// Pairwise observed orders p_k = log(e_k / e_{k+1}) / log(h_k / h_{k+1}) for
/// k = 0..n-2. h strictly decreasing and > 0, e >= 0 and finite, same size >= 2
/// (InputError otherwise). p_k is NaN when e_k or e_{k+1} is 0 (an exact or
/// round-off-level error has no order).
std::vector<double> pairwiseOrders(const std::vector<double>& h, const std::vector<double>& e);

/// The least-squares fit log e = log C + p log h.
struct OrderFit {
  double order = 0.0;     ///< p
  double constant = 0.0;  ///< C
  double r2 = 0.0;        ///< coefficient of determination of the fit in log-log space
};

/// Fits log e = log C + p log h by least squares over all points. Needs >= 2 points
/// with h > 0, e > 0, finite, and at least two different h (InputError otherwise).
/// r2 = 1 - SS_res / SS_tot; it is 1 when SS_tot = 0 (all errors equal, p = 0 fits
/// exactly) and trivially 1 for two points.
OrderFit leastSquaresOrder(const std::vector<double>& h, const std::vector<double>& e);

/// Richardson extrapolation from three grids h, h/r, h/r².
struct Richardson {
  double order = 0.0;          ///< p = log(d1/d2) / log r, d1 = fC - fM, d2 = fM - fF
  double extrapolated = 0.0;   ///< f0 = fF - d2 / (r^p - 1) = fF - d2² / (d1 - d2)
  double errorEstimate = 0.0;  ///< |f0 - fF|: the estimated error of the finest grid
};

/// Richardson extrapolation of a scalar functional f computed on grids h, h/r, h/r²
/// (f = f0 + C h^p + ...). r > 1 finite, f finite (InputError otherwise).
/// Degenerate data:
///  - d1 = d2 = 0 (no measurable change): order NaN, extrapolated = fF, errorEstimate 0;
///  - d1 d2 <= 0 otherwise (oscillating or stalled sequence, not in the asymptotic
///    range): order, extrapolated and errorEstimate NaN;
///  - p <= 0 (d1/d2 <= 1, not converging): the order is reported, extrapolated and
///    errorEstimate are NaN (extrapolation assumes convergence).
Richardson richardson(double fCoarse, double fMedium, double fFine, double r);

/// Self-convergence order from the norms of differences of successive solutions,
/// d1 = |u_h - u_{h/r}|, d2 = |u_{h/r} - u_{h/r²}|: p = log(d1/d2) / log r.
/// d >= 0 finite and r > 1 (InputError otherwise); NaN when d1 or d2 is 0.
double selfConvergenceOrder(double dCoarseMedium, double dMediumFine, double r);

}  // namespace cesf::convergence
