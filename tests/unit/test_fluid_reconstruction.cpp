// Unit tests of the fluid reconstruction kernels (§4.2.2–4.2.3): PPM face values and
// parabolas, monotonicity, the swept-mass property of the tracing, second-order
// convergence on a linear wave, the flattening coefficient, direction invariance.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>

#include "core/Error.hpp"
#include "fluid/Reconstruction.hpp"
#include "fluid/ReconstructionKernels.hpp"

using namespace cesf;
using namespace cesf::fluid;

namespace {

constexpr Real kEps = std::numeric_limits<Real>::epsilon();
constexpr Real kGamma = 1.4;
constexpr Real kPi = 3.14159265358979323846;

template <typename... A>
void report(const char* fmt, A... a) {
  if (std::getenv("CESF_TEST_VERBOSE")) std::printf(fmt, a...);
}

/// A cell state (ρ, v_x, v_y, v_z, P, Q) of the ideal gas γ = 1.4; ρ𝓔, c, K_S follow.
struct State {
  Real rho = 1, u = 0, v = 0, w = 0, p = 1, Q = 0;
};

/// q, aux, χ and the traced states on `cells` (q and aux with 3 ghosts).
template <int D>
struct Data {
  Box<D> cells;
  FArray<D> q, aux, chi, qm, qp;
  explicit Data(const Box<D>& c)
      : cells(c), q(grow(c, 3), kNumPrim), aux(grow(c, 3), kNumAux), chi(c, 1, 1.0), qm(c, kNumPrim), qp(c, kNumPrim) {}
  /// Sets cell p to state s, with the velocity components permuted so that s.u is
  /// along direction `normal` and s.v, s.w are the next two in cyclic order.
  void set(const IntVect<D>& p, const State& s, int normal = 0) {
    Real vel[3];
    vel[normal] = s.u;
    vel[(normal + 1) % 3] = s.v;
    vel[(normal + 2) % 3] = s.w;
    const Real e[kNumPrim] = {s.rho, vel[0], vel[1], vel[2], s.p / (kGamma - 1), s.p, s.Q};
    for (int n = 0; n < kNumPrim; ++n) q(p, n) = e[n];
    aux(p, ACS) = std::sqrt(kGamma * s.p / s.rho);
    aux(p, AKS) = kGamma * s.p;
  }
  void flatten(const FlatteningParams& f = {}) { flattening<D>(cells, q.view(), aux.view(), chi.view(), f); }
  void trace(int d, Real dt, Real dx, Reconstruction k, bool useChi = true) {
    traceDirection<D>(d, cells, dt, dx, k, q.constView(), aux.constView(), useChi ? chi.constView() : ConstView{},
                      qm.view(), qp.view());
  }
};

/// A 1D problem on cells [0, n) with cell states s(i) on [−3, n+3).
Data<1> line(int n, const std::function<State(int)>& s) {
  Data<1> a(Box<1>(IntVect<1>{0}, IntVect<1>{n - 1}));
  for (int i = -3; i < n + 3; ++i) a.set(IntVect<1>{i}, s(i));
  return a;
}

/// A reproducible pseudo-random number in [0, 1) for index i.
Real hash01(int i) {
  unsigned x = static_cast<unsigned>(i) * 2654435761u + 12345u;
  x ^= x >> 13;
  x *= 0x5bd1e995u;
  x ^= x >> 15;
  return (x & 0xffffff) / Real(0x1000000);
}

}  // namespace

TEST_CASE("Reconstruction names parse and flattening parameters validate", "[fluid][reconstruction]") {
  for (auto r : {Reconstruction::Godunov, Reconstruction::PLM, Reconstruction::PPM})
    CHECK(parseReconstruction(reconstructionName(r)) == r);
  try {
    parseReconstruction("weno");
    FAIL("no InputError");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("weno") != std::string::npos);
    CHECK(m.find("unknown reconstruction \"weno\": allowed \"ppm\", \"plm\", \"godunov\"") != std::string::npos);
  }
  FlatteningParams f;
  CHECK_NOTHROW(f.validate());
  f.a1 = f.a0;
  CHECK_THROWS_AS(f.validate(), InputError);
  f = FlatteningParams{};
  f.Z0 = 1;
  CHECK_THROWS_AS(f.validate(), InputError);
}

