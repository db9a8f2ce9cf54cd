// Space–time apertures (§3.3, src/coupling/Apertures.hpp): one cell's estimate against the
// exact time integral for translating planes in 1D, 2D and 3D, the complementary phase
// filling the rest of the face, the stationary interface on a face, eq. (47), and the
// 1D box function feeding the cut-cell update of a uniform flow (which then stays uniform).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "coupling/Apertures.hpp"
#include "coupling/BoundaryFlux.hpp"
#include "coupling_test_helpers.hpp"
#include "fluid/FluidVars.hpp"

using namespace cesf;
using namespace cesf::coupling;
using interface::RVec;

namespace {

constexpr Real kEps = std::numeric_limits<Real>::epsilon();

/// ∫₀¹ a(τ) dτ by the midpoint rule on m points (error O(1/m²) where a is smooth, O(1/m)
/// at a jump).
template <int D>
Real dense(const CellPlane<D>& p0, const CellPlane<D>& p1, int d, int side, const RVec<D>& h, int m) {
  Real s = 0;
  for (int q = 0; q < m; ++q) {
    const Real t = (q + 0.5) / m;
    RVec<D> n;
    for (int e = 0; e < D; ++e) n[e] = p0.n[e] + t * (p1.n[e] - p0.n[e]);
    s += faceOpenFraction<D>(n, p0.alpha + t * (p1.alpha - p0.alpha), d, side, h);
  }
  return s / m;
}

/// The aperture inputs of 1D arrays.
ApertureInputs<1> inputs1D(const FArray<1>& P0, const FArray<1>& P1, const FArray<1>& L0, const FArray<1>& L1,
                           const FArray<1>& V, Real dt, Real dx) {
  ApertureInputs<1> in;
  in.planes0 = P0.view();
  in.planes1 = P1.view();
  in.frac0 = L0.view();
  in.frac1 = L1.view();
  in.velocity0 = V.view();
  in.dt = dt;
  in.dx = {dx};
  return in;
}

template <int D>
CellPlane<D> plane(const RVec<D>& n, Real a) {
  CellPlane<D> p;
  p.n = n;
  p.alpha = a;
  p.exists = true;
  return p;
}

}  // namespace

TEST_CASE("apertures: a point interface in 1D, exact", "[coupling]") {
  // Phase on the left of x_I(t), x_I from 0.3 h to 1.2 h: the high face is covered for the
  // last 0.2/0.9 of the step, the low face all step.
  const RVec<1> h = {0.1}, n = {1.0};
  const CellPlane<1> p0 = plane<1>(n, 0.03), p1 = plane<1>(n, 0.12);
  CHECK(cellFaceAperture<1>(p0, p1, 0, 1, h) == Approx(0.2 / 0.9).epsilon(4 * kEps));
  CHECK(cellFaceAperture<1>(p0, p1, 0, 0, h) == 1.0);
  // The other phase (on the right): the complement.
  const CellPlane<1> q0 = plane<1>({-1.0}, -0.03), q1 = plane<1>({-1.0}, -0.12);
  CHECK(cellFaceAperture<1>(q0, q1, 0, 1, h) == Approx(0.7 / 0.9).epsilon(4 * kEps));
}

TEST_CASE("apertures: translating planes in 2D and 3D are integrated exactly", "[coupling]") {
  // A translating plane: a(τ) is piecewise linear (2D) or quadratic (3D) between corner
  // crossings, which 2-point Gauss integrates exactly; the midpoint rule on 2e5 points
  // agrees to its own O(1/m²) error at the kinks (≤ 1e-9).
  std::mt19937 gen(5);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    {
      const RVec<2> h = {0.1, 0.07}, n = {u(gen), u(gen)};
      const Real a0 = 0.1 * u(gen), a1 = 0.1 * u(gen);
      for (int d = 0; d < 2; ++d)
        for (int s = 0; s < 2; ++s) {
          const Real g = cellFaceAperture<2>(plane<2>(n, a0), plane<2>(n, a1), d, s, h);
          CHECK(std::fabs(g - dense<2>(plane<2>(n, a0), plane<2>(n, a1), d, s, h, 200000)) <= 1e-9);
          // The complementary phase (−n, −α) opens the rest of the face.
          const Real c = cellFaceAperture<2>(plane<2>({-n[0], -n[1]}, -a0), plane<2>({-n[0], -n[1]}, -a1), d, s, h);
          CHECK(std::fabs(g + c - 1) <= 16 * kEps);
        }
    }
    {
      const RVec<3> h = {0.1, 0.07, 0.12}, n = {u(gen), u(gen), u(gen)};
      const Real a0 = 0.1 * u(gen), a1 = 0.1 * u(gen);
      for (int d = 0; d < 3; ++d)
        for (int s = 0; s < 2; ++s) {
          const Real g = cellFaceAperture<3>(plane<3>(n, a0), plane<3>(n, a1), d, s, h);
          CHECK(std::fabs(g - dense<3>(plane<3>(n, a0), plane<3>(n, a1), d, s, h, 200000)) <= 1e-9);
          const RVec<3> m = {-n[0], -n[1], -n[2]};
          CHECK(std::fabs(g + cellFaceAperture<3>(plane<3>(m, -a0), plane<3>(m, -a1), d, s, h) - 1) <= 16 * kEps);
        }
    }
  }
  // A plane parallel to the face, passing it at τ = 0.25: open for the last 3/4 of the step.
  const RVec<2> h = {0.1, 0.1};
  CHECK(cellFaceAperture<2>(plane<2>({1.0, 0.0}, 0.09), plane<2>({1.0, 0.0}, 0.13), 0, 1, h) ==
        Approx(0.75).epsilon(8 * kEps));
}

