#include "Sampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "Gsl.hpp"
#include "core/Error.hpp"

namespace cesf::reference {
namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

// Integrand layout: conserved (25), σ (9, row-major), T·occupied, occupied, frac0, frac1.
constexpr int kSig = kNumConserved;
constexpr int kT = kSig + 9;
constexpr int kOcc = kT + 1;
constexpr int kF0 = kOcc + 1;
constexpr int kF1 = kF0 + 1;
constexpr int kN = kF1 + 1;
using Vec = std::array<Real, kN>;

Vec integrand(const PointState& s) {
  Vec f{};
  const Conserved c = conserved(s);
  std::copy(c.begin(), c.end(), f.begin());
  if (s.isVacuum()) return f;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) f[kSig + 3 * a + b] = s.sigma(a, b);
  f[kT] = std::isfinite(s.T) ? s.T : 0.0;
  f[kOcc] = 1.0;
  f[s.material == 0 ? kF0 : kF1] = 1.0;
  return f;
}

// ∫ over ξ ∈ [lo, hi] of a fan piece by composite n-point Gauss–Legendre, doubling the
// number of panels until two successive sums agree (per component, relative to the
// largest magnitude seen). The rule runs in s ∈ [0, 1] with ξ = lo + (hi − lo) s²(3 − 2s),
// which clusters nodes at both ends: a gas fan ending in vacuum has ρ ∝ (ξ − ξ_v)^(2/(γ−1)),
// not smooth at ξ_v for non-integer 2/(γ−1); mapped, it behaves as s^(4/(γ−1)+1), and a
// smooth integrand stays smooth.
Vec integrateFan(const Segment& seg, Real lo, Real hi, Real relTol) {
  constexpr int kPoints = 16;
  std::vector<Real> x, w;
  gsl::gaussLegendre(kPoints, 0.0, 1.0, x, w);
  auto composite = [&](int panels, Vec& scale) {
    Vec sum{};
    const Real h = 1.0 / panels;
    for (int p = 0; p < panels; ++p)
      for (int q = 0; q < kPoints; ++q) {
        const Real s = h * (p + x[static_cast<size_t>(q)]);
        const Real jac = (hi - lo) * 6.0 * s * (1.0 - s);
        const Vec f = integrand(seg.at(lo + (hi - lo) * s * s * (3.0 - 2.0 * s)));
        for (int k = 0; k < kN; ++k) {
          sum[k] += h * w[static_cast<size_t>(q)] * jac * f[k];
          scale[k] = std::max(scale[k], std::fabs(f[k]));
        }
      }
    return sum;
  };
  Vec scale{};
  Vec prev = composite(1, scale);
  for (int panels = 2; panels <= 4096; panels *= 2) {
    const Vec next = composite(panels, scale);
    bool done = true;
    for (int k = 0; k < kN; ++k)
      if (std::fabs(next[k] - prev[k]) > relTol * scale[k] * (hi - lo)) done = false;
    if (done) return next;
    prev = next;
  }
  throw RunError(fmt::format("cell average: the fan on [{:.10g}, {:.10g}] did not converge",
                             lo, hi));
}

}  // namespace

const std::vector<std::string>& primitiveColumns() {
  static const std::vector<std::string> c = {
      "material", "rho",  "u",    "v",    "w",    "p",    "sigma_xx", "sigma_yy", "sigma_zz",
      "e",        "T",    "Q",    "g11",  "g22",  "g33",  "Fp11",     "Fp22",     "Fp33",
      "kappa"};
  return c;
}

