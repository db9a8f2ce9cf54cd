#pragma once
/// \file CoupledLevel.hpp
/// \brief One level of a coupled problem (§2): N phases on one layout (2 ≤ N ≤ 4) — each a
/// fluid, a solid, vacuum, or (with N = 2) a rigid wall — with their volume fractions, and
/// the coupled step that joins the pieces of src/coupling/ in the order of §2 and
/// design.md's "one time step".
///
/// References: G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, §2 (steps
/// 1–4), §3, §4.1, §5.3, §6.2.
///
/// The step (`advance`), per box where not said otherwise:
///  1. ghosts of every phase's U and of the fractions;
///  2. the classes of each material phase and its extended states (§4.1), their ghosts;
///  3. the tⁿ planes (ELVIRA) and, in every mixed cell, the interface Riemann problem
///     along the plane's normal (§5.3): the interface velocity (eq. 153) and each
///     material side's F^B (eq. 151), with the normal out of its phase (where three
///     phases meet, see "More than two phases" below). Also in the
///     one-phase cells whose face is the interface (a face neighbour holds only the other
///     phase: an interface resting on a face, as at the start of the paper's problems),
///     with the face normal and the other phase's extended state; without it such a
///     cell would get A^B ≠ 0 as soon as the interface leaves the face, and no F^B;
///     Then each material phase's extended cells get the interface-velocity correction of
///     eqs. (50)–(52) (the Pilliod mean of [n·(v^interface − v)] n of the nearby interface
///     cells; optional and off by default: the paper reports it for "certain stiff
///     modeling experiments", not for its examples, and here it gains nothing on Table II
///     and breaks the release of a gas into vacuum, docs/method.md);
///  4. the interface velocity field (eqs. 152–153 in the interface cells and their
///     neighbourhood, InterfaceVelocityRule; extended into vacuum), averaged to the faces
///     (eq. 28); the fractions advanced (eqs. 24–27) and the tⁿ⁺¹ planes;
///  5. each phase's space–time apertures (eqs. 42–46; renormalized where more than two
///     phases meet, §3.3) and A^B (eq. 47), F^B estimated where A^B ≠ 0 but no interface
///     was solved (§6.2.2);
///  6. each material phase's face fluxes by its own CTU solver on its present and
///     extended cells, first order next to extended data (§4.2);
///  7. the cut-cell update, the redistribution (eqs. 11–17) and the phase's sources:
///     a fluid's (eq. 63: the reaction) on the hybrid state before the redistribution
///     (eq. 159), a solid's (the plastic return and constraints) on the redistributed one
///     (eqs. 157–158), both only where the phase is at tⁿ⁺¹; cells the phase has left
///     hold its absent state.
/// The step of §5.4: the largest rate of each material phase over the cells it occupies
/// (no allowance for fractional occupancy), and the VOF's stable step near interfaces.
///
/// More than two phases (§3.2–3.3: "ad hoc" where three meet, a set of codimension 2).
/// With N = 2 only phase 0 is reconstructed (phase 1's planes are its planes negated) and
/// the fractions sum to 1 by construction. With N > 2 every phase has its own planes and
/// its fractions advance separately, eq. (26) restoring Σ Λ = 1 with each phase's modulus
/// M (eqs. 154–156; vacuum 0). Each mixed cell holds one interface problem per pair of
/// phases it needs: the pair of its two largest fractions (the cell's interface velocity
/// and normal, step 4), and for every other phase present a problem against the largest
/// one; a pair's normal is out of its lower-numbered phase, the difference of the two
/// phases' unit plane normals. A cell full of one phase whose face neighbours lack it
/// takes the phase that fills those neighbours most. The phases' apertures, each from its
/// own planes, are scaled down on the faces where they sum to more than the face
/// (Apertures.hpp, renormalizeApertures). The Riemann problems use the cells' tⁿ states
/// advanced by half a step of their sources, as the paper does (§5.3.3, end), where the
/// phase's tracing does too.

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "coupling/Extension.hpp"
#include "coupling/riemann/InterfaceRiemann.hpp"
#include "grid/BoxLayout.hpp"
#include "grid/LevelData.hpp"
#include "grid/PhysBC.hpp"
#include "hydro/UnsplitGodunov.hpp"
#include "interface/VofAdvection.hpp"

