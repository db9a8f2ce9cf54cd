/// \file GasCurve.cpp
/// \brief The exact right-facing wave curve of the polytropic ideal gas (eq. 103), inert
/// and — in the INSTANTANEOUS-REACTION (CHAPMAN–JOUGUET) LIMIT of eq. (106) — reacting.
/// See GasCurve.hpp for the structure of the curve and the ignition gap.

#include "GasCurve.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/Error.hpp"

namespace cesf::reference {
namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();
constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

// A state of the gas with the ahead state's material and transverse velocity (carried
// unchanged across the right-facing waves). ρ = 0 is the vacuum-like end of a fan:
// 𝓔, P, T are their limits 0 there.
PointState makeState(const materials::ReactingIdealGas& eos, const PointState& ahead, Real rho,
                     Real u, Real p, Real Q) {
  PointState s;
  s.material = ahead.material;
  s.v = Vec3(u, ahead.v(1), ahead.v(2));
  s.Q = Q;
  if (rho > 0) {
    s.rho = rho;
    s.e = eos.energyFromPressure(rho, p);  // eq. (103)
    s.sigma = -p * Mat3::Identity();
    s.T = eos.temperature(rho, s.e);  // eq. (104)
  } else {
    s.rho = 0;
    s.e = 0;
    s.T = 0;
  }
  return s;
}

Wave makeWave(WaveKind kind, Real head, Real tail, const PointState& ahead,
              const PointState& behind) {
  Wave w;
  w.kind = kind;
  w.family = +1;
  w.head = head;
  w.tail = tail;
  w.ahead = ahead;
  w.behind = behind;
  return w;
}

void checkStress(Real sigmaStar) {
  if (std::isnan(sigmaStar))
    throw InputError("gas wave curve: the interface normal stress sigma* is NaN");
  if (sigmaStar > 0)
    throw InputError(fmt::format("gas wave curve: sigma* = {:.17g} GPa is tension, which a gas "
                                 "cannot carry (sigma* = -P* <= 0)",
                                 sigmaStar));
}

}  // namespace

PointState gasState(const materials::GasParams& p, Real rho, const Vec3& v, Real pressure, Real Q) {
  // Step 1. Validate (InputError naming the value).
  if (!(std::isfinite(rho) && rho > 0))
    throw InputError(fmt::format("gas state: density rho = {:.17g} g/cc must be finite and > 0", rho));
  if (!(std::isfinite(pressure) && pressure >= 0))
    throw InputError(fmt::format("gas state: pressure P = {:.17g} GPa must be finite and >= 0", pressure));
  if (!(std::isfinite(Q) && Q >= 0))
    throw InputError(fmt::format("gas state: chemical energy Q = {:.17g} kJ/g must be finite and >= 0", Q));
  if (!v.allFinite())
    throw InputError(fmt::format("gas state: velocity {} is not finite", materials::formatVec3(v)));
  const materials::ReactingIdealGas eos(p);  // validates the parameters
  // Step 2. 𝓔 from eq. (103), σ = −P I, T from eq. (104).
  PointState s;
  s.material = 0;
  s.rho = rho;
  s.v = v;
  s.Q = Q;
  s.e = eos.energyFromPressure(rho, pressure);
  s.sigma = -pressure * Mat3::Identity();
  s.T = eos.temperature(rho, s.e);
  return s;
}

