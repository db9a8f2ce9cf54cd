#include "coupling/riemann/InterfaceRiemann.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/Error.hpp"
#include "fluid/riemann/ColellaGlaz.hpp"

namespace cesf::coupling {

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

const char* kindName(SideKind k) {
  switch (k) {
    case SideKind::Fluid: return "fluid";
    case SideKind::Solid: return "solid";
    case SideKind::Vacuum: return "vacuum";
    case SideKind::Rigid: return "rigid wall";
  }
  return "?";
}

bool finite(const Vec3& v) { return std::isfinite(v.sum()); }

/// RunError naming both sides.
[[noreturn]] void fail(const std::string& what, const InterfaceSide& L, const InterfaceSide& R) {
  throw RunError("interface Riemann problem: " + what + " (left: " + describe(L) + "; right: " + describe(R) + ")");
}

/// Step 1. A side must be admissible for its kind.
void check(const InterfaceSide& s, const InterfaceSide& L, const InterfaceSide& R) {
  if (s.kind == SideKind::Fluid) {
    if (!(s.rho > 0) || !(s.ks > 0) || !(s.rhoe + s.pressure() > 0) || !finite(s.v) || !std::isfinite(s.rhoe))
      fail("a fluid side is not admissible (rho > 0, rho c^2 > 0, rho e + P > 0 needed)", L, R);
  } else if (s.kind == SideKind::Solid) {
    if (!(s.rho > 0) || !(s.lam.minCoeff() > 0) || !finite(s.v) || !finite(s.t) || !std::isfinite(s.X.sum()))
      fail("a solid side is not admissible (rho > 0 and acoustic speeds > 0 needed)", L, R);
  }
}

/// Z⁻¹ = X Λ⁻¹ Xᵀ / ρ, the solid's compliance to a traction change (eq. 142).
Mat3 compliance(const InterfaceSide& s) { return s.X * s.lam.cwiseInverse().asDiagonal() * s.X.transpose() / s.rho; }

fluid::FaceState faceState(const InterfaceSide& s) {
  fluid::FaceState f;
  f.rho = s.rho;
  f.un = s.v(0);
  f.ut1 = s.v(1);
  f.ut2 = s.v(2);
  f.rhoe = s.rhoe;
  f.p = s.pressure();
  f.ks = s.ks;
  return f;
}

/// A side's normal star velocity as a function of the normal traction −P* (no shear on
/// the interface), with its slope: the pieces of the one-equation solve.
struct NormalCurve {
  SideKind kind;
  Real sgn = 1;                ///< +1 left, −1 right
  fluid::cg::Side fl{};        ///< fluid
  Mat3 M = Mat3::Zero();       ///< solid: Z⁻¹
  Vec3 v = Vec3::Zero(), t = Vec3::Zero();
  Real wall = 0;               ///< rigid

