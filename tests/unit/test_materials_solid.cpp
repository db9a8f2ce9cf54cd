// Elastically isotropic solid (eqs. 101, 107–122): stress against differences of the
// energy, reference-state moduli, hydrostat, objectivity, temperature, invalid states.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "materials/ElasticSolid.hpp"
#include "materials/Presets.hpp"
#include "test_materials_helpers.hpp"

using namespace cesf;
using namespace cesf::materials;
using namespace cesf::materials::testing;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Eq. (101) by central differences of the fundamental equation 𝓔(g, Fᵖ, κ, S):
/// σ_μβ = −ρ Σ_γ ∂𝓔/∂g_γβ g_γμ, and a per-entry error bound derived from the step:
/// truncation ≈ |D(2h) − D(h)|/3 · 2 (Richardson: D(h) = D + ch² + …, the factor 2 is
/// headroom for the O(h⁴) term) plus round-off 16 ε 𝓔_scale / h.
void stressByDifferences(const ElasticPlasticSolid& m, const SolidState& s, double dS, Mat3& sigma, Mat3& bound) {
  const double h = 1e-5;
  const double escale = 4.0 + std::abs(s.e) + 1.0;  // |𝓔_h| offset scale ≈ 3.94 kJ/g, plus the state's energy
  Mat3 D, err;
  for (int c = 0; c < 3; ++c)
    for (int b = 0; b < 3; ++b) {
      auto diff = [&](double hh) {
        Mat3 gp = s.g, gm = s.g;
        gp(c, b) += hh;
        gm(c, b) -= hh;
        return (m.energy(gp, s.Fp, s.kappa, dS) - m.energy(gm, s.Fp, s.kappa, dS)) / (2 * hh);
      };
      const double d1 = diff(h), d2 = diff(2 * h);
      D(c, b) = d1;
      err(c, b) = 2.0 * std::abs(d2 - d1) / 3.0 + 16 * kEps * escale / h;
    }
  const double rho = m.params().rho0 * s.g.determinant() * s.Fp.determinant();  // ρ̃ (eq. 96a)
  for (int mu = 0; mu < 3; ++mu)
    for (int b = 0; b < 3; ++b) {
      double v = 0, e = 0;
      for (int c = 0; c < 3; ++c) {
        v += D(c, b) * s.g(c, mu);
        e += err(c, b) * std::abs(s.g(c, mu));
      }
      sigma(mu, b) = -rho * v;  // eq. (101)
      bound(mu, b) = rho * e;
    }
}

bool messageHas(const std::exception& e, const std::string& s) { return std::string(e.what()).find(s) != std::string::npos; }

}  // namespace

TEST_CASE("solid: closed-form stress equals the thermodynamic derivative of eq. 101", "[materials]") {
  const ElasticPlasticSolid cu(copperSolid());
  int n = 0;
  for (double r : {0.7, 0.85, 1.0, 1.3, 2.0})
    for (double shear : {0.0, 0.04, 0.25})
      for (double plastic : {0.0, 0.15})
        for (double dS : {0.0, 3e-4}) {
          const double kappa = plastic > 0 ? 0.4 : 0.0;
          const SolidState s = makeState(cu, deformation(r, shear), plasticDeformation(plastic), kappa, dS);
          Mat3 fd, bound;
          stressByDifferences(cu, s, dS, fd, bound);
          const Mat3 sigma = cu.stress(s);
          INFO("rho/rho0 = " << r << ", shear = " << shear << ", plastic = " << plastic << ", dS = " << dS);
          INFO("sigma = " << sigma << "\nfd = " << fd << "\nbound = " << bound);
          CHECK(((sigma - fd).array().abs() <= bound.array()).all());
          // The bound is a real test: far below the stress scale (GPa).
          CHECK(bound.maxCoeff() < 1e-5 * (1.0 + sigma.cwiseAbs().maxCoeff()));
          // Also the entropy form of the stress agrees with the energy form.
          CHECK((cu.stressAtEntropy(s.g, s.Fp, dS) - sigma).norm() <= 1e-12 * (1.0 + sigma.norm()));
          ++n;
        }
  CHECK(n == 60);
}

