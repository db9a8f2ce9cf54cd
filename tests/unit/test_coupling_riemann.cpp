// The interface frame (eqs. 123-126, 149-150) and the interface Riemann problems of §5.3
// (src/coupling/riemann/InterfaceRiemann.hpp): each pair against the exact oracle's
// interface velocity and normal stress (reference/), mirror symmetry, separation, and
// the diagnoses of bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "PointState.hpp"
#include "Riemann.hpp"
#include "GasCurve.hpp"
#include "core/Error.hpp"
#include "coupling/InterfaceFrame.hpp"
#include "coupling/riemann/InterfaceRiemann.hpp"
#include "materials/ElasticSolid.hpp"
#include "materials/Presets.hpp"
#include "solid/SolidPhysics.hpp"
#include "coupling/BoundaryFlux.hpp"
#include "solid_test_helpers.hpp"

using namespace cesf;
using namespace cesf::coupling;
namespace ref = cesf::reference;

namespace {

using testing::copperAt;
using testing::copperSpec;

constexpr Real kEps = std::numeric_limits<Real>::epsilon();

ref::MaterialSpec gasSpec(Real gamma) { return testing::inertGasSpec(gamma); }

ref::PointState gasAt(const ref::MaterialSpec& m, Real rho, Real u, Real p) {
  return ref::gasState(m.gas, rho, Vec3(u, 0, 0), p);
}

/// The interface side of an oracle point state (normal x, the frame is the grid's).
InterfaceSide sideOf(const ref::MaterialSpec& m, const ref::PointState& s) {
  if (m.kind == ref::MaterialSpec::Kind::Gas) {
    fluid::FaceState f;
    f.rho = s.rho;
    f.un = s.v(0);
    f.ut1 = s.v(1);
    f.ut2 = s.v(2);
    f.p = s.pressure();
    f.rhoe = f.p / (m.gas.gamma - 1);  // eq. (103)
    f.ks = m.gas.gamma * f.p;
    return fluidSide(f);
  }
  const materials::ElasticPlasticSolid cu(m.solid);
  const materials::AcousticModes a = cu.acousticModes(ref::toSolidState(s), Vec3::UnitX());
  solid::AcousticSide r;
  r.rho = s.rho;
  r.v = s.v;
  r.t = s.sigma.col(0);
  r.lam = a.speeds;
  r.X = a.vectors;
  return solidSide(r);
}

/// x → −x of a side in the frame: v_n, σ_nτ, σ_nω and the first row of X change sign.
InterfaceSide mirrored(InterfaceSide s) {
  s.v(0) = -s.v(0);
  s.t(1) = -s.t(1);
  s.t(2) = -s.t(2);
  s.X.row(0) = -s.X.row(0);
  return s;
}

}  // namespace

TEST_CASE("interface frame: R of eqs. 123-125 is a right-handed rotation with first row n", "[coupling]") {
  std::vector<Vec3> normals = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(),
                               -Vec3::UnitZ(), Vec3(1, 1, 1).normalized(), -Vec3(1, 1, 1).normalized(),
                               Vec3(1, -1, 1).normalized(), -Vec3(1, -1, 1).normalized(), Vec3(1, 1, 0).normalized(),
                               Vec3(0, 1, -1).normalized()};
  std::mt19937 gen(7);
  std::normal_distribution<Real> nd;
  for (int k = 0; k < 2000; ++k) normals.push_back(Vec3(nd(gen), nd(gen), nd(gen)).normalized());
  for (const Vec3& n : normals) {
    const Mat3 R = interfaceRotation(n);
    INFO("n = " << n.transpose());
    // Orthonormal to round-off (a few ε per entry), det +1, first row n.
    CHECK((R * R.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() <= 8 * kEps);
    CHECK(std::fabs(R.determinant() - 1) <= 8 * kEps);
    CHECK((R.row(0).transpose() - n).cwiseAbs().maxCoeff() == 0);
    // Eqs. (126) and (149): into the frame and back is the identity; R n = e_x.
    const Vec3 v(0.3, -1.2, 2.5);
    Mat3 A;
    A << 1.1, 0.2, -0.3, 0.05, 0.9, 0.4, -0.2, 0.1, 1.3;
    CHECK((fromFrame(R, toFrame(R, v)) - v).cwiseAbs().maxCoeff() <= 8 * kEps * 2.5);
    CHECK((tensorFromFrame(R, toFrame(R, A)) - A).cwiseAbs().maxCoeff() <= 16 * kEps * 1.3);
    CHECK((toFrame(R, n) - Vec3::UnitX()).cwiseAbs().maxCoeff() <= 8 * kEps);
  }
  CHECK_THROWS_AS(interfaceRotation(Vec3(1, 1, 0)), LogicError);
}

