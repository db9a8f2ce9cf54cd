#pragma once
/// \file Sampling.hpp
/// \brief Point values and exact cell averages of a Riemann solution, as table rows.
///
/// Cell averages integrate the solution over a cell at time t: the cell is split at
/// every breakpoint of the solution (shocks, contacts, fan edges); a constant piece is
/// exact, a fan piece is integrated by composite Gauss–Legendre rules refined until two
/// successive refinements agree to `relTol` (the fans are smooth inside, so the rules
/// converge spectrally). Conserved variables are averaged over the whole cell (vacuum
/// counts as zero), which is what a conservative scheme's cell holds.

#include <string>
#include <vector>

#include "PointState.hpp"
#include "Riemann.hpp"

namespace cesf::reference {

/// Names of the primitive columns written for every point or cell.
const std::vector<std::string>& primitiveColumns();

/// The primitive columns of a point state: material, rho, u, v, w, p, sigma_xx, sigma_yy,
/// sigma_zz, e, T, Q, g11, g22, g33, Fp11, Fp22, Fp33, kappa. In vacuum the velocity,
/// energy, T, g, Fᵖ and κ columns are NaN and ρ, p, σ are 0.
std::vector<Real> primitiveValues(const PointState& s);

/// An exact cell average.
struct CellAverage {
  Real xLo = 0, xHi = 0;
  Conserved U{};                  ///< ∫ U dx / (xHi − xLo), vacuum counting as zero
  Mat3 sigma = Mat3::Zero();      ///< ∫ σ dx / (xHi − xLo)
  Real T = 0;                     ///< ∫ T dx over the occupied part / its length (NaN if empty)
  Real fraction[2] = {0, 0};      ///< volume fraction of material 0 (left) and 1 (right)

  /// Primitive columns of the averaged state: ρ = U₀, v = ρv/ρ, 𝓔 = E − ½|v|² − Q,
  /// Q = ρQ/ρ, g and Fᵖ = ρFᵖ/ρ, κ = ρκ/ρ (the state a conservative scheme's cell holds),
  /// with σ and T the averages above; p = −tr σ/3; material is the majority material.
  std::vector<Real> primitiveValues() const;
};

/// The exact average of `sol` at time t over [xLo, xHi] (xLo < xHi), refined until
/// successive composite Gauss–Legendre sums agree to relTol (relative to the largest
/// magnitude of each component over the cell, so that near-zero components converge too).
CellAverage cellAverage(const RiemannSolution& sol, Real xLo, Real xHi, Real t,
                        Real relTol = 1e-13);

/// Cell averages over n equal cells of [xLo, xHi].
std::vector<CellAverage> cellAverages(const RiemannSolution& sol, Real xLo, Real xHi, int n,
                                      Real t, Real relTol = 1e-13);

}  // namespace cesf::reference
