/// \file SolidUniaxial.cpp
/// \brief The solid of §5.2.2 in uniaxial strain: validation of the undisturbed state,
/// the yield surface (eq. 118) in the variables (ln ρ, Δπ, κ), and the sound speeds of
/// the elastic (eq. 139) and plastic (eqs. 119–120) paths.

#include "SolidUniaxial.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/Error.hpp"

namespace cesf::reference::solid {
namespace {

constexpr Real kDiagTol = 1e-12;  // off-diagonal / transverse asymmetry accepted as round-off

Real offDiagonal(const Mat3& a) {
  Real m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) m = std::max(m, std::fabs(a(i, j)));
  return m;
}

}  // namespace

Real newtonRoot(const std::function<Real(Real, Real*)>& f, Real lo, Real hi, Real x0,
                const std::string& what) {
  Real d;
  Real flo = f(lo, &d), fhi = f(hi, &d);
  if (flo == 0) return lo;
  if (fhi == 0) return hi;
  if (!(std::isfinite(flo) && std::isfinite(fhi)) || (flo > 0) == (fhi > 0))
    throw RunError(fmt::format("{}: root not bracketed in [{:.17g}, {:.17g}] (f = {:.6g}, {:.6g})",
                               what, lo, hi, flo, fhi));
  const bool increasing = fhi > flo;
  Real x = (x0 >= std::min(lo, hi) && x0 <= std::max(lo, hi)) ? x0 : 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    Real df = 0;
    const Real fx = f(x, &df);
    if (fx == 0) return x;
    // Step 1. Shrink the bracket with the sign of f(x).
    if ((fx > 0) == increasing) hi = x; else lo = x;
    // Step 2. Newton step, or bisection when it leaves the bracket.
    Real next = x - fx / df;
    if (!(std::isfinite(next) && next > std::min(lo, hi) && next < std::max(lo, hi)))
      next = 0.5 * (lo + hi);
    const Real dx = std::fabs(next - x);
    x = next;
    if (dx <= 4e-16 * std::fabs(x) || std::fabs(hi - lo) <= 4e-16 * std::fabs(x)) return x;
  }
  throw RunError(fmt::format("{}: Newton iteration did not converge near {:.17g}", what, x));
}

Uniaxial::Uniaxial(const materials::SolidParams& p, const PointState& ahead)
    : model_(p), ahead_(ahead) {
  // Step 1. The state must be a solid state, diagonal and transversely isotropic about x.
  if (ahead.isVacuum())
    throw InputError("solid wave curve: the undisturbed state is vacuum (material = -1)");
  if (!(ahead.g.allFinite() && ahead.Fp.allFinite() && ahead.v.allFinite() &&
        std::isfinite(ahead.rho) && std::isfinite(ahead.e) && std::isfinite(ahead.kappa)))
    throw InputError("solid wave curve: the undisturbed state has a non-finite component: " +
                     describe(ahead));
  const Mat3 &g = ahead.g, &Fp = ahead.Fp;
  const Real gScale = g.diagonal().cwiseAbs().maxCoeff(), pScale = Fp.diagonal().cwiseAbs().maxCoeff();
  if (offDiagonal(g) > kDiagTol * gScale || offDiagonal(Fp) > kDiagTol * pScale)
    throw InputError(fmt::format(
        "solid wave curve: g and Fp must be diagonal in the wave frame (uniaxial strain along x); "
        "got g = {}, Fp = {}", materials::formatMat3(g), materials::formatMat3(Fp)));
  if (std::fabs(g(1, 1) - g(2, 2)) > kDiagTol * gScale ||
      std::fabs(Fp(1, 1) - Fp(2, 2)) > kDiagTol * pScale)
    throw InputError(fmt::format(
        "solid wave curve: the state must be transversely isotropic about x (g22 = g33, "
        "Fp22 = Fp33); got g22 = {:.17g}, g33 = {:.17g}, Fp22 = {:.17g}, Fp33 = {:.17g}",
        g(1, 1), g(2, 2), Fp(1, 1), Fp(2, 2)));
  if (!(g(0, 0) > 0 && g(1, 1) > 0 && g(2, 2) > 0 && Fp(0, 0) > 0 && Fp(1, 1) > 0 && Fp(2, 2) > 0))
    throw InputError(fmt::format("solid wave curve: g and Fp need positive diagonals; got g = {}, Fp = {}",
                                 materials::formatMat3(g), materials::formatMat3(Fp)));
  const Real detFp = Fp(0, 0) * Fp(1, 1) * Fp(2, 2);
  if (std::fabs(detFp - 1.0) > kDiagTol)
    throw InputError(fmt::format("solid wave curve: det Fp = {:.17g} must be 1 (isochoric plastic flow)", detFp));
  const Real rhoTilde = p.rho0 * g(0, 0) * g(1, 1) * g(2, 2);  // eq. (96a)
  if (!(std::fabs(ahead.rho - rhoTilde) <= kDiagTol * rhoTilde))
    throw InputError(fmt::format("solid wave curve: rho = {:.17g} differs from rho0 det g = {:.17g} (eq. 96)",
                                 ahead.rho, rhoTilde));
  if (!(ahead.kappa >= 0))
    throw InputError(fmt::format("solid wave curve: kappa = {:.17g} must be >= 0", ahead.kappa));
  g2_ = g(1, 1);
  g3_ = g(2, 2);
  lnRho0g2g3_ = std::log(p.rho0 * g2_ * g3_);

  // Step 2. Complete σ and T; the state must lie inside (or on) the yield surface.
  ahead_.g = g.diagonal().asDiagonal();
  ahead_.Fp = Fp.diagonal().asDiagonal();
  materials::SolidState s = toSolidState(ahead);
  s.g = ahead_.g;
  s.Fp = ahead_.Fp;
  try {
    ahead_.sigma = model_.stress(s);
    ahead_.T = model_.temperature(s);
    (void)model_.entropy(s);  // RunError when T <= 0
  } catch (const RunError& e) {
    throw InputError(std::string("solid wave curve: the undisturbed state is outside the model: ") + e.what());
  }
  const Real f = model_.yieldFunction(s);
  const Real Y = model_.flowStress(ahead.kappa);
  if (f > 1e-10 * Y)
    throw InputError(fmt::format("solid wave curve: the undisturbed state lies outside the yield surface "
                                 "(f = {:.6g} GPa > 0, eq. 118)", f));
}

