#pragma once
// Shared helpers of the materials tests: states of the copper preset.
#include <Eigen/Dense>

#include <cmath>

#include "materials/ElasticSolid.hpp"
#include "materials/Presets.hpp"

namespace cesf::materials::testing {

/// Deformation 𝓕 = (compression to ρ = r ρ₀) · (simple shear γ in the x–y plane).
inline Mat3 deformation(double r, double shear) {
  Mat3 S = Mat3::Identity();
  S(0, 1) = shear;
  return std::cbrt(1.0 / r) * S;
}

/// A rotation by angle `a` about the unit axis `axis`.
inline Mat3 rotation(double a, const Vec3& axis) { return Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix(); }

/// A plastic deformation with det = 1: a rotated isochoric stretch followed by a shear.
inline Mat3 plasticDeformation(double amount) {
  Mat3 Fp = Mat3::Zero();  // exp of the traceless diag(1, −0.4, −0.6) · amount
  Fp.diagonal() << std::exp(amount), std::exp(-0.4 * amount), std::exp(-0.6 * amount);
  Mat3 S = Mat3::Identity();
  S(1, 2) = 0.5 * amount;
  Fp = rotation(0.3, Vec3(1, 2, 3)) * Fp * rotation(0.3, Vec3(1, 2, 3)).transpose() * S;
  return Fp / std::cbrt(Fp.determinant());
}

/// The solid state with total deformation 𝓕, plastic deformation Fᵖ, κ and S − S₀.
inline SolidState makeState(const ElasticPlasticSolid& m, const Mat3& F, const Mat3& Fp, double kappa, double dS) {
  SolidState s;
  s.g = F.inverse();
  s.Fp = Fp;
  s.kappa = kappa;
  s.rho = m.params().rho0 * s.g.determinant();
  s.e = m.energy(s.g, s.Fp, kappa, dS);
  return s;
}

}  // namespace cesf::materials::testing
