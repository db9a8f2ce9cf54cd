/// \file SolidCurve.cpp
/// \brief The right-facing wave curve of the solid in uniaxial strain: which waves a
/// given σ* needs (shocks in compression, rarefactions in tension, elastic then plastic),
/// u*(σ*), and the fan (waves and segments in ξ). The paths themselves are in
/// SolidShock.cpp and SolidRarefaction.cpp.

#include "SolidCurve.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "Gsl.hpp"
#include "SolidPaths.hpp"
#include "core/Error.hpp"

namespace cesf::reference {

using solid::PathPoint;
using solid::RarefactionLeg;

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();
constexpr Real kOnSurface = 1e-10;  // f ≥ −1e-10 Y: the state is on the yield surface

}  // namespace

// ----------------------------------------------------------------------------------
// Complete states

PointState solidState(const materials::SolidParams& p, const Vec3& v, const Mat3& g, const Mat3& Fp,
                      Real kappa, Real e, int material) {
  const materials::ElasticPlasticSolid model(p);
  if (!(v.allFinite() && g.allFinite() && Fp.allFinite() && std::isfinite(kappa) && std::isfinite(e)))
    throw InputError(fmt::format("solid state: non-finite input (v = {}, g = {}, Fp = {}, kappa = {}, e = {})",
                                 materials::formatVec3(v), materials::formatMat3(g),
                                 materials::formatMat3(Fp), kappa, e));
  const Real detG = g.determinant(), detFp = Fp.determinant();
  if (!(detG > 0)) throw InputError(fmt::format("solid state: det g = {:.17g} must be > 0", detG));
  if (!(std::fabs(detFp - 1.0) <= 1e-12))
    throw InputError(fmt::format("solid state: det Fp = {:.17g} must be 1 (isochoric plastic flow)", detFp));
  if (!(kappa >= 0)) throw InputError(fmt::format("solid state: kappa = {:.17g} must be >= 0", kappa));
  materials::SolidState s;
  s.rho = p.rho0 * detG;  // eq. (96)
  s.v = v;
  s.e = e;
  s.g = g;
  s.Fp = Fp;
  s.kappa = kappa;
  PointState out;
  out.material = material;
  out.rho = s.rho;
  out.v = v;
  out.e = e;
  out.g = g;
  out.Fp = Fp;
  out.kappa = kappa;
  try {
    (void)model.entropy(s);  // RunError below the cold curve (T ≤ 0)
    out.sigma = model.stress(s);
    out.T = model.temperature(s);
  } catch (const RunError& err) {
    throw InputError(fmt::format("solid state: e = {:.17g} kJ/g is outside the model: {}", e, err.what()));
  }
  return out;
}

PointState solidStateZeroThermal(const materials::SolidParams& p, const Vec3& v, const Mat3& g,
                                 const Mat3& Fp, Real kappa, int material) {
  if (!(g.allFinite() && Fp.allFinite() && g.determinant() > 0 && Fp.determinant() > 0 && kappa >= 0))
    throw InputError(fmt::format("solid state: need finite g, Fp with positive determinants and kappa >= 0 "
                                 "(g = {}, Fp = {}, kappa = {})", materials::formatMat3(g),
                                 materials::formatMat3(Fp), kappa));
  const materials::ElasticPlasticSolid model(p);
  return solidState(p, v, g, Fp, kappa, model.energyWithZeroThermal(g, Fp, kappa), material);  // eq. (121)
}

// ----------------------------------------------------------------------------------
// The two branches, built on first use

/// Compression: the elastic precursor end P and the overdrive threshold.
struct SolidCurve::Compression {
  bool onSurface = false;  ///< ahead already on the compressive yield branch: no precursor
  Real tP = 0;             ///< ln ρ at P
  PathPoint P;             ///< the HEL state
  Real sigP = 0, s1 = 0;   ///< σ_xx at P and the precursor speed
  Real tOD = 0, sigOD = 0; ///< threshold of the overdriven single plastic shock
};

/// Tension: the elastic and plastic rarefaction legs.
struct SolidCurve::Tension {
  std::shared_ptr<const RarefactionLeg> elastic;  ///< null when the ahead is on the tensile surface
  std::shared_ptr<const RarefactionLeg> plastic;  ///< null when the elastic leg ends first
  Real sigR = 0;    ///< σ_xx at the tensile yield point
  Real sigMax = 0;  ///< the largest σ_xx of the branch
};

/// The waves for one σ*, outermost (fastest) first.
struct SolidCurve::Structure {
  struct Piece {
    WaveKind kind = WaveKind::ElasticShock;
    PathPoint ahead, behind;
    bool aheadUndisturbed = false;
    Real speed = 0;                              ///< shocks
    std::shared_ptr<const RarefactionLeg> leg;   ///< fans
  };
  std::vector<Piece> waves;
  PathPoint star;
};

SolidCurve::SolidCurve(const materials::SolidParams& p, const PointState& ahead)
    : ux_(std::make_shared<solid::Uniaxial>(p, ahead)) {}

SolidCurve::~SolidCurve() = default;

