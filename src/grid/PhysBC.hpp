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
  /// Even under every mirror (density, energy, volume fraction).
  static Parity scalar() { return {}; }
  /// Component a of a vector: odd under the mirror normal to a, even otherwise.
  static Parity vector(int a) { return {[a](int d) { return d == a ? -1 : 1; }}; }
  /// Component (a, b) of a rank-2 tensor: odd when exactly one of a, b is normal.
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
  /// kinds[d][0] is the low face of direction d, kinds[d][1] the high face;
  /// `parity[n]` is how component n mirrors (empty: every component a scalar).
  /// Throws InputError when only one face of a direction is periodic.
  PhysBC(const std::array<std::array<BCKind, 2>, D>& kinds, std::vector<Parity> parity)
      : kinds_(kinds), parity_(std::move(parity)) {
    for (int d = 0; d < D; ++d)
      if ((kinds_[d][0] == BCKind::Periodic) != (kinds_[d][1] == BCKind::Periodic))
        throw InputError("boundary conditions: direction " + std::to_string(d) +
                         " is periodic on one face only (both faces must be periodic, or neither)");
  }

  BCKind kind(int d, int side) const { return kinds_[d][side]; }
  /// The periodicity these kinds imply (for the ProblemDomain).
  std::array<bool, D> periodicity() const;

  /// Fills ghost cells of every local box of `ld` that lie beyond a non-periodic face
  /// (and no others), including those of boxes that do not touch the face but whose
  /// ghost region reaches past it. The domain's periodicity must match the kinds.
  void fill(LevelData<D>& ld) const;
  /// The same for the local boxes b with into[b] != 0 only (flags by global box index,
  /// as LevelData::exchangeInto takes them).
  void fillInto(LevelData<D>& ld, const std::vector<char>& into) const;
  /// The same for one FArray whose valid box is `valid` (exposed for tests).
  void fill(FArray<D>& f, const Box<D>& valid, const ProblemDomain<D>& dom) const;

 private:
  std::array<std::array<BCKind, 2>, D> kinds_{};
  std::vector<Parity> parity_;
};

}  // namespace cesf