namespace cesf::coupling {

/// Where a phase's sources enter the coupled step (§6.2.3).
enum class SourcePlacement {
  /// In the single-phase update, before the redistribution (eq. 159): the paper's choice
  /// for "all other source terms, including chemical reaction" (the fluid's).
  BeforeRedistribution,
  /// After it, on the redistributed state (eqs. 157–158): the solid's plastic return and
  /// its constraint corrections.
  AfterRedistribution,
};

/// What the coupled step needs of a material phase (a fluid or a solid), over the level.
template <int D>
class MaterialPhase {
 public:
  virtual ~MaterialPhase() = default;
  virtual SideKind kind() const = 0;
  virtual int nComp() const = 0;
  /// The conserved state (kGhost ghosts).
  virtual LevelData<D>& U() = 0;
  virtual const LevelData<D>& U() const = 0;
  virtual int ghost() const = 0;
  virtual const ExtensionSpec& extension() const = 0;
  /// Exchange and physical-boundary ghosts of U (and of carried fields); with `into`
  /// (a flag per box of the layout), of the flagged boxes only.
  virtual void fillGhosts(const std::vector<char>* into = nullptr) = 0;
  /// After extension on box l (the solid: §6.2.4 rescaling).
  virtual void afterExtension(int l, const Box<D>& cells, ConstView cls) = 0;
  /// The material velocity of a cell.
  virtual materials::Vec3 velocity(int l, int i, int j, int k) const = 0;
  /// The side of an interface problem of a cell's state, in the frame R of normal n,
  /// advanced by half a step Δt/2 of its sources where its tracing adds them too (§5.3.3,
  /// end: a solid's plastic source of eq. 136 from its last rates, solid.trace_source; a
  /// fluid's reaction, fluid.trace_reaction), so that the interface problem and the faces
  /// next to it are centred alike.
  virtual InterfaceSide side(int l, int i, int j, int k, const Mat3& R, const materials::Vec3& n, Real dt) const = 0;
  /// F^B (eq. 151) of the cell's phase with outward normal nOut (grid frame): the
  /// interface traction σ* nOut, the side's starred velocity v (grid), its amplitudes c
  /// (solid) in the frame R, whose normal is ±nOut; `side` is the cell's side of the
  /// problem (from `side`: a solid's acoustic decomposition, not computed again).
  virtual void boundaryFlux(int l, int i, int j, int k, const InterfaceSide& side, const Mat3& R,
                            const materials::Vec3& nOut, const materials::Vec3& tOut, const materials::Vec3& v,
                            const materials::Vec3& c, Real* F) const = 0;
  /// The physical flux of the cell's own state through a surface of unit normal n (grid
  /// frame), F(U)·n = Σ_d n_d F_d(U) (the phase's face flux with that state on both
  /// sides). It closes the apertures of a cell the phase fills at both times whose faces
  /// do not close (eq. 42's mean next to a cut cell): a uniform state then stays uniform.
  virtual void ownFlux(int l, int i, int j, int k, const materials::Vec3& n, Real* F) const = 0;
  /// Whether the redistribution (eqs. 16–17) weighs the phase's components apart
  /// (redistributionWeights); false: the mass weighting ρ^ref of every component (a solid).
  virtual bool weighsComponents() const { return false; }
  /// Per-component weights of the redistribution on the cells of `region` from U^ref,
  /// into w (nComp components), where weighsComponents(). A fluid weighs its energy by
  /// the thermal energy density ρ𝓔 = ρE − ρQ − ½|ρv|²/ρ (floored at 1e-12 ρE): a cold gas
  /// then gives up or takes a deficit's mass and chemical energy but almost none of its
  /// total energy, which the hot neighbours take — a cold explosive next to a detonation
  /// front stays admissible.
  virtual void redistributionWeights(const Box<D>& region, ConstView Uref, View w) const {
    (void)region;
    (void)Uref;
    (void)w;
  }
  /// The Cauchy stress of a cell's state (a fluid's −P I).
  virtual Mat3 stress(int l, int i, int j, int k) const = 0;
  /// The modulus M of the fractions' eq. (26) at a cell's state: a fluid's isentropic
  /// K_S = ρc² (eq. 154), a solid's K_S from its elastic constants (eqs. 155–156). With two
  /// phases eq. 26 is the identity (Σ Λ̃ = 1 by construction), so the two-phase step does
  /// not evaluate it; a vacuum's M is 0 and a rigid wall's ∞ (VofAdvection.hpp).
  virtual Real modulus(int l, int i, int j, int k) const = 0;
  /// The CTU fluxes of box l (eqs. 54–58) with the masks.
  virtual void computeFluxes(int l, const hydro::CellMasks& masks, Real dt, hydro::BoxFluxes<D>& F) = 0;
  /// The sources (eq. 63, the solid's §6.2.3) on box l: U1 += Δt G of the time-centred
  /// state of U0 and U1 (eqs. 158–159), in every valid cell.
  virtual void sources(int l, ConstView U0, View U1, Real dt) = 0;
  /// Where they enter the step.
  virtual SourcePlacement sourcePlacement() const = 0;
  /// Whether `sources` changes anything (a fluid without reaction or body force: no), so
  /// that the step can skip the call and its per-cell preparation.
  virtual bool hasSources() const { return true; }
  /// The largest signal rate max_d (|v_d| + c)/Δx_d over `cells` of box l (a box, not a
  /// cell, per call: the step's rate is taken over rows of cells, not cell by cell).
  virtual Real maxRate(int l, const Box<D>& cells) const = 0;
  /// U of the absent state.
  virtual void absentConserved(Real* U) const = 0;
  /// The level passes that keep the phase's constraints after the coupled step, given
  /// the fractions at tⁿ⁺¹ (ghosts filled) and the phase's component `a`: for a solid in
  /// 2D and 3D the ∇×gᵀ correction of §6.2.3 with strength `curlNu` in the cells whose
  /// 3^D neighbourhood is all solid, and det g relaxed again there. Collective; a fluid
  /// has none.
  virtual void constraintPasses(const LevelData<D>& fractions, int a, Real curlNu) {
    (void)fractions;
    (void)a;
    (void)curlNu;
  }
  /// Whether constraintPasses does anything (else the step skips the fractions' ghosts
  /// it would need).
  virtual bool hasConstraintPasses() const { return false; }
  /// The tracing's reach (1 PLM, 2 PPM) for the first-order mask.
  virtual int reach() const = 0;
  /// Whether the state of cell (i, j, k) of `U` (this phase's components, e.g. U() of
  /// box l or a U^ref) is one the phase can hold: a fluid's ρ > 0 and internal energy
  /// > 0, a solid's ρ > 0.
  virtual bool admissible(ConstView U, int i, int j, int k) const = 0;
};

/// One phase of a coupled level: a material (fluid or solid), vacuum, or a rigid wall at
/// rest (v_n = 0; the fractions then stay as they are; two phases only).
template <int D>
struct CoupledPhase {
  std::string name;
  std::unique_ptr<MaterialPhase<D>> material;  ///< null for vacuum and a wall
  bool rigid = false;                          ///< a wall at rest (material null)
};

/// What one coupled step did (over the level).
struct CoupledStepReport {
  long interfaceCells = 0;     ///< two-phase cells with a Riemann problem
  long separatedCells = 0;     ///< of those, sides that came apart
  long unresolvedFB = 0;       ///< cells with A^B ≠ 0 and no F^B to estimate from
  std::vector<std::vector<Real>> unplaced;  ///< per phase, deficits with no receiver (level-wide sums)
  long renormalizedFaces = 0;  ///< faces whose apertures were scaled (more than two phases)
  long refusedCells = 0;       ///< cells that refused redistribution shares (a second pass)
  interface::VofStepStats vof;
};

/// Wall time per part of the coupled steps (this rank), in the order of a step: so that a
/// user sees where a coupled run's time goes (summary.json "timers", the end of run.log).
struct CoupledStepTimers {
  double extension = 0;     ///< ghosts, classes and extended states (§4.1, §6.2.4)
  double planes = 0;        ///< the tⁿ and tⁿ⁺¹ planes (ELVIRA, §3.1)
  double interfaces = 0;    ///< the interface Riemann problems and F^B (§5.3, eq. 151)
  double vof = 0;           ///< the interface velocity field and the fractions' advection (eqs. 24–28, 152–153)
  double apertures = 0;     ///< space–time apertures, A^B and the missing F^B (eqs. 42–47, §6.2.2)
  double fluxes = 0;        ///< each phase's own CTU fluxes (§4.2)
  double cutCells = 0;      ///< the hybrid update, the fluids' sources and the ledger (eqs. 11–15, 159)
  double redistribution = 0;///< the deficits' redistribution and its passes (eqs. 16–17)
  double sources = 0;       ///< the solids' sources after the redistribution (eqs. 157–158)
  double constraints = 0;   ///< the constraint passes (§6.2.3)

