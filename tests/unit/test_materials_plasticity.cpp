// Plastic return of eqs. (118)–(120) and the Hugoniot elastic limit.
#include <catch2/catch.hpp>

#include <cmath>

#include "materials/ElasticSolid.hpp"
#include "materials/Presets.hpp"
#include "test_materials_helpers.hpp"

using namespace cesf;
using namespace cesf::materials;
using namespace cesf::materials::testing;

namespace {

/// Principal deviatoric log elastic strains of the state, in the eigenbasis `axes`
/// of a reference state's b̄ᵉ (the return keeps those axes).
Vec3 logStrainsIn(const SolidState& s, const Mat3& axes) {
  const Mat3 Fe = ElasticPlasticSolid::elasticDeformation(s.g, s.Fp);
  const Mat3 b = Fe * Fe.transpose();
  const Mat3 bl = axes.transpose() * b * axes;  // diagonal when coaxial
  Vec3 e;
  for (int i = 0; i < 3; ++i) e(i) = 0.5 * std::log(bl(i, i));
  return (e.array() - e.mean()).matrix();
}

/// Uniaxial strain: 𝓕 = diag(λ, 1, 1), Fᵖ = I, 𝓔_t = 0.
SolidState uniaxial(const ElasticPlasticSolid& m, double lambda) {
  Mat3 F = Mat3::Identity();
  F(0, 0) = lambda;
  SolidState s;
  s.g = F.inverse();
  s.rho = m.params().rho0 / lambda;
  s.e = m.energyWithZeroThermal(s.g, s.Fp, 0.0);
  return s;
}

/// The compression λ at first yield in uniaxial strain (bisection to 1e-15) and σ_xx there.
double hugoniotElasticLimit(const ElasticPlasticSolid& m) {
  double lo = 0.9, hi = 1.0;  // f(lo) > 0, f(hi) < 0
  REQUIRE(m.yieldFunction(uniaxial(m, lo)) > 0);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (m.yieldFunction(uniaxial(m, mid)) > 0 ? lo : hi) = mid;
  }
  return -m.stress(uniaxial(m, 0.5 * (lo + hi)))(0, 0);
}

}  // namespace

TEST_CASE("plasticity: a state inside the yield surface is left untouched", "[materials]") {
  const ElasticPlasticSolid cu(copperSolid());
  // Elastic part 𝓕 Fᵖ⁻¹ = compression · small shear; Fᵖ ≠ I from earlier flow.
  const Mat3 Fp = plasticDeformation(0.1);
  const SolidState s = makeState(cu, deformation(1.2, 1e-3) * Fp, Fp, 0.3, 1e-4);
  REQUIRE(cu.yieldFunction(s) < 0);
  const PlasticReturn r = cu.plasticReturn(s);
  CHECK_FALSE(r.plastic);
  CHECK(r.dZeta == 0.0);
  CHECK(r.state.Fp == s.Fp);
  CHECK(r.state.kappa == s.kappa);
  CHECK(r.state.g == s.g);
  CHECK(r.state.e == s.e);
}

TEST_CASE("plasticity: return lands on f = 0 with det Fp = 1 and kappa by eq. 119b", "[materials]") {
  for (double beta : {0.0, 0.5, 1.0}) {
    SolidParams p = copperSolid();
    p.beta = beta;
    const ElasticPlasticSolid cu(p);
    for (double r : {0.8, 1.0, 1.6})
      for (double shear : {0.01, 0.05, 0.3})
        for (double plastic : {0.0, 0.2}) {
          const double kappa0 = plastic > 0 ? 0.5 : 0.0;
          // Trial elastic part Fᵉ = compression · shear (𝓕 = Fᵉ Fᵖ); shear 0.3 is a large trial strain.
          const Mat3 Fp = plasticDeformation(plastic);
          const SolidState s = makeState(cu, deformation(r, shear) * Fp, Fp, kappa0, 1e-4);
          INFO("beta = " << beta << ", r = " << r << ", shear = " << shear << ", plastic = " << plastic);
          REQUIRE(cu.yieldFunction(s) > 0);
          const PlasticReturn ret = cu.plasticReturn(s);
          const SolidState& n = ret.state;
          REQUIRE(ret.plastic);
          // eq. (120): f = 0 (checked with the full-tensor stress, not the solver's principal form).
          CHECK(std::abs(cu.yieldFunction(n)) <= 1e-12 * cu.flowStress(n.kappa));
          CHECK(std::abs(n.Fp.determinant() - 1.0) <= 1e-14);  // isochoric plastic flow
          CHECK(n.g == s.g);                                     // total deformation preserved
          CHECK(n.e == s.e);                                     // no energy source: plastic work → 𝓔_t
          CHECK(n.rho == s.rho);
          CHECK(cu.thermalEnergyFromTotal(n) > cu.thermalEnergyFromTotal(s));  // dissipation ≥ 0
          CHECK(n.kappa > s.kappa);
          // eq. (119b) integrated at fixed ρ: Δκ = sqrt(2/3)(ρ₀/ρ̃)Δζ, with Δζ measured
          // independently as the length of the change of the deviatoric log strains.
          const Mat3 FeTr = ElasticPlasticSolid::elasticDeformation(s.g, s.Fp);
          Mat3 Bt = FeTr * FeTr.transpose();
          const Eigen::SelfAdjointEigenSolver<Mat3> es(Bt);
          const Vec3 eTr = logStrainsIn(s, es.eigenvectors()), eNew = logStrainsIn(n, es.eigenvectors());
          const double dzeta = (eTr - eNew).norm();
          CHECK(dzeta == Approx(ret.dZeta).epsilon(1e-9));
          const double rhoTilde = p.rho0 * s.g.determinant();
          CHECK(n.kappa - s.kappa == Approx(std::sqrt(2.0 / 3.0) * p.rho0 / rhoTilde * ret.dZeta).epsilon(1e-13));
          // Flow direction (eq. 119a, backward Euler): ē_tr − ē ∥ dev σ(ē) in the principal axes.
          const Mat3 sd = deviator(es.eigenvectors().transpose() * cu.stress(n) * es.eigenvectors());
          const Vec3 N = sd.diagonal().normalized();
          CHECK((eTr - eNew).normalized().dot(N) == Approx(1.0).epsilon(1e-10));
          CHECK(sd.norm() == Approx(sd.diagonal().norm()).epsilon(1e-10));  // coaxial
          // A second return does nothing (round-off at most).
          const PlasticReturn again = cu.plasticReturn(n);
          CHECK(again.dZeta <= 1e-14);
          CHECK(ret.iterations <= 8);  // quadratic convergence from the radial-return guess
        }
  }
}

