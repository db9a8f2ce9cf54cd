#pragma once
/// \file UnsplitGodunov.hpp
/// \brief The unsplit corner-transport-upwind (CTU) Godunov driver of §4.2.1,
/// eqs. (53)–(58) and (63), written once for every phase (Colella 1990; Saltzman 1994).
///
/// The driver knows the algorithm's structure — predictor fluxes, transverse corrections
/// of the traced states in conserved variables, corner-coupled final fluxes, the
/// conservative update — and nothing of the physics, which comes from a class that
/// satisfies `hydro::GodunovPhysics` (Physics.hpp). In D = 1 the predictor flux is the
/// final flux; in 2D the final states are corrected by the other direction's predictor
/// flux with Δt/(2Δ); in 3D six secondary fluxes F̃^{d|e} with Δt/(3Δ) corrections
/// (eqs. 55–56) feed the Δt/(2Δ) corner-coupled corrections of eq. (58): 12 Riemann
/// solves per cell. In 3D the stages run as a pipeline along z, a few planes at a time
/// (computeFluxes3D), so that their arrays are read back from cache; the values are those
/// of the stages run one after the other.
///
/// The step comes in three parts that a coupled update calls apart (the cut-cell
/// update of §2 uses the fluxes but not the plain update):
///  1. `computeFluxes`: the face fluxes F^d of a box (eqs. 54–58) into a `BoxFluxes`;
///  2. `update`: the conservative update of eq. (53) from given fluxes;
///  3. `sources`: the time-centred sources of eq. (63).
/// `advanceBox` calls them in that order (bit for bit the same as calling them apart).
///
/// Faces: the fluxes normal to d of the cells of a box live on the node box
/// `surroundingNodes(cells, d)`; face index c in direction d is the low d-face of
/// cell c (the one convention of the code, as in Chombo).
///
/// Ghost cells: U must hold Physics::kGhost filled ghosts around the box. The traced
/// states are needed on the box grown by one (the cells beside it feed the faces of the
/// box and the transverse corrections of the cells next to them), the tracing and
/// flattening of those cells read the rest (the Physics derives kGhost; for the fluid,
/// Reconstruction.hpp).

#include <array>
#include <utility>
#include <vector>

#include "core/Error.hpp"
#include "core/Real.hpp"
#include "grid/Box.hpp"
#include "grid/FArray.hpp"
#include "grid/PlaneRing.hpp"
#include "hydro/Physics.hpp"
#include "hydro/StepTimers.hpp"

namespace cesf::hydro {

/// The face fluxes of the cells of one box: `f[d]` holds the fluxes through the faces
/// normal to d, on `surroundingNodes(cells, d)`, per unit area and time.
template <int D>
struct BoxFluxes {
  std::array<FArray<D>, D> f;
  /// Sizes the arrays for the faces of `cells` with `nComp` components, their values
  /// unspecified (the storage is reused: FArray::reshapeScratch).
  void define(const Box<D>& cells, int nComp);
};

/// Per-cell switches of one box that a coupled update sets (each an empty view when
/// unused). Values are read as flags: 0 is off, anything else on.
struct CellMasks {
  /// Where the phase is present, its extension border included (§4.1); on the box grown
  /// by Physics::kGhost. No primitive is computed where it is 0 (the cell holds the
  /// Physics' absentState), and the fluxes of every face with an absent side are 0.
  /// The caller marks `firstOrder` the cells whose stencils reach absent cells.
  ConstView present;
  /// Where the traced states drop to first order: χ = 0, so q at every face of the cell
  /// is the cell value plus the tracing's half-step source, if the Physics has one (paper,
  /// end of §4.2: next to extended data); on the box grown by 1.
  ConstView firstOrder;
};

/// One CTU step of a box, in parts, for a Physics that satisfies the contract.
template <int D, class Physics>
  requires GodunovPhysics<Physics, D>
class UnsplitGodunov {
 public:
  static constexpr int NC = Physics::kNumCons, NP = Physics::kNumPrim, NA = Physics::kNumAux;
  /// Planes along z that each turn of the 3D plane pipeline advances its stages by
  /// (computeFluxes3D; docs/performance.md has the measurements it was chosen from).
  static constexpr int kDefaultPlaneSlab = 1;
  /// Values per traced state for its corrections (TracedAux) in 3D, 0 without. In 2D a
  /// traced state is corrected once at most (the final fluxes, eq. 58), so computing them
  /// with the tracing would save nothing (and the tracing's cells are more than the
  /// corrected ones): the Physics computes them in each correction there.
  static constexpr int NT = [] {
    if constexpr (D == 3 && TracedAux<Physics, D>)
      return Physics::kNumTracedAux;
    else
      return 0;
  }();

