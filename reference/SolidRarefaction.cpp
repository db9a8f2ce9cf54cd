/// \file SolidRarefaction.cpp
/// \brief Right-facing elastic and plastic rarefaction paths of the solid in uniaxial
/// strain: the characteristic ODEs integrated once on a dense table in t = ln ρ, cubic
/// Hermite interpolation with the ODE's own derivative, and the inversions σ_xx → t and
/// ξ = u + c → t that the wave curve and the fan use.
///
/// Right-facing simple wave (the left-going Riemann invariant is constant across it):
/// in the mass coordinate, τ_t = u_m and u_t = σ_m, so du = −dσ_xx/(ρc) = −ρc dτ = c d ln ρ
/// with ρ²c² = dσ_xx/dτ along the path; the energy follows d𝓔 = σ_xx dτ (eq. 93,
/// smooth flow: ρ D𝓔/Dt = σ_xx ∂u/∂x). Elastic: Fᵖ, κ fixed, so d𝓔 = σ_xx dτ is the
/// isentrope and c² = 𝒜_xx,xx/ρ (eq. 139). Plastic: f = 0 kept by the consistency
/// condition (eq. 120), Fᵖ and κ by eqs. (119a–b), and the plastic work that d𝓔 = σ_xx dτ
/// implies raises the entropy by ρT dS = σ_Y s dΔπ (see Uniaxial::plasticSlope).

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "Gsl.hpp"
#include "SolidPaths.hpp"
#include "core/Error.hpp"

