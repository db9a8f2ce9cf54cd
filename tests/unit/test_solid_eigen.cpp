// The solid phase's layout (SolidVars.hpp) and characteristic structure (SolidEigen.hpp,
// eqs. 133-139): L R = I, L A R = Λ, the closed forms against the dense matrices, the
// eigenvalues against the model's speeds, and A itself against finite differences of the
// conservative system (93).
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "core/Error.hpp"
#include "materials/ElasticSolid.hpp"
#include "materials/Presets.hpp"
#include "solid/SolidEigen.hpp"
#include "solid/SolidVars.hpp"
#include "test_materials_helpers.hpp"

using namespace cesf;
using namespace cesf::solid;
using cesf::materials::ElasticPlasticSolid;
using cesf::materials::SolidState;
using namespace cesf::materials::testing;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

using Vec27 = Eigen::Matrix<double, kNumPrim, 1>;
/// The 24 independent primitives w = (ρ, v, 𝓔, g, Fᵖ, κ): the first 24 entries of q.
constexpr int kNumW = 24;
using Vec24 = Eigen::Matrix<double, kNumW, 1>;
using Mat24 = Eigen::Matrix<double, kNumW, kNumW>;
using Mat3x24 = Eigen::Matrix<double, 3, kNumW>;

/// The copper model of Table I.
const ElasticPlasticSolid& copper() {
  static const ElasticPlasticSolid m(materials::copperSolid());
  return m;
}

/// The longitudinal speed at ρ₀, c_L = sqrt((K₀S + 4G₀/3)/ρ₀) ≈ 4.74 km/s: the velocity scale.
double cL() {
  const auto& p = copper().params();
  return std::sqrt((p.K0S + 4 * p.G0 / 3) / p.rho0);
}

/// Scales of the 27 primitives that make every entry of S⁻¹ A S a velocity of order c_L:
/// ρ₀, c_L, c_L², 1 (g), 1 (Fᵖ), 1 (κ), ρ₀ c_L² (σ e_n).
Vec27 scales() {
  Vec27 S;
  const double rho0 = copper().params().rho0, c = cL();
  for (int i = 0; i < kNumPrim; ++i) S(i) = 1.0;
  S(QRHO) = rho0;
  for (int a = 0; a < 3; ++a) {
    S(QU + a) = c;
    S(QSIG + a) = rho0 * c * c;
  }
  S(QE) = c * c;
  return S;
}

/// A random deformed, plastically strained state of the copper: Fᵉ = R₁ diag(stretches in
/// [0.9, 1.1]) R₂, Fᵖ a rotated isochoric stretch times a shear with det Fᵖ = 1, g = (Fᵉ Fᵖ)⁻¹,
/// κ in [0.05, 1], S − S₀ in [0, 4e-4] kJ/(g K), v in [−1, 1]³ km/s.
SolidState randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Every draw is its own statement, so the sequence does not depend on the (unspecified)
  // order in which a compiler evaluates function arguments.
  auto draw = [&](double scale) { return scale * u(rng); };
  auto vec = [&](double scale) {
    Vec3 x;
    for (int a = 0; a < 3; ++a) x(a) = draw(scale);
    return x;
  };
  auto rot = [&] {
    const double angle = draw(3.0);
    const Vec3 axis = vec(1.0) + Vec3(0, 0, 1.5);
    return rotation(angle, axis);
  };
  Mat3 stretch = Mat3::Zero();
  stretch.diagonal() = Vec3::Ones() + vec(0.1);
  const Mat3 R1 = rot();
  const Mat3 R2 = rot();
  const Mat3 Fe = R1 * stretch * R2;
  const double a = draw(0.2);
  const double b = draw(0.2);
  Mat3 P = Mat3::Zero();
  P.diagonal() << std::exp(a), std::exp(b), std::exp(-a - b);
  Mat3 shear = Mat3::Identity();
  shear(0, 2) = draw(0.2);
  const Mat3 Rp = rot();
  Mat3 Fp = Rp * P * Rp.transpose() * shear;
  Fp /= std::cbrt(Fp.determinant());
  const double kappa = 0.525 + draw(0.475);
  const double dS = 2e-4 + draw(2e-4);
  SolidState s = makeState(copper(), Fe * Fp, Fp, kappa, dS);
  s.v = vec(1.0);
  return s;
}