TEST_CASE("PPM face values are fourth order, single valued, and the parabola keeps the average",
          "[fluid][reconstruction]") {
  // A monotone cubic in every component: cell averages are exact, so the unlimited
  // face value (67) reproduces the cubic at the face; van Leer and (69) stay inactive.
  // With dt = 0 and subsonic flow (|u| < c) both reference states of (89) are the
  // parabola edges, so qm, qp are the face values.
  const int n = 32;
  const Real dx = 1.0 / n;
  auto F = [](Real x, Real s) { return s * (x + x * x / 2 + 0.1 * x * x * x + 0.05 * x * x * x * x); };  // ∫f
  auto f = [](Real x, Real s) { return s * (1 + x + 0.3 * x * x + 0.2 * x * x * x); };
  auto avg = [&](int i, Real s) { return (F((i + 1) * dx, s) - F(i * dx, s)) / dx; };
  Data<1> a = line(n, [&](int i) {
    return State{2 + avg(i, 1), avg(i, 0.05), avg(i, -0.3), avg(i, 0.2), 1 + avg(i, 0.7), avg(i, 0.1)};
  });
  a.flatten();
  a.trace(0, 0, dx, Reconstruction::PPM);
  ConstView q = a.q.constView(), m = a.qm.constView(), p = a.qp.constView();
  const Real scale[kNumPrim] = {1, 0.05, -0.3, 0.2, 0.7 / (kGamma - 1), 0.7, 0.1};
  const Real shift[kNumPrim] = {2, 0, 0, 0, 1 / (kGamma - 1), 1, 0};
  Real worst = 0;
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < kNumPrim; ++c) {
      const Real exact = shift[c] + f((i + 1) * dx, scale[c]);
      // Eq. (67) written out from the cell averages.
      const Real e67 =
          7.0 / 12 * (q(i + 1, 0, 0, c) + q(i, 0, 0, c)) - 1.0 / 12 * (q(i + 2, 0, 0, c) + q(i - 1, 0, 0, c));
      const Real scl = std::fabs(q(i + 2, 0, 0, c)) + std::fabs(q(i - 1, 0, 0, c));  // size of the terms
      worst = std::max(worst, std::fabs(p(i, 0, 0, c) - exact) / scl);
      // Round-off: (66) and (67) are ~8 operations on terms of size <= scl.
      CHECK(std::fabs(p(i, 0, 0, c) - e67) <= 16 * kEps * scl);
      CHECK(std::fabs(p(i, 0, 0, c) - exact) <= 32 * kEps * scl);  // + the rounding of the exact averages
      if (i + 1 < n) CHECK(m(i + 1, 0, 0, c) == p(i, 0, 0, c));    // computed once per face
    }
  report("cubic face values: max error / term size %.3g (eps = %.3g)\n", worst, kEps);
  REQUIRE(a.chi.constView()(5, 0, 0) == 1.0);

  // Eq. (73): sweeping the whole cell (u dt = dx) averages the limited parabola over the
  // cell, which gives back the cell average, for rough data with active limiters.
  for (Real u : {1.0, -1.0}) {
    Data<1> b =
        line(n, [&](int i) { return State{0.5 + hash01(i) + (i > 16 ? 3.0 : 0.0), u, 0.3, -0.2, 1, hash01(i + 99)}; });
    for (int i = -3; i < n + 3; ++i) b.aux(IntVect<1>{i}, ACS) = 1e-9;  // u ± c sweep the cell too
    b.trace(0, 1.0 * dx / std::fabs(u), dx, Reconstruction::PPM, false);
    for (int i = 0; i < n; ++i)
      for (int c : {QRHO, QQ}) {
        const Real qi = b.q.constView()(i, 0, 0, c);
        const Real t = u > 0 ? b.qp.constView()(i, 0, 0, c) : b.qm.constView()(i, 0, 0, c);
        CHECK(std::fabs(t - qi) <= 16 * kEps * 4.5);  // round-off of (90) and (72) on values <= 4.5
      }
  }
}