TEST_CASE("interface Riemann: solid against vacuum, second order in the jump against the oracle", "[coupling]") {
  // Copper with g = (1 + ε/5) I moving at +ε against vacuum on its right: σ* = 0 exactly
  // (eq. 127); v* of the linearization errs by O(ε²), so its error relative to the jump ε
  // halves with ε (order 1 within 0.05, as the stick solver's test).
  const ref::MaterialSpec cu = copperSpec(), vac{};
  const Real eps[] = {4e-3, 2e-3, 1e-3};
  Real e[3];
  for (int k = 0; k < 3; ++k) {
    const ref::PointState l = copperAt(1.0 + 0.2 * eps[k], Vec3(eps[k], 0, 0));
    const ref::RiemannSolution exact = ref::solveRiemann(cu, l, vac, ref::PointState{}, 0.0);
    const InterfaceStar s = solveInterface(sideOf(cu, l), vacuumSide());
    CHECK(s.t.cwiseAbs().maxCoeff() == 0);
    CHECK(!s.separated);
    e[k] = std::fabs(s.vn - exact.interfaceVelocity()) / eps[k];
    INFO("eps " << eps[k] << ": v* " << s.vn << " vs " << exact.interfaceVelocity());
    CHECK(e[k] < 0.02);
    // Mirror: vacuum on the left gives −v*.
    const InterfaceStar m = solveInterface(vacuumSide(), mirrored(sideOf(cu, l)));
    CHECK(std::fabs(m.vn + s.vn) <= 4 * kEps * std::fabs(s.vn));
  }
  for (int k = 0; k < 2; ++k) CHECK(std::log2(e[k] / e[k + 1]) == Approx(1.0).margin(0.05));
}

TEST_CASE("interface Riemann: an ideal gas against vacuum escapes at the exact speed", "[coupling]") {
  // P* = 0 (eq. 128) reached along the isentrope: v* = u + 2c/(γ − 1) for an ideal gas,
  // exact (the oracle's rarefaction to vacuum); round-off of a few operations.
  const ref::MaterialSpec g = gasSpec(1.4), vac{};
  const ref::PointState l = gasAt(g, 1.2, 0.3, 0.8);
  const ref::RiemannSolution exact = ref::solveRiemann(g, l, vac, ref::PointState{}, 0.0);
  const InterfaceStar s = solveInterface(sideOf(g, l), vacuumSide());
  const Real c = std::sqrt(1.4 * 0.8 / 1.2);
  INFO("v* " << s.vn << " vs " << exact.interfaceVelocity() << ", u + 5c = " << 0.3 + 5 * c);
  CHECK(std::fabs(s.vn - (0.3 + 5 * c)) <= 16 * kEps * (0.3 + 5 * c));
  CHECK(std::fabs(s.vn - exact.interfaceVelocity()) <= 1e-10 * (0.3 + 5 * c));
  CHECK(s.t.cwiseAbs().maxCoeff() == 0);
}

