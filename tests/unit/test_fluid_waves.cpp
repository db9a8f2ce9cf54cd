// Smooth convergence of the fluid phase (sound and entropy waves through periodic 2D and
// 3D boxes, obliquely) and the Table I gas detonation speed.
#include <catch2/catch.hpp>

#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "fluid_test_helpers.hpp"
#include "materials/Detonation.hpp"
#include "materials/IdealGas.hpp"
#include "materials/Presets.hpp"

using namespace cesf;
using cesf::testing::FluidRun;
using materials::Vec3;

namespace {

std::string waveDeck(int dim, int n, const std::string& wave, const std::string& k, const std::string& v,
                     const std::string& recon) {
  return cesf::testing::gasDeck(dim, cesf::testing::unitGrid(dim, n, "periodic", "periodic"),
                                fmt::format("reconstruction = \"{}\"", recon),
                                fmt::format(R"([fluid.init]
kind = "wave"
wave = "{}"
amplitude = 1e-5
wavevector = {}
rho = 1.0
p = 0.7142857142857143
v = {}
)",
                                            wave, k, v));
}

// L1 error of ρ against the exact linear wave after time t, relative to the amplitude.
template <int D>
Real waveError(int n, const std::string& wave, const std::string& k, const std::string& v, Real t,
               const std::string& recon = "ppm") {
  FluidRun<D> run(waveDeck(D, n, wave, k, v, recon));
  run.runTo(t);
  const fluid::LinearWave w = fluid::linearWave(run.deck, *run.eos);
  LevelData<D> exact(run.layout, fluid::kNumCons, 0);
  fluid::fillCellAverages<D>(exact, *run.eos, [&](const Vec3& x) { return w.at(x, t); });
  Real err = 0;
  const Real vol = run.domain.cellVolume();
  for (int l = 0; l < run.U.numLocal(); ++l) {
    const auto a = run.U[l].constView(), b = exact[l].constView();
    forEachCell(run.U.validBox(l), [&](int i, int j, int k2) {
      err += std::fabs(a(i, j, k2, fluid::URHO) - b(i, j, k2, fluid::URHO)) * vol;
    });
  }
  return err / (w.amplitude * w.background.rho);
}

}  // namespace

TEST_CASE("fluid: an oblique sound wave converges at second order in 2D and 3D", "[fluid][waves]") {
  // c0 = 1; in 2D k = 2π(1, 1): one period is 1/√2; in 3D k = 2π(1, 1, 1), period 1/√3.
  const Real e16 = waveError<2>(16, "sound", "[1, 1, 0]", "[0, 0, 0]", 1 / std::sqrt(2.0));
  const Real e32 = waveError<2>(32, "sound", "[1, 1, 0]", "[0, 0, 0]", 1 / std::sqrt(2.0));
  const Real e64 = waveError<2>(64, "sound", "[1, 1, 0]", "[0, 0, 0]", 1 / std::sqrt(2.0));
  const Real o2 = std::log2(e32 / e64);
  std::cout << fmt::format("2D sound wave L1/eps: {:.3e} {:.3e} {:.3e}, order {:.2f} {:.2f}\n", e16, e32, e64,
                           std::log2(e16 / e32), o2);
  // The issue asks for at least 1.9 (a second-order scheme in the asymptotic range).
  CHECK(o2 >= 1.9);
  const Real f16 = waveError<3>(16, "sound", "[1, 1, 1]", "[0, 0, 0]", 1 / std::sqrt(3.0));
  const Real f32 = waveError<3>(32, "sound", "[1, 1, 1]", "[0, 0, 0]", 1 / std::sqrt(3.0));
  const Real o3 = std::log2(f16 / f32);
  std::cout << fmt::format("3D sound wave L1/eps: {:.3e} {:.3e}, order {:.2f}\n", f16, f32, o3);
  CHECK(o3 >= 1.9);
}

TEST_CASE("fluid: an entropy wave carried obliquely converges at second order", "[fluid][waves]") {
  // Two periods in y: at 32 cells per domain the quadratic limiter (69a) still clips the
  // smooth extrema of the density (order 1.77 from 32 to 64); 64 → 128 is asymptotic.
  const Real e64 = waveError<2>(64, "entropy", "[1, 2, 0]", "[1.0, 0.5, 0]", 0.5);
  const Real e128 = waveError<2>(128, "entropy", "[1, 2, 0]", "[1.0, 0.5, 0]", 0.5);
  const Real o = std::log2(e64 / e128);
  std::cout << fmt::format("2D entropy wave L1/eps: {:.3e} {:.3e}, order {:.2f}\n", e64, e128, o);
  CHECK(o >= 1.9);
}