TEST_CASE("Monotone data give monotone parabolas, at an extremum PPM and PLM go flat", "[fluid][reconstruction]") {
  // Increasing data with smooth parts, a jump and a kink. With u = 0 and dt = 0 every
  // wave reaches both faces, so qm, qp are the reconstruction's edges (PLM and PPM).
  const int n = 48;
  Real acc = 1;
  std::array<Real, 60> rho{};
  for (int i = -3; i < n + 3; ++i) {
    acc += (i == 20 ? 5.0 : 0.0) + (i > 30 ? 0.02 : 0.3 * hash01(i));
    rho[i + 3] = acc;
  }
  auto R = [&](int i) { return rho[i + 3]; };
  for (auto kind : {Reconstruction::PLM, Reconstruction::PPM}) {
    Data<1> a = line(n, [&](int i) { return State{R(i), 0, 0, 0, 1, -R(i)}; });
    a.trace(0, 0, 1.0 / n, kind, false);
    for (int i = 0; i < n; ++i)
      for (int c : {QRHO, QQ}) {
        const Real s = c == QRHO ? 1 : -1;  // Q is decreasing
        const Real lo = s * a.qm.constView()(i, 0, 0, c), hi = s * a.qp.constView()(i, 0, 0, c);
        const Real qi = s * a.q.constView()(i, 0, 0, c);
        CHECK(s * a.q.constView()(i - 1, 0, 0, c) <= lo);
        CHECK(lo <= qi);
        CHECK(qi <= hi);
        CHECK(hi <= s * a.q.constView()(i + 1, 0, 0, c));
        // The parabola (71) is monotone in the cell: |q6| <= |Δq| (round-off on |q| <= 20).
        CHECK(std::fabs(recon::q6of(qi, lo, hi)) <= (hi - lo) + 64 * kEps * 20);
      }
  }
  // A local maximum at cell 10 (and a minimum at 20): eq. (69a) and the van Leer
  // extremum rule give flat reconstructions there.
  for (auto kind : {Reconstruction::PLM, Reconstruction::PPM}) {
    Data<1> a = line(32, [](int i) { return State{2 + std::sin(2 * kPi * (i - 5) / 20.0), 0, 0, 0, 1, 0}; });
    a.trace(0, 0, 1.0 / 32, kind, false);
    for (int i : {10, 20}) {
      CHECK(a.qm.constView()(i, 0, 0, QRHO) == a.q.constView()(i, 0, 0, QRHO));
      CHECK(a.qp.constView()(i, 0, 0, QRHO) == a.q.constView()(i, 0, 0, QRHO));
    }
  }
  // Flattening (70): χ = 0 gives first order, χ = ½ the midpoint of edge and average.
  Data<1> a = line(32, [](int i) { return State{2 + std::sin(0.4 * i), 0, 0, 0, 1, 0}; });
  a.trace(0, 0, 1.0 / 32, Reconstruction::PPM, false);
  FArray<1> m0(a.qm.box(), kNumPrim);
  m0.copy(a.qm, a.qm.box(), 0, 0, kNumPrim);
  for (Real chi : {0.0, 0.5}) {
    a.chi.setVal(chi);
    for (auto kind : {Reconstruction::PLM, Reconstruction::PPM}) {
      a.trace(0, 0, 1.0 / 32, kind, true);
      for (int i = 0; i < 32; ++i) {
        const Real qi = a.q.constView()(i, 0, 0, QRHO), t = a.qm.constView()(i, 0, 0, QRHO);
        if (chi == 0) CHECK(t == qi);
        if (chi == 0.5 && kind == Reconstruction::PPM)
          CHECK(std::fabs(t - (0.5 * m0.constView()(i, 0, 0, QRHO) + 0.5 * qi)) <= 4 * kEps * 3);  // 3 ops, |q| <= 3
      }
    }
  }
}

TEST_CASE("Uniform flow: the traced density is the swept average, u and P stay exact", "[fluid][reconstruction]") {
  // ρ and Q vary (smooth part and a jump), u, v, w, P are constant. By eqs. (89)–(90)
  // the state at the downwind face is the average of the reconstruction over the
  // swept interval: the parabola (PPM) or the linear profile (PLM).
  const int n = 40;
  const Real dx = 1.0 / n;
  for (Real u : {0.7, -0.7})
    for (auto kind : {Reconstruction::PLM, Reconstruction::PPM}) {
      auto s = [&](int i) {
        return State{1 + 0.5 * std::sin(0.3 * i) + (i >= 25 ? 2 : 0), u, 0.25, -0.5, 1.5, 0.1 * i + hash01(i)};
      };
      Data<1> e = line(n, [&](int i) {
        State z = s(i);
        z.u = 0;
        return z;
      });  // edges: u = 0, dt = 0
      e.trace(0, 0, dx, kind, false);
      Data<1> a = line(n, s);
      const Real c = a.aux(IntVect<1>{0}, ACS), dt = 0.8 * dx / (std::fabs(u) + c), sig = std::fabs(u) * dt / dx;
      a.trace(0, dt, dx, kind, false);
      for (int i = 0; i < n; ++i) {
        for (int k : {QRHO, QQ}) {
          const Real lo = e.qm.constView()(i, 0, 0, k), hi = e.qp.constView()(i, 0, 0, k);
          const Real qi = a.q.constView()(i, 0, 0, k);
          // The reconstruction in ξ ∈ [0, 1]: eq. (71) for PPM, q_i + δq (ξ − ½) for PLM.
          auto prof = [&](Real x) {
            if (kind == Reconstruction::PLM) return qi + (hi - lo) * (x - 0.5);
            return lo + x * ((hi - lo) + recon::q6of(qi, lo, hi) * (1 - x));
          };
          // Simpson's rule, exact for a quadratic, over the swept part of the cell.
          const Real x0 = u > 0 ? 1 - sig : 0, x1 = u > 0 ? 1 : sig;
          const Real mean = (prof(x0) + 4 * prof(0.5 * (x0 + x1)) + prof(x1)) / 6;
          const Real traced = u > 0 ? a.qp.constView()(i, 0, 0, k) : a.qm.constView()(i, 0, 0, k);
          CHECK(std::fabs(traced - mean) <= 64 * kEps * 6);  // round-off of ~20 operations on |q| <= 6
        }
        for (int k : {QU, QV, QW, QREINT, QPRES}) {  // ρ𝓔 = P/(γ − 1) is constant too
          CHECK(a.qm.constView()(i, 0, 0, k) == a.q.constView()(i, 0, 0, k));
          CHECK(a.qp.constView()(i, 0, 0, k) == a.q.constView()(i, 0, 0, k));
        }
      }
    }
}

