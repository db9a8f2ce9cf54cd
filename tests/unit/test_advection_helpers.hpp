#pragma once
// Shared set-up for the advection tests: levels on the unit box, cell-average
// initial data, time loops and norms.
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include "advection/ScalarAdvection.hpp"
#include "grid/LevelData.hpp"
#include "grid/PhysBC.hpp"
#include "parallel/Mpi.hpp"

namespace advtest {

using namespace cesf;
using namespace cesf::advection;
constexpr Real kPi = std::numbers::pi_v<Real>;

/// A cell [lo, hi] (3-padded: unused directions [0, 1]).
using CellAvg = std::function<Real(const std::array<Real, 3>& lo, const std::array<Real, 3>& hi)>;

/// The unit box [0, 1]^D cut into n^D cells (n[d] per direction when given).
template <int D>
ProblemDomain<D> unitDomain(const std::array<int, D>& n, const std::array<bool, D>& periodic) {
  IntVect<D> hi;
  std::array<Real, D> lo{}, dx{};
  for (int d = 0; d < D; ++d) {
    hi[d] = n[d] - 1;
    dx[d] = Real(1) / n[d];
  }
  return ProblemDomain<D>(Box<D>(IntVect<D>::zero(), hi), periodic, lo, dx);
}

template <int D>
std::array<int, D> cube(int n) {
  std::array<int, D> a;
  a.fill(n);
  return a;
}

template <int D>
PhysBC<D> allBC(BCKind k) {
  std::array<std::array<BCKind, 2>, D> kinds;
  for (auto& s : kinds) s = {k, k};
  return PhysBC<D>(kinds, {});
}

template <int D>
std::array<bool, D> allPeriodic(bool p = true) {
  std::array<bool, D> a;
  a.fill(p);
  return a;
}

/// Sets component 0 of every local box to f's cell averages.
template <int D>
void setAverages(LevelData<D>& phi, const CellAvg& f) {
  const ProblemDomain<D>& dom = phi.domain();
  for (int l = 0; l < phi.numLocal(); ++l) {
    View v = phi[l].view();
    forEachCell(phi.validBox(l), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      std::array<Real, 3> lo{0, 0, 0}, hi{1, 1, 1};
      for (int d = 0; d < D; ++d) {
        lo[d] = dom.faceCoord(d, idx[d]);
        hi[d] = dom.faceCoord(d, idx[d] + 1);
      }
      v(i, j, k, 0) = f(lo, hi);
    });
  }
}

/// Cell average of a point function by a tensor 4-point Gauss-Legendre rule (error
/// O(h^8 f^(8)), far below the schemes' errors at the test resolutions).
template <int D>
CellAvg gaussAverage(std::function<Real(const std::array<Real, 3>&)> f) {
  return [f](const std::array<Real, 3>& lo, const std::array<Real, 3>& hi) {
    static const Real xg[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    static const Real wg[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    Real s = 0;
    const int nq[3] = {4, D > 1 ? 4 : 1, D > 2 ? 4 : 1};
    for (int c = 0; c < nq[2]; ++c)
      for (int b = 0; b < nq[1]; ++b)
        for (int a = 0; a < nq[0]; ++a) {
          const int q[3] = {a, b, c};
          std::array<Real, 3> x{0, 0, 0};
          Real w = 1;
          for (int d = 0; d < D; ++d) {
            x[d] = 0.5 * (lo[d] + hi[d]) + 0.5 * (hi[d] - lo[d]) * xg[q[d]];
            w *= 0.5 * wg[q[d]];
          }
          s += w * f(x);
        }
    return s;
  };
}

/// Cell averages of 1 + prod_d sin(2 pi (x_d - s_d)) (exact: product of 1D averages).
template <int D>
CellAvg sineAverage(const std::array<Real, 3>& shift) {
  return [shift](const std::array<Real, 3>& lo, const std::array<Real, 3>& hi) {
    Real p = 1;
    for (int d = 0; d < D; ++d)
      p *= (std::cos(2 * kPi * (lo[d] - shift[d])) - std::cos(2 * kPi * (hi[d] - shift[d]))) /
           (2 * kPi * (hi[d] - lo[d]));
    return 1 + p;
  };
}

/// The C^3 bump cos^4(pi r / (2R)) for r < R around c (x-y plane).
inline std::function<Real(const std::array<Real, 3>&)> bump2(Real cx, Real cy, Real R) {
  return [=](const std::array<Real, 3>& x) {
    const Real r = std::hypot(x[0] - cx, x[1] - cy);
    if (r >= R) return Real(0);
    const Real c = std::cos(kPi * r / (2 * R));
    return c * c * c * c;
  };
}

/// L1 norm (volume-weighted, normalised by the domain volume) of phi - f's averages.
template <int D>
Real l1Error(const LevelData<D>& phi, const CellAvg& f) {
  const ProblemDomain<D>& dom = phi.domain();
  Real s = 0;
  for (int l = 0; l < phi.numLocal(); ++l) {
    ConstView v = phi[l].view();
    forEachCell(phi.validBox(l), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      std::array<Real, 3> lo{0, 0, 0}, hi{1, 1, 1};
      for (int d = 0; d < D; ++d) {
        lo[d] = dom.faceCoord(d, idx[d]);
        hi[d] = dom.faceCoord(d, idx[d] + 1);
      }
      s += std::fabs(v(i, j, k, 0) - f(lo, hi));
    });
  }
  Real vol = 1;
  for (int d = 0; d < D; ++d) vol *= dom.length(d);
  return s * dom.cellVolume() / vol;
}

/// Total sum phi V over local valid cells, accumulated in long double (so that the
/// summation itself adds no visible rounding at these sizes).
template <int D>
long double total(const LevelData<D>& phi) {
  long double s = 0;
  for (int l = 0; l < phi.numLocal(); ++l) {
    ConstView v = phi[l].view();
    forEachCell(phi.validBox(l), [&](int i, int j, int k) { s += v(i, j, k, 0); });
  }
  return s * phi.domain().cellVolume();
}

/// Minimum and maximum of the valid cells.
template <int D>
std::array<Real, 2> range(const LevelData<D>& phi) {
  std::array<Real, 2> r{1e300, -1e300};
  for (int l = 0; l < phi.numLocal(); ++l) {
    ConstView v = phi[l].view();
    forEachCell(phi.validBox(l), [&](int i, int j, int k) {
      r[0] = std::min(r[0], v(i, j, k, 0));
      r[1] = std::max(r[1], v(i, j, k, 0));
    });
  }
  return r;
}

/// Runs from 0 to tEnd in equal steps no longer than the stable step at `cfl`
/// evaluated at t = 0 (the built-in time-dependent fields are fastest at t = 0:
/// their factor cos(pi t / T) has modulus <= 1); returns the number of steps.
/// `each` is called after every step.
template <int D>
int runTo(ScalarAdvection<D>& adv, LevelData<D>& phi, Real tEnd, Real cfl,
          const std::function<void(int)>& each = {}) {
  const Real dt0 = adv.stableDt(phi, 0, cfl);
  const int n = static_cast<int>(std::ceil(tEnd / dt0 - 1e-12));
  const Real dt = tEnd / n;
  for (int s = 0; s < n; ++s) {
    adv.advance(phi, s * dt, dt);
    if (each) each(s);
  }
  return n;
}

}  // namespace advtest
