// The solid's linearized stick Riemann solver (src/solid/riemann/LinearStick.hpp): the
// stick conditions it imposes, its closed form for shear, its symmetry, and its
// convergence to the exact uniaxial-strain oracle (reference/) as the jump vanishes.
#include <catch2/catch.hpp>

#include <cmath>

#include "PointState.hpp"
#include "Riemann.hpp"
#include "SolidCurve.hpp"
#include "solid_test_helpers.hpp"
#include "materials/ElasticSolid.hpp"
#include "materials/Presets.hpp"
#include "solid/riemann/LinearStick.hpp"

using namespace cesf;
using namespace cesf::solid;
namespace ref = cesf::reference;

namespace {

using testing::copperAt;
using testing::copperSpec;

/// The face side of a state for faces normal to x.
AcousticSide side(const materials::ElasticPlasticSolid& m, const ref::PointState& s) {
  const materials::AcousticModes a = m.acousticModes(ref::toSolidState(s), Vec3::UnitX());
  AcousticSide r;
  r.rho = s.rho;
  r.v = s.v;
  r.t = s.sigma.col(0);
  r.lam = a.speeds;
  r.X = a.vectors;
  return r;
}

}  // namespace

TEST_CASE("solid stick solver: continuous velocity and traction, from the acoustic waves", "[solid][riemann]") {
  const materials::ElasticPlasticSolid cu(materials::copperSolid());
  // A deformed, sheared left state and a compressed right state moving obliquely.
  Mat3 gl = Mat3::Identity();
  gl(0, 1) = 0.01;
  gl(1, 0) = -0.004;
  gl(2, 2) = 1.003;
  const ref::PointState l = ref::solidStateZeroThermal(materials::copperSolid(), Vec3(0.02, 0.01, -0.005), gl,
                                                       Mat3::Identity(), 0.0);
  const ref::PointState r = copperAt(1.004, Vec3(-0.03, 0.0, 0.02));
  const AcousticSide L = side(cu, l), R = side(cu, r);
  const StickStar s = stickStar(L, R);
  // Each side's star state, rebuilt from its own waves (eq. 140 with the columns of
  // eq. 138): velocity ±X Λ c, traction ρ X Λ² c. Both must meet (stick, eq. 132). The
  // 3×3 solve leaves round-off of order 1e-16 × cond(Z_L + Z_R) ≈ 1e-15 relative.
  const Vec3 vL = L.v + L.X * L.lam.cwiseProduct(s.cL), vR = R.v - R.X * R.lam.cwiseProduct(s.cR);
  const Vec3 tL = L.t + L.rho * (L.X * L.lam.cwiseProduct(L.lam).cwiseProduct(s.cL));
  const Vec3 tR = R.t + R.rho * (R.X * R.lam.cwiseProduct(R.lam).cwiseProduct(s.cR));
  const Real vs = (L.v - R.v).norm(), ts = (L.t - R.t).norm() + L.rho * L.lam(0) * vs;
  CHECK((vL - s.v).norm() <= 1e-13 * vs);
  CHECK((vR - s.v).norm() <= 1e-13 * vs);
  CHECK((tL - s.t).norm() <= 1e-13 * ts);
  CHECK((tR - s.t).norm() <= 1e-13 * ts);
}

