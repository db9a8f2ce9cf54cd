#pragma once
/// \file ElasticResponse.hpp
/// \brief The isotropic solid's response at one state evaluated once, for its stress
/// (eq. 101) and the acoustic modes (eqs. 135, 139) of several directions.

#include "materials/ElasticSolid.hpp"

namespace cesf::materials {

/// The elastic response of one state evaluated once (Fᵉ, the closed-form terms of eqs.
/// 109–117, the thermal energy of eq. 121), for its stress and the acoustic modes of
/// several directions: `stress()` is ElasticPlasticSolid::stress(s) and `acousticModes(n)`
/// is ElasticPlasticSolid::acousticModes(s, n), bit for bit (the same operations on the
/// same values), without evaluating the response again for each. The constructor throws
/// where stress(s) does.
class ElasticResponse {
 public:
  ElasticResponse(const ElasticPlasticSolid& m, const SolidState& s);
  const Mat3& stress() const { return sigma_; }
  AcousticModes acousticModes(const Vec3& n) const;
  /// acousticModes(n).speeds without the eigenvectors (for the time step), bit for bit.
  Vec3 acousticSpeeds(const Vec3& n) const;

 private:
  const SolidParams& p_;
  Mat3 Fe_, sigma_;
  Real A_;    ///< the entropy amplitude 𝓔_t / exp[(γ₀ − γ)/q] (eq. 111)
  Real rho_;  ///< ρ̃ = ρ₀ det(Fᵖ g) (eq. 96a)
};

/// ElasticResponse of the states of several SIMD lanes (Lanes.hpp), one state a lane:
/// `stress()` is ElasticResponse::stress() of each lane's state and `acousticTensor(n)`
/// the tensor 𝒜_nn whose decomposition (acousticModesFromTensor at `density()`) is
/// ElasticResponse::acousticModes(n), bit for bit (the same kernels, operation for
/// operation). `valid` gets the lanes whose state ElasticResponse takes (its constructor
/// throws for the others, whose values here are unspecified).
class ElasticResponseLanes {
 public:
  ElasticResponseLanes(const ElasticPlasticSolid& m, const SolidStateLanes& s, LaneMask& valid);
  const Mat3Lanes& stress() const { return sigma_; }
  /// 𝒜_nn (eq. 135) of each lane for the unit direction of n.
  Mat3Lanes acousticTensor(const Vec3& n) const;
  /// ρ̃ = ρ₀ det(Fᵖ g) (eq. 96a), the density of the decomposition of eq. (139).
  const RealLanes& density() const { return rho_; }

 private:
  const SolidParams& p_;
  Mat3Lanes Fe_, sigma_;
  RealLanes A_;    ///< the entropy amplitude 𝓔_t / exp[(γ₀ − γ)/q] (eq. 111)
  RealLanes rho_;  ///< ρ̃
};

}  // namespace cesf::materials