/// The undeformed reference state (coincident shear speeds), moving, with κ > 0.
SolidState undeformedState() {
  SolidState s = makeState(copper(), Mat3::Identity(), Mat3::Identity(), 0.3, 0.0);
  s.v = Vec3(0.3, -0.2, 0.1);
  return s;
}

/// max over entries of |E_ij| / B_ij where B_ij > 0 (and ∞ where E_ij ≠ 0 = B_ij).
double worstRatio(const Mat27& E, const Mat27& B) {
  double worst = 0;
  for (int i = 0; i < kNumPrim; ++i)
    for (int j = 0; j < kNumPrim; ++j) {
      if (E(i, j) == 0.0) continue;
      worst = std::max(worst, B(i, j) > 0 ? std::abs(E(i, j)) / B(i, j) : std::numeric_limits<double>::infinity());
    }
  return worst;
}

/// L R = I and L A R = Λ at state s for every direction; returns the worst relative
/// residuals. Tolerance: an entry of a product of n = 27 terms computed in floating point
/// is within γ_n (|L||R|)_ij ≈ 27ε (|L||R|)_ij of the exact product (Higham, Accuracy and
/// Stability, §3.5), and L, R, A are themselves closed forms exact to a few ε relative per
/// entry, and 𝒜_nn X = ρXΛ² holds to the symmetric eigen-solver's residual ~ 10ε ‖𝒜_nn‖.
/// So the residuals are O(100 ε) = O(1e-14) relative to |L||R| and |L||A||R|: the bound
/// 1e-10 has four orders of margin and still catches any wrong entry (an O(1) error).
void checkDecomposition(const SolidState& s, double& worstLR, double& worstLAR) {
  for (int d = 0; d < 3; ++d) {
    const SolidWaves w = makeWaves(copper(), s, d);
    const Mat27 R = rightEigenvectors(w), L = leftEigenvectors(w);
    const Mat27 A = quasiLinearMatrix(w, copper().acousticTensor(s, Vec3::Unit(d)));
    Real lam[kNumWaves];
    eigenvalues(w, lam);
    Mat27 Lambda = Mat27::Zero();
    for (int j = 0; j < kNumWaves; ++j) Lambda(j, j) = lam[j];
    const Mat27 absL = L.cwiseAbs(), absR = R.cwiseAbs();
    const double rLR = worstRatio(L * R - Mat27::Identity(), absL * absR);
    const double rLAR = worstRatio(L * A * R - Lambda, absL * A.cwiseAbs() * absR);
    INFO("direction " << d << ": worst |LR - I|/(|L||R|) = " << rLR << ", |LAR - Lambda|/(|L||A||R|) = " << rLAR);
    CHECK(rLR <= 1e-10);
    CHECK(rLAR <= 1e-10);
    worstLR = std::max(worstLR, rLR);
    worstLAR = std::max(worstLAR, rLAR);
  }
}

}  // namespace