namespace cesf::reference::solid {
namespace {

constexpr Real kNodeSpacing = 1e-3;  // Δ ln ρ between table nodes (Hermite error ~ h⁴/384)
constexpr int kMinNodes = 16;        // nodes on a short (elastic) leg
constexpr int kChunk = 32;           // nodes integrated per driver call
constexpr Real kFarDrop = 3.0;       // a plastic leg stops after ln ρ drops this much

}  // namespace

RarefactionLeg::RarefactionLeg(std::shared_ptr<const Uniaxial> ux, const PathPoint& start,
                               bool plastic, int s)
    : ux_(std::move(ux)), plastic_(plastic), s_(s), pBase_(start.p), kappaBase_(start.kappa) {}

PathPoint RarefactionLeg::point(Real t, const Real* y) const {
  PathPoint q;
  q.lnRho = t;
  q.u = y[0];
  q.e = y[2];
  if (!plastic_) {
    q.p = pBase_;
    q.kappa = kappaBase_;
    return q;
  }
  // On the yield surface: η = η_Y(ρ, κ) fixes Δπ through η = η(t, p_base) − (3/2)Δπ.
  q.kappa = y[1];
  const Real dPi = (ux_->eta(t, pBase_) - ux_->yieldEta(t, q.kappa, s_)) / 1.5;
  q.p = Uniaxial::plasticStrain(pBase_, dPi);
  return q;
}

Real RarefactionLeg::c2(const PathPoint& q) const {
  return plastic_ ? ux_->plasticSlope(q, s_).c2 : ux_->elasticC2(q);
}

Real RarefactionLeg::soundSpeed(const PathPoint& q) const { return std::sqrt(std::max(c2(q), 0.0)); }

void RarefactionLeg::rhs(Real t, const Real* y, Real* dy) const {
  // Called from inside the GSL driver: a failing model evaluation becomes NaN, which the
  // driver reports (gsl::integrate throws RunError) instead of unwinding through C code.
  try {
    const PathPoint q = point(t, y);
    const Real rho = std::exp(t);
    dy[2] = -ux_->sigmaXX(q) / rho;  // d𝓔/d ln ρ = −σ_xx τ
    Real cc;
    if (plastic_) {
      const PlasticSlope sl = ux_->plasticSlope(q, s_);
      dy[1] = ux_->model().params().rho0 / rho * s_ * sl.dPi;  // eq. (119b)
      cc = sl.c2;
    } else {
      dy[1] = 0.0;
      cc = ux_->elasticC2(q);
    }
    dy[0] = std::sqrt(std::max(cc, 0.0));  // du/d ln ρ = c (clipped at the spinodal)
  } catch (const std::exception&) {
    dy[0] = dy[1] = dy[2] = std::numeric_limits<Real>::quiet_NaN();
  }
}

void RarefactionLeg::addNode(Real t, const std::array<Real, 3>& y) {
  std::array<Real, 3> dy;
  rhs(t, y.data(), dy.data());
  if (plastic_) {
    // Kuhn–Tucker (eq. 120): the plastic strain must grow as ρ falls, s dΔπ/d ln ρ ≤ 0.
    const PlasticSlope sl = ux_->plasticSlope(point(t, y.data()), s_);
    if (s_ * sl.dPi > 0)
      throw RunError(fmt::format("solid plastic rarefaction: the path leaves the yield surface at "
                                 "rho = {:.12g} (s dPi/dlnrho = {:.3g} > 0)", std::exp(t), s_ * sl.dPi));
  }
  t_.push_back(t);
  y_.push_back(y);
  dy_.push_back(dy);
  const PathPoint q = point(t, y.data());
  sigma_.push_back(ux_->sigmaXX(q));
  xi_.push_back(y[0] + soundSpeed(q));
}

bool RarefactionLeg::march(Real tStop, Real h) {
  auto f = [this](Real t, const Real* y, Real* dy) { rhs(t, y, dy); };
  while (t_.back() > tStop) {
    // Step 1. The next chunk of nodes, ending exactly at tStop.
    std::vector<Real> ts{t_.back()};
    while (static_cast<int>(ts.size()) <= kChunk && ts.back() > tStop)
      ts.push_back(std::max(tStop, ts.back() - h));
    if (ts.size() >= 3 && ts.back() == tStop && ts[ts.size() - 2] - tStop < 0.25 * h)
      ts.erase(ts.end() - 2);  // no sliver interval before tStop
    // Step 2. Integrate it with one driver; where the model fails, node by node.
    std::vector<std::vector<Real>> ys;
    const std::vector<Real> y0(y_.back().begin(), y_.back().end());
    bool failed = false;
    try {
      ys = gsl::integrateTo(f, y0, ts, "solid rarefaction");
    } catch (const RunError&) {
      failed = true;
      ys.assign(1, y0);
      for (size_t k = 1; k < ts.size(); ++k) {
        try {
          ys.push_back(gsl::integrate(f, ys.back(), ts[k - 1], ts[k], "solid rarefaction"));
        } catch (const RunError&) {
          break;
        }
      }
    }
    // Step 3. Accept nodes while c² > 0; locate the loss of hyperbolicity otherwise.
    for (size_t k = 1; k < ys.size(); ++k) {
      const std::array<Real, 3> y{ys[k][0], ys[k][1], ys[k][2]};
      Real cc;
      try {
        cc = c2(point(ts[k], y.data()));
      } catch (const RunError&) {
        return true;  // the model's range ends here
      }
      if (cc > 0) {
        addNode(ts[k], y);
        continue;
      }
      const Real tPrev = t_.back();
      const std::vector<Real> yPrev(y_.back().begin(), y_.back().end());
      auto yAt = [&](Real t) { return gsl::integrate(f, yPrev, tPrev, t, "solid rarefaction (spinodal)"); };
      auto c2At = [&](Real t) {
        const std::vector<Real> v = yAt(t);
        return c2(point(t, v.data()));
      };
      const Real tSp = cc == 0 ? ts[k] : gsl::brent(c2At, ts[k], tPrev, "solid rarefaction: c = 0", 1e-15, 1e-15);
      if (tPrev - tSp > 1e-12 * h) {
        const std::vector<Real> v = yAt(tSp);
        addNode(tSp, {v[0], v[1], v[2]});
      }  // else the last node already is the spinodal to round-off
      spinodal_ = true;
      return true;
    }
    if (failed) return true;
  }
  return false;
}

std::shared_ptr<const RarefactionLeg> RarefactionLeg::elastic(std::shared_ptr<const Uniaxial> ux,
                                                              const PathPoint& start, Real tEnd) {
  auto leg = std::shared_ptr<RarefactionLeg>(new RarefactionLeg(std::move(ux), start, false, 0));
  leg->addNode(start.lnRho, {start.u, start.kappa, start.e});
  const Real span = start.lnRho - tEnd;
  if (span > 0) leg->march(tEnd, std::min(kNodeSpacing, span / kMinNodes));
  leg->finish();
  return leg;
}

std::shared_ptr<const RarefactionLeg> RarefactionLeg::plastic(std::shared_ptr<const Uniaxial> ux,
                                                              const PathPoint& start, int s) {
  auto leg = std::shared_ptr<RarefactionLeg>(new RarefactionLeg(std::move(ux), start, true, s));
  leg->addNode(start.lnRho, {start.u, start.kappa, start.e});
  leg->march(start.lnRho - kFarDrop, kNodeSpacing);
  leg->finish();
  return leg;
}

void RarefactionLeg::finish() {
  // Genuine nonlinearity along the table: σ_xx increases and ξ = u + c decreases as ρ falls.
  for (size_t k = 1; k < t_.size(); ++k)
    if (!(sigma_[k] >= sigma_[k - 1]) || !(xi_[k] <= xi_[k - 1]))
      throw RunError(fmt::format(
          "solid {} rarefaction is not genuinely nonlinear near rho = {:.12g} (sigma {:.10g} -> {:.10g}, "
          "u + c {:.10g} -> {:.10g}): composite waves are not implemented",
          plastic_ ? "plastic" : "elastic", std::exp(t_[k]), sigma_[k - 1], sigma_[k], xi_[k - 1], xi_[k]));
}

int RarefactionLeg::interval(Real t) const {
  // Nodes decrease in t: the k with t_[k] ≥ t ≥ t_[k+1].
  int lo = 0, hi = static_cast<int>(t_.size()) - 1;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (t_[static_cast<size_t>(mid)] >= t) lo = mid; else hi = mid;
  }
  return lo;
}