TEST_CASE("plasticity: uniaxial strain reproduces the Hugoniot elastic limit 0.492 GPa", "[materials]") {
  const SolidParams p = copperSolid();
  const ElasticPlasticSolid cu(p);
  const double smallStrain = (p.K0S + 4 * p.G0 / 3) / (2 * p.G0) * p.sigmaY;  // reading notes
  CHECK(smallStrain == Approx(0.492).epsilon(1e-3));
  // Finite-strain model vs the small-strain formula: the strain at yield is
  // ε ≈ σ_Y/(2G₀) = 2.5e-3, and the relative correction is O(K'₀S ε) ≈ 1.2 %.
  const double eps = p.sigmaY / (2 * p.G0);
  const double hel = hugoniotElasticLimit(cu);
  CHECK(std::abs(hel / smallStrain - 1) <= p.K0Sprime * eps);
  // The correction is first order in ε: with σ_Y / 1000 the gap shrinks ~1000×.
  SolidParams weak = p;
  weak.sigmaY = p.sigmaY / 1000;
  const ElasticPlasticSolid cuw(weak);
  const double helw = hugoniotElasticLimit(cuw);
  const double gap = hel / smallStrain - 1, gapw = helw / (smallStrain / 1000) - 1;
  CHECK(std::abs(gapw) <= p.K0Sprime * eps / 1000);
  CHECK(gapw / gap == Approx(1e-3).epsilon(0.05));  // next order: O(ε) relative to the first
}

TEST_CASE("plasticity: incremental uniaxial loading stays on the yield surface past the HEL", "[materials]") {
  const ElasticPlasticSolid cu(copperSolid());
  const double helStrain = cu.params().sigmaY / (2 * cu.params().G0);  // ≈ 2.45e-3 (small strain)
  SolidState s = uniaxial(cu, 1.0);
  bool yielded = false;
  double firstYieldStrain = 0;
  for (int k = 1; k <= 40; ++k) {
    const double lambda = 1.0 - 2.5e-4 * k;
    // Advance the total deformation, keep Fᵖ, κ and the thermal energy's entropy unchanged
    // (elastic step: isentropic), then return.
    SolidState t = s;
    Mat3 F = Mat3::Identity();
    F(0, 0) = lambda;
    const double dS = cu.entropy(s);
    t.g = F.inverse();
    t.rho = cu.params().rho0 / lambda;
    t.e = cu.energy(t.g, t.Fp, t.kappa, dS);
    const PlasticReturn r = cu.plasticReturn(t);
    if (r.plastic) {
      if (!yielded) firstYieldStrain = 1 - lambda;
      yielded = true;
      CHECK(std::abs(cu.yieldFunction(r.state)) <= 1e-12 * cu.flowStress(r.state.kappa));
    } else {
      CHECK_FALSE(yielded);  // once yielding in monotonic loading, every step is plastic
    }
    s = r.state;
  }
  REQUIRE(yielded);
  CHECK(firstYieldStrain >= helStrain * 0.97);  // first plastic step just after the (finite-strain) HEL strain
  CHECK(firstYieldStrain <= helStrain * 1.03 + 2.5e-4);
  CHECK(s.kappa > 0);
}