  std::vector<std::pair<std::string, double>> named() const {
    return {{"extension", extension}, {"planes", planes},   {"interface_problems", interfaces},
            {"vof", vof},             {"apertures", apertures}, {"phase_fluxes", fluxes},
            {"cut_cell_update", cutCells}, {"redistribution", redistribution}, {"solid_sources", sources},
            {"constraints", constraints}};
  }
};

/// Where the interface problems' velocity (eq. 153) enters the interface velocity field
/// of §5.3.4 (`coupled.interface_velocity`).
enum class InterfaceVelocityRule {
  /// In the interface cells and their face neighbours (eq. 153 "in the neighborhood of the
  /// material interface"), where the star state has matter on each material side and the
  /// sides hold together; eq. 28 then gives every face of an interface cell the interface
  /// problems' velocity. At a gas's front into vacuum (starred density 0: the tail of a
  /// fan whose velocity varies up to the front) and where sides separated, as Cells.
  Neighbourhood,
  /// In the interface cells only; their faces average it with the neighbours' material
  /// velocities (eq. 28 on eqs. 152–153 as printed).
  Cells,
};

/// The options of a coupled level (the deck's `[coupled]`).
struct CoupledOptions {
  interface::VofOptions vof{};                 ///< the fractions' advection (floor ε of eq. 27)
  SolidContact contact = SolidContact::Stick;  ///< two solids: eq. (132) or (131)
  bool velocityCorrection = false;             ///< eqs. (50)–(52) on the extended states
  InterfaceVelocityRule interfaceVelocity = InterfaceVelocityRule::Neighbourhood;
  /// N > 2: in a cell where vacuum meets two or more materials, each material whose
  /// interface problem is not the one with the vacuum moves its fraction with the velocity
  /// of its own problem against the vacuum (VofAdvection's per-phase fields), not with the
  /// cell's one velocity: a gas sliding over a solid then fills the vacuum between them
  /// at its front's speed instead of being held at the solid's (docs/method.md).
  bool phaseVelocities = true;
  /// ν of a solid phase's ∇×gᵀ correction after each step in 2D and 3D (§6.2.3,
  /// solid/CurlCorrection.hpp), in the cells whose neighbourhood is all solid; 0 turns it off.
  Real curlDiffusion = 0.1;
  /// Which boxes one phase fills take the shortcuts of CoupledLevel::findPureBoxes (the
  /// same values as the cut-cell path gives there, without its passes): FilledAndPure, the
  /// run's; Filled, the single-phase update but every CTU with masks; None, every box the
  /// cut-cell path (the references the tests compare the shortcuts with).
  enum class BoxShortcuts { None, Filled, FilledAndPure };
  BoxShortcuts boxShortcuts = BoxShortcuts::FilledAndPure;
};

/// N phases on one layout and their coupled step (see the file comment).
template <int D>
class CoupledLevel {
 public:
  /// The most phases a level holds.
  static constexpr int kMaxPhases = 4;
  /// `phases` (2 to kMaxPhases, at least one material; a rigid wall only with N = 2) on
  /// `layout`; `kinds` the physical boundary kinds (for the fractions and the velocity
  /// fields).
  CoupledLevel(const BoxLayout<D>& layout, std::vector<CoupledPhase<D>> phases,
               const std::array<std::array<BCKind, 2>, D>& kinds, CoupledOptions options = {});

