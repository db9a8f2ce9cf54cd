#pragma once
/// \file RiemannDeck.hpp
/// \brief The deck's `[riemann]` section: a planar Riemann problem along x between two
/// materials (or a material and vacuum), as posed by Tables II and III of the paper.
///
/// \code
///   [riemann]
///   x0 = 50.0                       # the initial interface [length]
///   [riemann.left]
///   material = "copper"             # a [[material]] name, or "vacuum"
///   v = [2.0, 0.0, 0.0]             # velocity [km/s]
///   rho = 8.93                      # density; a solid's g = (ρ/ρ₀)^(1/3) I (reading notes)
///   [riemann.right]
///   material = "gas"
///   rho = 1.84
///   e = 2.938e-5                    # or p = …
///   Q = 5.543
/// \endcode
/// A solid side without `e` takes "𝓔 such that 𝓔_t = 0" (Tables II, III, eq. 121).
/// The same section will initialise `cesf run` of the multi-material solver; today it is
/// read by `cesf-exact`, which evaluates the exact solution (reference/).

#include <optional>
#include <string>

#include "core/Real.hpp"
#include "io/Deck.hpp"
#include "io/Schema.hpp"
#include "materials/Tensor.hpp"

namespace cesf::setup {

/// One side of a `[riemann]` problem as the deck gives it (the model fills the rest).
struct RiemannSide {
  std::string material;            ///< a [[material]] name, "vacuum", or "rigid" (coupled runs)
  materials::Vec3 v = materials::Vec3::Zero();  ///< velocity [km/s]
  std::optional<Real> rho;         ///< density [g/cc]
  std::optional<Real> p;           ///< pressure [GPa] (fluids)
  std::optional<Real> e;           ///< specific internal energy 𝓔 [kJ/g]
  Real Q = 0;                      ///< chemical energy [kJ/g] (fluids)
  std::optional<materials::Vec3> g;  ///< diagonal of g (solids)
  materials::Vec3 Fp = materials::Vec3::Ones();  ///< diagonal of Fᵖ (solids)
  Real kappa = 0;                  ///< work hardening κ (solids)
  bool isVacuum() const { return material == "vacuum"; }
  /// A rigid wall at rest (run.physics = "coupled" only).
  bool isRigid() const { return material == "rigid"; }
};

/// A `[riemann]` problem.
struct RiemannSetup {
  Real x0 = 0;          ///< initial interface position [length]
  bool stick = true;    ///< two solids stick (carry tension) across the interface
  RiemannSide left, right;
};

/// Adds `[riemann]` (and run.physics = "riemann") to `s`.
void registerRiemannKeys(io::Schema& s);

/// Adds the keys of one side's state (v, rho, p, e, Q, g, Fp, kappa; not `material`) to
/// `t`: the [riemann] sides, the phases of [[coupled.phase]] and their regions.
void addSideStateKeys(io::TableSpec& t);

/// Rule helper: the state at deck table `path` (keys of addSideStateKeys) suits the
/// material `material` (a [[material]] name, "vacuum", or, with run.physics = "coupled",
/// "rigid"): the keys its model needs, none it does not use. Errors name `path`.
void checkSideState(io::RuleContext& c, const std::string& path, const std::optional<std::string>& material);

/// Reads the state at `path` of a validated deck for `material`.
RiemannSide readSideState(const io::Deck& deck, const std::string& path, const std::string& material);

/// Reads the `[riemann]` section of a validated deck; InputError when it is absent.
RiemannSetup readRiemann(const io::Deck& deck);

}  // namespace cesf::setup