TEST_CASE("interface Riemann: solid against fluid (eq. 129) against the oracle, mirrored", "[coupling]") {
  // Copper at rest against an inert gas at rest at pressure p: the copper is loaded
  // elastically (its linearization errs by O(p²), relative O(p)), the gas expands by a
  // rarefaction far weaker than p (the two-shock curve errs by O(ΔP³)).
  const ref::MaterialSpec cu = copperSpec(), g = gasSpec(2.85);
  const Real ps[] = {0.4, 0.2, 0.1};
  Real ev[3], es[3];
  for (int k = 0; k < 3; ++k) {
    const ref::PointState l = copperAt(1.0, Vec3::Zero()), r = gasAt(g, 1.84, 0.0, ps[k]);
    const ref::RiemannSolution exact = ref::solveRiemann(cu, l, g, r, 0.0);
    const InterfaceStar s = solveInterface(sideOf(cu, l), sideOf(g, r));
    INFO("p " << ps[k] << ": v* " << s.vn << " vs " << exact.interfaceVelocity() << ", sigma* " << s.t(0) << " vs "
              << exact.interfaceStress() << " (" << s.iterations << " iterations)");
    ev[k] = std::fabs(s.vn - exact.interfaceVelocity()) / std::fabs(exact.interfaceVelocity());
    es[k] = std::fabs(s.t(0) - exact.interfaceStress()) / ps[k];
    CHECK(ev[k] < 0.01);
    CHECK(es[k] < 0.01);
    // The fluid side carries no shear (eq. 129) and both normal velocities agree.
    CHECK(s.t(1) == 0);
    CHECK(s.t(2) == 0);
    CHECK(std::fabs(s.vL(0) - s.vR(0)) <= 1e-11 * std::fabs(s.vn));
    // Mirror: the gas on the left, the solid on the right.
    const InterfaceStar m = solveInterface(mirrored(sideOf(g, r)), mirrored(sideOf(cu, l)));
    CHECK(std::fabs(m.vn + s.vn) <= 1e-11 * std::fabs(s.vn));
    CHECK(std::fabs(m.t(0) - s.t(0)) <= 1e-11 * std::fabs(s.t(0)));
  }
  for (int k = 0; k < 2; ++k) {
    INFO("relative errors " << ev[k] << " -> " << ev[k + 1] << ", " << es[k] << " -> " << es[k + 1]);
    CHECK(std::log2(ev[k] / ev[k + 1]) >= 0.9);
    CHECK(std::log2(es[k] / es[k + 1]) >= 0.9);
  }
}

TEST_CASE("interface Riemann: two gases (eq. 130) colliding are solved exactly", "[coupling]") {
  // Two shocks: the two-shock curve is the exact Hugoniot of the ideal gas, so v* and P*
  // agree with the oracle to the iteration's tolerance (1e-12 of the pressure scale).
  const ref::MaterialSpec a = gasSpec(2.85), b = gasSpec(1.4);
  const ref::PointState l = gasAt(a, 1.84, 0.5, 0.3), r = gasAt(b, 0.5, -0.4, 0.1);
  const ref::RiemannSolution exact = ref::solveRiemann(a, l, b, r, 0.0);
  const InterfaceStar s = solveInterface(sideOf(a, l), sideOf(b, r));
  INFO("v* " << s.vn << " vs " << exact.interfaceVelocity() << ", sigma* " << s.t(0) << " vs "
             << exact.interfaceStress());
  CHECK(std::fabs(s.vn - exact.interfaceVelocity()) <= 1e-10);
  CHECK(std::fabs(s.t(0) - exact.interfaceStress()) <= 1e-10 * std::fabs(exact.interfaceStress()));
  // Moving apart faster than they can expand: the sides separate, each against vacuum.
  const ref::PointState l2 = gasAt(a, 1.84, -3.0, 0.3), r2 = gasAt(b, 0.5, 3.0, 0.1);
  const InterfaceStar sep = solveInterface(sideOf(a, l2), sideOf(b, r2));
  CHECK(sep.separated);
  CHECK(sep.t.cwiseAbs().maxCoeff() == 0);
  CHECK(sep.vL(0) < sep.vR(0));
}

TEST_CASE("interface Riemann: a gas and a solid on a rigid wall, against the oracle's mirror problem",
          "[coupling]") {
  // A wall (v_n = 0) is the symmetry plane of the state against its mirror image.
  const ref::MaterialSpec g = gasSpec(2.85), cu = copperSpec();
  {
    const ref::PointState l = gasAt(g, 1.84, 0.2, 0.1);  // into the wall: a reflected shock, exact
    const ref::RiemannSolution exact = ref::solveRiemann(g, l, g, ref::mirror(l), 0.0);
    const InterfaceStar s = solveInterface(sideOf(g, l), rigidSide());
    CHECK(s.vn == Approx(0.0).margin(1e-12));
    CHECK(std::fabs(s.t(0) - exact.interfaceStress()) <= 1e-10 * std::fabs(exact.interfaceStress()));
    const InterfaceStar m = solveInterface(rigidSide(), mirrored(sideOf(g, l)));
    CHECK(std::fabs(m.t(0) - s.t(0)) <= 1e-12 * std::fabs(s.t(0)));
  }
  {
    // Away from the wall faster than the escape speed 2c/(γ − 1): the gas separates.
    const Real c = std::sqrt(2.85 * 0.1 / 1.84);
    const InterfaceStar s = solveInterface(sideOf(g, gasAt(g, 1.84, -1.2 * 2 * c / 1.85, 0.1)), rigidSide());
    CHECK(s.separated);
  }
  {
    const Real eps = 1e-3;
    const ref::PointState l = copperAt(1.0, Vec3(eps, 0, 0));  // copper into the wall
    const ref::RiemannSolution exact = ref::solveRiemann(cu, l, cu, ref::mirror(l), 0.0);
    const InterfaceStar s = solveInterface(sideOf(cu, l), rigidSide());
    CHECK(s.vn == Approx(0.0).margin(1e-15));
    CHECK(std::fabs(s.t(0) - exact.interfaceStress()) <= 0.01 * std::fabs(exact.interfaceStress()));
    // Copper moving away from the wall would need tension: it separates.
    const InterfaceStar away = solveInterface(sideOf(cu, copperAt(1.0, Vec3(-eps, 0, 0))), rigidSide());
    CHECK(away.separated);
  }
}

