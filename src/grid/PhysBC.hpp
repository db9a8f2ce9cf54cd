#pragma once
/// \file PhysBC.hpp
/// \brief Physical boundary conditions: fill the ghost cells that lie outside a
/// non-periodic face of the domain.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "grid/LevelData.hpp"

namespace cesf {

/// What happens at one face of the domain.
enum class BCKind {
  Periodic,    ///< handled by the exchange (both sides of a direction must agree)
  Outflow,     ///< zero gradient: ghost cells copy the nearest valid cell
  Reflecting,  ///< a slip wall: mirror image, odd components (the normal vector component) flip sign
  Symmetry     ///< a symmetry plane: mirror image with the same parities as Reflecting
};

/// Parses "periodic", "outflow", "reflecting", "symmetry" (throws InputError otherwise).
BCKind parseBCKind(const std::string& s);
const char* toString(BCKind k);

/// How a component transforms under the mirror in direction d: +1 or -1.
/// Scalars are even; the component a of a vector is odd in direction a only; a
/// tensor component T_ab is odd when exactly one of a, b is the normal (the hook for
/// g and Fp of the solid phase: use `Parity::tensor`).
struct Parity {
  /// sign(d): the sign of the mirrored value for a face normal to direction d.
  std::function<int(int d)> sign = [](int) { return 1; };
  static Parity scalar() { return {}; }
  static Parity vector(int a) { return {[a](int d) { return d == a ? -1 : 1; }}; }
  static Parity tensor(int a, int b) { return {[a, b](int d) { return ((a == d) != (b == d)) ? -1 : 1; }}; }
};

/// The boundary conditions of a level: one kind per face, one parity per component.
/// `fill` must follow `LevelData::exchange`: it fills direction after direction, each
/// slab spanning the full ghosted extent of the other directions, so that edge and
/// corner ghosts come out right (they take the already-filled values of the earlier
/// directions).
template <int D>
class PhysBC {
 public:
  PhysBC() = default;
  /// kinds[d][0] is the low face of direction d, kinds[d][1] the high face.
  PhysBC(const std::array<std::array<BCKind, 2>, D>& kinds, std::vector<Parity> parity)
      : kinds_(kinds), parity_(std::move(parity)) {}

  BCKind kind(int d, int side) const { return kinds_[d][side]; }
  /// The periodicity these kinds imply (for the ProblemDomain).
  std::array<bool, D> periodicity() const;

  /// Fills ghost cells of every local box of `ld` that lie beyond a non-periodic face.
  void fill(LevelData<D>& ld) const;
  /// The same for one FArray whose valid box is `valid` (exposed for tests).
  void fill(FArray<D>& f, const Box<D>& valid, const ProblemDomain<D>& dom) const;

 private:
  std::array<std::array<BCKind, 2>, D> kinds_{};
  std::vector<Parity> parity_;
};

}  // namespace cesf