  /// v*_n(P*) and dv*_n/dP*.
  void at(Real P, Real& vn, Real& dv) const {
    if (kind == SideKind::Fluid) {
      // Eq. (143): v*_n = v_n − s (P* − P)/W, slope −s (1 + C²/W²)/(2W) (−s/W on the
      // expansion bound, where W is constant).
      bool floored;
      const Real w2 = fluid::cg::waveW2(fl, P, floored);
      const Real iw = 1 / std::sqrt(w2);
      vn = fl.u - sgn * (P - fl.p) * iw;
      dv = -sgn * (floored ? iw : 0.5 * iw * (1 + fl.C2 / w2));
    } else if (kind == SideKind::Solid) {
      // Eq. (142) with t* = −P* e_n: v* = v + s Z⁻¹(t* − t), so v*_n = v_n − s (M_nn P* + (M t)_n).
      vn = v(0) - sgn * (M(0, 0) * P + M.row(0).dot(t));
      dv = -sgn * M(0, 0);
    } else {
      vn = wall;
      dv = 0;
    }
  }
  /// The acoustic impedance of the normal response (∞ for a wall: returned as 0 here
  /// and handled by the caller).
  Real impedance() const {
    if (kind == SideKind::Fluid) return fl.C;
    if (kind == SideKind::Solid) return 1 / M(0, 0);
    return 0;
  }
  Real pressure() const { return kind == SideKind::Fluid ? fl.p : (kind == SideKind::Solid ? -t(0) : 0); }
};

NormalCurve curve(const InterfaceSide& s, Real sgn) {
  NormalCurve c;
  c.kind = s.kind;
  c.sgn = sgn;
  if (s.kind == SideKind::Fluid) c.fl = fluid::cg::side(faceState(s));
  if (s.kind == SideKind::Solid) c.M = compliance(s);
  c.v = s.v;
  c.t = s.t;
  c.wall = s.v(0);
  return c;
}

/// The lowest P* a fluid side admits: above the tension offset −π of its fitted
/// stiffened gas when that is a real tension (π > 10⁻¹⁰ of the scale), else above 0, by
/// the floor 10⁻¹² of the scale (as fluid/riemann/ColellaGlaz.hpp).
Real fluidFloor(const fluid::cg::Side& c, Real scale) {
  const Real pi = c.ks / c.gam - c.p;
  return (pi > 1e-10 * scale ? -pi : 0) + 1e-12 * scale;
}

/// ρ* of a fluid side at P* on its two-shock curve (eq. 143): τ* = τ − (P* − P)/W².
Real fluidStarDensity(const InterfaceSide& s, Real P) {
  const fluid::cg::Side c = fluid::cg::side(faceState(s));
  bool floored;
  const Real w2 = fluid::cg::waveW2(c, P, floored);
  return w2 / (w2 * c.tau - (P - c.p));
}

struct NormalSolve {
  Real P = 0, vn = 0;
  int iterations = 0;
  bool separated = false;
};

/// Step 2. The root P* of g(P) = v*_L(P) − v*_R(P) (strictly decreasing) above `pmin` (a
/// fluid's floor: this solve always has a fluid side):
/// Newton from the acoustic estimate, kept inside a bracket (bisection when a step
/// leaves it). separated when g(pmin) < 0: even at the floor the left side moves slower
/// than the right, so they come apart.
NormalSolve solveNormal(const NormalCurve& l, const NormalCurve& r, Real pmin, Real scale, const InterfaceSide& L,
                        const InterfaceSide& R) {
  auto g = [&](Real P, Real& dg) {
    Real vl, dl, vr, dr;
    l.at(P, vl, dl);
    r.at(P, vr, dr);
    dg = dl - dr;
    return vl - vr;
  };
  NormalSolve out;
  Real dg;
  if (g(pmin, dg) < 0) {
    out.separated = true;
    out.P = pmin;
    return out;
  }
  // The acoustic estimate (linearized sides; a wall is infinitely stiff).
  const Real zl = l.impedance(), zr = r.impedance();
  Real vl0, vr0, tmp;
  l.at(l.pressure(), vl0, tmp);
  r.at(r.pressure(), vr0, tmp);
  Real P;
  if (l.kind == SideKind::Rigid)
    P = r.pressure() + zr * (vl0 - vr0);
  else if (r.kind == SideKind::Rigid)
    P = l.pressure() + zl * (vl0 - vr0);
  else
    P = (zr * l.pressure() + zl * r.pressure() + zl * zr * (vl0 - vr0)) / (zl + zr);
  Real lo = pmin, hi = std::numeric_limits<Real>::infinity();
  if (!(P > lo)) P = lo + 1e-3 * scale;
  for (int it = 1; it <= kInterfaceMaxIterations; ++it) {
    const Real gv = g(P, dg);
    if (gv > 0) lo = P; else hi = P;
    Real Pn = P - gv / dg;
    out.iterations = it;
    // Converged when the Newton step is below the tolerance (quadratic convergence: the
    // error of Pn is then far smaller still).
    if (std::fabs(Pn - P) <= kInterfaceTolerance * scale) {
      out.P = Pn;
      Real vl, vr, d;
      l.at(Pn, vl, d);
      r.at(Pn, vr, d);
      out.vn = 0.5 * (vl + vr);
      return out;
    }
    if (!(Pn > lo && Pn < hi)) {
      // Outside the bracket: bisect, or step up by the scale while no upper end is known.
      Pn = std::isfinite(hi) ? 0.5 * (lo + hi) : P + std::max(scale, std::fabs(P));
    }
    P = Pn;
  }
  fail(fmt::format("the iteration for P* did not converge in {} steps (last P* = {:.9g})", kInterfaceMaxIterations, P),
       L, R);
}

/// A fluid side against vacuum (eq. 128): P* = 0. A rarefaction on the isentrope of the
/// local stiffened gas (P + π = (γ̂ − 1)(ρ𝓔 + π)); a fluid in tension is compressed to 0
/// by a shock of the two-shock curve.
Vec3 fluidToVacuum(const InterfaceSide& s, Real sgn, Real& rhoStar) {
  const fluid::cg::Side c = fluid::cg::side(faceState(s));
  Vec3 v = s.v;
  rhoStar = c.rho;
  if (c.p > 0) {
    const Real pi = c.ks / c.gam - c.p;  // the fitted stiffened-gas constant
    const Real cs = std::sqrt(c.ks / c.rho);
    Real cStar = 0;  // π ≤ 0: the isentrope reaches zero density before P = 0
    rhoStar = 0;
    if (pi > 0) {
      rhoStar = c.rho * std::pow(pi / (c.p + pi), 1 / c.gam);
      cStar = std::sqrt(c.gam * pi / rhoStar);
    }
    v(0) += sgn * 2 * (cs - cStar) / (c.gam - 1);  // the Riemann invariant v_n ∓ 2c/(γ̂ − 1)
  } else if (c.p < 0) {
    bool floored;
    v(0) -= sgn * (0 - c.p) / std::sqrt(fluid::cg::waveW2(c, 0, floored));
    rhoStar = fluidStarDensity(s, 0);
  }
  return v;
}

/// The solid side's star velocity for a given traction t* (eq. 140–142).
Vec3 solidStar(const InterfaceSide& s, Real sgn, const Vec3& tStar) { return s.v + sgn * (compliance(s) * (tStar - s.t)); }

/// The amplitudes c = Λ⁻¹Xᵀa of a solid side with velocity change a (eq. 141).
Vec3 amplitudes(const InterfaceSide& s, const Vec3& a) { return (s.X.transpose() * a).cwiseQuotient(s.lam); }

/// The pressure scale of a problem: |P| of both sides, ρc² of fluids, ρλ₀² of solids.
Real pressureScale(const InterfaceSide& L, const InterfaceSide& R) {
  Real s = 0;
  for (const InterfaceSide* x : {&L, &R}) {
    if (x->kind == SideKind::Fluid) s += std::fabs(x->pressure()) + x->ks;
    if (x->kind == SideKind::Solid) s += x->t.cwiseAbs().sum() + x->rho * x->lam(0) * x->lam(0);
  }
  return s;
}

/// The star of one material side against vacuum (t* = 0); its starred density in
/// rhoStar (solids: filled in by solveInterface from the amplitudes).
Vec3 againstVacuum(const InterfaceSide& s, Real sgn, Real& rhoStar) {
  rhoStar = 0;
  return s.kind == SideKind::Fluid ? fluidToVacuum(s, sgn, rhoStar) : solidStar(s, sgn, Vec3::Zero());
}

}  // namespace