TEST_CASE("solid: d sigma / d e at fixed g, Fp, kappa is -rho gamma I (source b_n of eq. 137)", "[materials][solid]") {
  const ElasticPlasticSolid cu(copperSolid());
  const SolidParams& p = cu.params();
  // The stress is affine in 𝓔 at fixed (g, Fᵖ, κ) (only 𝓔_t = 𝓔 − 𝓔_h − 𝓔_s − 𝓔_w, eq. 121,
  // depends on it), so a central difference has no truncation error (its h² σ_𝓔𝓔𝓔/6 is 0)
  // and its error is the round-off of the two stresses over 2h: ≤ 16 ε σ_scale / h with
  // σ_scale = K₀S + 4G₀/3 + |σ| (the hydrostat's 3K₀S(1 − x) cancels in 1 − x, as in the
  // acoustic tests). h = 1e-3 kJ/g: the bound is ≈ 1e-9 GPa/(kJ/g), 1e-10 of ρ̃γ ≈ 17.5.
  const double h = 1e-3;
  int n = 0;
  for (double r : {0.7, 1.0, 1.4})
    for (double shear : {0.0, 0.2})
      for (double plastic : {0.0, 0.15}) {
        const SolidState s = makeState(cu, deformation(r, shear), plasticDeformation(plastic), 0.3, 2e-4);
        SolidState sp = s, sm = s;
        sp.e += h;
        sm.e -= h;
        const Mat3 fd = (cu.stress(sp) - cu.stress(sm)) / (2 * h);
        const Mat3 dsde = cu.stressEnergyDerivative(s);
        const double sscale = p.K0S + 4 * p.G0 / 3 + cu.stress(s).cwiseAbs().maxCoeff();
        const double bound = 16 * kEps * sscale / h;
        INFO("rho/rho0 = " << r << ", shear = " << shear << ", plastic = " << plastic << "\nfd = " << fd
                           << "\ndsde = " << dsde);
        CHECK((fd - dsde).cwiseAbs().maxCoeff() <= bound);
        // −ρ̃ γ(ρ̃) I with ρ̃ = ρ₀ det(Fᵖ g) (eqs. 96a, 111–112): the same numbers up to the
        // round-off of a determinant and a cube root (a few ε relative).
        const double rhoT = p.rho0 * (s.Fp * s.g).determinant();
        CHECK((dsde + rhoT * cu.gruneisen(rhoT) * Mat3::Identity()).norm() <= 1e-14 * rhoT * p.gamma0 * 3);
        ++n;
      }
  CHECK(n == 12);
}

TEST_CASE("solid: reference state has zero stress and recovers K0S and G0", "[materials]") {
  const ElasticPlasticSolid cu(copperSolid());
  const SolidParams& p = cu.params();
  SolidState s;
  s.rho = p.rho0;
  s.e = 0.0;
  CHECK(cu.stress(s).norm() == 0.0);                  // exactly: every term vanishes at g = Fᵖ = I
  CHECK(cu.hydrostaticEnergy(p.rho0) == 0.0);         // offset convention: 𝓔_h(ρ₀) = 0
  CHECK(cu.temperature(s) == Approx(p.T0).epsilon(1e-15));
  CHECK(cu.energy(s.g, s.Fp, 0.0, 0.0) == 0.0);
  CHECK(cu.shearModulus(p.rho0) == Approx(p.G0).epsilon(1e-15));
  // dG/dP = G'₀ at zero pressure (eqs. 114–115), with dP/dρ = K₀S/ρ₀.
  CHECK(cu.shearModulusSlope(p.rho0) * p.rho0 / p.K0S == Approx(p.G0prime).epsilon(1e-13));
  // Bulk modulus from the elastic constants (eqs. 155–156).
  CHECK(cu.bulkModulus(s) == Approx(p.K0S).epsilon(1e-12));
  // Isentropic K_S = ∂P/∂ln ρ along the hydrostat by central differences; error
  // h²|P'''|/6 with |P'''| ~ K₀S (K'₀S)² ≈ 3.4e3 GPa per unit ln ρ³: 6e-9 GPa at h = 1e-5.
  const double h = 1e-5;
  auto P = [&](double lnr) {
    const double r = std::exp(lnr);
    return cu.pressure(makeState(cu, deformation(r, 0.0), Mat3::Identity(), 0.0, 0.0));
  };
  CHECK(std::abs((P(h) - P(-h)) / (2 * h) - p.K0S) <= 1e-7);
  // Shear modulus: σ_xy = G γ + O(γ³) in simple shear (σ_xy is odd in γ); γ = 1e-4 → 1e-8 relative.
  const double gam = 1e-4;
  const SolidState sh = makeState(cu, deformation(1.0, gam), Mat3::Identity(), 0.0, 0.0);
  CHECK(cu.stress(sh)(0, 1) / gam == Approx(p.G0).epsilon(1e-7));
}