TEST_CASE("solid vars: layout of eqs. 93 and 133 by columns and the strided helpers", "[solid]") {
  CHECK(kNumCons == 24);
  CHECK(kNumPrim == 27);
  CHECK(UG + 9 == UFP);
  CHECK(UFP + 9 == URHOK);
  CHECK(QG + 9 == QFP);
  CHECK(QFP + 9 == QK);
  CHECK(QK + 1 == QSIG);
  Mat3 g;
  g << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  // By columns: entry QG + 3β + μ is g_μβ, so column β = g e_β is contiguous.
  const std::ptrdiff_t stride = 5;
  double buf[9 * 5] = {};
  storeMat3(g, buf, stride);
  for (int mu = 0; mu < 3; ++mu)
    for (int beta = 0; beta < 3; ++beta) CHECK(buf[tensorEntry(mu, beta) * stride] == g(mu, beta));
  CHECK(buf[(3 * 1 + 0) * stride] == 2.0);  // g_01: column 1, row 0
  CHECK(loadMat3(buf, stride) == g);

  // Primitive and conserved round trips through the strided helpers.
  std::mt19937 rng(7);
  const SolidState s = randomState(rng);
  const Vec3 t = copper().stress(s).col(0);
  double q[kNumPrim * 3];
  storePrimitive(s, t, q, 3);
  const SolidState r = stateFromPrimitive(q, 3);
  CHECK(r.rho == s.rho);
  CHECK(r.v == s.v);
  CHECK(r.e == s.e);
  CHECK(r.g == s.g);
  CHECK(r.Fp == s.Fp);
  CHECK(r.kappa == s.kappa);
  CHECK(loadVec3(q + QSIG * 3, 3) == t);
  CHECK(q[(QG + tensorEntry(2, 1)) * 3] == s.g(2, 1));
  const materials::SolidConserved c = materials::toConserved(s);
  double u[kNumCons];
  storeConserved(c, u);
  CHECK(u[UENER] == c.rhoE);
  CHECK(u[UMY] == c.mom(1));
  CHECK(u[UFP + tensorEntry(1, 2)] == c.rhoFp(1, 2));
  const materials::SolidConserved c2 = conservedFrom(u);
  CHECK(c2.g == c.g);
  CHECK(c2.rhoFp == c.rhoFp);
  CHECK(c2.rhoKappa == c.rhoKappa);
}

TEST_CASE("solid eigen: L R = I and L A R = Lambda at deformed plastically strained states", "[solid]") {
  std::mt19937 rng(20020101);
  double worstLR = 0, worstLAR = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const SolidState s = randomState(rng);
    INFO("trial " << trial << ": " << materials::describe(s));
    checkDecomposition(s, worstLR, worstLAR);
  }
  // Measured: ≲ 5e-14 (L R − I) and ≲ 7e-14 (L A R − Λ) relative, i.e. O(100 ε).
  INFO("worst relative residuals over 20 states x 3 directions: L R - I " << worstLR << ", L A R - Lambda "
                                                                          << worstLAR);
  CHECK(std::max(worstLR, worstLAR) <= 1e-10);
}

TEST_CASE("solid eigen: coincident shear speeds at the undeformed state", "[solid]") {
  // At g = Fᵖ = I the two shear speeds are equal (sqrt(G₀/ρ₀)): X_ac from the symmetric
  // eigen-solver is still orthonormal, and nothing in the closed forms divides by a
  // difference of speeds. Also just off the degeneracy (simple shear 1e-9).
  for (double shear : {0.0, 1e-9}) {
    SolidState s = undeformedState();
    if (shear != 0.0) s = makeState(copper(), deformation(1.0, shear), Mat3::Identity(), 0.3, 0.0);
    for (int d = 0; d < 3; ++d) {
      const SolidWaves w = makeWaves(copper(), s, d);
      INFO("shear " << shear << ", direction " << d << ", speeds " << w.lam.transpose());
      CHECK(std::abs(w.lam(1) - w.lam(2)) <= 1e-8 * w.lam(1));
      // Orthonormal to round-off of the eigen-solver (a few ε).
      CHECK((w.X.transpose() * w.X - Mat3::Identity()).cwiseAbs().maxCoeff() <= 1e-14);
    }
    double worstLR = 0, worstLAR = 0;
    checkDecomposition(s, worstLR, worstLAR);
    INFO("undeformed (shear " << shear << "): L R - I " << worstLR << ", L A R - Lambda " << worstLAR);
    CHECK(std::max(worstLR, worstLAR) <= 1e-10);  // measured ≈ 2e-16
  }
}

TEST_CASE("solid eigen: eigenvalues are v_n and v_n -+ acoustic speeds", "[solid]") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const SolidState s = trial == 0 ? undeformedState() : randomState(rng);
    for (int d = 0; d < 3; ++d) {
      const SolidWaves w = makeWaves(copper(), s, d);
      const materials::AcousticModes m = copper().acousticModes(s, Vec3::Unit(d));
      Real lam[kNumWaves];
      eigenvalues(w, lam);
      for (int j = 0; j < kNumZeroWaves; ++j) CHECK(lam[j] == s.v(d));
      // λ_ac,k² = x_kᵀ𝒜x_k/ρ against the eigen-solver's ρ̃λ²: equal to a few ε relative
      // (ρ = ρ̃ here, eq. 96b); 1e-13 allows the ρ₀ det(Fᵖ g) round-off with margin.
      for (int k = 0; k < 3; ++k) {
        CHECK(std::abs(lam[kWaveMinus + k] - (s.v(d) - m.speeds(k))) <= 1e-13 * m.speeds(0));
        CHECK(std::abs(lam[kWavePlus + k] - (s.v(d) + m.speeds(k))) <= 1e-13 * m.speeds(0));
      }
      CHECK(w.lam(0) >= w.lam(1));
      CHECK(w.lam(1) >= w.lam(2));
    }
  }
}