const PointState& SolidCurve::ahead() const { return ux_->ahead(); }

const SolidCurve::Compression& SolidCurve::compression() const {
  if (comp_) return *comp_;
  auto c = std::make_shared<Compression>();
  const solid::Uniaxial& ux = *ux_;
  const PathPoint a = ux.aheadPoint();
  const Real sigA = ux.ahead().sigmaN();
  const materials::SolidState sa = ux.solidState(a);
  const Real fA = ux.model().yieldFunction(sa), Y = ux.flowStress(a.kappa);
  c->onSurface = fA >= -kOnSurface * Y && ux.shearDifference(a.lnRho, a.p) < 0;
  if (c->onSurface) {
    c->tP = c->tOD = a.lnRho;
    c->P = a;
    c->sigP = c->sigOD = sigA;
  } else {
    // Step 1. The elastic precursor to the compressive yield point (eq. 118).
    c->tP = solid::elasticYieldDensity(ux, a, -1);
    const solid::ShockEnd pre = solid::elasticShock(ux, a, sigA, c->tP);
    c->P = pre.behind;
    c->sigP = pre.sigma;
    c->s1 = pre.speed;
    // Step 2. The plastic shock from P whose speed equals the precursor's.
    auto dSpeed = [&](Real t) { return solid::plasticShock(ux, c->P, c->sigP, t, -1).speed - c->s1; };
    const Real lo = c->tP + 1e-9;
    if (dSpeed(lo) >= 0) {
      c->tOD = c->tP;
      c->sigOD = c->sigP;
    } else {
      const Real hi = gsl::bracket(dSpeed, lo, lo + 0.01, "solid overdrive threshold (bracket)");
      c->tOD = gsl::brent(dSpeed, lo, hi, "solid overdrive threshold");
      c->sigOD = solid::plasticShock(ux, c->P, c->sigP, c->tOD, -1).sigma;
    }
  }
  comp_ = c;
  return *comp_;
}

const SolidCurve::Tension& SolidCurve::tension() const {
  if (tens_) return *tens_;
  auto r = std::make_shared<Tension>();
  const solid::Uniaxial& ux = *ux_;
  const PathPoint a = ux.aheadPoint();
  const materials::SolidState sa = ux.solidState(a);
  const Real fA = ux.model().yieldFunction(sa), Y = ux.flowStress(a.kappa);
  const bool onSurface = fA >= -kOnSurface * Y && ux.shearDifference(a.lnRho, a.p) > 0;
  PathPoint start = a;
  if (!onSurface) {
    // Step 1. Elastic rarefaction to the tensile yield point (reverse yield from a
    // compressive yielded state crosses the whole elastic range).
    const Real tR = solid::elasticYieldDensity(ux, a, +1);
    r->elastic = RarefactionLeg::elastic(ux_, a, tR);
    r->sigR = r->sigMax = r->elastic->sigmaEnd();
    if (r->elastic->endsAtSpinodal() || r->elastic->tEnd() != tR) {
      tens_ = r;
      return *tens_;
    }
    start = r->elastic->at(tR);
  } else {
    r->sigR = ux.ahead().sigmaN();
  }
  // Step 2. Plastic rarefaction on the tensile yield branch to the loss of hyperbolicity.
  r->plastic = RarefactionLeg::plastic(ux_, start, +1);
  r->sigMax = r->plastic->sigmaEnd();
  tens_ = r;
  return *tens_;
}

Real SolidCurve::compressiveYieldStress() const { return compression().sigP; }
Real SolidCurve::tensileYieldStress() const { return tension().sigR; }
Real SolidCurve::overdriveStress() const { return compression().sigOD; }
Real SolidCurve::maxNormalStress() const { return tension().sigMax; }

// ----------------------------------------------------------------------------------
// The waves for one σ*