PathPoint Uniaxial::aheadPoint() const {
  PathPoint q;
  q.lnRho = std::log(model_.params().rho0 * ahead_.g(0, 0) * g2_ * g3_);
  q.p = ahead_.Fp.diagonal();
  q.kappa = ahead_.kappa;
  q.e = ahead_.e;
  q.u = ahead_.u();
  return q;
}

materials::SolidState Uniaxial::solidState(const PathPoint& q) const {
  materials::SolidState s;
  s.rho = std::exp(q.lnRho);
  s.v = ahead_.v;
  s.v(0) = q.u;
  s.e = q.e;
  s.g = Vec3(std::exp(q.lnRho - lnRho0g2g3_), g2_, g3_).asDiagonal();
  s.Fp = q.p.asDiagonal();
  s.kappa = q.kappa;
  return s;
}

PointState Uniaxial::complete(const PathPoint& q) const {
  const materials::SolidState s = solidState(q);
  PointState out = ahead_;
  out.rho = s.rho;
  out.v = s.v;
  out.e = s.e;
  out.g = s.g;
  out.Fp = s.Fp;
  out.kappa = s.kappa;
  out.sigma = model_.stress(s);
  out.T = model_.temperature(s);
  return out;
}

Real Uniaxial::sigmaXX(const PathPoint& q) const { return model_.stress(solidState(q))(0, 0); }

// λ₁ = 1/(g₁₁ p₁), λ₂ = 1/sqrt(g₂₂g₃₃p₂p₃) (eq. 100); the geometric mean is exact for
// g₂₂ = g₃₃ and first-order exact for round-off asymmetry.
Real Uniaxial::eta(Real lnRho, const Vec3& p) const {
  const Real lnG1 = lnRho - lnRho0g2g3_;
  return 0.5 * std::log(g2_ * g3_ * p(1) * p(2)) - lnG1 - std::log(p(0));
}

// h(η) = (3/4) dW/dη, W = βĪ₁ + (1−β)Ī₂ − 3 (eq. 113) with b̄ = diag(e^{4η/3}, e^{−2η/3}, e^{−2η/3});
// written with expm1 so that the differences are of numbers of opposite sign.
Real Uniaxial::h(Real eta) const {
  const Real b = model_.params().beta;
  return b * (std::expm1(4.0 * eta / 3.0) - std::expm1(-2.0 * eta / 3.0)) +
         (1.0 - b) * (std::expm1(2.0 * eta / 3.0) - std::expm1(-4.0 * eta / 3.0));
}