TEST_CASE("interface Riemann: solid-solid slip (eq. 131) and stick (eq. 132)", "[coupling]") {
  const ref::MaterialSpec cu = copperSpec();
  const InterfaceSide l = sideOf(cu, copperAt(1.0, Vec3(1e-3, 0, 0)));
  const InterfaceSide r = sideOf(cu, copperAt(1.0 + 2e-4, Vec3(-1e-3, 0, 0)));
  // Uniaxial data carry no shear: slip and stick give the same normal solution (the
  // normal and shear equations decouple for these axis-aligned isotropic states).
  const InterfaceStar stick = solveInterface(l, r, SolidContact::Stick);
  const InterfaceStar slip = solveInterface(l, r, SolidContact::Slip);
  CHECK(std::fabs(slip.t(0) - stick.t(0)) <= 1e-12 * std::fabs(stick.t(0)));
  CHECK(std::fabs(slip.vn - stick.vn) <= 1e-12 * 1e-3);
  // With a tangential velocity jump: stick makes the velocities equal and carries shear,
  // slip keeps them apart and carries none.
  InterfaceSide ls = l;
  ls.v(1) = 2e-3;
  const InterfaceStar st2 = solveInterface(ls, r, SolidContact::Stick);
  const InterfaceStar sl2 = solveInterface(ls, r, SolidContact::Slip);
  CHECK(std::fabs(st2.vL(1) - st2.vR(1)) <= 4 * kEps * 2e-3);
  CHECK(std::fabs(st2.t(1)) > 1e-3);  // ρ c_s Δv_t/2 ≈ 8.93 · 2.3 · 1e-3 GPa
  CHECK(sl2.t(1) == 0);
  CHECK(std::fabs(sl2.vL(1) - 2e-3) <= 4 * kEps * 2e-3);
  CHECK(sl2.vR(1) == 0);
  CHECK(std::fabs(sl2.t(0) - slip.t(0)) <= 1e-12 * std::fabs(slip.t(0)));
  // Pulled apart: slip separates, stick sustains the tension.
  const InterfaceSide a = sideOf(cu, copperAt(1.0, Vec3(-1e-3, 0, 0))), b = sideOf(cu, copperAt(1.0, Vec3(1e-3, 0, 0)));
  CHECK(solveInterface(a, b, SolidContact::Slip).separated);
  const InterfaceStar pulled = solveInterface(a, b, SolidContact::Stick);
  CHECK(!pulled.separated);
  CHECK(pulled.t(0) > 0);
}

TEST_CASE("interface Riemann: bad sides are named", "[coupling]") {
  const ref::MaterialSpec g = gasSpec(2.85);
  InterfaceSide bad = sideOf(g, gasAt(g, 1.84, 0.0, 0.1));
  bad.ks = -1;
  try {
    solveInterface(bad, vacuumSide());
    FAIL("no error");
  } catch (const RunError& e) {
    const std::string w = e.what();
    CHECK(w.find("fluid side is not admissible") != std::string::npos);
    CHECK(w.find("rho c^2 = -1") != std::string::npos);
    CHECK(w.find("right: vacuum") != std::string::npos);
  }
  CHECK_THROWS_AS(solveInterface(vacuumSide(), rigidSide()), RunError);
}