TEST_CASE("solid eigen: synthesize(amplitudes(dq)) = dq and the closed forms equal L and R", "[solid]") {
  // In the scaled components (scales()) R and L have O(1) entries and condition number
  // O(10) (the shear speed is ~ c_L/2, so Λ⁻² is at most ~4/c_L²), so the round trip is
  // exact to O(10) ε of the largest scaled component; 1e-13 is ~500 ε.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec27 S = scales();
  for (int trial = 0; trial < 10; ++trial) {
    const SolidState s = trial == 0 ? undeformedState() : randomState(rng);
    for (int d = 0; d < 3; ++d) {
      const SolidWaves w = makeWaves(copper(), s, d);
      const Mat27 R = rightEigenvectors(w), L = leftEigenvectors(w);
      Vec27 dq, alpha, back;
      for (int i = 0; i < kNumPrim; ++i) dq(i) = u(rng) * S(i);
      amplitudes(w, dq.data(), alpha.data());
      synthesize(w, alpha.data(), back.data());
      CHECK(((back - dq).cwiseQuotient(S)).cwiseAbs().maxCoeff() <= 1e-13);
      // amplitudes = L dq, synthesize = R α (the dense matrices are written from (138)
      // and the derivation separately): same sums in another order, a few ε of the terms.
      const Vec27 Ldq = L * dq;
      const Vec27 Ra = R * alpha;
      const double aScale = (L.cwiseAbs() * dq.cwiseAbs()).maxCoeff();
      CHECK((alpha - Ldq).cwiseAbs().maxCoeff() <= 1e-14 * aScale);
      CHECK(((Ra - back).cwiseQuotient(S)).cwiseAbs().maxCoeff() <= 1e-13);
    }
  }
}