namespace {

/// Max and mean errors (relative to the amplitude ε) of the face states of a linear wave
/// (two sound waves, an entropy, a shear and a Q wave on a flow u0) on n periodic cells,
/// against the exact solution at the faces at t = dt/2. The state compared is the
/// upwind (linear Riemann) combination of the two traced states of each face: the
/// left state carries the waves with λ > 0, the right state those with λ < 0,
/// q* = q_L + Σ_{λ<0} (l·(q_R − q_L)) r with the background eigenvectors (81)–(82). (A
/// traced state's components along the waves moving away from its face are only
/// reference values, by design of (86) and (89); the Riemann solver discards them.)
std::array<Real, 2> waveError(int n, Reconstruction kind, Real u0) {
  const Real eps = 1e-6, rho0 = 1, p0 = 1, c0 = std::sqrt(kGamma * p0 / rho0), dx = 1.0 / n;
  const Real dt = 0.8 * dx / (std::fabs(u0) + c0), h0 = (p0 / (kGamma - 1) + p0) / (rho0 * c0 * c0);
  // Wave speeds, amplitudes and phases: u+c, u−c, entropy, shear (v), Q.
  const Real lam[5] = {u0 + c0, u0 - c0, u0, u0, u0}, amp[5] = {1, 0.5, 0.7, 0.4, 0.3}, ph[5] = {0, 0.3, 0.1, 0.2, 0.6};
  // S_w: average over [x0, x1] of sin(2π(x − λ_w t + φ_w)) (a point value when x0 = x1).
  auto S = [&](int w, Real x0, Real x1, Real t) {
    const Real a = 2 * kPi * (x0 - lam[w] * t + ph[w]), b = 2 * kPi * (x1 - lam[w] * t + ph[w]);
    return x1 == x0 ? std::sin(a) : (std::cos(a) - std::cos(b)) / (b - a);
  };
  auto state = [&](Real x0, Real x1, Real t) {
    const Real sp = amp[0] * S(0, x0, x1, t), sm = amp[1] * S(1, x0, x1, t);
    return State{rho0 + eps * (amp[2] * S(2, x0, x1, t) + (sp + sm) / (c0 * c0)),
                 u0 + eps * (sp - sm) / (rho0 * c0),
                 0.1 + eps * amp[3] * S(3, x0, x1, t),
                 0.05,
                 p0 + eps * (sp + sm),
                 0.5 + eps * amp[4] * S(4, x0, x1, t)};
  };
  Data<1> a = line(n, [&](int i) { return state(i * dx, (i + 1) * dx, 0); });
  a.flatten();
  for (int i = 0; i < n; ++i) REQUIRE(a.chi.constView()(i, 0, 0) == 1.0);  // smooth: no flattening
  a.trace(0, dt, dx, kind);
  const Real icc = 1 / (c0 * c0), irc = 1 / (rho0 * c0);
  Real emax = 0, esum = 0;
  for (int i = 1; i < n; ++i) {
    const State ex = state(i * dx, i * dx, dt / 2);
    const Real e[kNumPrim] = {ex.rho, ex.u, ex.v, ex.w, ex.p / (kGamma - 1), ex.p, ex.Q};
    ConstView L = a.qp.constView(), R = a.qm.constView();
    Real dq[kNumPrim], st[kNumPrim];
    for (int c = 0; c < kNumPrim; ++c) dq[c] = R(i, 0, 0, c) - L(i - 1, 0, 0, c);
    for (int c = 0; c < kNumPrim; ++c) st[c] = L(i - 1, 0, 0, c);
    if (u0 < 0) {  // the five u waves (rows 1–5 of L, eq. 82)
      st[QQ] += dq[QQ];
      st[QV] += dq[QV];
      st[QW] += dq[QW];
      st[QREINT] += dq[QREINT] - h0 * dq[QPRES];
      st[QRHO] += dq[QRHO] - icc * dq[QPRES];
    }
    const Real a6 = 0.5 * (dq[QPRES] - rho0 * c0 * dq[QU]), a7 = 0.5 * (dq[QPRES] + rho0 * c0 * dq[QU]);
    for (int w = 0; w < 2; ++w) {  // the u − c and u + c waves, r₆ and r₇ of eq. (81)
      const Real al = w == 0 ? a6 : a7, sg = w == 0 ? -1 : 1;
      if (u0 + sg * c0 >= 0) continue;
      st[QRHO] += al * icc;
      st[QU] += sg * al * irc;
      st[QREINT] += al * h0;
      st[QPRES] += al;
    }
    for (int c = 0; c < kNumPrim; ++c) {
      const Real err = std::fabs(st[c] - e[c]) / eps;
      emax = std::max(emax, err);
      esum += err;
    }
  }
  return {emax, esum / ((n - 1) * kNumPrim)};
}

}  // namespace