namespace {

/// A deformed, plastically strained, moving copper state with work hardening.
materials::SolidState deformedCopper(const materials::ElasticPlasticSolid& m) {
  materials::SolidState s;
  s.g << 1.01, 0.02, -0.01, 0.015, 0.99, 0.005, -0.02, 0.01, 1.005;
  s.Fp << 1.002, 0.001, 0, -0.001, 0.999, 0.0005, 0, 0.0003, 0.999;
  s.Fp /= std::cbrt(s.Fp.determinant());
  s.rho = m.referenceDensity() * (s.Fp * s.g).determinant();
  s.v = Vec3(0.3, -0.2, 0.1);
  s.kappa = 1e-3;
  s.e = m.energyWithZeroThermal(s.g, s.Fp, s.kappa) + 1e-3;
  return s;
}

}  // namespace

TEST_CASE("boundary flux (eq. 151): the flux of eq. 93 less v_n U on a material interface", "[coupling]") {
  // On a surface moving with the material (v_s = v_n), F^B = F_n(U) − v_n U. F_x(U) is
  // the solid's own face flux with equal states on both sides (the Riemann solution is
  // then the state itself): the two differ by round-off of the same products.
  const materials::ElasticPlasticSolid m(materials::copperSolid());
  const materials::SolidState s = deformedCopper(m);
  const auto model = std::make_shared<materials::ElasticPlasticSolid>(materials::copperSolid());
  const solid::SolidPhysics phys(model, solid::SolidOptions{});
  Real q[solid::kNumPrim], a[solid::kNumSolidAux], U[solid::kNumCons], F[solid::kNumCons], FB[solid::kNumCons];
  const Mat3 sigma = m.stress(s);
  solid::storePrimitive(s, sigma.col(0), q);
  solid::solidAux(m, s, 1, a);
  phys.primToCons(q, U);
  hydro::RowsIn<solid::kNumPrim> qr;
  hydro::RowsIn<solid::kNumSolidAux> ar;
  hydro::RowsOut<solid::kNumCons> fr;
  for (int c = 0; c < solid::kNumPrim; ++c) qr[c] = q + c;
  for (int c = 0; c < solid::kNumSolidAux; ++c) ar[c] = a + c;
  for (int c = 0; c < solid::kNumCons; ++c) fr[c] = F + c;
  phys.fluxRow(0, 1, qr, ar, qr, ar, fr);
  solidBoundaryFlux(Vec3::UnitX(), sigma.col(0), s.v, s.g, FB);
  for (int c = 0; c < solid::kNumCons; ++c) {
    INFO("component " << c << ": F^B " << FB[c] << ", F_x - v_x U " << F[c] - s.v(0) * U[c]);
    const Real scale = std::fabs(F[c]) + std::fabs(s.v(0) * U[c]) + 1e-300;
    CHECK(std::fabs(FB[c] - (F[c] - s.v(0) * U[c])) <= 64 * kEps * scale);
  }
  // Rotation (eqs. 149-150): momentum rows rotate as a vector, the g rows as a tensor.
  const Mat3 Q = interfaceRotation(Vec3(0.3, -0.5, 0.8).normalized()).transpose();
  Real FQ[solid::kNumCons];
  solidBoundaryFlux(Q * Vec3::UnitX(), Q * sigma.col(0), Q * s.v, Q * s.g * Q.transpose(), FQ);
  const Vec3 mom(FB[solid::UMX], FB[solid::UMY], FB[solid::UMZ]), momQ(FQ[solid::UMX], FQ[solid::UMY], FQ[solid::UMZ]);
  CHECK((momQ - Q * mom).cwiseAbs().maxCoeff() <= 16 * kEps * mom.norm());
  CHECK(std::fabs(FQ[solid::UENER] - FB[solid::UENER]) <= 16 * kEps * sigma.col(0).norm() * s.v.norm());
  Mat3 G, GQ;
  for (int b = 0; b < 3; ++b)
    for (int mu = 0; mu < 3; ++mu) {
      G(mu, b) = FB[solid::UG + solid::tensorEntry(mu, b)];
      GQ(mu, b) = FQ[solid::UG + solid::tensorEntry(mu, b)];
    }
  CHECK((GQ - Q * G * Q.transpose()).cwiseAbs().maxCoeff() <= 32 * kEps * G.cwiseAbs().maxCoeff());
  // A fluid: F^B = (0, P n, P v_n, 0), the Euler flux less v_n U.
  Real Ff[fluid::kNumCons];
  const Vec3 n = Vec3(1, 2, -2) / 3.0, v(0.4, 0.1, -0.3);
  fluidBoundaryFlux(n, 0.7, v, Ff);
  CHECK(Ff[fluid::URHO] == 0);
  CHECK(Ff[fluid::UMY] == 0.7 * n(1));
  CHECK(Ff[fluid::UENER] == Approx(0.7 * n.dot(v)).epsilon(4 * kEps));
}