TEST_CASE("solid stick solver: the closed form of a shear problem at the undeformed state", "[solid][riemann]") {
  // Undeformed copper: X_ac = I (x longitudinal, y and z shear of equal speed c_s), so
  // the three conditions decouple. For a tangential velocity jump alone the shear waves
  // carry v*_y = ½(v_yL + v_yR) and σ*_xy = ½ρc_s(v_yR − v_yL), v*_x = σ*_xx = 0.
  const materials::ElasticPlasticSolid cu(materials::copperSolid());
  const ref::PointState l = copperAt(1.0, Vec3(0, -0.01, 0)), r = copperAt(1.0, Vec3(0, 0.03, 0));
  const AcousticSide L = side(cu, l), R = side(cu, r);
  REQUIRE(std::fabs(L.lam(1) - L.lam(2)) <= 1e-12 * L.lam(1));  // the coincident shear pair
  const StickStar s = stickStar(L, R);
  const Real cs = L.lam(1), Zs = L.rho * cs;
  // The undeformed state's stress is zero to round-off of the model (|σ| ≤ 1e-12 GPa
  // against ρc_s·Δv ≈ 0.7 GPa here).
  CHECK(s.v(1) == Approx(0.01).epsilon(1e-12));
  CHECK(s.t(1) == Approx(0.5 * Zs * 0.04).epsilon(1e-12));
  CHECK(std::fabs(s.v(0)) <= 1e-14);
  CHECK(std::fabs(s.t(0)) <= 1e-11);
  CHECK(std::fabs(s.v(2)) <= 1e-14);
  // The shear waves' amplitudes: the y-polarized wave of each side, none longitudinal.
  CHECK(std::fabs(s.cL(0)) <= 1e-14);
  CHECK(std::fabs(s.cR(0)) <= 1e-14);
}

TEST_CASE("solid stick solver: mirror symmetry of a symmetric impact", "[solid][riemann]") {
  const materials::ElasticPlasticSolid cu(materials::copperSolid());
  const Real u = 0.01;
  const AcousticSide L = side(cu, copperAt(1.0, Vec3(u, 0.002, 0))), R = side(cu, copperAt(1.0, Vec3(-u, 0.002, 0)));
  const StickStar s = stickStar(L, R);
  CHECK(std::fabs(s.v(0)) <= 1e-15);  // round-off of the solve, |v| ≈ 1e-2
  CHECK(s.v(1) == Approx(0.002).epsilon(1e-13));
  CHECK(s.t(0) == Approx(-L.rho * L.lam(0) * u).epsilon(1e-12));  // acoustic: σ* = −ρc_L u
  CHECK((s.cL - s.cR).norm() <= 1e-13 * s.cL.norm());
}

TEST_CASE("solid stick solver: second order in the jump against the exact uniaxial oracle", "[solid][riemann]") {
  // Copper at rest against copper with g = (1 + ε/5)·I moving at −ε km/s: elastic
  // waves only for these strengths (ε ≤ 4e-3, far below the Hugoniot elastic limit).
  // The oracle's v* and σ*_xx are exact; the linearization's error is O(ε²) relative to
  // the O(ε) jump, so the relative error halves at each halving of ε.
  const materials::ElasticPlasticSolid cu(materials::copperSolid());
  const ref::MaterialSpec spec = copperSpec();
  const Real eps[] = {4e-3, 2e-3, 1e-3};
  Real ev[3], es[3];
  for (int k = 0; k < 3; ++k) {
    const ref::PointState l = copperAt(1.0, Vec3::Zero()), r = copperAt(1.0 + 0.2 * eps[k], Vec3(-eps[k], 0, 0));
    const ref::RiemannSolution exact = ref::solveRiemann(spec, l, spec, r, 0.0);
    const StickStar s = stickStar(side(cu, l), side(cu, r));
    const Real vScale = eps[k], sScale = std::fabs(exact.interfaceStress());
    ev[k] = std::fabs(s.v(0) - exact.interfaceVelocity()) / vScale;
    es[k] = std::fabs(s.t(0) - exact.interfaceStress()) / sScale;
    INFO("eps " << eps[k] << ": v* " << s.v(0) << " vs " << exact.interfaceVelocity() << ", sigma* " << s.t(0)
                << " vs " << exact.interfaceStress());
    CHECK(ev[k] < 0.02);  // a few per cent at the strongest: the linearization is close
    CHECK(es[k] < 0.02);
  }
  for (int k = 0; k < 2; ++k) {
    INFO("relative errors " << ev[k] << " -> " << ev[k + 1] << ", " << es[k] << " -> " << es[k + 1]);
    // The next term of the error is O(ε) relative to the leading one: the observed order
    // is 1 within a few times ε, far inside 0.05.
    CHECK(std::log2(ev[k] / ev[k + 1]) == Approx(1.0).margin(0.05));
    CHECK(std::log2(es[k] / es[k + 1]) == Approx(1.0).margin(0.05));
  }
}