TEST_CASE("A linear wave: traced states converge at second order", "[fluid][reconstruction]") {
  // Subsonic to the right and to the left, supersonic both ways (u0 = ±1.3 c0): every
  // branch of the wave selection of (86) and (89).
  const Real c0 = std::sqrt(kGamma);
  for (Real u0 : {0.2, -0.3, 1.3 * c0, -1.3 * c0})
    for (auto kind : {Reconstruction::PLM, Reconstruction::PPM}) {
      std::array<std::array<Real, 2>, 4> e;
      for (int l = 0; l < 4; ++l) {
        e[l] = waveError(32 << l, kind, u0);
        report("%s u0=%.2f n=%d  Linf %.3e  L1 %.3e\n", std::string(reconstructionName(kind)).c_str(), u0, 32 << l,
               e[l][0], e[l][1]);
      }
      for (int l = 1; l < 4; ++l) {
        const Real o1 = std::log2(e[l - 1][1] / e[l][1]);
        report("  L1 order %.2f\n", o1);
        CHECK(o1 > 1.8);  // second order, O(Δx²) (86, 89); margin for the pre-asymptotic range
      }
      // L∞ over 32 → 256: the limiters clip the extrema of the sine, which makes the
      // pairwise L∞ orders erratic; the fit over the whole range is still second order.
      const Real oInf = std::log2(e[0][0] / e[3][0]) / 3;
      report("  Linf order (32 -> 256) %.2f\n", oInf);
      CHECK(oInf > 1.7);
    }
}