Real Uniaxial::hPrime(Real eta) const {
  const Real b = model_.params().beta;
  return b * (4.0 * std::exp(4.0 * eta / 3.0) + 2.0 * std::exp(-2.0 * eta / 3.0)) / 3.0 +
         (1.0 - b) * (2.0 * std::exp(2.0 * eta / 3.0) + 4.0 * std::exp(-4.0 * eta / 3.0)) / 3.0;
}

Real Uniaxial::shearDifference(Real lnRho, const Vec3& p) const {
  return model_.shearModulus(std::exp(lnRho)) * h(eta(lnRho, p));  // eqs. (101), (113)–(114)
}

Real Uniaxial::flowStressSlope(Real kappa) const {
  const auto& P = model_.params();
  return P.theta0 * P.theta1 * std::exp(-P.theta1 * kappa);  // d/dκ of eq. (118) with eq. (117)
}

// f = 0 (eq. 118): G(ρ) h(η) = s Y(κ).
Real Uniaxial::yieldEta(Real lnRho, Real kappa, int s) const {
  const Real G = model_.shearModulus(std::exp(lnRho));
  if (!(G > 0))
    throw RunError(fmt::format("solid wave curve: shear modulus G = {:.6g} <= 0 at rho = {:.10g}", G,
                               std::exp(lnRho)));
  const Real target = s * flowStress(kappa) / G;
  auto fn = [&](Real x, Real* d) {
    *d = hPrime(x);
    return h(x) - target;
  };
  // h is increasing with h(0) = 0 and h'(0) = 2: the root has the sign of s, near target/2.
  Real far = 2.0 * target;
  for (int k = 0; k < 60 && s * (h(far) - target) < 0; ++k) far *= 2.0;
  const Real lo = std::min(0.0, far), hi = std::max(0.0, far);
  return newtonRoot(fn, lo, hi, 0.5 * target, "solid wave curve: yield surface (eq. 118)");
}

Vec3 Uniaxial::plasticStrain(const Vec3& pBase, Real dPi) {
  const Real t = std::exp(-0.5 * dPi);
  return Vec3(pBase(0) * std::exp(dPi), pBase(1) * t, pBase(2) * t);  // eq. (119a), det unchanged
}

// eq. (139): ρ c² = 𝒜_xx,xx = ∂σ_xx/∂ln λ₁ at fixed S, Fᵖ, κ (eq. 135).
Real Uniaxial::elasticC2(const PathPoint& q) const {
  const materials::SolidState s = solidState(q);
  return model_.acousticTensor(s, Vec3::UnitX())(0, 0) / s.rho;
}

// Along the yield surface (eqs. 118–120), per unit ln ρ:
//   consistency: d(G h) = s Y' dκ, dκ = (ρ₀/ρ) s dΔπ (eq. 119b), dη = −d ln ρ − (3/2) dΔπ
//     ⇒ dΔπ/d ln ρ = (ρG_ρ h − G h') / ((3/2) G h' + (ρ₀/ρ) Y');
//   stress: dσ_xx = −𝒜 d ln ρ + (∂σ_xx/∂Δπ)|_{ρ,S} dΔπ + (∂σ_xx/∂S) dS with
//     ∂σ_xx/∂Δπ = −[(G − ρG_ρ) h + G h'] (eq. 101 in η), ∂σ/∂S = −ργT (eq. 111) and the
//     dissipation ρT dS = sqrt(2/3) σ_Y dζ = σ_Y s dΔπ (eqs. 117–119);
//   c² = −(1/ρ) dσ_xx/d ln ρ.
PlasticSlope Uniaxial::plasticSlope(const PathPoint& q, int s) const {
  const materials::SolidState st = solidState(q);
  const Real rho = st.rho;
  const Real G = model_.shearModulus(rho);
  const Real Grho = rho * model_.shearModulusSlope(rho);
  const Real et = eta(q.lnRho, q.p);
  const Real hv = h(et), hp = hPrime(et);
  const Real J = model_.params().rho0 / rho;
  PlasticSlope out;
  out.dPi = (Grho * hv - G * hp) / (1.5 * G * hp + J * flowStressSlope(q.kappa));
  const Real A = model_.acousticTensor(st, Vec3::UnitX())(0, 0);
  const Real dSigdPi = -((G - Grho) * hv + G * hp);
  const Real thermal = -model_.gruneisen(rho) * model_.params().sigmaY * s;  // (∂σ/∂S) dS/dΔπ
  out.c2 = (A - (dSigdPi + thermal) * out.dPi) / rho;
  return out;
}

}  // namespace cesf::reference::solid
