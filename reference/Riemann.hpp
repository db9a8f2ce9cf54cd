#pragma once
/// \file Riemann.hpp
/// \brief The exact solution of a 1D Riemann problem between two materials (gas,
/// solid or vacuum on either side): the interface conditions of eqs. (127)–(130) in
/// uniaxial strain — continuity of the normal velocity and of the normal stress — solved
/// for the star normal stress σ*, and the self-similar solution assembled from the two
/// sides' fans.

#include <memory>
#include <string>
#include <vector>

#include "PointState.hpp"
#include "Wave.hpp"
#include "WaveCurve.hpp"
#include "materials/IdealGas.hpp"
#include "materials/SolidParams.hpp"

namespace cesf::reference {

/// A material of a reference problem.
struct MaterialSpec {
  enum class Kind { Gas, Solid, Vacuum };
  Kind kind = Kind::Vacuum;
  std::string name;          ///< for messages and reports ("PBX-9404-like", "copper", …)
  materials::GasParams gas;  ///< when kind == Gas; Qdot0 = 0 makes it inert
  materials::SolidParams solid;  ///< when kind == Solid
};

/// The right-facing curve of material `m` from the complete state `ahead`
/// (GasCurve, inert or reacting, or SolidCurve). InputError for vacuum.
std::unique_ptr<RightWaveCurve> makeRightCurve(const MaterialSpec& m, const PointState& ahead);

/// x → −x: u → −u, and σ, g, Fᵖ conjugated by diag(−1, 1, 1). An involution.
PointState mirror(const PointState& s);

/// A left-side curve seen through the mirror: the left problem's state, mirrored,
/// is the ahead state of a right-facing curve.
class MirroredCurve {
 public:
  explicit MirroredCurve(std::unique_ptr<RightWaveCurve> right) : right_(std::move(right)) {}
  /// u*_L(σ*) = −u*_R(σ*) of the mirrored problem; increasing in σ*.
  Real velocity(Real sigmaStar) const { return -right_->velocity(sigmaStar); }
  Real maxNormalStress() const { return right_->maxNormalStress(); }
  /// The fan on (−∞, u*], segments in increasing ξ, waves from the contact outward.
  SideFan fan(Real sigmaStar) const;

 private:
  std::unique_ptr<RightWaveCurve> right_;
};

/// Options of the interface solve.
struct RiemannOptions {
  /// Relative tolerance on σ* and u* (issue: 1e-12); the root is bracketed and refined
  /// by Brent to 1e-15 and then checked against this.
  Real tolerance = 1e-12;
  /// Two solids stick (sustain tension across the interface) when true; otherwise any
  /// interface separates when it would have to carry tension.
  bool stick = true;
};

/// The exact self-similar solution of a Riemann problem, centred at x0.
class RiemannSolution {
 public:
  RiemannSolution(std::vector<Segment> segments, std::vector<Wave> waves, Real x0,
                  Real uStar, Real sigmaStar);

  /// The state at ξ = (x − x0)/t. At a discontinuity, the state on its right.
  PointState sample(Real xi) const;
  /// The state at (x, t), t > 0 (the initial data at t = 0).
  PointState at(Real x, Real t) const;
  /// All waves, left to right, with the contact(s) in between.
  const std::vector<Wave>& waves() const { return waves_; }
  /// The segments in increasing ξ.
  const std::vector<Segment>& segments() const { return segments_; }
  /// ξ of every segment boundary (discontinuities and fan edges), increasing.
  std::vector<Real> breakpoints() const;
  /// Interface (contact) velocity u* and normal stress σ* [km/s, GPa]. For a vacuum gap
  /// between two fronts, u* is NaN and σ* = 0.
  Real interfaceVelocity() const { return uStar_; }
  Real interfaceStress() const { return sigmaStar_; }
  /// Centre x0 of the problem.
  Real x0() const { return x0_; }
  /// The wave structure as text: one line per wave (kind, family, head, tail speeds)
  /// followed by the state between consecutive waves.
  std::string describeWaves() const;

 private:
  std::vector<Segment> segments_;
  std::vector<Wave> waves_;
  Real x0_, uStar_, sigmaStar_;
};

/// Solves the Riemann problem with `left` on x < x0 and `right` on x > x0.
/// Complete states are expected (see gasState/solidState). Either side may be vacuum
/// (material kVacuum), not both.
/// Errors: InputError for an impossible problem (both vacuum; two solids pulled apart
/// when options.stick = false is fine, but a stuck interface beyond a solid's tensile
/// limit is cavitation the model cannot represent).
RiemannSolution solveRiemann(const MaterialSpec& leftMaterial, const PointState& left,
                             const MaterialSpec& rightMaterial, const PointState& right,
                             Real x0 = 0.0, const RiemannOptions& options = {});

}  // namespace cesf::reference