GasCurve::GasCurve(const materials::GasParams& params, const PointState& ahead)
    : params_(params), eos_(params), ahead_(ahead), gamma_(params.gamma), pIgn_(kNaN),
      uIgn_(kNaN), pDet_(kNaN) {
  // Step 1. The ahead state: a complete, non-vacuum gas state.
  if (ahead.isVacuum())
    throw InputError("gas wave curve: the ahead state is vacuum (solveRiemann handles vacuum sides)");
  if (!(std::isfinite(ahead.rho) && ahead.rho > 0))
    throw InputError(fmt::format("gas wave curve: ahead density rho = {:.17g} must be > 0", ahead.rho));
  if (!(std::isfinite(ahead.e) && ahead.e >= 0))
    throw InputError(fmt::format("gas wave curve: ahead energy e = {:.17g} must be >= 0", ahead.e));
  if (!(std::isfinite(ahead.Q) && ahead.Q >= 0))
    throw InputError(fmt::format("gas wave curve: ahead chemical energy Q = {:.17g} must be >= 0", ahead.Q));
  if (!ahead.v.allFinite())
    throw InputError(fmt::format("gas wave curve: ahead velocity {} is not finite",
                                 materials::formatVec3(ahead.v)));
  rhoA_ = ahead.rho;
  uA_ = ahead.u();
  pA_ = eos_.pressure(rhoA_, ahead.e);  // eq. (103)
  if (!(std::fabs(-ahead.sigmaN() - pA_) <= 1e-12 * pA_ + 1e-300))
    throw InputError(fmt::format("gas wave curve: ahead state is not complete: sigma_xx = {:.17g} "
                                 "GPa but P(rho, e) = {:.17g} GPa (use gasState)",
                                 ahead.sigmaN(), pA_));
  cA_ = std::sqrt(eos_.soundSpeedSquared(rhoA_, ahead.e));
  ahead_.T = eos_.temperature(rhoA_, ahead.e);

  // Step 2. Reacting gas: the ignition threshold of eq. (106) on the inert shock branch.
  reacting_ = params.Qdot0 > 0 && ahead.Q > 0;
  if (!reacting_) return;
  if (ahead_.T >= params.TR)
    throw InputError(fmt::format("gas wave curve: the unburnt ahead state has T = {:.6g} K >= T_R = "
                                 "{:.6g} K with Q = {:.6g} kJ/g: it is burning (eq. 106), not "
                                 "undisturbed",
                                 ahead_.T, params.TR, ahead.Q));
  const Real eR = params.TR * params.CV();  // eqs. (104), (105)
  pIgn_ = ReactiveHugoniot::inertShockPressureAtEnergy(gamma_, rhoA_, pA_, eR);
  uIgn_ = inertVelocity(pIgn_);

  // Step 3. The detonation branch: the CJ point and the Taylor wave's curve in the
  // burnt gas (Q = 0, so that curve is inert).
  hugoniot_.emplace(gamma_, rhoA_, uA_, pA_, ahead.Q);
  const DetonationFront& cj = hugoniot_->chapmanJouguet();
  cj_ = makeState(eos_, ahead_, cj.rho, cj.u, cj.p, 0.0);
  taylor_ = std::make_unique<GasCurve>(params_, cj_);

  // Step 4. P_det: the detonation branch's pressure at u_ign (the top of the gap).
  if (uIgn_ >= cj.u) {
    pDet_ = hugoniot_->strongBranchPressure(uIgn_);
  } else {
    // Invert u = u_CJ + 2c_CJ/(γ−1) [(P/P_CJ)^((γ−1)/2γ) − 1] (Toro §4.2).
    const Real cCJ = std::sqrt(eos_.soundSpeedSquared(cj_.rho, cj_.e));
    const Real base = 1.0 + 0.5 * (gamma_ - 1.0) * (uIgn_ - cj.u) / cCJ;
    if (!(base > 0))
      throw RunError(fmt::format("gas wave curve: the ignition velocity {:.10g} km/s lies below the "
                                 "Taylor wave's vacuum velocity; the detonation branch is undefined "
                                 "there",
                                 uIgn_));
    pDet_ = cj.p * std::pow(base, 2.0 * gamma_ / (gamma_ - 1.0));
  }
  if (!(pDet_ > pIgn_))
    throw RunError(fmt::format("gas wave curve: the detonation branch at the ignition velocity "
                               "{:.10g} km/s has P = {:.10g} GPa, not above the ignition pressure "
                               "{:.10g} GPa; this reacting curve is not monotone",
                               uIgn_, pDet_, pIgn_));
}