  /// The number of phases N.
  int numPhases() const { return static_cast<int>(phases_.size()); }
  /// Λ of the phases (component a for phase a). The access for writing forgets the
  /// planes kept from the last step (nextPlanes_): the next step reconstructs its tⁿ
  /// planes from the fractions as they are then.
  LevelData<D>& fractions() {
    nextPlanesValid_ = false;
    filledValid_ = false;
    return frac_;
  }
  const LevelData<D>& fractions() const { return frac_; }
  /// Phase a's material (null for vacuum).
  MaterialPhase<D>* material(int a) { return phases_[a].material.get(); }
  /// How this rank's boxes took the last step (findPureBoxes): cut (the cut-cell path),
  /// filled by one phase within the small margin only (its single-phase update from CTU
  /// fluxes with masks), pure (its single-phase update without masks).
  struct BoxCounts {
    int cut = 0, filled = 0, pure = 0;
  };
  BoxCounts boxCounts() const {
    BoxCounts c;
    for (std::size_t l = 0; l < filled_.size(); ++l) {
      if (pure_[l] >= 0)
        ++c.pure;
      else if (filled_[l] >= 0)
        ++c.filled;
      else
        ++c.cut;
    }
    return c;
  }
  const std::string& name(int a) const { return phases_[a].name; }