TEST_CASE("solid: on the hydrostat E_s = 0 and the stress is isotropic", "[materials]") {
  const ElasticPlasticSolid cu(copperSolid());
  for (double r : {0.7, 0.9, 1.1, 1.5, 2.0}) {
    const SolidState s = makeState(cu, deformation(r, 0.0), Mat3::Identity(), 0.0, 2e-4);
    const Vec3 I = invariants(ElasticPlasticSolid::elasticGreen(s.g, s.Fp));
    CHECK(std::abs(cu.shearEnergy(I(0), I(1), I(2))) <= 1e-14);  // round-off of O(1) invariants
    const Mat3 sigma = cu.stress(s);
    const double P = -sigma.trace() / 3;
    CHECK((sigma + P * Mat3::Identity()).norm() <= 1e-14 * std::abs(P) + 1e-15);
    // Pressure = Vinet hydrostat + Mie–Grüneisen thermal pressure ργ𝓔_t.
    const double rho = r * cu.params().rho0;
    const double Et = cu.thermalEnergyFromTotal(s);
    CHECK(P == Approx(cu.hydrostaticPressure(rho) + rho * cu.gruneisen(rho) * Et).epsilon(1e-12));
    // P_h = −d𝓔_h/dV by central differences in V (error h²|P_h''|/6, |P_h''| ≲ 1e4 GPa (g/cc)²).
    const double V = 1 / rho, hv = 1e-6 * V;
    const double dEdV = (cu.hydrostaticEnergy(1 / (V + hv)) - cu.hydrostaticEnergy(1 / (V - hv))) / (2 * hv);
    CHECK(std::abs(cu.hydrostaticPressure(rho) + dEdV) <= 1e-6 * (1 + std::abs(cu.hydrostaticPressure(rho))));
  }
}

TEST_CASE("solid: objectivity (eq. 126) and symmetry of the stress", "[materials]") {
  const ElasticPlasticSolid cu(copperSolid());
  const SolidState s = makeState(cu, deformation(1.2, 0.1), plasticDeformation(0.1), 0.3, 1e-4);
  const Mat3 sigma = cu.stress(s);
  const double scale = sigma.norm();
  CHECK((sigma - sigma.transpose()).norm() <= 1e-14 * scale);
  for (const Mat3& R : {rotation(0.7, Vec3(1, 0, 0)), rotation(2.1, Vec3(1, -2, 0.5)), rotation(-1.3, Vec3(0.2, 0.3, 1))}) {
    // Eq. (126): the whole state rotated (spatial and material frames).
    const SolidState rs = rotate(s, R);
    CHECK((cu.stress(rs) - R * sigma * R.transpose()).norm() <= 1e-13 * scale);
    CHECK(cu.thermalEnergyFromTotal(rs) == Approx(cu.thermalEnergyFromTotal(s)).epsilon(1e-12));
    // Spatial rotation only (𝓕 → R𝓕: g → g Rᵀ, Fᵖ unchanged): frame indifference.
    SolidState ss = s;
    ss.g = s.g * R.transpose();
    CHECK((cu.stress(ss) - R * sigma * R.transpose()).norm() <= 1e-13 * scale);
  }
}