InterfaceSide fluidSide(const fluid::FaceState& s) {
  InterfaceSide x;
  x.kind = SideKind::Fluid;
  x.rho = s.rho;
  x.v = Vec3(s.un, s.ut1, s.ut2);
  x.t = Vec3(-s.p, 0, 0);
  x.rhoe = s.rhoe;
  x.ks = s.ks;
  return x;
}

InterfaceSide solidSide(const solid::AcousticSide& s) {
  InterfaceSide x;
  static_cast<solid::AcousticSide&>(x) = s;
  x.kind = SideKind::Solid;
  return x;
}

InterfaceSide vacuumSide() { return InterfaceSide{}; }

InterfaceSide rigidSide(Real w) {
  InterfaceSide x;
  x.kind = SideKind::Rigid;
  x.v = Vec3(w, 0, 0);
  return x;
}

Vec3 massWeightedVelocity(const InterfaceStar& s) {
  const Real m = s.rhoL + s.rhoR;
  return m > 0 ? Vec3((s.rhoL * s.vL + s.rhoR * s.vR) / m) : Vec3(0.5 * (s.vL + s.vR));
}

Vec3 interfaceVelocity(const InterfaceStar& s) {
  if (s.separated)
    throw LogicError("interfaceVelocity: the sides have separated; each front moves with its own side's velocity");
  // Eq. (153a): the normal component is single valued; the tangential ones are averaged
  // with the starred densities.
  const Vec3 avg = massWeightedVelocity(s);
  return Vec3(s.vn, avg(1), avg(2));
}

