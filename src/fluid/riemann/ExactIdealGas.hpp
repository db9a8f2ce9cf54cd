#pragma once
/// \file ExactIdealGas.hpp
/// \brief The exact Riemann solver of a polytropic gas, sampled at the face (ξ = 0):
/// the Godunov flux without approximation, for tests and as a reference option.
///
/// References:
///  - E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
///    ch. 4: the pressure function f = f_L + f_R + Δu (eqs. 4.5-4.9), its derivative
///    (4.37), the initial guesses (§4.3.2 and §9.5.1), the Newton iteration (4.44),
///    u* (4.9), the sampling (§4.5, eqs. 4.53-4.63) and vacuum (§4.6).
///  - G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, eqs. (91)-(92),
///    (103) (the polytropic gas P = (γ−1)ρ𝓔).
///
/// Each side is a polytropic gas with its own γ = 1 + P/ρ𝓔 (eq. 103) and sound speed
/// c = sqrt(γP/ρ): if γ_L ≠ γ_R each wave curve uses its own side's γ, and the contact
/// separates the two gases. `ks` is not used (only checked), so that the solution is
/// exact for the polytropic gas the states describe. γ − 1 is floored at 10⁻⁶ so that
/// a cold side (P = 0) stays finite.
///
/// Newton's iteration on P* runs to round-off: it stops when |ΔP*| ≤ 10⁻¹⁴ P*, when |f|
/// is at the round-off level of its terms (16ε(|f_L| + |f_R| + |Δu|): a few ulps from
/// each logarithm, power and sum), or when a step below 10⁻¹⁰ P* no longer shrinks (the
/// round-off plateau of a near-vacuum P*, whose relative conditioning is poor). The pressure
/// function is increasing and concave, so Newton overshoots only downward, from above
/// the root; such steps are damped to at most a factor 10 down. A vacuum is generated
/// when 2c_L/(γ_L−1) + 2c_R/(γ_R−1) ≤ u_R − u_L (Toro eq. 4.82).

#include <algorithm>
#include <cmath>
#include <limits>

#include "fluid/riemann/RiemannCommon.hpp"