  /// Keeps a reference to `phys`, which must outlive the driver.
  explicit UnsplitGodunov(const Physics& phys) : phys_(phys) {}

  /// Part 1. The face fluxes F^d of the cells of `valid` (eqs. 54–58) over a step dt, into
  /// `F` (defined here for `valid`). U holds kGhost filled ghosts; `carried` (the
  /// Physics' kNumCarried fields, same ghosts) is read by the tracing.
  void computeFluxes(const Box<D>& valid, ConstView U, const std::array<Real, D>& dx, Real dt, BoxFluxes<D>& F,
                     const CellMasks& masks = {}, ConstView carried = {});

  /// Part 2. Eq. (53): U −= Δt/Δx_d (F_d(c + e_d) − F_d(c)) on `valid`, the directions in
  /// order 0, 1, 2, component after component.
  void update(const Box<D>& valid, View U, const BoxFluxes<D>& F, const std::array<Real, D>& dx, Real dt);

  /// Part 3. The sources of eq. (63) on `valid`: U1 += Δt G(½(q(U0) + q(U1))), U0 = Uⁿ.
  void sources(const Box<D>& valid, ConstView U0, View U1, Real dt, View carried = {});

  /// Parts 1–3 in order: the step of eqs. (53)–(63) of one box. The fluxes stay in
  /// `fluxes()` (for refluxing and diagnostics).
  void advanceBox(const Box<D>& valid, View U, const std::array<Real, D>& dx, Real dt, View carried = {});

  /// One sweep of a dimensionally split step (a comparison option, not the paper's
  /// method): the predictor flux of direction d alone (eq. 54 with the 1D tracing) updates
  /// the cells of `valid`; U's ghost cells must be current (the level exchanges between
  /// sweeps). With `withSources`, the sources of eq. (63) follow, time-centred over this sweep.
  void sweepBox(int d, const Box<D>& valid, View U, const std::array<Real, D>& dx, Real dt, bool withSources,
                View carried = {});

  /// The planes a turn of the 3D plane pipeline advances by (≥ 1; a number at least the
  /// box's height runs the stages one after the other over the whole box). The fluxes do
  /// not depend on it, bit for bit (a unit test); only where the arrays are read from does.
  void setPlaneSlab(int planes) {
    CESF_REQUIRE(planes >= 1, "UnsplitGodunov::setPlaneSlab: needs at least one plane a turn");
    planeSlab_ = planes;
  }
  int planeSlab() const { return planeSlab_; }

  /// The fluxes of the last `advanceBox` or `sweepBox` (direction d only for a sweep).
  const BoxFluxes<D>& fluxes() const { return fluxes_; }
  /// Time spent in each part since the driver was made (or reset).
  const StepTimers& timers() const { return timers_; }
  StepTimers& timers() { return timers_; }

 private:
  // The 3D plane pipeline's lags (computeFluxes3D's comment): the planes each stage runs
  // ahead of the finals.
  static constexpr int kLagFinal = 0, kLagSecondary = kLagFinal + 1, kLagPredictor = kLagSecondary + 1;
  static constexpr int kLagTrace = kLagPredictor, kLagFlattening = kLagTrace;
  static constexpr int kLagPrimitives = kLagFlattening + (Physics::kGhost - 1);