TEST_CASE("apertures: the box function in 1D, eq. 47, and a uniform flow kept by the cut-cell update",
          "[coupling]") {
  // Gas on the left of an interface moving at u through cells 0..9 of width 0.1; planes at
  // tⁿ and tⁿ⁺¹ only in the cells that hold the interface then (the others are estimated
  // by translation with the tⁿ interface velocity u, exact here).
  constexpr int NC = fluid::kNumCons;
  const Real dx = 0.1, rho = 1.3, p = 0.7, gamma = 1.4;
  for (const Real u : {0.4, -0.4})
    for (const Real x0 : {0.43, 0.499, 0.47}) {
      const Real dt = 0.2 * dx / std::fabs(u);
      const Real x1 = x0 + u * dt;
      testing::CutCell1D C(10, dt, dx);
      const Box<1> cells = C.cells, data = C.data;
      FArray<1> P0(data, 2, 0.0), P1(data, 2, 0.0), V(data, 3, 0.0), NT(data, 3, 0.0);
      forEachCell(data, [&](int i, int, int) {
        const Real xl = i * dx;
        auto frac = [&](Real x) { return std::clamp((x - xl) / dx, 0.0, 1.0); };
        C.l0.view()(i, 0, 0) = frac(x0);
        C.l1.view()(i, 0, 0) = frac(x1);
        if (x0 > xl && x0 < xl + dx) {
          P0.view()(i, 0, 0, 0) = 1;
          P0.view()(i, 0, 0, 1) = x0 - xl;
        }
        if (x1 > xl && x1 < xl + dx) {
          P1.view()(i, 0, 0, 0) = 1;
          P1.view()(i, 0, 0, 1) = x1 - xl;
        }
        V.view()(i, 0, 0, 0) = u;
      });
      spaceTimeApertures<1>(cells, inputs1D(P0, P1, C.l0, C.l1, V, dt, dx), {C.A.view()}, C.AB.view(), NT.view());
      const ConstView A = C.A.view(), AB = C.AB.view();
      INFO("u " << u << ", x0 " << x0 << " -> " << x1);
      // Faces: the time each is on the gas side.
      forEachCell(surroundingNodes(cells, 0), [&](int i, int, int) {
        const Real xf = i * dx;
        Real covered;
        if (xf <= std::min(x0, x1)) covered = dt;
        else if (xf >= std::max(x0, x1)) covered = 0;
        else covered = u > 0 ? dt - (xf - x0) / u : (xf - x0) / u;
        CHECK(std::fabs(A(i, 0, 0) - covered) <= 8 * kEps * dt);
      });
      // Eq. (47) in 1D: A^B = |A_{i−½} − A_{i+½}|, the time the interface spends in the cell.
      forEachCell(cells, [&](int i, int, int) {
        const Real lo = std::max(std::min(x0, x1), i * dx), hi = std::min(std::max(x0, x1), (i + 1) * dx);
        const Real inCell = hi > lo ? (hi - lo) / std::fabs(u) : 0;
        CHECK(std::fabs(AB(i, 0, 0) - inCell) <= 8 * kEps * dt);
        if (inCell > 0) CHECK(NT.view()(i, 0, 0, 0) == 1.0);  // ñ out of the gas: +x
      });
      // The cut-cell update with these apertures keeps the uniform gas uniform.
      Real Us[NC], Fs[NC], fb[NC];
      testing::eulerState(rho, u, p, gamma, Us, Fs);
      fluidBoundaryFlux(materials::Vec3::UnitX(), p, materials::Vec3(u, 0, 0), fb);
      forEachCell(data, [&](int i, int, int) {
        for (int n = 0; n < NC; ++n) {
          C.U0.view()(i, 0, 0, n) = Us[n];
          C.FB.view()(i, 0, 0, n) = fb[n];
        }
      });
      forEachCell(C.faces, [&](int i, int, int) {
        for (int n = 0; n < NC; ++n) C.F.view()(i, 0, 0, n) = Fs[n];
      });
      C.run();
      forEachCell(cells, [&](int i, int, int) {
        if (!(C.l1.view()(i, 0, 0) > 0)) return;
        for (int n = 0; n < NC; ++n)
          CHECK(std::fabs(C.U1.view()(i, 0, 0, n) - Us[n]) <= 64 * kEps * (std::fabs(Us[n]) + std::fabs(Fs[n]) * dt / dx));
      });
    }
}

TEST_CASE("apertures: an interface resting on a face lets neither phase through", "[coupling]") {
  // Cells 0..4 full of the phase, 5..9 empty, no planes: face 5 is the interface.
  const Box<1> cells(IntVect<1>::zero(), IntVect<1>::uniform(9)), data = grow(cells, 2);
  for (int phase = 0; phase < 2; ++phase) {
    FArray<1> P(data, 2, 0.0), L(data, 1, 0.0), V(data, 3, 0.0);
    FArray<1> A(surroundingNodes(cells, 0), 1, 0.0), AB(data, 1, 0.0), NT(data, 3, 0.0);
    forEachCell(data, [&](int i, int, int) { L.view()(i, 0, 0) = ((i <= 4) == (phase == 0)) ? 1.0 : 0.0; });
    spaceTimeApertures<1>(cells, inputs1D(P, P, L, L, V, 0.01, 0.1), {A.view()}, AB.view(), NT.view());
    CHECK(A.view()(5, 0, 0) == 0);
    CHECK(A.view()(phase == 0 ? 3 : 7, 0, 0) == 0.01);
    // Eq. (47) then sees the boundary in the full cell next to the face.
    CHECK(AB.view()(phase == 0 ? 4 : 5, 0, 0) == 0.01);
  }
}