TEST_CASE("Flattening: hand-computed values on a 1D profile", "[fluid][reconstruction]") {
  // Cells 0..21, K_S = 4, v_x = −i/10 (convergent) up to cell 15, then increasing.
  // Feature A: a step P 1 → 3 between cells 3 and 4: at cells 3, 4 β = 2/2 = 1 → χ_min = 0,
  //   Z = 2/4 = ½ → (Z1 − Z)/(Z1 − Z0) = ¼/½ = ½, so χ̃ = ½ and χ = ½ on cells 2..5.
  // Feature B: P = 3, 4, 6.5, 7.5 on cells 10..13: at cells 11, 12 β = 3.5/4.5 = 7/9 →
  //   χ_min = (0.85 − 7/9)/0.1 = 13/18, Z = 7/8 > Z1 → χ̃ = 13/18, so χ = 13/18 on 10..13.
  // Feature C: a step 7.5 → 30 between cells 17 and 18 in expansion: χ = 1.
  const int n = 22;
  auto P = [](int i) { return i <= 3 ? 1.0 : i <= 10 ? 3.0 : i == 11 ? 4.0 : i == 12 ? 6.5 : i <= 17 ? 7.5 : 30.0; };
  Data<1> a = line(n, [&](int i) { return State{1, i <= 15 ? -0.1 * i : 0.1 * (i - 30), 0, 0, P(i), 0}; });
  for (int i = -3; i < n + 3; ++i) a.aux(IntVect<1>{i}, AKS) = 4;
  a.flatten();
  for (int i = 0; i < n; ++i) {
    const Real expect = (i >= 2 && i <= 5) ? 0.5 : (i >= 10 && i <= 13) ? 13.0 / 18 : 1.0;
    // (0.85 − 7/9)/0.1 is computed in floating point: a few ulps.
    CHECK(a.chi.constView()(i, 0, 0) == Approx(expect).epsilon(8 * kEps));
  }
  // Disabled flattening writes 1.
  FlatteningParams off;
  off.enabled = false;
  a.flatten(off);
  for (int i = 0; i < n; ++i) CHECK(a.chi.constView()(i, 0, 0) == 1.0);
  // A one-cell pressure spike (P = 3 at cell 8, else 1) in convergent flow: at cells 7 and
  // 9 the 4-cell difference vanishes, β = ∞ (floored denominator) so χ_min = 0 and the
  // strength Z = 2/4 decides: χ̃ = ½, hence χ = ½ on cells 6..10.
  Data<1> s = line(16, [](int i) { return State{1, -0.1 * i, 0, 0, i == 8 ? 3.0 : 1.0, 0}; });
  for (int i = -3; i < 19; ++i) s.aux(IntVect<1>{i}, AKS) = 4;
  s.flatten();
  for (int i = 0; i < 16; ++i) CHECK(s.chi.constView()(i, 0, 0) == (i >= 6 && i <= 10 ? 0.5 : 1.0));
}

TEST_CASE("Flattening: smooth flow and expansion keep chi = 1, a strong steep shock gives 0",
          "[fluid][reconstruction]") {
  const int n = 40;
  // A strong shock: P 10 | 1 with v_x 2 | 0 (convergent), two-cell jump.
  Data<1> sh = line(n, [](int i) { return i < 20 ? State{4, 2, 0, 0, 10, 0} : State{1, 0, 0, 0, 1, 0}; });
  sh.flatten();
  // The same jump in expansion (v_x 0 | 2); and a compression P 100 → 1 spread linearly
  // over 12 cells: Z > Z1 inside, but β <= 2/3 < a0 everywhere (resolved, no flattening).
  Data<1> ex = line(n, [](int i) { return i < 20 ? State{4, 0, 0, 0, 10, 0} : State{1, 2, 0, 0, 1, 0}; });
  ex.flatten();
  Data<1> ramp = line(n, [](int i) {
    const Real s = std::clamp((i - 14) / 12.0, 0.0, 1.0);
    return State{4 - 3 * s, 2 - 2 * s, 0, 0, 100 - 99 * s, 0};
  });
  ramp.flatten();
  Data<1> smooth =
      line(n, [](int i) { return State{1, 0.1 * std::cos(0.3 * i), 0, 0, 1 + 0.1 * std::sin(0.3 * i), 0}; });
  smooth.flatten();
  for (int i = 0; i < n; ++i) {
    // β = 1 at cells 19, 20 (χ_min = 0); Z = 9/K_S: 9/14 at 19 → χ̃ = (0.75 − 9/14)/0.5 = 3/14,
    // 9/1.4 > Z1 at 20 → χ̃ = 0. Eq. (78): χ = 3/14 at 18, 0 at 19..21.
    const Real expect = i == 18 ? 3.0 / 14 : (i >= 19 && i <= 21) ? 0.0 : 1.0;
    CHECK(sh.chi.constView()(i, 0, 0) == Approx(expect).epsilon(4 * kEps));  // two roundings
    CHECK(ex.chi.constView()(i, 0, 0) == 1.0);
    CHECK(smooth.chi.constView()(i, 0, 0) == 1.0);
    CHECK(ramp.chi.constView()(i, 0, 0) == 1.0);
  }
  // The ramp is a strong compression: Z = |ΔP|/K_S = 16.5/12.95 > Z1 near its foot (cell 25).
  const Real Z =
      (ramp.q.constView()(24, 0, 0, QPRES) - ramp.q.constView()(26, 0, 0, QPRES)) / ramp.aux.constView()(25, 0, 0, AKS);
  CHECK(Z > 0.75);
}