std::vector<Real> primitiveValues(const PointState& s) {
  if (s.isVacuum())
    return {Real(kVacuum), 0, kNaN, kNaN, kNaN, 0, 0, 0, 0, kNaN, kNaN, kNaN,
            kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  return {Real(s.material), s.rho,       s.v(0),      s.v(1),      s.v(2),
          s.pressure(),     s.sigma(0, 0), s.sigma(1, 1), s.sigma(2, 2), s.e,
          s.T,              s.Q,         s.g(0, 0),   s.g(1, 1),   s.g(2, 2),
          s.Fp(0, 0),       s.Fp(1, 1),  s.Fp(2, 2),  s.kappa};
}

std::vector<Real> CellAverage::primitiveValues() const {
  const Real rho = U[0];
  const int mat = fraction[0] + fraction[1] == 0 ? kVacuum : (fraction[0] >= fraction[1] ? 0 : 1);
  const Real p = -sigma.trace() / 3.0;
  if (!(rho > 0))
    return {Real(mat), 0, kNaN, kNaN, kNaN, p, sigma(0, 0), sigma(1, 1), sigma(2, 2), kNaN,
            T, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  const Real u = U[1] / rho, v = U[2] / rho, w = U[3] / rho, Q = U[5] / rho;
  const Real e = U[4] / rho - 0.5 * (u * u + v * v + w * w) - Q;  // eq. (92)
  return {Real(mat), rho,       u,           v,           w,          p,
          sigma(0, 0), sigma(1, 1), sigma(2, 2), e,      T,          Q,
          U[6],      U[10],     U[14],       U[15] / rho, U[19] / rho, U[23] / rho,
          U[24] / rho};
}

CellAverage cellAverage(const RiemannSolution& sol, Real xLo, Real xHi, Real t, Real relTol) {
  CESF_REQUIRE(xHi > xLo && t > 0, "cellAverage needs xLo < xHi and t > 0");
  // Step 1. The cell in ξ, split at every breakpoint inside it.
  const Real a = (xLo - sol.x0()) / t, b = (xHi - sol.x0()) / t;
  std::vector<Real> cuts{a};
  for (Real xi : sol.breakpoints())
    if (xi > a && xi < b) cuts.push_back(xi);
  cuts.push_back(b);
  // Step 2. Each piece lies in one segment: exact for constants, quadrature for fans.
  Vec total{};
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const Real lo = cuts[k], hi = cuts[k + 1];
    if (!(hi > lo)) continue;
    const Real mid = 0.5 * (lo + hi);
    const auto& segs = sol.segments();
    auto it = std::upper_bound(segs.begin(), segs.end(), mid,
                               [](Real x, const Segment& s) { return x < s.xiHi; });
    if (it == segs.end()) it = std::prev(segs.end());
    Vec piece{};
    if (it->constant) {
      const Vec f = integrand(it->value);
      for (int c = 0; c < kN; ++c) piece[c] = f[c] * (hi - lo);
    } else {
      piece = integrateFan(*it, lo, hi, relTol);
    }
    for (int c = 0; c < kN; ++c) total[c] += piece[c];
  }
  // Step 3. Divide by the cell width (in ξ: the t's cancel).
  CellAverage avg;
  avg.xLo = xLo;
  avg.xHi = xHi;
  const Real width = b - a;
  for (int c = 0; c < kNumConserved; ++c) avg.U[static_cast<size_t>(c)] = total[c] / width;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) avg.sigma(r, c) = total[kSig + 3 * r + c] / width;
  avg.T = total[kOcc] > 0 ? total[kT] / total[kOcc] : kNaN;
  avg.fraction[0] = total[kF0] / width;
  avg.fraction[1] = total[kF1] / width;
  return avg;
}

std::vector<CellAverage> cellAverages(const RiemannSolution& sol, Real xLo, Real xHi, int n,
                                      Real t, Real relTol) {
  CESF_REQUIRE(n > 0, "cellAverages needs n > 0");
  std::vector<CellAverage> out;
  out.reserve(static_cast<size_t>(n));
  const Real dx = (xHi - xLo) / n;
  for (int i = 0; i < n; ++i)
    out.push_back(cellAverage(sol, xLo + i * dx, i + 1 == n ? xHi : xLo + (i + 1) * dx, t, relTol));
  return out;
}

}  // namespace cesf::reference