TEST_CASE("solid: temperature (eq. 122) is dE/dS and the energy split (eq. 121)", "[materials]") {
  const ElasticPlasticSolid cu(copperSolid());
  const SolidParams& p = cu.params();
  for (double r : {0.8, 1.0, 1.6})
    for (double dS : {0.0, 5e-4}) {
      const SolidState s = makeState(cu, deformation(r, 0.05), plasticDeformation(0.05), 0.2, dS);
      // 𝓔 is ∝ exp(S/C_V) in S: third derivative 𝓔_t/C_V³ ≲ 1 kJ/g / C_V³; step h_S = 1e-4 C_V.
      const double hs = 1e-4 * p.CV;
      const double dEdS =
          (cu.energy(s.g, s.Fp, s.kappa, dS + hs) - cu.energy(s.g, s.Fp, s.kappa, dS - hs)) / (2 * hs);
      const double T = cu.temperature(s);
      // truncation h²𝓔'''/6 = (1e-8/6)(T) relative; round-off 16ε·5/h_S ≈ 4.5e-7 K.
      CHECK(std::abs(T - dEdS) <= 1e-8 * T + 16 * kEps * 5.0 / hs);
      CHECK(cu.entropy(s) == Approx(dS).margin(1e-14));
      // 𝓔 such that 𝓔_t = 0 (reading notes): T = T₀ exp[(γ₀ − γ)/q] (eq. 122), entropy S₀.
      SolidState c = s;
      c.e = cu.energyWithZeroThermal(s.g, s.Fp, s.kappa);
      CHECK(cu.thermalEnergyFromTotal(c) == Approx(0.0).margin(1e-15));
      const double rho = r * p.rho0;
      CHECK(cu.temperature(c) == Approx(p.T0 * std::exp((p.gamma0 - cu.gruneisen(rho)) / p.q)).epsilon(1e-13));
    }
  // Work-hardening modulus (eq. 117) is ρ ∂𝓔/∂κ.
  const double kap = 0.7, hk = 1e-5, rho = 9.5;
  const double dEdk = (cu.workHardeningEnergy(kap + hk) - cu.workHardeningEnergy(kap - hk)) / (2 * hk);
  CHECK(cu.hardeningModulus(rho, kap) == Approx(rho * dEdk).epsilon(1e-8));
}

TEST_CASE("solid: conversions and invalid states", "[materials]") {
  const ElasticPlasticSolid cu(copperSolid());
  SolidState s = makeState(cu, deformation(1.1, 0.02), plasticDeformation(0.1), 0.2, 1e-4);
  s.v = Vec3(2.0, -0.5, 0.1);
  const SolidConserved u = toConserved(s);
  CHECK(u.rhoE == Approx(s.rho * (s.e + 0.5 * s.v.squaredNorm())).epsilon(1e-15));  // eq. (99)
  const SolidState w = toPrimitive(u);
  CHECK((w.Fp - s.Fp).norm() <= 1e-15 * s.Fp.norm());
  CHECK(w.e == Approx(s.e).epsilon(1e-12));
  CHECK(w.kappa == Approx(s.kappa).epsilon(1e-15));

  SolidState bad = s;
  bad.g(0, 0) = -bad.g(0, 0);
  try {
    (void)cu.stress(bad);
    FAIL("det g < 0 accepted");
  } catch (const RunError& e) {
    CHECK(messageHas(e, "det g = -"));
    CHECK(messageHas(e, "g = [["));
  }
  bad = s;
  bad.rho = 0.0;
  CHECK_THROWS_AS(cu.stress(bad), RunError);
  bad = s;
  bad.Fp(1, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)cu.acousticTensor(bad, Vec3(1, 0, 0));
    FAIL("NaN accepted");
  } catch (const RunError& e) {
    CHECK(messageHas(e, "not finite"));
    CHECK(messageHas(e, "nan"));
  }
}

TEST_CASE("solid: invalid parameters are input errors naming parameter, value and range", "[materials]") {
  auto expectBad = [](SolidParams p, const std::string& text) {
    try {
      ElasticPlasticSolid m(p);
      FAIL("accepted: " << text);
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(messageHas(e, text));
    }
  };
  SolidParams p = copperSolid();
  p.G0 = -46.9;
  expectBad(p, "G0 = -46.9 is out of range: allowed > 0");
  p = copperSolid();
  p.K0S = -1;
  expectBad(p, "K0S = -1 is out of range: allowed > 0");
  p = copperSolid();
  p.beta = 1.5;
  expectBad(p, "beta = 1.5 is out of range: allowed in [0, 1]");
  p = copperSolid();
  p.beta = -0.1;
  expectBad(p, "beta = -0.1 is out of range: allowed in [0, 1]");
  p = copperSolid();
  p.q = 0;
  expectBad(p, "q = 0 is out of range: allowed finite and != 0");
  p = copperSolid();
  p.K0Sprime = 1.0;
  expectBad(p, "K0S_prime = 1 is out of range: allowed > 1");
  CHECK_THROWS_AS(solidPreset("steel"), InputError);
  CHECK(solidPreset("copper").K0S == 138.0);
}