std::string describe(const InterfaceSide& s) {
  switch (s.kind) {
    case SideKind::Fluid:
      return fmt::format("fluid rho = {:.9g}, v = {}, P = {:.9g}, rho e = {:.9g}, rho c^2 = {:.9g}", s.rho,
                         materials::formatVec3(s.v), s.pressure(), s.rhoe, s.ks);
    case SideKind::Solid:
      return fmt::format("solid rho = {:.9g}, v = {}, sigma e_n = {}, acoustic speeds {}", s.rho,
                         materials::formatVec3(s.v), materials::formatVec3(s.t), materials::formatVec3(s.lam));
    case SideKind::Vacuum: return "vacuum";
    case SideKind::Rigid: return fmt::format("rigid wall moving at {:.9g}", s.v(0));
  }
  return kindName(s.kind);
}

InterfaceStar solveInterface(const InterfaceSide& L, const InterfaceSide& R, SolidContact contact) {
  // Step 1. Admissible sides, at least one material.
  check(L, L, R);
  check(R, L, R);
  const bool lMat = L.kind == SideKind::Fluid || L.kind == SideKind::Solid;
  const bool rMat = R.kind == SideKind::Fluid || R.kind == SideKind::Solid;
  if (!lMat && !rMat) fail(fmt::format("{} against {} has no material", kindName(L.kind), kindName(R.kind)), L, R);

  InterfaceStar st;
  // The solid sides' amplitudes (eq. 141) and starred densities (the ρ row of eq. 138).
  auto finish = [&]() {
    if (L.kind == SideKind::Solid) {
      st.cL = amplitudes(L, st.vL - L.v);
      st.rhoL = L.rho * (1 - (L.X * st.cL)(0));
    }
    if (R.kind == SideKind::Solid) {
      st.cR = amplitudes(R, R.v - st.vR);
      st.rhoR = R.rho * (1 - (R.X * st.cR)(0));
    }
    return st;
  };
  // Both sides separated from each other: each faces vacuum (eqs. 127–128).
  auto separate = [&]() {
    st.separated = true;
    st.t.setZero();
    st.vL = lMat ? againstVacuum(L, +1, st.rhoL) : Vec3::Zero();
    st.vR = rMat ? againstVacuum(R, -1, st.rhoR) : Vec3::Zero();
    st.vn = kNaN;
    return finish();
  };

  // Step 2a. A material against vacuum (eqs. 127, 128): t* = 0.
  if (L.kind == SideKind::Vacuum || R.kind == SideKind::Vacuum) {
    const bool left = lMat;
    const Vec3 v = left ? againstVacuum(L, +1, st.rhoL) : againstVacuum(R, -1, st.rhoR);
    st.vL = st.vR = v;
    st.vn = v(0);
    return finish();
  }

  const Real scale = pressureScale(L, R);
  const bool solids = L.kind == SideKind::Solid && R.kind == SideKind::Solid;

  // Step 2b. Two solids that stick (eq. 132): the linearized stick solution.
  if (solids && contact == SolidContact::Stick) {
    const solid::StickStar s = solid::stickStar(L, R);
    st.vL = st.vR = s.v;
    st.vn = s.v(0);
    st.t = s.t;
    return finish();
  }

  // Step 2c. A solid without shear on the contact (slip solids, eq. 131; a solid on a
  // rigid wall): one linear equation for σ*, t* = σ* e_n; σ* > 0 (tension) separates.
  const bool solidWall = (L.kind == SideKind::Solid && R.kind == SideKind::Rigid) ||
                         (R.kind == SideKind::Solid && L.kind == SideKind::Rigid);
  if (solids || solidWall) {
    Real num = 0, den = 0;  // σ* = num/den
    if (solids) {
      // v_L0 + M_L00 σ − (M_L t_L)_0 = v_R0 − M_R00 σ + (M_R t_R)_0.
      const Mat3 ML = compliance(L), MR = compliance(R);
      num = R.v(0) - L.v(0) + ML.row(0).dot(L.t) + MR.row(0).dot(R.t);
      den = ML(0, 0) + MR(0, 0);
    } else {
      const bool left = L.kind == SideKind::Solid;
      const InterfaceSide& s = left ? L : R;
      const Real w = left ? R.v(0) : L.v(0);
      const Mat3 M = compliance(s);
      // v_0 + s_g (M_00 σ − (M t)_0) = w.
      const Real sg = left ? 1 : -1;
      num = (w - s.v(0)) / sg + M.row(0).dot(s.t);
      den = M(0, 0);
    }
    const Real sigma = num / den;
    if (sigma > 0) return separate();
    st.t = Vec3(sigma, 0, 0);
    st.vL = L.kind == SideKind::Solid ? solidStar(L, +1, st.t) : L.v;
    st.vR = R.kind == SideKind::Solid ? solidStar(R, -1, st.t) : R.v;
    if (L.kind == SideKind::Rigid) st.vL = Vec3(L.v(0), st.vR(1), st.vR(2));
    if (R.kind == SideKind::Rigid) st.vR = Vec3(R.v(0), st.vL(1), st.vL(2));
    st.vn = L.kind == SideKind::Solid ? st.vL(0) : st.vR(0);
    return finish();
  }

  // Step 2d. A fluid on at least one side (solid–fluid 129, fluid–fluid 130, fluid on a
  // wall): one monotone equation for P*, t* = −P* e_n.
  const NormalCurve cl = curve(L, +1), cr = curve(R, -1);
  Real pmin = -std::numeric_limits<Real>::infinity();
  if (L.kind == SideKind::Fluid) pmin = std::max(pmin, fluidFloor(cl.fl, scale));
  if (R.kind == SideKind::Fluid) pmin = std::max(pmin, fluidFloor(cr.fl, scale));
  const NormalSolve ns = solveNormal(cl, cr, pmin, scale, L, R);
  st.iterations = ns.iterations;
  if (ns.separated) return separate();
  st.t = Vec3(-ns.P, 0, 0);
  st.vn = ns.vn;
  auto sideStar = [&](const InterfaceSide& s, Real sgn, const InterfaceSide& other) -> Vec3 {
    if (s.kind == SideKind::Solid) return solidStar(s, sgn, st.t);
    if (s.kind == SideKind::Fluid) return Vec3(ns.vn, s.v(1), s.v(2));  // tangential velocity carried by the contact
    return Vec3(s.v(0), other.v(1), other.v(2));                       // a wall: the normal velocity is its own
  };
  st.vL = sideStar(L, +1, R);
  st.vR = sideStar(R, -1, L);
  if (L.kind == SideKind::Fluid) st.rhoL = fluidStarDensity(L, ns.P);
  if (R.kind == SideKind::Fluid) st.rhoR = fluidStarDensity(R, ns.P);
  if (L.kind == SideKind::Solid) st.vn = st.vL(0);
  if (R.kind == SideKind::Solid) st.vn = st.vR(0);
  return finish();
}

}  // namespace cesf::coupling