namespace {

/// w → the state (ρ, v, 𝓔, g, Fᵖ, κ); ρ is independent of g here.
SolidState stateOf(const Vec24& w) { return stateFromPrimitive(w.data()); }

/// The conserved U(w) of eq. (93) through the library's conversion and layout.
Vec24 conservedOf(const Vec24& w) {
  Vec24 U;
  storeConserved(materials::toConserved(stateOf(w)), U.data());
  return U;
}

/// The flux F_d(w) of eq. (93) in direction d, written out here: ρv_d, ρv v_d − σe_d,
/// ρE v_d − v·σe_d, column β of g: g v δ_βd, ρFᵖ v_d, ρκ v_d.
Vec24 fluxOf(const Vec24& w, int d) {
  const SolidState s = stateOf(w);
  const Vec3 sd = copper().stress(s).col(d);
  const double vd = s.v(d);
  const double rhoE = s.rho * (s.e + 0.5 * s.v.squaredNorm());  // eq. (99)
  Vec24 F = Vec24::Zero();
  F(URHO) = s.rho * vd;
  for (int a = 0; a < 3; ++a) F(UMX + a) = s.rho * s.v(a) * vd - sd(a);
  F(UENER) = rhoE * vd - s.v.dot(sd);
  const Vec3 gv = s.g * s.v;
  for (int mu = 0; mu < 3; ++mu) F(UG + tensorEntry(mu, d)) = gv(mu);
  for (int c = 0; c < 9; ++c) F(UFP + c) = s.rho * s.Fp.data()[c] * vd;
  F(URHOK) = s.rho * s.kappa * vd;
  return F;
}

/// σ e_d(w) from the model.
Vec3 tractionOf(const Vec24& w, int d) { return copper().stress(stateOf(w)).col(d); }

/// Central-difference Jacobian of f at w with steps h·S_j.
template <int M, class F>
Eigen::Matrix<double, M, kNumW> jacobian(F f, const Vec24& w, const Vec27& S, double h) {
  Eigen::Matrix<double, M, kNumW> J;
  for (int j = 0; j < kNumW; ++j) {
    Vec24 wp = w, wm = w;
    wp(j) += h * S(j);
    wm(j) -= h * S(j);
    J.col(j) = (f(wp) - f(wm)) / (2 * h * S(j));
  }
  return J;
}

/// The curl source of eq. (93) for the g rows in 1D along d, S_g = C ∂w/∂x_d. From
/// (v × (∇ × gᵀ))ᵀ e_β, component μ, = Σ_γ v_γ ∂_β g_μγ − Σ_γ v_γ ∂_γ g_μβ (the identity
/// v × (∇ × a) = ∇_a(v·a) − (v·∇)a for a = ∇a_μ, a_γ = g_μγ), with only ∂_d ≠ 0:
/// C(g_μβ, g_μγ) = δ_βd v_γ − v_d δ_γβ.
Mat24 curlSource(const Vec24& w, int d) {
  Mat24 C = Mat24::Zero();
  for (int mu = 0; mu < 3; ++mu)
    for (int beta = 0; beta < 3; ++beta)
      for (int gam = 0; gam < 3; ++gam)
        C(QG + tensorEntry(mu, beta), QG + tensorEntry(mu, gam)) +=
            (beta == d ? w(QU + gam) : 0.0) - (gam == beta ? w(QU + d) : 0.0);
  return C;
}

/// The finite-difference quantities at step h: A_w = (∂U/∂w)⁻¹ (∂F_d/∂w − C) and
/// D = ∂(σe_d)/∂w.
struct FdSystem {
  Mat24 Aw;
  Mat3x24 D;
};

FdSystem fdSystem(const Vec24& w, int d, const Vec27& S, double h, bool withCurlSource = true) {
  FdSystem out;
  const Mat24 M = jacobian<kNumW>(conservedOf, w, S, h);
  const Mat24 J = jacobian<kNumW>([d](const Vec24& x) { return fluxOf(x, d); }, w, S, h);
  out.Aw = M.partialPivLu().solve(withCurlSource ? Mat24(J - curlSource(w, d)) : J);
  out.D = jacobian<3>([d](const Vec24& x) { return tractionOf(x, d); }, w, S, h);
  return out;
}

/// The two residuals, scaled to velocities (S⁻¹ · S): the 24-variable reduction of (134)
/// against A_w, (A_ww + A_wσ D) − A_w, and the σe_n rows of (134) against the chain rule,
/// D A_w − (A_σw + v_n D) (∂_t σe_n = D ∂_t w = −D A_w ∂_x w must equal −(A_σw + A_σσ D) ∂_x w).
void residuals(const Mat27& A, const FdSystem& fd, const Vec27& S, Mat24& r1, Mat3x24& r2) {
  const Mat24 Ared = A.topLeftCorner<kNumW, kNumW>() + A.topRightCorner<kNumW, 3>() * fd.D;
  const Mat3x24 Asig = A.bottomLeftCorner<3, kNumW>() + A.bottomRightCorner<3, 3>() * fd.D;
  for (int i = 0; i < kNumW; ++i)
    for (int j = 0; j < kNumW; ++j) r1(i, j) = (Ared(i, j) - fd.Aw(i, j)) * S(j) / S(i);
  const Mat3x24 DA = fd.D * fd.Aw;
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < kNumW; ++j) r2(a, j) = (Asig(a, j) - DA(a, j)) * S(j) / S(QSIG + a);
}

}  // namespace