TEST_CASE("Flattening in 3D: the minimum of eq. (78) over the cross-shaped stencil", "[fluid][reconstruction]") {
  const Box<3> cells(IntVect<3>::zero(), IntVect<3>::uniform(7));
  for (int e = 0; e < 3; ++e) {
    // P steps 1 → 10 between index 3 and 4 along e; v_e is convergent only on the plane
    // where the index along m = e+1 is 5; the other velocities are 0.
    const int m = (e + 1) % 3;
    Data<3> a(cells);
    forEachCell(a.q.box(), [&](int i, int j, int k) {
      const int x[3] = {i, j, k};
      State s{1, x[m] == 5 ? -0.1 * x[e] : 0.0, 0, 0, x[e] >= 4 ? 10.0 : 1.0, 0};
      a.set({i, j, k}, s, e);
    });
    a.flatten();
    forEachCell(cells, [&](int i, int j, int k) {
      const int x[3] = {i, j, k};
      // On that plane χ̃_e = 0 at index 3 (Z = 9/1.4), 3/14 at index 4 (Z = 9/14), else 1;
      // χ is their minimum over ±1 along e only: 0 at 2..4, 3/14 at 5.
      const Real expect = x[m] != 5 ? 1.0 : (x[e] >= 2 && x[e] <= 4) ? 0.0 : x[e] == 5 ? 3.0 / 14 : 1.0;
      CHECK(a.chi.constView()(i, j, k) == Approx(expect).epsilon(4 * kEps));  // two roundings
    });
  }
  // Random data against a direct evaluation of eqs. (74)–(78), cell by cell.
  Data<3> a(cells);
  int idx = 0;
  forEachCell(a.q.box(), [&](int i, int j, int k) {
    ++idx;
    a.set({i, j, k},
          State{1, hash01(idx) - 0.5, hash01(idx + 7) - 0.5, hash01(idx + 11) - 0.5, 1 + hash01(idx + 3), 0});
  });
  a.flatten();
  ConstView q = a.q.constView(), x = a.aux.constView();
  auto ct = [&](int e, IntVect<3> c) {
    auto at = [&](int s, int n) {
      IntVect<3> p = c + IntVect<3>::basis(e, s);
      return q(p[0], p[1], p[2], n);
    };
    const Real dp1 = std::fabs(at(1, QPRES) - at(-1, QPRES)), dp2 = std::fabs(at(2, QPRES) - at(-2, QPRES));
    const Real beta = dp1 / dp2, Z = dp1 / x(c[0], c[1], c[2], AKS);
    const Real cmin = std::max(0.0, std::min(1.0, (0.85 - beta) / (0.85 - 0.75)));
    return at(1, QU + e) < at(-1, QU + e) ? std::max(cmin, std::min(1.0, (0.75 - Z) / 0.5)) : 1.0;
  };
  int partial = 0;
  forEachCell(cells, [&](int i, int j, int k) {
    Real expect = 1;
    for (int e = 0; e < 3; ++e)
      for (int s = -1; s <= 1; ++s) expect = std::min(expect, ct(e, IntVect<3>{i, j, k} + IntVect<3>::basis(e, s)));
    partial += expect > 0 && expect < 1;
    CHECK(a.chi.constView()(i, j, k) == Approx(expect).epsilon(4 * kEps));  // differently ordered divisions
  });
  CHECK(partial > 0);  // the random data exercise intermediate values
}

