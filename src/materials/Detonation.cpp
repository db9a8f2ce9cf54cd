/// \file Detonation.cpp
/// \brief Chapman–Jouguet state from the Rankine–Hugoniot relations (cf. eq. 143).

#include "materials/Detonation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "core/Error.hpp"

namespace cesf::materials {

namespace {

struct HugoniotPoint {
  Real e, p, D2, c2;
};

/// The point of the reactive Hugoniot at burnt volume V, or nothing when the
/// Hugoniot does not reach V with positive pressure.
std::optional<HugoniotPoint> hugoniotAt(const FluidEos& eos, Real rho0, Real e0, Real p0, Real Q, Real V) {
  const Real V0 = 1.0 / rho0, rho = 1.0 / V;
  // H(𝓔) = 𝓔 − 𝓔₀ − Q − ½(P(ρ, 𝓔) + p₀)(V₀ − V) = 0, Newton from 𝓔 = 𝓔₀ + Q.
  Real e = e0 + Q;
  for (int it = 0; it < 100; ++it) {
    if (!(e > 0.0)) return std::nullopt;
    const Real H = e - e0 - Q - 0.5 * (eos.pressure(rho, e) + p0) * (V0 - V);
    const Real dH = 1.0 - 0.5 * eos.dPdE(rho, e) * (V0 - V);
    if (!(dH > 0.0)) return std::nullopt;  // past the Hugoniot's asymptote
    const Real de = -H / dH;
    e += de;
    if (std::abs(de) <= 1e-15 * std::abs(e)) break;
  }
  if (!(e > 0.0)) return std::nullopt;
  const Real p = eos.pressure(rho, e);
  if (!(p > p0)) return std::nullopt;
  HugoniotPoint h;
  h.e = e;
  h.p = p;
  h.D2 = (p - p0) / (rho0 * rho0 * (V0 - V));  // Rayleigh line
  h.c2 = eos.soundSpeedSquared(rho, e);
  return h;
}

/// Sonic residual (ρ₀ D V)² − c²: the square of the burnt gas speed relative to the
/// front minus c². Negative values also for volumes the Hugoniot does not reach.
Real sonicResidual(const FluidEos& eos, Real rho0, Real e0, Real p0, Real Q, Real V) {
  const auto h = hugoniotAt(eos, rho0, e0, p0, Q, V);
  if (!h) return -1.0;
  return rho0 * rho0 * h->D2 * V * V - h->c2;
}

}  // namespace

ChapmanJouguetState chapmanJouguet(const FluidEos& eos, Real rho0, Real e0, Real Q) {
  if (!(rho0 > 0.0 && e0 >= 0.0 && Q > 0.0 && std::isfinite(rho0 + e0 + Q)))
    throw RunError(fmt::format("chapmanJouguet: needs rho0 > 0, e0 >= 0, Q > 0 (rho0 = {}, e0 = {}, Q = {})", rho0, e0, Q));
  const Real p0 = eos.pressure(rho0, e0);
  const Real V0 = 1.0 / rho0;
  // Bracket: just below V0 the Rayleigh line is steep (supersonic outflow, residual > 0);
  // scan to smaller volumes until the outflow is subsonic (residual < 0).
  Real hi = V0 * (1.0 - 1e-6);
  if (!(sonicResidual(eos, rho0, e0, p0, Q, hi) > 0.0))
    throw RunError("chapmanJouguet: no supersonic branch next to the initial state");
  Real lo = hi;
  bool found = false;
  for (int k = 1; k <= 1000; ++k) {
    lo = V0 * (1.0 - k * 1e-3);
    if (sonicResidual(eos, rho0, e0, p0, Q, lo) < 0.0) {
      found = true;
      break;
    }
    hi = lo;
  }
  if (!found) throw RunError("chapmanJouguet: no Chapman-Jouguet point found");
  for (int it = 0; it < 200 && (hi - lo) > 1e-14 * hi; ++it) {
    const Real mid = 0.5 * (lo + hi);
    if (sonicResidual(eos, rho0, e0, p0, Q, mid) > 0.0)
      hi = mid;
    else
      lo = mid;
  }
  const Real V = 0.5 * (lo + hi);
  const auto h = hugoniotAt(eos, rho0, e0, p0, Q, V);
  if (!h) throw RunError("chapmanJouguet: lost the Hugoniot at the CJ point");
  ChapmanJouguetState s;
  s.D = std::sqrt(h->D2);
  s.rho = 1.0 / V;
  s.e = h->e;
  s.p = h->p;
  s.u = s.D * (1.0 - rho0 * V);  // mass: ρ₀ D = ρ (D − u)
  s.c = std::sqrt(h->c2);
  return s;
}

}  // namespace cesf::materials
