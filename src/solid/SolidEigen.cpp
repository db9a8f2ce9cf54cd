/// \file SolidEigen.cpp
/// \brief The per-cell wave data and the dense eigenvector matrices of the solid phase
/// (eqs. 134, 138, 139).

#include "solid/SolidEigen.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "core/Error.hpp"

namespace cesf::solid {

SolidWaves makeWaves(int d, Real rho, const Vec3& v, const Mat3& g, const Vec3& sigmaEn,
                     const materials::AcousticModes& modes) {
  // Step 1. The direction and the scalar and tensor data of the cell.
  CESF_REQUIRE(d >= 0 && d < 3, "makeWaves: direction " + std::to_string(d) + " is not 0, 1 or 2");
  auto fail = [&](const std::string& why) {
    throw RunError(fmt::format("solid waves (direction {}): {}: rho = {:.17g}, v = {}, g = {}, sigma e_d = {}, A_nn = {}",
                               d, why, rho, materials::formatVec3(v), materials::formatMat3(g),
                               materials::formatVec3(sigmaEn), materials::formatMat3(modes.A)));
  };
  if (!(std::isfinite(rho) && rho > 0.0)) fail("density must be finite and > 0");
  if (!(v.allFinite() && g.allFinite() && sigmaEn.allFinite() && modes.A.allFinite() && modes.vectors.allFinite()))
    fail("a component is not finite");
  SolidWaves w;
  w.d = d;
  w.vn = v(d);
  w.rho = rho;
  w.invRho = 1.0 / rho;
  w.sn = sigmaEn;
  w.g = g;
  w.X = modes.vectors;
  // Step 2. λ_ac,k² = x_kᵀ 𝒜_nn x_k / ρ with the state's ρ (eq. 139; file comment).
  for (int k = 0; k < 3; ++k) {
    const Vec3 x = w.X.col(k);
    const Real l2 = x.dot(modes.A * x) * w.invRho;
    if (!(l2 > 0.0 && std::isfinite(l2)))
      fail(fmt::format("acoustic speed squared {:.17g} of wave {} is not > 0", l2, k));
    w.lam(k) = std::sqrt(l2);
    w.invLam(k) = 1.0 / w.lam(k);
  }
  return w;
}

SolidWaves makeWaves(const materials::SolidModel& model, const materials::SolidState& s, int d) {
  CESF_REQUIRE(d >= 0 && d < 3, "makeWaves: direction " + std::to_string(d) + " is not 0, 1 or 2");
  const Vec3 n = Vec3::Unit(d);
  const Vec3 sn = model.stress(s) * n;  // σ e_n (eq. 101)
  return makeWaves(d, s.rho, s.v, s.g, sn, model.acousticModes(s, n));
}

// Eq. (138), without its all-zero tenth block column (file comment of SolidEigen.hpp).
Mat27 rightEigenvectors(const SolidWaves& w) {
  Mat27 R = Mat27::Zero();
  // Step 1. Columns 1–21: unit vectors of ρ, 𝓔, g, Fᵖ, κ.
  for (int j = 0; j < kNumZeroWaves; ++j) R(kZeroWavePrim[j], j) = 1.0;
  // Step 2. Columns 22–24 ("−") and 25–27 ("+"), acoustic pair k.
  for (int k = 0; k < 3; ++k) {
    const Vec3 x = w.X.col(k);
    const Vec3 gx = w.g * x;
    for (int side = 0; side < 2; ++side) {
      const int j = (side == 0 ? kWaveMinus : kWavePlus) + k;
      const Real sgn = side == 0 ? 1.0 : -1.0;
      R(QRHO, j) = -w.rho * x(w.d);                     // −ρ e_nᵀ X_ac
      R(QE, j) = w.sn.dot(x) / w.rho;                   // (σe_n)ᵀ X_ac / ρ
      for (int a = 0; a < 3; ++a) {
        R(QU + a, j) = sgn * x(a) * w.lam(k);           // ±X_ac Λ_ac
        R(QG + tensorEntry(a, w.d), j) = -gx(a);        // −g X_ac in the rows of g e_n
        R(QSIG + a, j) = x(a) * w.lam(k) * w.lam(k) * w.rho;  // X_ac Λ_ac² ρ
      }
    }
  }
  return R;
}

// The closed form of `amplitudes`, row by row.
Mat27 leftEigenvectors(const SolidWaves& w) {
  Mat27 L = Mat27::Zero();
  // Step 1. The acoustic rows: c∓,k = ½(x_kᵀ d(σe_n)/(ρλ_k²) ± x_kᵀ dv/λ_k).
  for (int k = 0; k < 3; ++k)
    for (int a = 0; a < 3; ++a) {
      const Real sPart = 0.5 * w.X(a, k) / (w.rho * w.lam(k) * w.lam(k));
      const Real tPart = 0.5 * w.X(a, k) / w.lam(k);
      L(kWaveMinus + k, QSIG + a) = sPart;
      L(kWavePlus + k, QSIG + a) = sPart;
      L(kWaveMinus + k, QU + a) = tPart;
      L(kWavePlus + k, QU + a) = -tPart;
    }
  // Step 2. The "0" rows: unit rows plus the σe_n parts through u = 𝒜_nn⁻¹ d(σe_n),
  // 𝒜_nn⁻¹ = X_ac Λ_ac⁻² X_acᵀ / ρ.
  for (int j = 0; j < kNumZeroWaves; ++j) L(j, kZeroWavePrim[j]) = 1.0;
  Mat3 Ainv = Mat3::Zero();
  for (int k = 0; k < 3; ++k) Ainv += (w.X.col(k) * w.X.col(k).transpose()) / (w.rho * w.lam(k) * w.lam(k));
  const Eigen::Matrix<Real, 1, 3> rowRho = w.rho * Ainv.row(w.d);             // α_ρ: + ρ n·u
  const Eigen::Matrix<Real, 1, 3> rowE = -(w.sn.transpose() * Ainv) / w.rho;  // α_𝓔: − (σe_n)·u/ρ
  const Mat3 rowsG = w.g * Ainv;                                               // α_{g e_n}: + g u
  for (int a = 0; a < 3; ++a) {
    L(0, QSIG + a) = rowRho(a);
    L(1, QSIG + a) = rowE(a);
    for (int mu = 0; mu < 3; ++mu) L(2 + tensorEntry(mu, w.d), QSIG + a) = rowsG(mu, a);
  }
  return L;
}

// Eq. (134) in the global components (file comment of SolidEigen.hpp).
Mat27 quasiLinearMatrix(const SolidWaves& w, const Mat3& Ann) {
  Mat27 A = Mat27::Zero();
  // Step 1. v_n on the diagonal: every variable is carried with the material.
  for (int c = 0; c < kNumPrim; ++c) A(c, c) = w.vn;
  // Step 2. Row ρ: ρ e_nᵀ ∂v/∂x_n (mass).
  A(QRHO, QU + w.d) = w.rho;
  for (int a = 0; a < 3; ++a) {
    // Step 3. Rows v: −(1/ρ) ∂(σe_n)/∂x_n (momentum).
    A(QU + a, QSIG + a) = -1.0 / w.rho;
    // Step 4. Row 𝓔: −(σe_n)ᵀ/ρ ∂v/∂x_n (internal energy, eq. 99).
    A(QE, QU + a) = -w.sn(a) / w.rho;
    for (int k = 0; k < 3; ++k) {
      // Step 5. Rows g e_β: g δ_βn ∂v/∂x_n, only in column n of g.
      A(QG + tensorEntry(a, w.d), QU + k) = w.g(a, k);
      // Step 6. Rows σe_n: −𝒜_nn ∂v/∂x_n (eq. 135).
      A(QSIG + a, QU + k) = -Ann(a, k);
    }
  }
  return A;
}

}  // namespace cesf::solid