  /// Scratch arrays of one box, reused from box to box: moved to a box of the same shape,
  /// their storage reused for one of another (reshapeScratch). For the 3D plane pipeline
  /// the planes of those it writes and reads repeat in memory (PlaneRingArray) after the
  /// planes that are alive at once (Workspace::define derives them).
  struct Workspace {
    Box<D> valid;                           ///< the box the workspace was defined for
    int slab = -1;                          ///< the pipeline's planes a turn it was defined for (0: none)
    PlaneRingArray<D> q, a, chi;            ///< primitives, auxiliaries on valid grown by kGhost; χ on valid grown by 1
    std::array<PlaneRingArray<D>, 3> qm, qp;  ///< traced states at low / high d-faces (valid grown by 1)
    std::array<PlaneRingArray<D>, 3> tm, tp;  ///< their TracedAux values (NT components)
    std::array<PlaneRingArray<D>, 3> fPred;   ///< predictor fluxes F̃^d (eq. 54) on d-faces of valid grown by 1
    std::array<PlaneRingArray<D>, 6> fSec;    ///< secondary fluxes F̃^{d|e} (eq. 55), 3D only
    FArray<D> U0;                           ///< Uⁿ on valid, for the time-centred sources (eq. 63c)
    std::vector<Real> rows;                 ///< row scratch: corrected states and increments
    int rowLen = 0;                         ///< entries per scratch row
    /// With a presence mask that leaves cells of valid grown by 1 absent: per row (j, k)
    /// of that box, the first and last present cell (first > last: none). The tracing and
    /// the face passes then work on those spans only, and the faces beyond them, which
    /// have an absent side, get the flux 0 without a solve.
    bool restricted = false;
    std::vector<int> spanLo, spanHi;
    int spanJ0 = 0, spanK0 = 0, spanNj = 0;  ///< the rows' first j and k, and rows per k
    /// The arrays for the box v: for the 3D plane pipeline of `slab` planes a turn, their
    /// planes repeating (slab ≥ 1), or whole (slab 0: 1D, 2D, the split sweeps).
    void define(const Box<D>& v, int slab);
  };
  /// The span of cells [lo, hi] of row (j, k) of valid grown by 1 (restricted only).
  std::pair<int, int> span(int j, int k) const;

  /// Steps 1–3 of a step on the whole box (1D, 2D, the split sweeps): primitives and
  /// flattening, then the tracing of every direction (allDirections) or of onlyDir.
  void primitivesAndTrace(const Box<D>& valid, ConstView U, const std::array<Real, D>& dx, Real dt,
                          const CellMasks& masks, ConstView carried, bool allDirections, int onlyDir);
  /// The 3D fluxes: the stages of the step as a pipeline along z (computeFluxes3D's comment).
  void computeFluxes3D(const Box<D>& valid, ConstView U, const std::array<Real, D>& dx, Real dt, BoxFluxes<D>& F,
                       const CellMasks& masks, ConstView carried);
  /// The stages, each on any part of its box (valid's box grown by kGhost for the
  /// primitives, by 1 for the flattening and the tracing): each row's span of present
  /// cells (restricted; first), the primitives, the flattening χ, the tracing of d.
  void prepareSpans(const Box<D>& valid, const CellMasks& masks);
  void primitivesOn(const Box<D>& cells, const Box<D>& valid, ConstView U, const CellMasks& masks);
  void flatteningOn(const Box<D>& cells, const CellMasks& masks);
  void traceOn(int d, const Box<D>& cells, const std::array<Real, D>& dx, Real dt, ConstView carried, bool corrected);
  /// The d-fluxes F on `faces`: of the traced states (fe without data), or of the states
  /// corrected by the e-fluxes fe with ce and (ff with data) the f-fluxes ff with cf.
  void facePass(int d, const Box<D>& faces, int e, int f, Real ce, Real cf, ConstView fe, ConstView ff, View F,
                const CellMasks& masks);

  const Physics& phys_;
  Workspace ws_;
  BoxFluxes<D> fluxes_;
  StepTimers timers_;
  int planeSlab_ = kDefaultPlaneSlab;
};

}  // namespace cesf::hydro