TEST_CASE("fluid: the Table I gas detonates at the Chapman-Jouguet speed", "[fluid][detonation]") {
  // Table I gas at rest (Table II state) on [0, 40] mm; the first 1 mm already burnt
  // (E := E + Q, Q := 0, as the paper's cylinder ignition); a wall at x = 0.
  const auto gp = materials::pbx9404LikeGas();
  const Real rho = 1.84, e0 = 2.938e-5, Q = materials::kPbx9404HeatOfReaction;
  const Real p0 = (gp.gamma - 1) * rho * e0, pBurnt = (gp.gamma - 1) * rho * (e0 + Q);
  const std::string deck = fmt::format(R"(
[run]
dim = 1
t_end = 5.0
cfl = 0.8
physics = "fluid"
[grid]
cells = [800]
lo = [0.0]
hi = [40.0]
[boundary]
x_lo = "reflecting"
x_hi = "outflow"
[[material]]
name = "explosive"
model = "reacting-ideal-gas"
preset = "PBX-9404-like"
[fluid]
material = "explosive"
[fluid.init]
kind = "regions"
rho = {}
p = {}
Q = {}
[[fluid.init.region]]
rho = {}
p = {}
Q = 0.0
shape = {{ type = "half-space", normal = [1.0, 0, 0], offset = 1.0 }}
)",
                                       rho, p0, Q, rho, pBurnt);
  FluidRun<1> run(deck);
  // The front: where Q crosses Q0/2, interpolated between cell centres.
  auto front = [&]() {
    Real xPrev = 0, qPrev = 0, x = -1;
    bool first = true;
    run.forCells([&](const Vec3& c, const Real* u, const int*) {
      const Real q = u[fluid::URHOQ] / u[fluid::URHO];
      if (!first && x < 0 && qPrev < 0.5 * Q && q >= 0.5 * Q) x = xPrev + (c(0) - xPrev) * (0.5 * Q - qPrev) / (q - qPrev);
      xPrev = c(0);
      qPrev = q;
      first = false;
    });
    return x;
  };
  run.runTo(2.0);
  const Real x2 = front();
  run.runTo(4.0);
  const Real x4 = front();
  const materials::ReactingIdealGas eos(gp);
  const Real dcj = materials::chapmanJouguet(eos, rho, e0, Q).D;
  const Real speed = (x4 - x2) / 2.0;
  std::cout << fmt::format("detonation front {:.4f} mm at 2 us, {:.4f} mm at 4 us: speed {:.5f} km/s, D_CJ {:.5f}\n",
                           x2, x4, speed, dcj);
  CHECK(std::fabs(speed - dcj) <= 0.01 * dcj);  // the issue's acceptance: within 1 %
  // The leading shock (the last cell whose pressure is above 100 p0) travels with the
  // reaction: the instantaneous release has no reaction zone to resolve, so the shock
  // leads the Q front by a few cells of the shock's own smearing. 0.5 mm = 10 cells; a
  // shock decoupled from the burn (a numerical precursor) leads by millimetres.
  Real xShock = 0;
  run.forCells([&](const Vec3& c, const Real* u, const int*) {
    const Real r = u[fluid::URHO];
    Real v2 = 0;
    for (int a = 0; a < 3; ++a) v2 += (u[fluid::UMX + a] / r) * (u[fluid::UMX + a] / r);
    const Real e = u[fluid::UENER] / r - 0.5 * v2 - u[fluid::URHOQ] / r;
    if (eos.pressure(r, e) > 100 * p0) xShock = std::max(xShock, c(0));
  });
  INFO(fmt::format("leading shock {:.4f} mm, Q front {:.4f} mm", xShock, x4));
  CHECK(xShock - x4 <= 0.5);
  CHECK(xShock >= x4);
}

TEST_CASE("fluid: a density wave falling under a body force converges at second order", "[fluid][waves]") {
  // ρ = ρ₀(1 + ε sin 2πx), P uniform, v = 0 at t = 0, a body force g along x on a periodic
  // line: every parcel accelerates by g, so the exact solution is the initial wave moved by
  // ½gt² with v = gt and P unchanged. Its face states need the half-step source of eq. (86)
  // (+Δt/2·g in the traced velocities): without it the fluxes advect with the velocity of tⁿ
  // and the wave lags by Σ½gΔt² = ½gtΔt, a first-order error. ε = 0.1: an entropy wave is
  // exact at any amplitude.
  auto err = [](int n) {
    const std::string deck = waveDeck(1, n, "entropy", "[1, 0, 0]", "[0, 0, 0]", "ppm");
    const Real g = 2.0, t = 0.5, eps = 0.1;
    FluidRun<1> run(deck, {"fluid.body_force=[2.0, 0.0, 0.0]", "fluid.init.amplitude=0.1", "run.cfl=0.8"});
    run.runTo(t);
    const fluid::LinearWave w = fluid::linearWave(run.deck, *run.eos);
    LevelData<1> exact(run.layout, fluid::kNumCons, 0);
    fluid::fillCellAverages<1>(exact, *run.eos, [&](const Vec3& x) {
      fluid::GasState s = w.at(x - Vec3(0.5 * g * t * t, 0, 0), 0);
      s.v(0) = g * t;
      return s;
    });
    Real e = 0;
    for (int l = 0; l < run.U.numLocal(); ++l) {
      const auto a = run.U[l].constView(), b = exact[l].constView();
      forEachCell(run.U.validBox(l), [&](int i, int j, int k) {
        e += std::fabs(a(i, j, k, fluid::URHO) - b(i, j, k, fluid::URHO)) * run.domain.cellVolume();
      });
    }
    return e / eps;
  };
  const Real e64 = err(64), e128 = err(128), e256 = err(256);
  const Real o = std::log2(e128 / e256);
  std::cout << fmt::format("density wave under a body force L1/eps: {:.3e} {:.3e} {:.3e}, order {:.2f} {:.2f}\n",
                           e64, e128, e256, std::log2(e64 / e128), o);
  CHECK(o >= 1.8);  // second order, allowing PPM's clipping of the extrema (as for the entropy wave)
}