TEST_CASE("solid eigen: A of eq. 134 against finite differences of the conservative system 93", "[solid]") {
  // In 1D along n = e_d, with w = (ρ, v, 𝓔, g, Fᵖ, κ) (24 independent primitives), (93) is
  // ∂U/∂w ∂_t w + ∂F_d/∂w ∂_x w = C ∂_x w, the curl source of the g rows being linear in
  // ∂_x w (curlSource). So ∂_t w + A_w ∂_x w = 0 with A_w = (∂U/∂w)⁻¹(∂F_d/∂w − C). For the
  // g rows this is the advective form of (134): ∂_t g_μβ + v_d ∂_d g_μβ + δ_βd g_μγ ∂_d v_γ = 0
  // (the source turns ∂_d(g v) into g ∂_d v and adds the v_d ∂_d g of the columns β ≠ d).
  // (134) is reduced to w by d(σe_n) = D dw, D = ∂(σe_n)/∂w from the model's stress.
  //
  // Tolerance. Scaled by S (scales()), every entry is a velocity of order c_L. With steps
  // h S_j, h = 1e-5, the central differences have truncation a h² (a ~ c_L K'₀S² ~ 1e2 km/s:
  // ~1e-8 km/s) and round-off ≲ 16 ε c_L / h ≈ 2e-9 km/s (the stress's round-off is
  // ε (K₀S + 4G₀/3) = ε ρ₀ c_L², i.e. ε c_L scaled). The truncation is estimated from the
  // same residual at 2h by Richardson, |r(h) − r(2h)|/3, doubled for the O(h⁴) terms, and
  // the round-off added: the bound of each entry. An error in an entry of (134) would
  // leave r(h) ≈ r(2h) = the error, far above that bound.
  const Vec27 S = scales();
  const double h = 1e-5, c = cL();
  const double roundoff = 16 * kEps * c / h;
  std::mt19937 rng(93);
  double worst1 = 0, worst2 = 0, worstBound = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const SolidState s = trial == 0 ? undeformedState() : randomState(rng);
    Vec24 w;
    Real q[kNumPrim];
    storePrimitive(s, Vec3::Zero(), q);
    for (int i = 0; i < kNumW; ++i) w(i) = q[i];
    for (int d = 0; d < 3; ++d) {
      const SolidWaves waves = makeWaves(copper(), s, d);
      const Mat27 A = quasiLinearMatrix(waves, copper().acousticTensor(s, Vec3::Unit(d)));
      Mat24 r1h, r1H;
      Mat3x24 r2h, r2H;
      residuals(A, fdSystem(w, d, S, h), S, r1h, r2h);
      residuals(A, fdSystem(w, d, S, 2 * h), S, r1H, r2H);
      const Mat24 b1 = (2.0 / 3.0) * (r1H - r1h).cwiseAbs() + Mat24::Constant(roundoff);
      const Mat3x24 b2 = (2.0 / 3.0) * (r2H - r2h).cwiseAbs() + Mat3x24::Constant(roundoff);
      INFO("trial " << trial << ", direction " << d << "\nreduced (134) - A_w, scaled:\n"
                    << r1h << "\nsigma rows:\n"
                    << r2h);
      CHECK((r1h.cwiseAbs().array() <= b1.array()).all());
      CHECK((r2h.cwiseAbs().array() <= b2.array()).all());
      // The bound is a real test: far below the entries' scale c_L.
      CHECK(b1.maxCoeff() <= 1e-7 * c);
      CHECK(b2.maxCoeff() <= 1e-7 * c);
      // Without the curl source the g rows are the conservative ones, which differ from
      // (134) by C (entries ~ |v| = O(1) km/s at these moving states).
      Mat24 r1n;
      Mat3x24 r2n;
      residuals(A, fdSystem(w, d, S, h, false), S, r1n, r2n);
      CHECK(r1n.middleRows<9>(QG).cwiseAbs().maxCoeff() > 1e-2);
      worst1 = std::max(worst1, r1h.cwiseAbs().maxCoeff() / c);
      worst2 = std::max(worst2, r2h.cwiseAbs().maxCoeff() / c);
      worstBound = std::max({worstBound, b1.maxCoeff() / c, b2.maxCoeff() / c});
    }
  }
  // Measured: ≈ 5e-11 (reduced rows), ≈ 2e-10 (σ rows), bounds ≤ 7e-10, relative to c_L.
  INFO("finite differences against (134), relative to c_L: reduced rows " << worst1 << ", sigma rows " << worst2
                                                                          << ", largest bound " << worstBound);
  CHECK(std::max(worst1, worst2) <= 1e-7);
}