  /// The step of §5.4 at Courant number `cfl`.
  Real stableDt(Real cfl);
  /// One coupled step.
  CoupledStepReport advance(Real dt);
  /// Σ Λ V U of phase a over the level (deterministic order), per component.
  std::vector<Real> totals(int a) const;
  /// The smallest nonzero Λ of any phase on the level (1 if none is below 1). Collective.
  Real smallestFraction() const;
  /// Σ over the steps of the fluxes of phase a out of the domain through its boundary
  /// faces (Σ A F, outward positive), per component.
  const std::vector<Real>& boundaryOutflow(int a) const { return outflow_[a]; }
  /// Σ over the steps of what phase a gave through its interfaces (Σ A^B F^B, eq. 151
  /// with the normal out of the phase), per component. Over both phases the momentum and
  /// energy parts cancel (the tractions are equal and opposite), and the mass part is 0.
  const std::vector<Real>& interfaceOutflow(int a) const { return exchange_[a]; }
  /// Seconds per part of the steps so far (this rank).
  const CoupledStepTimers& timers() const { return timers_; }

 private:
  void extendPhases();
  void correctExtendedVelocities();
  void solveInterfaces(const std::vector<typename interface::VofAdvection<D>::Planes>& planes, Real dt);
  /// F^B in the cells with A^B ≠ 0 that the tⁿ problems left without one (what this
  /// code adds to §6.2.2): a cell counted full by the apertures, or nearly full at both
  /// times, takes its own state's flux through ñ; the others are left to the neighbours'
  /// mean (Step 5c). Collective (exchanges F^B and its flags).
  template <class Apertures, class Planes>
  void closeApertures(const Apertures& aps, const Planes& planes0, const Planes& planes1, const LevelData<D>& frac0);
  /// The local boxes one phase fills with every cell within a margin of them (Λ = 1 at
  /// tⁿ and the other phases' 0, in this box and in every cell that near, periodic images
  /// included). Within filledMargin_ (filled_[l], else −1) no interface stage reaches the
  /// box within the step — the interface moves less than a cell, a deficit lies within a
  /// cell of a cell that is not full at tⁿ or tⁿ⁺¹ and the redistribution gives it to
  /// cells within one more, the interface velocity's stars lie within a cell of such a
  /// cell and spread one more, A^B and F^B (and its estimate's reach of 2) only where a
  /// plane is — so its step is the phase's single-phase update from its CTU fluxes: full
  /// apertures, no A^B, no F^B, no deficits, its fractions unchanged, no planes, the other
  /// phases absent and computing nothing. Within pureMargin_ too (pure_[l]) its CTU
  /// takes no masks either: the extension, the phases' stencils and the first-order band
  /// reach at most ghost + reach cells, so every cell of its stencils is present and none
  /// first order, and it needs no classes beyond its cells grown by 1. The cells are
  /// looked at in tiles of kPureTile cells per direction (a box next to one the interface
  /// crosses is filled when the interface stays farther than the margin from it).
  /// Collective (an all-reduce of N integers per tile).
  void findPureBoxes();
  /// Per box of the layout: maskedBoxes_ and phaseBoxes_[a] both 1, the boxes that take
  /// phase a's classes and extended states into their ghosts.
  std::vector<char> maskedPhaseBoxes(int a) const;
  /// The tiles' edge (cells) of findPureBoxes.
  static constexpr int kPureTile = 4;
  /// Which of VofAdvection::Planes::planes describes phase a: with two phases only phase
  /// 0 is reconstructed (phase 1's planes are its negation), with more every phase.
  int planeSet(int a) const { return numPhases() == 2 ? 0 : a; }