SolidCurve::Structure SolidCurve::structure(Real sigmaStar) const {
  if (!std::isfinite(sigmaStar))
    throw InputError(fmt::format("solid wave curve: sigma* = {} is not finite", sigmaStar));
  const solid::Uniaxial& ux = *ux_;
  const PathPoint a = ux.aheadPoint();
  const Real sigA = ux.ahead().sigmaN();
  Structure S;
  S.star = a;
  if (sigmaStar == sigA) return S;
  using Piece = Structure::Piece;

  if (sigmaStar < sigA) {
    // Step 1. Compression: shocks. σ(t) on each Hugoniot decreases with t = ln ρ.
    const Compression& C = compression();
    auto rootOn = [&](auto&& sigmaOf, Real lo, Real sigLo, Real hi, bool expand) {
      auto F = [&](Real t) { return t == lo ? sigLo - sigmaStar : sigmaOf(t) - sigmaStar; };
      if (expand) hi = gsl::bracket(F, lo, hi, "solid shock (bracket)");
      return gsl::brent(F, lo, hi, "solid shock: sigma_xx -> rho");
    };
    if (!C.onSurface && sigmaStar >= C.sigP) {
      auto sig = [&](Real t) { return solid::elasticShock(ux, a, sigA, t).sigma; };
      const Real t = sigmaStar == C.sigP ? C.tP : rootOn(sig, a.lnRho, sigA, C.tP, false);
      const solid::ShockEnd e = solid::elasticShock(ux, a, sigA, t);
      S.waves.push_back(Piece{WaveKind::ElasticShock, a, e.behind, true, e.speed, nullptr});
      S.star = e.behind;
      return S;
    }
    if (!C.onSurface && sigmaStar >= C.sigOD && C.tOD > C.tP) {
      S.waves.push_back(Piece{WaveKind::ElasticShock, a, C.P, true, C.s1, nullptr});
      auto sig = [&](Real t) { return solid::plasticShock(ux, C.P, C.sigP, t, -1).sigma; };
      const Real t = rootOn(sig, C.tP, C.sigP, C.tOD, false);
      const solid::ShockEnd p = solid::plasticShock(ux, C.P, C.sigP, t, -1);
      S.waves.push_back(Piece{WaveKind::PlasticShock, C.P, p.behind, false, p.speed, nullptr});
      S.star = p.behind;
      return S;
    }
    // Overdriven (or from a state already on the compressive yield surface).
    auto sig = [&](Real t) { return solid::plasticShock(ux, a, sigA, t, -1).sigma; };
    const Real lo = C.onSurface ? a.lnRho : C.tOD;
    const Real sigLo = C.onSurface ? sigA : (C.tOD > C.tP ? sig(C.tOD) : C.sigP);
    const Real t = rootOn(sig, lo, sigLo, lo + 0.01, true);
    const solid::ShockEnd p = solid::plasticShock(ux, a, sigA, t, -1);
    S.waves.push_back(Piece{WaveKind::PlasticShock, a, p.behind, true, p.speed, nullptr});
    S.star = p.behind;
    return S;
  }

  // Step 2. Tension: rarefactions, elastic then plastic.
  const Tension& T = tension();
  if (sigmaStar > T.sigMax)
    throw InputError(fmt::format("solid wave curve: sigma* = {:.10g} GPa exceeds the largest tension "
                                 "{:.10g} GPa the model represents from this state (loss of hyperbolicity)",
                                 sigmaStar, T.sigMax));
  if (T.elastic) {
    const bool inside = !T.plastic || sigmaStar <= T.elastic->sigmaEnd();
    const Real t = inside ? T.elastic->tAtSigma(sigmaStar) : T.elastic->tEnd();
    const PathPoint b = T.elastic->at(t);
    S.waves.push_back(Piece{WaveKind::ElasticRarefaction, a, b, true, 0, T.elastic});
    S.star = b;
    if (inside) return S;
  }
  const PathPoint start = S.star;
  const PathPoint b = T.plastic->at(T.plastic->tAtSigma(sigmaStar));
  S.waves.push_back(Piece{WaveKind::PlasticRarefaction, start, b, !T.elastic, 0, T.plastic});
  S.star = b;
  return S;
}

Real SolidCurve::velocity(Real sigmaStar) const { return structure(sigmaStar).star.u; }

SideFan SolidCurve::fan(Real sigmaStar) const {
  const Structure S = structure(sigmaStar);
  const PointState& A = ux_->ahead();
  SideFan out;
  out.star = S.waves.empty() ? A : ux_->complete(S.star);
  // Step 1. Waves from the contact outward (S lists them outermost first).
  std::vector<Wave> waves;
  std::vector<Segment> fans;
  PointState behind = out.star;
  for (auto it = S.waves.rbegin(); it != S.waves.rend(); ++it) {
    Wave w;
    w.kind = it->kind;
    w.family = +1;
    w.ahead = it->aheadUndisturbed ? A : ux_->complete(it->ahead);
    w.behind = behind;
    Segment fanSeg;
    if (it->leg) {
      const auto leg = it->leg;
      w.head = it->ahead.u + leg->soundSpeed(it->ahead);
      w.tail = it->behind.u + leg->soundSpeed(it->behind);
      fanSeg.xiLo = w.tail;
      fanSeg.xiHi = w.head;
      fanSeg.constant = false;
      const Real tLo = it->behind.lnRho, tHi = it->ahead.lnRho;
      fanSeg.fan = [leg, tLo, tHi](Real xi) { return leg->state(leg->tAtXi(xi, tLo, tHi)); };
    } else {
      w.head = w.tail = it->speed;
    }
    waves.push_back(w);
    fans.push_back(fanSeg);
    behind = w.ahead;
  }
  // Step 2. Segments in increasing ξ: star, [fan], constant, ..., undisturbed to +∞.
  Real xi = out.star.u();
  PointState state = out.star;
  for (size_t k = 0; k < waves.size(); ++k) {
    out.segments.push_back(constantSegment(xi, waves[k].tail, state));
    if (!fans[k].constant) out.segments.push_back(fans[k]);
    xi = waves[k].head;
    state = waves[k].ahead;
  }
  out.segments.push_back(constantSegment(xi, kInf, A));
  out.waves = std::move(waves);
  return out;
}

}  // namespace cesf::reference