TEST_CASE("solid eigen: the isentropic acoustic tensor is the fixed-energy one plus the energy term", "[solid]") {
  // The σe_n row of (134) needs 𝒜_nn at fixed entropy (the library's, eq. 135): along the
  // characteristic, d(σe_n) = ∂(σe_n)/∂g|_𝓔 dg + ∂(σe_n)/∂𝓔 d𝓔 with dg = −g dv nᵀ and
  // d𝓔 = (σe_n)·dv/ρ, so 𝒜ˢ = 𝒜^𝓔 + ∂(σe_n)/∂𝓔 (σe_n)ᵀ/ρ = 𝒜^𝓔 − (ρ̃/ρ) γ n (σe_n)ᵀ
  // with 𝒜^𝓔 = −∂(σe_n)/∂(g e_n)|_𝓔 g. A 𝒜 at fixed 𝓔 in (134) would miss the rank-one
  // term, of size γ|σe_n| (here 2 to 90 GPa against |𝒜_nn| ≈ 200 GPa: the states are
  // compressed up to ρ/ρ₀ ≈ 1.4, P up to ~70 GPa). Measured agreement ≤ 2e-7 GPa.
  // Central differences in g with
  // h = 1e-6: truncation h²|σ'''|/6 ~ 1e-12 K₀S K'₀S²/6 ≈ 1e-9 GPa, round-off
  // 16ε ρ₀c_L²/h ≈ 7e-7 GPa (the stress's round-off is ε (K₀S + 4G₀/3) = ε ρ₀ c_L²).
  std::mt19937 rng(135);
  const double h = 1e-6, c = cL(), rho0 = copper().params().rho0;
  const double tol = 16 * kEps * rho0 * c * c / h + 1e-7;
  for (int trial = 0; trial < 5; ++trial) {
    const SolidState s = randomState(rng);
    for (int d = 0; d < 3; ++d) {
      const Vec3 n = Vec3::Unit(d);
      Mat3 AE = Mat3::Zero();  // 𝒜^𝓔_nn(a, k) = −Σ_j ∂σ_ad/∂g_jd g_jk
      for (int j = 0; j < 3; ++j) {
        SolidState sp = s, sm = s;
        sp.g(j, d) += h;
        sm.g(j, d) -= h;
        const Vec3 dsn = (copper().stress(sp).col(d) - copper().stress(sm).col(d)) / (2 * h);
        for (int k = 0; k < 3; ++k) AE.col(k) -= dsn * s.g(j, k);
      }
      const Vec3 sn = copper().stress(s).col(d);
      const Vec3 dsde = copper().stressEnergyDerivative(s).col(d);  // −ρ̃γ n
      const Mat3 AS = AE + dsde * sn.transpose() / s.rho;
      const Mat3 lib = copper().acousticTensor(s, n);
      INFO("trial " << trial << ", d " << d << "\nfixed-energy + term:\n" << AS << "\nlibrary:\n" << lib);
      CHECK((AS - lib).cwiseAbs().maxCoeff() <= tol);
      // The term is not negligible: the fixed-energy tensor alone is far off.
      CHECK((AE - lib).cwiseAbs().maxCoeff() > 1e3 * tol);
    }
  }
}

TEST_CASE("solid eigen: makeWaves rejects invalid data naming it", "[solid]") {
  const SolidState s = undeformedState();
  const materials::AcousticModes m = copper().acousticModes(s, Vec3::Unit(0));
  const Vec3 sn = copper().stress(s).col(0);
  CHECK_THROWS_AS(makeWaves(0, -1.0, s.v, s.g, sn, m), RunError);
  materials::AcousticModes flat = m;
  flat.A.setZero();  // no stiffness: no wave speed
  try {
    (void)makeWaves(1, s.rho, s.v, s.g, sn, flat);
    FAIL("zero acoustic tensor accepted");
  } catch (const RunError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("is not > 0") != std::string::npos);
    CHECK(msg.find("direction 1") != std::string::npos);
  }
  Vec3 bad = sn;
  bad(2) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(makeWaves(0, s.rho, s.v, s.g, bad, m), RunError);
  CHECK_THROWS_AS(makeWaves(3, s.rho, s.v, s.g, sn, m), LogicError);
}