  const BoxLayout<D>& layout_;
  std::vector<CoupledPhase<D>> phases_;
  PhysBC<D> scalarBC_, vectorBC_, oneBC_;
  interface::VofAdvection<D> vof_;
  CoupledOptions options_;
  LevelData<D> frac_;
  std::vector<LevelData<D>> cls_;       ///< extension classes per phase
  LevelData<D> vInterface_;              ///< eq. 153 where solved (3 components)
  LevelData<D> normal_;                  ///< the cell's interface normal (sign: of its first pair) where solved
  LevelData<D> hasStar_;                 ///< 1 where an interface problem was solved
  LevelData<D> spreads_;                 ///< 1 where its velocity also fills the face neighbours
  /// N > 2 (options_.phaseVelocities): per phase a, components 3a..3a+2 its own velocity
  /// against the vacuum where hasPhaseV_(a) = 1 (a cell of vacuum and ≥ 2 materials).
  LevelData<D> phaseV_, hasPhaseV_;
  std::vector<LevelData<D>> fB_;         ///< F^B per material phase where solved
  std::vector<LevelData<D>> hasFB_;      ///< 1 where phase a's F^B was solved
  std::vector<std::vector<Real>> outflow_, exchange_;
  long separated_ = 0, interfaces_ = 0;
  int pureMargin_ = 0;
  /// findPureBoxes' smaller margin: the interface's motion (1), the deficits (1) and the
  /// redistribution's reach (1).
  static constexpr int filledMargin_ = 3;
  std::vector<int> filled_;  ///< per local box: the phase that fills it within filledMargin_, or −1
  std::vector<int> pure_;    ///< per local box: the phase that fills it within pureMargin_, or −1
  std::vector<char> filledBoxFlags_;  ///< per local box: filled_ ≥ 0 (the VOF's still boxes; no planes there)
  /// Per local box, findPureBoxes' counts of the tiles it meets (per tile and phase, the
  /// cells where Λ ≠ 1 or another phase's Λ ≠ 0), kept for the boxes whose fractions
  /// the step leaves alone (the filled ones).
  std::vector<std::vector<long>> boxTileCounts_;
  /// Per phase, per local box: the phase that filled the box when extendPhases last set
  /// its classes (kept while the same phase fills it), kClsNotKept, or kClsVacuum (a
  /// vacuum's, absent once and for all).
  std::vector<std::vector<int>> clsKept_;
  static constexpr int kClsNotKept = -1, kClsVacuum = -2;
  /// filled_ describes the fractions as they are: set by findPureBoxes and kept by the
  /// step (the VOF leaves a filled box's fractions alone), forgotten by the access for
  /// writing. The level's sums skip by it the boxes another phase fills (Λ_a = 0 there).
  bool filledValid_ = false;
  /// The phase that fills local box l (its Λ 1, the others' exactly 0) by the last
  /// findPureBoxes, when that still describes the fractions; else −1.
  int filledBy(int l) const { return filledValid_ ? filled_[static_cast<std::size_t>(l)] : -1; }
  /// Per box of the layout (every rank the same): 1 where no phase fills it (filled_),
  /// the boxes whose ghosts the step's interface fields, velocity field, U^ref and the
  /// deficits need (LevelData::exchangeInto); a filled box reads none of them.
  std::vector<char> cutBoxes_;
  /// Per box of the layout: 1 where the CTU takes masks (not pure_), the boxes whose
  /// ghosts of the classes and of the extended states the step reads.
  std::vector<char> maskedBoxes_;
  /// Per phase, per box of the layout: 0 where another phase fills the box (filled_),
  /// the boxes whose ghosts of this phase's state the step reads (no stage of a box
  /// another phase fills reads this phase's state).
  std::vector<std::vector<char>> phaseBoxes_;
  /// Per local box: whether the interface fields' flags (hasStar_, hasFB_, hasPhaseV_;
  /// the values they flag are read only where set) are 0 on the whole box, ghosts
  /// included. A filled box's are, once cleared: nothing writes them (the exchanges go into
  /// the cut boxes only), so they are cleared in a filled box only when it was cut before,
  /// and the cut boxes' ghosts copied from it read 0.
  std::vector<char> fieldsClear_;
  CoupledStepTimers timers_;
  /// The last step's tⁿ⁺¹ planes, which are the next step's tⁿ planes: nothing changes
  /// the fractions between the two reconstructions (the step's later stages and the
  /// run's diagnostics only read them, and the ghost fills in between give the same
  /// values), so the next step takes them instead of reconstructing the same planes
  /// again — half of the step's ELVIRA calls. nextPlanesSkipped_: the boxes that were
  /// filled then and have none (reconstructed if they are cut now). Forgotten by
  /// fractions() for writing.
  std::vector<typename interface::VofAdvection<D>::Planes> nextPlanes_;
  std::vector<char> nextPlanesSkipped_;
  bool nextPlanesValid_ = false;
  /// The step's arrays, kept across steps (allocating and clearing them each step was a
  /// third of a large 2D step): the interface velocity field, the fractions at tⁿ, per
  /// material phase U^ref, the deficits and the redistribution weights, and per phase and
  /// box the apertures.
  struct BoxApertures {
    std::array<FArray<D>, D> A;
    FArray<D> AB, nT;
    std::array<View, D> views() {
      std::array<View, D> v;
      for (int d = 0; d < D; ++d) v[d] = A[d].view();
      return v;
    }
  };
  /// Per material phase, the scratch of one box's Steps 6–7 (the CTU fluxes and the
  /// masks), reused from box to box: every value is written before it is read.
  struct BoxScratch {
    hydro::BoxFluxes<D> F;
    FArray<D> present, first;
    /// Uⁿ of each local box, for the sources after the redistribution (a solid's): kept
    /// from step to step so that the copy allocates nothing after the first step.
    std::vector<FArray<D>> U0;
  };
  std::vector<BoxScratch> scratch_;
  /// A cut box's material fraction and mean material velocity (eq. 152) on its cells
  /// grown by 2, the interface velocity field's inputs (Step 4), reused from box to box.
  FArray<D> materialFrac_, materialV_;
  LevelData<D> vField_, frac0_;
  /// The interface velocity field's faces (eq. 28), and with N > 2 the phases' own fields
  /// and their faces (the advance's Step 4b), kept across steps.
  typename interface::VofAdvection<D>::FaceVelocities faceV_;
  std::vector<LevelData<D>> phaseField_;
  std::vector<typename interface::VofAdvection<D>::FaceVelocities> phaseFv_;
  std::vector<LevelData<D>> uref_, deficit_, weights_;
  /// What a local box's arrays of one phase hold from earlier steps, so that the step
  /// does not write them again (nothing else writes those valid cells: the exchanges
  /// write ghosts only).
  struct KeptBoxState {
    /// U^ref and the deficit hold 0 since the box last computed nothing for the phase.
    bool refZeroed = false;
    /// The deficit holds 0 (no cut-cell update since; the filled boxes' in-place update
    /// does not clear it again).
    bool deficitZeroed = false;
    /// Another phase fills the box and this phase's cells hold its absent state.
    bool absentHeld = false;
  };
  /// Per phase, per local box.
  std::vector<std::vector<KeptBoxState>> kept_;
  std::vector<std::vector<BoxApertures>> aps_;
};

}  // namespace cesf::coupling