namespace cesf::fluid {

/// The iteration cap of the exact solver's Newton iteration (reaching it is a RunError).
inline constexpr int kExactMaxIterations = 40;

namespace exact {

/// The per-side constants of the polytropic wave curve (Toro §4.3).
struct Side {
  Real rho, u, p, rhoe;
  Real gam;  ///< γ = 1 + P/ρ𝓔, floored at 1 + 10⁻⁶
  Real c;    ///< sqrt(γP/ρ)
  Real A;    ///< 2/((γ+1)ρ)
  Real B;    ///< (γ−1)P/(γ+1)
  Real z;    ///< (γ−1)/(2γ)
  Real a;    ///< 2c/(γ−1), the escape speed of a full rarefaction
};

/// Step 1. The constants of one side.
inline Side side(const FaceState& s) {
  Side c;
  c.rho = s.rho;
  c.u = s.un;
  c.p = s.p;
  c.rhoe = s.rhoe;
  c.gam = std::max(1 + s.p / s.rhoe, Real(1 + 1e-6));  // eq. (103)
  c.c = std::sqrt(c.gam * s.p / s.rho);
  c.A = 2 / ((c.gam + 1) * s.rho);
  c.B = (c.gam - 1) / (c.gam + 1) * s.p;
  c.z = (c.gam - 1) / (2 * c.gam);
  c.a = 2 * c.c / (c.gam - 1);
  return c;
}

/// f_K(P) and f'_K(P) (Toro eqs. 4.6-4.7, 4.37): a shock for P > P_K, a rarefaction
/// otherwise; (P/P_K)^z − 1 is evaluated as expm1(z ln(P/P_K)) with the logarithm taken
/// as log1p((P − P_K)/P_K) for P ≥ P_K/2 (P − P_K is then exact) so that a weak
/// rarefaction keeps its relative accuracy, and as log(P/P_K) below. Needs P > 0.
inline void waveFunction(const Side& s, Real p, Real& f, Real& df) {
  if (p > s.p) {
    const Real q = std::sqrt(s.A / (p + s.B));
    f = (p - s.p) * q;
    df = q * (1 - 0.5 * (p - s.p) / (p + s.B));
  } else {
    const Real lr = p >= 0.5 * s.p ? std::log1p((p - s.p) / s.p) : std::log(p / s.p);
    const Real t = std::expm1(s.z * lr);
    f = s.a * t;
    df = (1 + t) * s.c / (s.gam * p);  // = (P/P_K)^(−(γ+1)/(2γ)) / (ρ_K c_K)
  }
}

/// Step 2. Toro's adaptive initial guess (§9.5.1): PVRS in a smooth region
/// (P_max/P_min ≤ 2 and P_min ≤ P_pv ≤ P_max), else two-rarefaction below P_min (with the
/// mean z when γ_L ≠ γ_R; exact for equal γ), else two-shock.
inline Real initialGuess(const Side& l, const Side& r, Real pfloor) {
  const Real du = r.u - l.u;
  const Real pmin = std::min(l.p, r.p), pmax = std::max(l.p, r.p);
  const Real ppv = std::max(Real(0), 0.5 * (l.p + r.p) - 0.125 * du * (l.rho + r.rho) * (l.c + r.c));
  Real p0;
  if (pmax <= 2 * pmin && ppv >= pmin && ppv <= pmax) {
    p0 = ppv;
  } else if (ppv < pmin) {
    const Real z = 0.5 * (l.z + r.z);
    p0 = std::pow((l.a + r.a - du) / (l.a * std::pow(l.p, -z) + r.a * std::pow(r.p, -z)), 1 / z);
  } else {
    const Real ph = std::max(ppv, pfloor);
    const Real gL = std::sqrt(l.A / (ph + l.B)), gR = std::sqrt(r.A / (ph + r.B));
    p0 = (gL * l.p + gR * r.p - du) / (gL + gR);
  }
  return p0 > pfloor ? p0 : pfloor;
}

/// Step 3. P*, u* by Newton's iteration (Toro eq. 4.44) from the guess of step 2;
/// generated vacuum when the escape speeds cannot close the gap (Toro eq. 4.82).
inline RiemannStar solveStar(const Side& l, const Side& r, Real pfloor) {
  RiemannStar st;
  const Real du = r.u - l.u;
  if (l.a + r.a <= du) {  // vacuum between the two rarefactions' fronts
    st.vacuum = true;
    st.converged = true;
    st.p = 0;
    st.u = 0.5 * ((l.u + l.a) + (r.u - r.a));
    return st;
  }
  Real p = initialGuess(l, r, pfloor);
  constexpr Real eps = std::numeric_limits<Real>::epsilon();
  Real dpPrev = std::numeric_limits<Real>::infinity();
  for (int it = 1; it <= kExactMaxIterations; ++it) {
    Real fL, dfL, fR, dfR;
    waveFunction(l, p, fL, dfL);
    waveFunction(r, p, fR, dfR);
    const Real f = fL + fR + du;  // Toro eq. (4.5)
    Real pNew = p - f / (dfL + dfR);
    if (!(pNew >= 0.1 * p)) pNew = 0.1 * p;
    if (pNew < pfloor) pNew = pfloor;
    const Real dp = pNew - p;
    st.iterations = it;
    const Real adp = std::abs(dp);
    const bool roundoff = std::abs(f) <= 16 * eps * (std::abs(fL) + std::abs(fR) + std::abs(du)) ||
                          (adp >= dpPrev && adp <= 1e-10 * pNew);  // stagnation at round-off
    if (adp <= 1e-14 * pNew || roundoff) {
      st.converged = true;
      st.p = pNew;
      st.u = 0.5 * (l.u + r.u) + 0.5 * ((fR - fL) + (dfR - dfL) * dp);  // Toro eq. (4.9)
      return st;
    }
    dpPrev = adp;
    p = pNew;
  }
  st.p = p;
  return st;
}

/// The state at ξ = 0 inside the centred rarefaction of side `s` (Toro eqs. 4.56,
/// 4.63): sg = −1 for the left wave, +1 for the right one.
inline void fanState(const Side& s, Real sg, Real& rho, Real& u, Real& p) {
  const Real gp1 = s.gam + 1, gm1 = s.gam - 1;
  const Real fac = 2 / gp1 - sg * gm1 / (gp1 * s.c) * s.u;
  rho = s.rho * std::pow(fac, 2 / gm1);
  u = 2 / gp1 * (-sg * s.c + 0.5 * gm1 * s.u);
  p = s.p * std::pow(fac, 2 * s.gam / gm1);
}

}  // namespace exact

/// P* and u* of the exact polytropic Riemann problem, with the Newton iteration count
/// (for tests and diagnostics); vacuum: P* = 0, u* the mean of the two fronts.
/// RunError naming both states when one is inadmissible.
inline RiemannStar exactIdealGasStar(const FaceState& L, const FaceState& R) {
  checkFaceStates<PressureRange::kNonNegative>("exact", L, R);
  return exact::solveStar(exact::side(L), exact::side(R), pressureFloor(L, R));
}

/// The exact Godunov flux of the polytropic Riemann problem: the state at ξ = 0 (Toro
/// §4.5), its flux (eq. 91), and u*, P* in `un`, `p`. RunError naming both states when
/// one is inadmissible or when Newton's iteration does not converge.
inline FaceFlux exactIdealGasFlux(const FaceState& L, const FaceState& R) {
  // Step 1. Validity (one branch) and per-side constants.
  checkFaceStates<PressureRange::kNonNegative>("exact", L, R);
  const exact::Side l = exact::side(L), r = exact::side(R);
  // Steps 2–3. P*, u*.
  const RiemannStar st = exact::solveStar(l, r, pressureFloor(L, R));
  if (!st.converged) [[unlikely]]
    throw RunError("exact Riemann solver: Newton's iteration on P* did not converge in " +
                   std::to_string(kExactMaxIterations) + " iterations (last P* = " + std::to_string(st.p) +
                   "): left {" + describeFaceState(L) + "}, right {" + describeFaceState(R) + "}");

  // Step 4. Sample at ξ = 0. Vacuum: left fan, vacuum gap or right fan (Toro §4.6).
  Real rf, uf, pf, ref;
  const FaceState* up;
  if (st.vacuum) {
    const bool leftFan = l.u - l.c < 0 && l.u + l.a > 0;
    const bool rightFan = r.u + r.c > 0 && r.u - r.a < 0;
    if (l.u - l.c >= 0) {
      up = &L, rf = l.rho, uf = l.u, pf = l.p, ref = l.rhoe;
    } else if (r.u + r.c <= 0) {
      up = &R, rf = r.rho, uf = r.u, pf = r.p, ref = r.rhoe;
    } else if (leftFan) {
      up = &L;
      exact::fanState(l, -1, rf, uf, pf);
      ref = pf / (l.gam - 1);
    } else if (rightFan) {
      up = &R;
      exact::fanState(r, 1, rf, uf, pf);
      ref = pf / (r.gam - 1);
    } else {
      up = &L, rf = 0, uf = st.u, pf = 0, ref = 0;  // in the vacuum: no flux
    }
  } else {
    // Step 4 (no vacuum). The side left behind by the contact, and its wave.
    const bool fromLeft = st.u >= 0;
    const exact::Side& s = fromLeft ? l : r;
    up = fromLeft ? &L : &R;
    const Real sg = fromLeft ? -1 : 1;  // the wave moves in direction sg from the contact
    const Real ps = st.p, gp1 = s.gam + 1, gm1 = s.gam - 1;
    int region;  // 0: initial state, 1: star state, 2: inside the fan
    if (ps > s.p) {
      // Shock of mass flux Q = sqrt((P* + B)/A) (Toro eq. 4.20); outward speed sg·S.
      const Real Q = std::sqrt((ps + s.B) / s.A);
      region = sg * s.u + Q / s.rho > 0 ? 1 : 0;
      rf = s.rho * (gp1 * ps + gm1 * s.p) / (gm1 * ps + gp1 * s.p);  // Toro eq. (4.50)
    } else {
      // Rarefaction: head u ± c, tail u* ± c* (Toro eqs. 4.54-4.55).
      const Real ratio = ps / s.p;
      const Real cS = s.c * std::pow(ratio, s.z);
      region = sg * s.u + s.c <= 0 ? 0 : (sg * st.u + cS >= 0 ? 1 : 2);
      rf = s.rho * std::pow(ratio, 1 / s.gam);  // Toro eq. (4.53)
    }
    if (region == 0) {
      rf = s.rho, uf = s.u, pf = s.p, ref = s.rhoe;
    } else if (region == 1) {
      uf = st.u, pf = ps, ref = ps / gm1;  // eq. (103)
    } else {
      exact::fanState(s, sg, rf, uf, pf);
      ref = pf / gm1;
    }
  }

  // Step 5. The flux; tangential velocities and Q upwinded with the contact.
  FaceFlux F = physicalFlux(rf, uf, up->ut1, up->ut2, ref, pf, up->Q);
  F.un = st.u;
  F.p = st.p;
  return F;
}

}  // namespace cesf::fluid
