#pragma once
/// \file LevelIntegrator.hpp
/// \brief One level of a Godunov phase: ghost filling, the CFL step of §5.4, the unsplit
/// step of §4.2.1 (or split sweeps) on every local box, deterministic totals — written
/// once for every Physics that satisfies hydro::GodunovPhysics (the fluid today, the
/// solid next).

#include <array>
#include <memory>
#include <vector>

#include "grid/LevelData.hpp"
#include "grid/PhysBC.hpp"
#include "hydro/Physics.hpp"
#include "hydro/StepTimers.hpp"
#include "hydro/UnsplitGodunov.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::hydro {

/// mpi::collectively: `f` on this rank, and the lowest failing rank's RunError thrown on
/// every rank if `f` threw on any.
using mpi::collectively;

/// A phase on one level of boxes.
template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
class LevelIntegrator {
 public:
  /// Keeps references to `phys` and `bc`, which must outlive the integrator. With
  /// `split`, `advance` takes dimensionally split sweeps instead of the unsplit CTU.
  LevelIntegrator(const Physics& phys, const PhysBC<D>& bc, bool split = false);

  /// Ghost cells the conserved LevelData needs.
  static constexpr int ghostWidth() { return Physics::kGhost; }

  /// cfl / max over cells and directions of the Physics' signal rate (§5.4), a
  /// deterministic global minimum. The unsplit CTU is stable for CFL ≤ 1 in this measure.
  Real stableDt(const LevelData<D>& U, Real cfl) const;

  /// Neighbours and periodic images, then the physical boundaries (timed as "exchange"),
  /// of U and of the carried fields (with the Physics' `carriedParities()` if it has
  /// them, else as scalars).
  void fillGhosts(LevelData<D>& U);

  /// One step of length dt: ghost filling, then eqs. (53)–(63) on every local box. With
  /// split sweeps, D one-direction sweeps instead, each after its own ghost filling, in
  /// the order x, y, z on even steps and z, y, x on odd ones (Strang); the sources follow
  /// the last sweep.
  void advance(LevelData<D>& U, Real dt);

  /// Σ U V of every conserved component over the valid cells, summed per box and then in
  /// box order: the same on any number of ranks.
  std::vector<Real> totals(const LevelData<D>& U) const;

  /// The Physics' carried fields (kNumCarried components, kGhost ghosts) on U's layout,
  /// made on first use; null while kNumCarried = 0.
  LevelData<D>* carried(const LevelData<D>& U);

  /// The box driver (for the parts of a step a coupled update calls apart).
  UnsplitGodunov<D, Physics>& driver() { return ctu_; }
  /// Time per part of the steps so far on this rank (the exchange included).
  const StepTimers& timers() const { return ctu_.timers(); }

  const Physics& physics() const { return phys_; }

 private:
  const Physics& phys_;
  const PhysBC<D>& bc_;
  PhysBC<D> carriedBC_;  ///< U's boundary kinds with the carried fields' parities
  bool split_;
  UnsplitGodunov<D, Physics> ctu_;
  std::unique_ptr<LevelData<D>> carried_;
  long steps_ = 0;
};

}  // namespace cesf::hydro