std::array<Real, 3> RarefactionLeg::interpolate(Real t) const {
  if (t_.size() == 1) return y_.front();
  const size_t k = static_cast<size_t>(interval(t));
  const Real h = t_[k + 1] - t_[k];
  const Real th = (t - t_[k]) / h;
  const Real th2 = th * th, th3 = th2 * th;
  const Real h00 = 2 * th3 - 3 * th2 + 1, h10 = th3 - 2 * th2 + th, h01 = -2 * th3 + 3 * th2,
             h11 = th3 - th2;
  std::array<Real, 3> y;
  for (size_t i = 0; i < 3; ++i)
    y[i] = h00 * y_[k][i] + h10 * h * dy_[k][i] + h01 * y_[k + 1][i] + h11 * h * dy_[k + 1][i];
  return y;
}

PathPoint RarefactionLeg::at(Real t) const {
  t = std::clamp(t, tEnd(), tStart());
  const std::array<Real, 3> y = interpolate(t);
  return point(t, y.data());
}

Real RarefactionLeg::tAtSigma(Real sigma) const {
  if (sigma <= sigma_.front()) return tStart();
  if (sigma >= sigma_.back()) return tEnd();
  const size_t k = static_cast<size_t>(
      std::upper_bound(sigma_.begin(), sigma_.end(), sigma) - sigma_.begin()) - 1;
  if (sigma == sigma_[k]) return t_[k];
  auto F = [&](Real t) { return ux_->sigmaXX(at(t)) - sigma; };
  return gsl::brent(F, t_[k + 1], t_[k], "solid rarefaction: sigma_xx -> rho", 1e-15, 1e-15);
}

Real RarefactionLeg::tAtXi(Real xi, Real tLo, Real tHi) const {
  auto X = [&](Real t) {
    const PathPoint q = at(t);
    return q.u + soundSpeed(q);
  };
  if (xi >= X(tHi)) return tHi;
  if (xi <= X(tLo)) return tLo;
  // ξ decreases along the nodes; narrow the bracket to one node interval.
  const size_t k = static_cast<size_t>(
      std::upper_bound(xi_.begin(), xi_.end(), xi, std::greater<Real>()) - xi_.begin());
  Real a = tLo, b = tHi;
  if (k < t_.size()) a = std::max(a, t_[k]);
  if (k >= 1) b = std::min(b, t_[k - 1]);
  if (!(a < b)) return std::clamp(a, tLo, tHi);
  return gsl::brent([&](Real t) { return X(t) - xi; }, a, b, "solid rarefaction: xi -> rho", 1e-15, 1e-15);
}

}  // namespace cesf::reference::solid