TEST_CASE("starred solid state: the model's traction of g* and e* is the solver's to second order",
          "[coupling]") {
  // Copper released against vacuum: t* = 0. The starred g and 𝓔 (eq. 140 with eq. 138)
  // put back into the model give a traction O(ε²) (the linearization's error), and a
  // density ρ₀ det g* equal to the ρ row's ρ* (eq. 96) to round-off: det is linear in
  // the one column of g that changes, and the ρ row is that linear term.
  const materials::ElasticPlasticSolid m(materials::copperSolid());
  const ref::MaterialSpec cu = copperSpec();
  Real r[2], d[2];
  const Real eps[] = {2e-3, 1e-3};
  for (int k = 0; k < 2; ++k) {
    const ref::PointState l = copperAt(1.0 + 0.2 * eps[k], Vec3::Zero());
    const InterfaceStar st = solveInterface(sideOf(cu, l), vacuumSide());
    const materials::SolidState s0 = ref::toSolidState(l);
    const materials::AcousticModes a = m.acousticModes(s0, Vec3::UnitX());
    materials::SolidState s = s0;
    s.g = starredG(s0.g, a.vectors, st.cL);
    s.e = starredEnergy(s0.e, s0.rho, m.stress(s0).col(0), a.vectors, st.cL);
    s.rho = st.rhoL;
    const Vec3 t = m.stress(s).col(0);
    r[k] = t.norm() / std::fabs(m.stress(s0)(0, 0));  // relative to the released traction
    d[k] = std::fabs(m.referenceDensity() * s.g.determinant() - st.rhoL) / (s0.rho - st.rhoL);
    INFO("eps " << eps[k] << ": |t(g*, e*)| / |t| = " << r[k] << ", density mismatch " << d[k]);
    CHECK(r[k] < 0.01);
    CHECK(d[k] < 1e-10);
  }
  CHECK(std::log2(r[0] / r[1]) == Approx(1.0).margin(0.1));
}

TEST_CASE("interface velocity (eq. 153): v*_n and the density-weighted tangential average", "[coupling]") {
  const ref::MaterialSpec cu = copperSpec(), g = gasSpec(2.85);
  ref::PointState l = copperAt(1.0, Vec3(0, 0.1, 0)), r = gasAt(g, 1.84, 0.0, 0.2);
  r.v(1) = -0.2;
  const ref::RiemannSolution exact = ref::solveRiemann(cu, copperAt(1.0, Vec3::Zero()), g, gasAt(g, 1.84, 0.0, 0.2), 0.0);
  const InterfaceStar s = solveInterface(sideOf(cu, l), sideOf(g, r));
  // The starred densities: the gas's behind its rarefaction (ΔP/P = 0.023) against the
  // oracle's state right of the contact, within the two-shock curve's (ΔP/P)³ ≈ 1.2e-5
  // plus the 1/γ part of P*'s own error (3e-5 of P*, from the solid's linearization):
  // 5e-5; the copper's against the oracle's left of it (linearization, 1 % of its jump).
  const Real us = exact.interfaceVelocity();
  const ref::PointState gasStar = exact.sample(us + 1e-9), cuStar = exact.sample(us - 1e-9);
  INFO("rho* gas " << s.rhoR << " vs " << gasStar.rho << ", copper " << s.rhoL << " vs " << cuStar.rho);
  CHECK(std::fabs(s.rhoR - gasStar.rho) <= 5e-5 * gasStar.rho);
  CHECK(std::fabs(s.rhoL - cuStar.rho) <= 0.01 * std::fabs(cuStar.rho - 8.93));
  const Vec3 vi = interfaceVelocity(s);
  CHECK(vi(0) == s.vn);
  CHECK(vi(1) == Approx((s.rhoL * 0.1 + s.rhoR * -0.2) / (s.rhoL + s.rhoR)).epsilon(1e-14));
  // Vacuum on one side: the material side's velocity; separated sides have no common one.
  const InterfaceStar v = solveInterface(sideOf(cu, l), vacuumSide());
  CHECK(interfaceVelocity(v) == v.vL);
  const ref::PointState away = gasAt(g, 1.84, 3.0, 0.2);
  CHECK_THROWS_AS(interfaceVelocity(solveInterface(sideOf(cu, l), sideOf(g, away))), LogicError);
}
