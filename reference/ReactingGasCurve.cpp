/// \file ReactingGasCurve.cpp
/// \brief Closed forms of the polytropic reactive Rankine–Hugoniot relations
/// (instantaneous-reaction, Chapman–Jouguet limit; eqs. 92, 103).

#include "ReactingGasCurve.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/Error.hpp"

namespace cesf::reference {

ReactiveHugoniot::ReactiveHugoniot(Real gamma, Real rho0, Real u0, Real p0, Real Q)
    : gamma_(gamma), rho0_(rho0), u0_(u0), p0_(p0), Q_(Q) {
  if (!(gamma > 1)) throw InputError(fmt::format("reactive Hugoniot: gamma = {} must be > 1", gamma));
  if (!(rho0 > 0 && std::isfinite(rho0)))
    throw InputError(fmt::format("reactive Hugoniot: unburnt density rho0 = {} must be > 0", rho0));
  if (!(p0 >= 0 && std::isfinite(p0)))
    throw InputError(fmt::format("reactive Hugoniot: unburnt pressure P0 = {} must be >= 0", p0));
  if (!(Q > 0 && std::isfinite(Q)))
    throw InputError(fmt::format("reactive Hugoniot: chemical energy Q = {} must be > 0", Q));
  if (!std::isfinite(u0))
    throw InputError(fmt::format("reactive Hugoniot: unburnt velocity u0 = {} is not finite", u0));
  // Step 1. Tangency of the Rayleigh line: eliminating P between the Rayleigh line and
  // the Hugoniot gives (γ+1) m² y² − 2(m²V₀ − γP₀) y + 2(γ−1)Q = 0 in y = V₀ − V; a double
  // root needs m²V₀ − γP₀ = m sqrt(2(γ²−1)Q), i.e. w² − c₀² = K w with w = m V₀.
  const Real V0 = 1.0 / rho0;
  const Real c02 = gamma * p0 * V0;
  const Real K = std::sqrt(2.0 * (gamma * gamma - 1.0) * Q);
  const Real w = 0.5 * (K + std::sqrt(K * K + 4.0 * c02));
  // Step 2. The double root y = (m²V₀ − γP₀)/((γ+1)m²) = V₀ K/((γ+1) w); then the
  // Rayleigh line gives P and the mass flux gives u − u₀ = m y = K/(γ+1).
  const Real y = V0 * K / ((gamma + 1.0) * w);
  cj_.D = u0 + w;
  cj_.rho = 1.0 / (V0 - y);
  cj_.p = p0 + rho0 * w * K / (gamma + 1.0);
  cj_.u = u0 + K / (gamma + 1.0);
}

DetonationFront ReactiveHugoniot::strongBranch(Real p) const {
  if (!(p >= cj_.p))
    throw InputError(fmt::format("reactive Hugoniot: P = {:.17g} GPa is below the Chapman-Jouguet "
                                 "pressure {:.17g} GPa (weak detonations are not admissible)",
                                 p, cj_.p));
  const Real g = gamma_, V0 = 1.0 / rho0_;
  // Step 1. The Hugoniot hyperbola at P, written as V₀ − V to avoid cancellation:
  // V₀ − V = 2 (V₀ (P − P₀) − (γ−1) Q) / ((γ+1) P + (γ−1) P₀).
  const Real x = p - p0_;
  const Real dV = 2.0 * (V0 * x - (g - 1.0) * Q_) / ((g + 1.0) * p + (g - 1.0) * p0_);
  // Step 2. Rayleigh line and mass flux.
  const Real m = std::sqrt(x / dV);
  DetonationFront f;
  f.rho = 1.0 / (V0 - dV);
  f.u = u0_ + x / m;
  f.D = u0_ + m * V0;
  f.p = p;
  return f;
}

Real ReactiveHugoniot::strongBranchPressure(Real u) const {
  const Real du = u - u0_;
  if (!(u >= cj_.u))
    throw InputError(fmt::format("reactive Hugoniot: u = {:.17g} km/s is below the Chapman-Jouguet "
                                 "particle velocity {:.17g} km/s",
                                 u, cj_.u));
  const Real g = gamma_, V0 = 1.0 / rho0_;
  // (u − u₀)² = (P − P₀)(V₀ − V) on the Hugoniot is the quadratic
  // 2V₀ x² − b x − 2γ P₀ (u − u₀)² = 0 in x = P − P₀, b = 2(γ−1)Q + (γ+1)(u − u₀);
  // its positive root (the only one) lies on the strong branch for u ≥ u_CJ.
  const Real b = 2.0 * (g - 1.0) * Q_ + (g + 1.0) * du * du;
  const Real x = (b + std::sqrt(b * b + 16.0 * g * V0 * p0_ * du * du)) / (4.0 * V0);
  return p0_ + x;
}

Real ReactiveHugoniot::inertShockPressureAtEnergy(Real gamma, Real rho0, Real p0, Real eR) {
  const Real V0 = 1.0 / rho0;
  const Real e0 = p0 * V0 / (gamma - 1.0);  // eq. (103)
  if (!(eR > e0))
    throw InputError(fmt::format("inert shock: the target energy {:.17g} kJ/g is not above the "
                                 "unshocked energy {:.17g} kJ/g",
                                 eR, e0));
  // 𝓔_s = P V_s/(γ−1) with the inert Hugoniot V_s = V₀ ((γ−1)P + (γ+1)P₀)/((γ+1)P + (γ−1)P₀):
  // 𝓔_s = eR is V₀ P² + (γ+1)(𝓔₀ − eR) P − (γ−1) eR P₀ = 0; the positive root.
  const Real a = (gamma + 1.0) * (eR - e0);
  return (a + std::sqrt(a * a + 4.0 * V0 * (gamma - 1.0) * eR * p0)) / (2.0 * V0);
}

}  // namespace cesf::reference
