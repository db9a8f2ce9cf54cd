#pragma once
/// \file UnsplitGodunov.hpp
/// \brief The unsplit corner-transport-upwind (CTU) Godunov driver of §4.2.1,
/// eqs. (53)–(58), written once for every phase (Colella 1990; Saltzman 1994).
///
/// The driver knows the algorithm's structure — predictor fluxes, transverse corrections
/// of the traced states in conserved variables, corner-coupled final fluxes, the
/// conservative update — and nothing of the physics. A phase supplies a `Physics` class:
///
/// \code
///   struct Physics {
///     static constexpr int kNumCons, kNumPrim, kNumAux;  // component counts
///     static constexpr int kGhost;                        // ghost cells U needs
///     // Primitive q and auxiliary a (EOS derivatives, sound speed) on `cells` from U.
///     template <int D> void primitives(const Box<D>& cells, ConstView U, View q, View a) const;
///     // A per-cell limiter χ ∈ [0, 1] on `cells` (eqs. 74–78); 1 when unused.
///     template <int D> void flattening(const Box<D>& cells, ConstView q, ConstView a, View chi) const;
///     // Time-centred states at the low (qm) and high (qp) d-faces of every cell of
///     // `cells` (eqs. 64–90).
///     template <int D> void trace(int d, const Box<D>& cells, Real dt, Real dx, ConstView q,
///                                 ConstView a, ConstView chi, View qm, View qp) const;
///     // One state: q → U.
///     void primToCons(const Real* q, Real* U) const;
///     // One state: the traced q of a cell with auxiliaries a, corrected by the conserved
///     // increment dU (eqs. 56, 58), back to primitives with the thermodynamic update of
///     // eqs. (59)–(62).
///     void correct(const Real* q, const Real* a, const Real* dU, Real* qOut) const;
///     // The flux through a d-face from its left and right states (global frame).
///     void flux(int d, const Real* qL, const Real* aL, const Real* qR, const Real* aR,
///               Real* F) const;
///     // Source terms of eq. (63) on `cells`: U1 += dt G(½(q(U0) + q(U1))).
///     template <int D> void sources(const Box<D>& cells, ConstView U0, View U1, Real dt) const;
///   };
/// \endcode
///
/// In D = 1 the predictor flux is the final flux; in 2D the final states are corrected
/// by the other direction's predictor flux with Δt/(2Δ); in 3D six secondary fluxes
/// F̃^{d|e} with Δt/(3Δ) corrections (eqs. 55–56) feed the Δt/(2Δ) corner-coupled
/// corrections of eq. (58): 12 Riemann solves per cell.

#include <array>

#include "core/Real.hpp"
#include "grid/Box.hpp"
#include "grid/FArray.hpp"

namespace cesf::hydro {

/// Scratch arrays of one box, reused from box to box (re-defined only when the box
/// changes).
template <int D, class Physics>
struct CTUWorkspace {
  Box<D> valid;                        ///< the box the workspace was defined for
  FArray<D> q, a, chi;                 ///< primitives, auxiliaries, flattening on valid grown by kGhost - 2
  std::array<FArray<D>, 3> qm, qp;     ///< traced states at low / high d-faces (valid grown by 1)
  std::array<FArray<D>, 3> fPred;      ///< predictor fluxes F̃^d (eq. 54), on d-faces
  std::array<FArray<D>, 6> fSec;       ///< secondary fluxes F̃^{d|e} (eq. 55), 3D only
  std::array<FArray<D>, 3> fFinal;     ///< final fluxes F^d (eq. 57)
  FArray<D> U0;                        ///< Uⁿ on valid, for the time-centred sources (eq. 63c)
  void define(const Box<D>& v);
};

/// One CTU step of a box, and the pieces a level driver needs.
template <int D, class Physics>
class UnsplitGodunov {
 public:
  /// Keeps a reference to `phys`, which must outlive the driver.
  explicit UnsplitGodunov(const Physics& phys) : phys_(phys) {}

  /// Advances the conserved state U (Physics::kNumCons components, Physics::kGhost ghost
  /// cells filled) of the cells of `valid` by dt, eq. (53) then the sources of eq. (63).
  /// The final face fluxes (times nothing: per unit area and time) are left in
  /// `workspace().fFinal` for refluxing and diagnostics.
  void advanceBox(const Box<D>& valid, View U, const std::array<Real, D>& dx, Real dt);

  /// One sweep of a dimensionally split step (a comparison option, not the paper's
  /// method): the predictor flux of direction d alone (eq. 54 with the 1D tracing) updates
  /// the cells of `valid`; U's ghost cells must be current (the level exchanges between
  /// sweeps). With `sources`, the sources of eq. (63) follow, time-centred over this sweep.
  void sweepBox(int d, const Box<D>& valid, View U, const std::array<Real, D>& dx, Real dt, bool sources);

  /// The scratch arrays of the last box.
  const CTUWorkspace<D, Physics>& workspace() const { return ws_; }

 private:
  void saveAndUpdate(const Box<D>& valid, View U, int d0, int d1, const std::array<Real, D>& dx, Real dt);
  void correctedFluxes(int d, const Box<D>& faces, int e, int f, Real ce, Real cf,
                       const FArray<D>* Fe, const FArray<D>* Ff, FArray<D>& out);
  const Physics& phys_;
  CTUWorkspace<D, Physics> ws_;
  std::array<Real, D> dx_{};
  Real dt_ = 0;
};

}  // namespace cesf::hydro