GasCurve::~GasCurve() = default;

PointState GasCurve::state(Real rho, Real u, Real p, Real Q) const {
  return makeState(eos_, ahead_, rho, u, p, Q);
}

const PointState& GasCurve::chapmanJouguetState() const {
  if (!reacting_) throw InputError("gas wave curve: an inert curve has no Chapman-Jouguet state");
  return cj_;
}

Real GasCurve::chapmanJouguetSpeed() const {
  if (!reacting_) throw InputError("gas wave curve: an inert curve has no Chapman-Jouguet speed");
  return hugoniot_->chapmanJouguet().D;
}

Real GasCurve::inertVelocity(Real p) const {
  const Real g = gamma_;
  if (p == pA_) return uA_;
  if (p > pA_) {
    // Shock: u* = u_a + (P* − P_a)/m, m² = ρ_a ((γ+1)P* + (γ−1)P_a)/2 (Toro §4.2).
    const Real m = std::sqrt(0.5 * rhoA_ * ((g + 1.0) * p + (g - 1.0) * pA_));
    return uA_ + (p - pA_) / m;
  }
  // Rarefaction: u* = u_a + 2c_a/(γ−1) [(P*/P_a)^((γ−1)/2γ) − 1] (Toro §4.2), in the
  // form expm1(k log1p(.)) that keeps weak waves accurate; P* = 0 gives u_a − 2c_a/(γ−1).
  const Real k = 0.5 * (g - 1.0) / g;
  return uA_ + 2.0 * cA_ / (g - 1.0) * std::expm1(k * std::log1p((p - pA_) / pA_));
}

Real GasCurve::velocity(Real sigmaStar) const {
  checkStress(sigmaStar);
  const Real p = -sigmaStar;
  // Step 1. Inert branch: rarefactions, and shocks below the ignition threshold.
  if (!reacting_ || p < pIgn_) return inertVelocity(p);
  // Step 2. The ignition gap: u* held at u_ign (monotone, continuous).
  if (p < pDet_) return uIgn_;
  // Step 3. Detonation branch: overdriven above P_CJ, CJ + Taylor wave below.
  if (p >= hugoniot_->chapmanJouguet().p) return hugoniot_->strongBranch(p).u;
  return taylor_->velocity(sigmaStar);
}

SideFan GasCurve::fan(Real sigmaStar) const {
  checkStress(sigmaStar);
  const Real p = -sigmaStar;
  if (!reacting_ || p < pIgn_) return inertFan(p);
  if (p < pDet_)
    throw InputError(fmt::format(
        "gas wave curve (instantaneous-reaction limit): the interface pressure P* = {:.10g} GPa "
        "lies in the ignition gap [{:.10g}, {:.10g}) GPa at u* = {:.10g} km/s: the inert shock "
        "would reach T >= T_R = {:.6g} K and ignite, but the detonation it ignites needs "
        "P* >= {:.10g} GPa at that velocity; this Riemann problem has no self-similar solution "
        "in the instantaneous-reaction limit",
        p, pIgn_, pDet_, uIgn_, params_.TR, pDet_));
  return detonationFan(p);
}

