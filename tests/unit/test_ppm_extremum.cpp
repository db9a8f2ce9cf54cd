// The extremum-preserving PPM limiter of Colella & Sekora (2008) (ReconstructionKernels.hpp):
// fourth-order face values and parabola edges at smooth extrema, where the paper's limiter
// (eq. 69a) flattens the parabola; no new extrema on monotone data.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "fluid/ReconstructionKernels.hpp"

using namespace cesf;
using namespace cesf::fluid::recon;

namespace {

constexpr Real kPi = 3.14159265358979323846;

/// Cell averages of sin(2πx) + 0.3 cos(4πx) on n periodic cells of [0, 1] (exact
/// integrals), and the point values at the faces x = m/n.
struct Smooth {
  std::vector<Real> avg, face;
  explicit Smooth(int n) {
    auto prim = [](Real x) { return -std::cos(2 * kPi * x) / (2 * kPi) + 0.3 * std::sin(4 * kPi * x) / (4 * kPi); };
    auto f = [](Real x) { return std::sin(2 * kPi * x) + 0.3 * std::cos(4 * kPi * x); };
    for (int i = 0; i < n; ++i) {
      avg.push_back((prim(Real(i + 1) / n) - prim(Real(i) / n)) * n);
      face.push_back(f(Real(i) / n));
    }
  }
  Real at(int i) const {
    const int n = int(avg.size());
    return avg[((i % n) + n) % n];
  }
};

/// Max over cells of |edge − exact face value| for both edges, by the Colella–Sekora
/// limiter (cs) or the paper's face values (66) and limiter (69) (cw).
Real edgeError(int n, bool cs) {
  const Smooth s(n);
  Real err = 0;
  for (int i = 0; i < n; ++i) {
    const Real q5[5] = {s.at(i - 2), s.at(i - 1), s.at(i), s.at(i + 1), s.at(i + 2)};
    Real fa, fb, a, b;
    if (cs) {
      fa = faceValueCS(s.at(i - 2), s.at(i - 1), s.at(i), s.at(i + 1));
      fb = faceValueCS(s.at(i - 1), s.at(i), s.at(i + 1), s.at(i + 2));
      parabolaEdgesCS(q5, fa, fb, 1.0, a, b);
    } else {
      Real sl[3];
      for (int m = 0; m < 3; ++m) sl[m] = vanLeer(q5[m + 1] - q5[m], q5[m + 2] - q5[m + 1]);
      fa = faceValue(q5[1], q5[2], sl[0], sl[1]);
      fb = faceValue(q5[2], q5[3], sl[1], sl[2]);
      parabolaEdges(q5[2], fa, fb, 1.0, a, b);
    }
    err = std::max({err, std::fabs(a - s.face[i]), std::fabs(b - s.face[(i + 1) % n])});
  }
  return err;
}

}  // namespace

TEST_CASE("PPM Colella-Sekora: face values are the fourth-order interpolant on smooth data", "[fluid][ppm]") {
  // The interpolant (67) has error O(h⁴); at a smooth extremum its three second
  // differences agree to O(h), so the limiter leaves it alone: max-norm order ≥ 3.5
  // (4 less the O(h) lower-order terms still visible at these n).
  Real prev = 0;
  for (int n : {32, 64, 128}) {
    const Smooth s(n);
    Real err = 0;
    for (int i = 0; i < n; ++i) err = std::max(err, std::fabs(faceValueCS(s.at(i - 2), s.at(i - 1), s.at(i), s.at(i + 1)) - s.face[i]));
    INFO("n = " << n << " max face error " << err);
    if (prev > 0) CHECK(std::log2(prev / err) >= 3.5);
    prev = err;
  }
}

TEST_CASE("PPM Colella-Sekora: parabola edges keep fourth order at smooth extrema, the paper's limiter does not",
          "[fluid][ppm]") {
  // From n = 256 on, the three second differences around the maximum near x = 0.16
  // agree within the ratio C and the curvature limit is inactive (at 64 and 128 it still
  // scales the parabola there by 0.62 and 0.96): the edges are the face values.
  const Real cs1 = edgeError(256, true), cs2 = edgeError(512, true);
  const Real cw1 = edgeError(256, false), cw2 = edgeError(512, false);
  INFO("CS " << cs1 << " " << cs2 << "  CW " << cw1 << " " << cw2);
  // Colella–Sekora: fourth order (the interpolant 67) in the max norm, extrema included.
  CHECK(std::log2(cs1 / cs2) >= 3.5);
  // Eq. (69a) sets both edges to the average in an extremum cell: an error h²|q''|/8 or
  // so there, second order at best (the reason for the alternative).
  CHECK(std::log2(cw1 / cw2) <= 2.5);
  CHECK(cs2 < 0.01 * cw2);
}

TEST_CASE("PPM Colella-Sekora: no edge leaves the range of its cell's neighbours on monotone data", "[fluid][ppm]") {
  std::mt19937 gen(12345);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  std::vector<std::vector<Real>> cases;
  cases.push_back({0, 0, 0, 0, 1, 1, 1, 1});              // a step
  cases.push_back({0, 0, 0, 0.5, 1, 1, 1, 1});            // a step smeared over one cell
  std::vector<Real> t;
  for (int i = 0; i < 24; ++i) t.push_back(std::tanh((i - 11.5) / 2.0));  // a steep smooth front
  cases.push_back(t);
  for (int r = 0; r < 200; ++r) {  // random monotone data, increasing and decreasing
    std::vector<Real> v(12);
    for (Real& x : v) x = u(gen);
    std::sort(v.begin(), v.end());
    if (r % 2) std::reverse(v.begin(), v.end());
    cases.push_back(v);
  }
  for (const auto& v : cases) {
    const int n = int(v.size());
    for (int i = 2; i < n - 2; ++i) {
      const Real q5[5] = {v[i - 2], v[i - 1], v[i], v[i + 1], v[i + 2]};
      const Real fa = faceValueCS(v[i - 2], v[i - 1], v[i], v[i + 1]), fb = faceValueCS(v[i - 1], v[i], v[i + 1], v[i + 2]);
      Real a, b;
      parabolaEdgesCS(q5, fa, fb, 1.0, a, b);
      const Real lo = std::min({v[i - 1], v[i], v[i + 1]}), hi = std::max({v[i - 1], v[i], v[i + 1]});
      CHECK(a >= lo);
      CHECK(a <= hi);
      CHECK(b >= lo);
      CHECK(b <= hi);
      // and the parabola itself is monotone in the cell: |q6| ≤ |b − a| (eqs. 69b–c).
      CHECK(std::fabs(q6of(v[i], a, b)) <= std::fabs(b - a) * (1 + 1e-12) + 1e-15);
    }
  }
}