TEST_CASE("Direction invariance: a profile along x, y or z traces the same in 1D, 2D, 3D", "[fluid][reconstruction]") {
  // A rough profile with a shock (flattening active), smooth parts and a density jump.
  const int n = 14;
  auto prof = [](int s) {
    const bool post = s < 6;
    return State{(post ? 2.5 : 1.0) + 0.2 * hash01(s) + (s > 10 ? 0.8 : 0),
                 post ? 1.2 + 0.1 * hash01(s + 5) : 0.1,
                 0.3 * std::sin(0.7 * s),
                 -0.2 + 0.1 * hash01(s + 9),
                 post ? 4 + hash01(s + 2) : 1.0,
                 hash01(s + 13)};
  };
  const Real dx = 0.1, dt = 0.02;
  for (auto kind : {Reconstruction::Godunov, Reconstruction::PLM, Reconstruction::PPM}) {
    Data<1> r = line(n, prof);
    r.flatten();
    r.trace(0, dt, dx, kind);
    bool anyFlat = false;
    for (int i = 0; i < n; ++i) anyFlat |= r.chi.constView()(i, 0, 0) < 1;
    CHECK(anyFlat);
    auto compare = [&](ConstView m, ConstView p, int i, int j, int k, int s, int d) {
      // Components: ρ, ρ𝓔, P, Q as they are; velocity (u, v, w) of the profile at (d, d+1, d+2).
      for (int c = 0; c < kNumPrim; ++c) {
        const int c3 = (c >= QU && c <= QW) ? QU + (d + c - QU) % 3 : c;
        CHECK(m(i, j, k, c3) == r.qm.constView()(s, 0, 0, c));
        CHECK(p(i, j, k, c3) == r.qp.constView()(s, 0, 0, c));
      }
    };
    for (int d = 0; d < 3; ++d) {
      IntVect<3> hi = IntVect<3>::uniform(3);  // n cells along d, 4 across
      hi[d] = n - 1;
      Data<3> a(Box<3>(IntVect<3>::zero(), hi));
      forEachCell(a.q.box(), [&](int i, int j, int k) {
        const int x[3] = {i, j, k};
        a.set({i, j, k}, prof(x[d]), d);
      });
      a.flatten();
      a.trace(d, dt, dx, kind);
      forEachCell(a.cells, [&](int i, int j, int k) {
        const int x[3] = {i, j, k};
        compare(a.qm.constView(), a.qp.constView(), i, j, k, x[d], d);
      });
    }
    for (int d = 0; d < 2; ++d) {
      Data<2> a(Box<2>(IntVect<2>::zero(), IntVect<2>::uniform(n - 1)));
      forEachCell(a.q.box(), [&](int i, int j, int) { a.set({i, j}, prof(d == 0 ? i : j), d); });
      a.flatten();
      a.trace(d, dt, dx, kind);
      forEachCell(a.cells, [&](int i, int j, int k) {
        // In 2D the tangential components are the next two in cyclic order too.
        compare(a.qm.constView(), a.qp.constView(), i, j, k, d == 0 ? i : j, d);
      });
    }
  }
}

TEST_CASE("Positivity safeguard and first-order Godunov", "[fluid][reconstruction]") {
  // One cell (index 0) with ρ = 1, u = 0, c = 1, P = 1 | 11 | 21: δP = 10 (van Leer),
  // Δt/Δx = ½. By eq. (86): a₅ = δρ − δP/c² = −10, α₆ = α₇ = δP/2 = 5.
  //   high face: ρ = 1 + ½ a₅ + ½(1 − ½) α₇ = −2.75 < 0  → falls back to the cell value;
  //   low face:  ρ = 1 − ½ a₅ − ½(1 − ½) α₆ = 4.75, P = 11 − 1.25 = 9.75, u = +1.25.
  Data<1> a(Box<1>(IntVect<1>{0}, IntVect<1>{0}));
  for (int i = -3; i <= 3; ++i) {
    a.set(IntVect<1>{i}, State{1, 0, 0.2, 0.3, i < 0 ? 1.0 : i == 0 ? 11.0 : 21.0, 0.4});
    a.aux(IntVect<1>{i}, ACS) = 1;
  }
  a.trace(0, 0.5, 1, Reconstruction::PLM, false);
  ConstView q = a.q.constView(), m = a.qm.constView(), p = a.qp.constView();
  for (int c = 0; c < kNumPrim; ++c) CHECK(p(0, 0, 0, c) == q(0, 0, 0, c));
  CHECK(m(0, 0, 0, QRHO) == Approx(4.75).epsilon(4 * kEps));  // a few roundings of O(10) terms
  CHECK(m(0, 0, 0, QPRES) == Approx(9.75).epsilon(4 * kEps));
  CHECK(m(0, 0, 0, QU) == Approx(1.25).epsilon(4 * kEps));
  // With pMin = 10 the low-face state (P = 9.75) falls back too.
  traceDirection<1>(0, a.cells, 0.5, 1, Reconstruction::PLM, q, a.aux.constView(), ConstView{}, a.qm.view(),
                    a.qp.view(), 10.0);
  for (int c = 0; c < kNumPrim; ++c) CHECK(m(0, 0, 0, c) == q(0, 0, 0, c));
  // Godunov: both states are the cell values, bitwise.
  Data<1> g = line(8, [](int i) { return State{1 + 0.1 * i, 0.3, 0, 0, 2 - 0.1 * i, 0}; });
  g.trace(0, 0.01, 0.1, Reconstruction::Godunov);
  for (int i = 0; i < 8; ++i)
    for (int c = 0; c < kNumPrim; ++c) {
      CHECK(g.qm.constView()(i, 0, 0, c) == g.q.constView()(i, 0, 0, c));
      CHECK(g.qp.constView()(i, 0, 0, c) == g.q.constView()(i, 0, 0, c));
    }
}