SideFan GasCurve::inertFan(Real p) const {
  const Real g = gamma_;
  SideFan f;
  // Step 1. No wave when P* = P_a.
  if (p == pA_) {
    f.star = ahead_;
    f.segments.push_back(constantSegment(uA_, kInf, ahead_));
    return f;
  }
  // Step 2. Shock: Rankine–Hugoniot density ratio (Toro §4.4) and speed u_a + m/ρ_a.
  if (p > pA_) {
    const Real m = std::sqrt(0.5 * rhoA_ * ((g + 1.0) * p + (g - 1.0) * pA_));
    const Real uS = uA_ + (p - pA_) / m;
    const Real rhoS =
        rhoA_ * ((g + 1.0) * p + (g - 1.0) * pA_) / ((g - 1.0) * p + (g + 1.0) * pA_);
    const Real S = uA_ + m / rhoA_;
    f.star = state(rhoS, uS, p, ahead_.Q);
    f.waves.push_back(makeWave(WaveKind::Shock, S, S, ahead_, f.star));
    f.segments.push_back(constantSegment(uS, S, f.star));
    f.segments.push_back(constantSegment(S, kInf, ahead_));
    return f;
  }
  // Step 3. Rarefaction on the isentrope P ∝ ρ^γ (Toro §4.4–4.6), to vacuum at P* = 0.
  const Real uS = inertVelocity(p);
  const Real ratio = p / pA_;
  const Real rhoS = rhoA_ * std::pow(ratio, 1.0 / g);
  const Real cS = cA_ * std::pow(ratio, 0.5 * (g - 1.0) / g);
  f.star = state(rhoS, uS, p, ahead_.Q);
  const Real head = uA_ + cA_, tail = uS + cS;
  f.waves.push_back(makeWave(WaveKind::Rarefaction, head, tail, ahead_, f.star));
  if (tail > uS) f.segments.push_back(constantSegment(uS, tail, f.star));
  Segment fanSeg;
  fanSeg.xiLo = tail;
  fanSeg.xiHi = head;
  fanSeg.constant = false;
  fanSeg.value = f.star;
  // Inside the fan the right-facing characteristic through the origin has ξ = u + c and
  // u − 2c/(γ−1) is the ahead value: c = (2c_a − (γ−1)(u_a − ξ))/(γ+1), ρ and P follow the
  // isentrope. Everything is captured by value: the fan outlives the curve.
  fanSeg.fan = [eos = eos_, a = ahead_, g, rA = rhoA_, uA = uA_, pA = pA_, cA = cA_](Real xi) {
    const Real c = std::max(0.0, (2.0 * cA - (g - 1.0) * (uA - xi)) / (g + 1.0));
    const Real r = c / cA;
    const Real rho = rA * std::pow(r, 2.0 / (g - 1.0));
    const Real pr = pA * std::pow(r, 2.0 * g / (g - 1.0));
    return makeState(eos, a, rho, xi - c, pr, a.Q);
  };
  f.segments.push_back(std::move(fanSeg));
  f.segments.push_back(constantSegment(head, kInf, ahead_));
  return f;
}

SideFan GasCurve::detonationFan(Real p) const {
  const DetonationFront& cj = hugoniot_->chapmanJouguet();
  SideFan f;
  // Step 1. Overdriven: one front on the strong branch, burnt gas (Q = 0) behind it.
  if (p > cj.p) {
    const DetonationFront d = hugoniot_->strongBranch(p);
    f.star = state(d.rho, d.u, p, 0.0);
    f.waves.push_back(makeWave(WaveKind::OverdrivenDetonation, d.D, d.D, ahead_, f.star));
    f.segments.push_back(constantSegment(d.u, d.D, f.star));
    f.segments.push_back(constantSegment(d.D, kInf, ahead_));
    return f;
  }
  // Step 2. CJ front, then the Taylor rarefaction of the burnt gas from the CJ state down
  // to P* (its head u_CJ + c_CJ = D_CJ, the sonic condition).
  f = taylor_->fan(-p);
  f.segments.pop_back();  // the constant CJ state up to +inf
  if (f.segments.empty())
    f.segments.push_back(constantSegment(cj.u, cj.D, cj_));  // P* = P_CJ: no Taylor wave
  else
    f.segments.back().xiHi = cj.D;  // the fan's head, u_CJ + c_CJ = D_CJ up to round-off
  f.segments.push_back(constantSegment(cj.D, kInf, ahead_));
  f.waves.push_back(makeWave(WaveKind::CJDetonation, cj.D, cj.D, ahead_, cj_));
  return f;
}

}  // namespace cesf::reference
