#pragma once
/// \file FluidIntegrator.hpp
/// \brief A level of the single-phase fluid: ghost filling, the CFL step of §5.4 and
/// the unsplit PPM step of §4.2 on every local box.

#include <array>
#include <vector>

#include "fluid/FluidPhysics.hpp"
#include "grid/LevelData.hpp"
#include "grid/PhysBC.hpp"
#include "hydro/UnsplitGodunov.hpp"

namespace cesf::fluid {

/// How the conserved components mirror at a reflecting wall or symmetry plane:
/// ρ, ρE, ρQ even; ρv_a odd under the mirror normal to a.
std::vector<Parity> fluidParities();

/// Names of the conserved components for plotfiles ("density", "momentum_x", …).
std::vector<std::string> conservedNames();

/// The single-phase fluid on one level.
template <int D>
class FluidIntegrator {
 public:
  /// Keeps references to `phys` and `bc`, which must outlive the integrator.
  FluidIntegrator(const FluidPhysics& phys, const PhysBC<D>& bc);

  /// Ghost cells the conserved LevelData needs.
  static constexpr int ghostWidth() { return FluidPhysics::kGhost; }

  /// cfl / max over cells and directions of (|v_d| + c)/Δx_d (§5.4), a deterministic
  /// global minimum. The unsplit CTU is stable for CFL ≤ 1 in this measure.
  Real stableDt(const LevelData<D>& U, Real cfl) const;

  /// One step of length dt: ghost exchange, physical boundaries, then eqs. (53)–(63) on
  /// every local box. With options().split, D one-direction sweeps instead, each after its
  /// own exchange, in the order x, y, z on even steps and z, y, x on odd ones (Strang);
  /// the sources follow the last sweep.
  void advance(LevelData<D>& U, Real dt);

 private:
  const FluidPhysics& phys_;
  const PhysBC<D>& bc_;
  hydro::UnsplitGodunov<D, FluidPhysics> ctu_;
  long steps_ = 0;
};

}  // namespace cesf::fluid
