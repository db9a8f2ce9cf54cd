#pragma once
/// \file SolidPhysics.hpp
/// \brief The elastic-plastic solid as a Physics of the hydro driver (paper §4.2 with the
/// solid's equations, §5.1–5.3.3, §6.2.3–6.2.4; Miller & Colella 2001): conserved
/// variables of eq. (93), primitives of eq. (133), characteristic PLM tracing with the
/// eigenvectors of eq. (138) (PLM or PPM), the linearized stick Riemann solver inside the solid, and
/// the plastic return and constraint corrections as sources.
///
/// Aux per cell (computed with q at tⁿ): the stress σ (by columns, σ e_d contiguous), the
/// pressure −tr σ/3, and for each direction d of the grid the acoustic speeds and
/// polarizations of 𝒜_dd (eq. 139) and the longitudinal modulus ρλ₀² (the flattening's
/// K_S). Carried from step to step: the last plastic rates h (9, by columns) and K of
/// eq. (93), the tracing's half-step source (eq. 136).

#include <array>
#include <memory>
#include <vector>

#include "core/Real.hpp"
#include "core/Registry.hpp"
#include "fluid/Reconstruction.hpp"
#include "grid/FArray.hpp"
#include "grid/Box.hpp"
#include "grid/PhysBC.hpp"
#include "hydro/Physics.hpp"
#include "materials/ElasticSolid.hpp"
#include "solid/SolidVars.hpp"

namespace cesf::solid {

/// The solid's reconstructions, all traced in the characteristic variables of eq. (138).
enum class SolidReconstruction {
  Godunov,  ///< piecewise constant (first order)
  PLM,      ///< piecewise linear, MC-limited characteristic slopes (minmod at plastic shocks), tracing of eq. (86)
  PPM,      ///< piecewise parabolic (eqs. 66–73), tracing of eqs. (89)–(90)
  PPMCS     ///< PPM with the extremum-preserving limiter of Colella & Sekora (2008)
};

/// The solid reconstructions by deck name (solid.reconstruction), in the order of the
/// deck reference.
Registry<OptionEntry<SolidReconstruction>>& solidReconstructions();
/// "godunov", "plm", "ppm", "ppm-cs".
inline std::string solidReconstructionName(SolidReconstruction r) {
  return std::string(nameOf(solidReconstructions(), r));
}
/// The reconstruction of a deck name; InputError listing the allowed names otherwise.
inline SolidReconstruction parseSolidReconstruction(const std::string& name) {
  return solidReconstructions().get(name).value;
}

/// Options of the solid scheme.
struct SolidOptions {
  SolidReconstruction reconstruction = SolidReconstruction::PLM;
  /// Eqs. (74)–(78) on −tr σ/3, v_d and ρλ₀², with the shock-strength thresholds of
  /// eq. (77) at 1 % and 5 % of ρλ₀² (not the gas's 25 % and 75 %): the strength is the
  /// volumetric strain across the shock, and a metal's strongest shocks here (48 GPa in
  /// copper at 2 km/s, Z ≈ 0.24) never reach the gas thresholds, while post-shock
  /// oscillations of 1e-3 in ρ unload the deviatoric stress elastically by ≈ 0.15 GPa
  /// (2/3 of σ_Y): the end state of a plastic shock then misses the yield surface and the
  /// error stops converging (docs/method.md, "Flattening in the solid").
  fluid::FlatteningParams flattening{0.75, 0.85, 0.01, 0.05, true};
  /// ω of the relaxation of det g toward ρ/ρ₀ after each step (§6.2.3):
  /// g ← g·(1 + ω((ρ/(ρ₀ det g))^{1/3} − 1)); 1 rescales fully, 0 leaves g alone.
  Real detgRelaxation = 1.0;
  bool traceSource = true;  ///< the half-step plastic source +Δt/2·s in the tracing (eq. 136)
  /// PLM: the acoustic waves' slopes by minmod, not MC, in a cell that flowed plastically
  /// in the last step and is compressed along the direction (v_d(i+1) < v_d(i−1)): a
  /// plastic shock. The elastic tangent of eq. (138) sees the precursor and the plastic
  /// shock behind it as one acoustic wave, and MC's steepening of that wave (∝ 1 − |ν|)
  /// holds the precursor on the shock where the Courant number of its family is small:
  /// copper at 2 km/s on Table II loses its precursor altogether, while the same problem
  /// in the frame of the shocked copper has it (docs/method.md, "Plastic shocks").
  bool plasticShockMinmod = true;
  /// Multi-D: a transversely corrected face state beyond the yield surface (eq. 118 > 0)
  /// is returned to it (eqs. 118–120) before its stress is taken, so that the faces carry
  /// tractions a plastic state can hold (with tractionIncrement, the traced state's stress
  /// that is subtracted is returned likewise). Off: the paper's method, and the 1D step's
  /// traced states, which are not returned either. With the traction recomputed from the
  /// model (tractionIncrement false) it kept long multi-D runs of flowing metal alive (a
  /// closed box of copper: step 548 → 10⁴ steps) but not a shear band (976), at a cost on
  /// oblique plastic waves (Table III at 30°: L1(u_n) +45 %); with the increment it is not
  /// needed. docs/method.md, "Transverse corrections".
  bool returnCorrectedStates = false;
  /// Multi-D: the traction σe_d of a transversely corrected face state is the traced one
  /// (eq. 133's primitive, characteristically extrapolated by eq. 86) plus the change of
  /// the model's traction over the transverse increment (eqs. 56, 58),
  /// σe_d + [σ(U + ΔU) − σ(U)]e_d with U the conserved vector of the traced state, rather
  /// than σ(U + ΔU)e_d. The traced g, Fᵖ and 𝓔 are extrapolated wave by wave, each zero wave
  /// (eq. 138) at fixed σe_d only to first order and limited on its own, so σ(U) is not the
  /// traced traction: where the copper flows plastically g and Fᵖ vary from cell to cell by
  /// the plastic strain while the elastic strain σ/G varies 10³ times less, and σ(U) misses
  /// the traced traction by a fraction of σ_Y (mean 0.02 σ_Y, 1 % of the faces beyond 0.5 σ_Y
  /// in the first 30 steps of verification/solid-hard/shear-band-2d.toml; 0 with first
  /// order, where the traced state is the cell's). Fed to the final Riemann problems, that
  /// error grows into a grid-scale mode of ρ, g, v and σ in long runs of flowing metal.
  /// With the increment a vanishing correction gives the traced (1D) face, and the
  /// reconstruction's own error cancels in the difference. false: σ(U + ΔU)e_d (the shear
  /// band then fails at step 136; docs/method.md, "Transverse corrections").
  bool tractionIncrement = true;
  /// Coupled runs: an extended state of this solid (§4.1: eqs. 48–49 average g and ρFᵖ
  /// of the neighbours separately, §6.2.4 rescales their determinants) is returned to the
  /// yield surface (eqs. 118–120, g kept) after the rescaling. Where the metal has flowed
  /// far (κ of order 1, Fᵖ far from I) the neighbours' g and Fᵖ differ by the plastic
  /// strain while their elastic strains Fᵉ = (Fᵖg)⁻¹ are all at the yield strain; the
  /// averages' Fᵉ is then not any neighbour's, and can be so strained that the acoustic
  /// tensor is no longer positive (the triple junction at CFL 0.7: an extended copper
  /// cell at step 1965 with elastic stretches 2.05, 0.97, 0.49). The return keeps g (the
  /// averaged total deformation, rescaled to ρ/ρ₀) and ρ, v, ρE, and takes up the excess
  /// strain as plastic strain, as the material would. An average within the yield
  /// surface is untouched. Off: the paper's extension (docs/method.md, "Extended states").
  bool returnExtendedStates = true;
};

/// Aux layout (see the file comment).
inline constexpr int ASIG = 0;                 ///< σ by columns: ASIG + 3β + μ = σ_μβ
inline constexpr int APRES = 9;                ///< P = −tr σ / 3
inline constexpr int AKS = 10;                 ///< ρλ₀² of direction d at AKS + d
inline constexpr int AWAVE = 13;               ///< direction d: λ_ac (3) at AWAVE + 12d, X_ac (9, by columns) after
inline constexpr int kNumSolidAux = AWAVE + 36;
/// Carried layout: h by columns (9), then K.
inline constexpr int CH = 0;
inline constexpr int CK = 9;
inline constexpr int kNumSolidCarried = 10;

/// The solid phase for the hydro driver (satisfies hydro::GodunovPhysics for D = 1, 2, 3).
class SolidPhysics {
 public:
  static constexpr int kNumCons = solid::kNumCons;
  static constexpr int kNumPrim = solid::kNumPrim;
  static constexpr int kNumAux = kNumSolidAux;
  static constexpr int kNumCarried = kNumSolidCarried;
  /// The traced cells are the valid cells grown by 1 (the transverse corrections); PLM
  /// reads q at ±1 of them, PPM at ±2, and the flattening P at ±3 (eqs. 74, 78):
  /// 1 + 3 = 4, as the fluid.
  static constexpr int kGhost = 4;
  /// Per traced state of direction d, for its transverse corrections (hydro::TracedAux):
  /// the model's traction σ(U)e_d of the state (tracedTraction), which the traction
  /// increment subtracts (SolidOptions::tractionIncrement).
  static constexpr int kNumTracedAux = 3;

  SolidPhysics(std::shared_ptr<const materials::ElasticPlasticSolid> model, SolidOptions opt);

  const materials::ElasticPlasticSolid& model() const { return *model_; }
  const SolidOptions& options() const { return opt_; }

  /// q (eq. 133, QSIG = σ e_0) and the aux of every cell; RunError naming the cell and
  /// the state where it is not admissible (ρ ≤ 0, det g ≤ 0, a non-hyperbolic 𝒜_dd).
  template <int D>
  void primitives(const Box<D>& cells, ConstView U, View q, View a) const;
  /// The same with the acoustic decomposition of direction d (its λ_ac, X_ac and ρλ₀²)
  /// only on the cells of `cells` in waveBoxes[d], NaN elsewhere (hydro::DirectionalAux:
  /// the eigen-solve of eq. 139 is most of the primitives' cost, and the driver needs it
  /// on the traced cells only, not on the whole ghosted box). The admissibility checks of
  /// a cell whose decomposition is skipped are those of its own box.
  template <int D>
  void primitives(const Box<D>& cells, ConstView U, View q, View a, const std::array<Box<D>, D>& waveBoxes) const;
  /// χ of eqs. (74)–(78) on −tr σ/3, v_d and ρλ₀² (1 when flattening is off).
  template <int D>
  void flattening(const Box<D>& cells, ConstView q, ConstView a, View chi) const;
  /// The traced states of direction d (characteristic PLM, eq. 86, or PPM, eqs. 89–90,
  /// with the eigenvectors of eq. 138, limited by χ), with the half-step source of eq. (136) from the carried
  /// plastic rates. A traced state that is not admissible (ρ ≤ 0, det g ≤ 0, not finite)
  /// falls back to the cell value.
  template <int D>
  void trace(int d, const Box<D>& cells, Real dt, Real dx, ConstView q, ConstView a, ConstView chi,
             ConstView carried, View qm, View qp) const;
  /// The same, with tracedTraction of each traced state in tm (low faces) and tp (high
  /// faces) for the corrections (hydro::TracedAux); not written when they are null or
  /// without SolidOptions::tractionIncrement (the corrections then do not read them).
  template <int D>
  void trace(int d, const Box<D>& cells, Real dt, Real dx, ConstView q, ConstView a, ConstView chi,
             ConstView carried, View qm, View qp, View tm, View tp) const;
  /// After the conservative update (§6.2.3): the plastic return of the updated state
  /// (eqs. 118–120; ρ, v, 𝓔, g kept, so ρE is conserved), the rescaling of Fᵖ to det 1,
  /// the relaxation of det g toward ρ/ρ₀, and the carried rates h, K of the return.
  template <int D>
  void sources(const Box<D>& cells, ConstView U0, View U1, Real dt, View carried) const;
  /// The relaxation of det g toward ρ/ρ₀ alone (Step 1 of sources), for a pass that
  /// changes g after the step (the ∇×gᵀ correction): g ← g·(1 + ω(r − 1)),
  /// r = (ρ/(ρ₀ det g))^{1/3}, on the cells of U.
  template <int D>
  void relaxDetG(const Box<D>& cells, View U) const;
  /// Steps 2–3 of sources on cell (i, j, k) of U: Fᵖ rescaled to det 1, then the
  /// plastic return (eqs. 118–120) with ρ, v, 𝓔 and g kept; ρFᵖ and ρκ stored. Returns
  /// false (U untouched) for a cell whose conserved state is not a valid one (the next
  /// primitives() report it). `change`, if given, receives Fᵖ and κ before and after.
  /// `inside`: the caller knows the state lies inside the yield surface
  /// (allInsideYieldLanes), whose return is the identity, so it is not computed.
  struct YieldReturn {
    materials::Mat3 FpTrial, Fp;
    Real kappaTrial = 0, kappa = 0;
  };
  bool returnToYield(View U, int i, int j, int k, YieldReturn* change = nullptr, bool inside = false) const;
  /// Whether each of the |RealLanes| cells whose conserved states start at u (component
  /// stride su) is valid and lies inside the yield surface by more than kYieldMargin of
  /// its flow stress: the von Mises stress of the model's σ (eq. 101) below
  /// (1 − kYieldMargin) Y(κ) (eq. 118), the test of the plastic return by another route —
  /// the return's is the deviator of the principal log strains, equal in exact arithmetic,
  /// each to ≈ 1e-13 of G ε; the margin keeps every state where the two could disagree for
  /// the return itself.
  bool allInsideYieldLanes(const Real* u, std::ptrdiff_t su) const;
  static constexpr Real kYieldMargin = 1e-6;
  /// The stress a face can carry from the state s (SolidOptions::returnCorrectedStates:
  /// s first returned to the yield surface when beyond it, s updated).
  materials::Mat3 faceStress(materials::SolidState& s) const;
  /// max_d (|v_d| + λ_ac,max(d))/Δx_d over the cells of U.
  template <int D>
  Real maxRate(const Box<D>& cells, ConstView U, const std::array<Real, D>& dx) const;

  /// The transverse correction of n traced states (eqs. 56, 58): q → U, U + dU → q, the
  /// traction the traced one plus the model's change over dU (SolidOptions::
  /// tractionIncrement; else recomputed from the model), with SolidOptions::
  /// returnCorrectedStates a state beyond the yield surface first returned to it (eqs.
  /// 118–120); an inadmissible corrected state keeps the traced one.
  void correctRow(int d, int n, const hydro::RowsIn<kNumPrim>& q, const hydro::RowsIn<kNumAux>& a,
                  const hydro::RowsIn<kNumCons>& dU, const hydro::RowsOut<kNumPrim>& qOut) const;
  /// The same with the traced states' tracedTraction given (rows t, as the tracing wrote
  /// them) instead of computed here: bit for bit the same corrected states.
  void correctRow(int d, int n, const hydro::RowsIn<kNumPrim>& q, const hydro::RowsIn<kNumAux>& a,
                  const hydro::RowsIn<kNumTracedAux>& t, const hydro::RowsIn<kNumCons>& dU,
                  const hydro::RowsOut<kNumPrim>& qOut) const;
  /// The traction a corrected face takes from the model at the traced state q of
  /// direction d, before any increment: faceStress(s)e_d of the state s of q's conserved
  /// vector (eq. 93 and back, as correctRow converts), into t; NaN where s is not one the
  /// model takes (ρ, det g, det Fᵖ, 𝓔 not admissible, or the model refuses it).
  void tracedTraction(int d, const Real* q, Real* t) const;
  /// tracedTraction of the n traced states of rows q into rows t, bit for bit (groups of
  /// states in SIMD lanes, detail::forEachGroupOfRow; a row shorter than a group and all
  /// states with returnCorrectedStates one by one).
  void tracedTractionRow(int d, int n, const hydro::RowsIn<kNumPrim>& q, const hydro::RowsOut<3>& t) const;
  /// The fluxes of eq. (93) through n faces normal to d: the stick solution of the two
  /// traced states (LinearStick.hpp), each side linearized about its cell (aux), the
  /// state at the face sampled from the waves, and its flux.
  void fluxRow(int d, int n, const hydro::RowsIn<kNumPrim>& qL, const hydro::RowsIn<kNumAux>& aL,
               const hydro::RowsIn<kNumPrim>& qR, const hydro::RowsIn<kNumAux>& aR,
               const hydro::RowsOut<kNumCons>& F) const;

  /// U of a primitive vector (eq. 93; QSIG is not used).
  void primToCons(const Real* q, Real* U) const;
  /// The reference state at rest (ρ₀, g = Fᵖ = I, 𝓔 of zero stress), its aux.
  void absentState(Real* q, Real* a) const;
  /// Mirror parities: v_a odd across a wall normal to a; g_μβ and ρFᵖ_μβ odd when
  /// exactly one of μ, β is the normal.
  static std::vector<Parity> parities();
  /// The carried rates' parities: h_μβ as a tensor, K a scalar.
  static std::vector<Parity> carriedParities();

 private:
  /// correctRow's loop, with t null (tracedTraction computed per state) or given.
  void correctRows(int d, int n, const hydro::RowsIn<kNumPrim>& q, const Real* const* t,
                   const hydro::RowsIn<kNumCons>& dU, const hydro::RowsOut<kNumPrim>& qOut) const;
  /// primitives() of |materials::RealLanes| cells of a row, one in each SIMD lane: their
  /// conserved vectors at u (component c of cell l at u[c·su + l]), primitives into q and
  /// aux into a (the same layout, strides sq, sa), the directions < dims whose bit is set
  /// in waves[l] decomposed; bit for bit the one-by-one path. False (some outputs written)
  /// when a cell is one that path must diagnose: an invalid state, a model that refuses
  /// it, a tensor that is not positive definite.
  bool primitiveLanes(const Real* u, std::ptrdiff_t su, Real* q, std::ptrdiff_t sq, Real* a, std::ptrdiff_t sa,
                      int dims, const unsigned* waves) const;
  /// maxRate of |materials::RealLanes| cells of a row (conserved vectors at u as for
  /// primitiveLanes), folded into rate; false (rate untouched) when a cell is one maxRate
  /// must diagnose.
  bool rateLanes(const Real* u, std::ptrdiff_t su, int dims, const std::array<Real, 3>& dx, Real& rate) const;
  /// trace's PLM or PPM for direction d on the cells (i + l, j, k), l <
  /// |materials::RealLanes|, one in each SIMD lane, bit for bit the cell's path; false
  /// (nothing written) when the half-step source is on and a cell of the group flowed
  /// (the source is cell by cell).
  bool traceLanes(int d, int i, int j, int k, Real dtdx, ConstView q, ConstView a, ConstView chi,
                  ConstView carried, bool source, View qm, View qp) const;
  /// correctRows on the faces i .. i + |materials::RealLanes| − 1, one state in each SIMD
  /// lane: the same operations on the same values (bit for bit the loop), the refusals as
  /// masks (the model's through ElasticPlasticSolid::stress of lanes).
  void correctLanes(int d, int i, const hydro::RowsIn<kNumPrim>& q, const Real* const* t,
                    const hydro::RowsIn<kNumCons>& dU, const hydro::RowsOut<kNumPrim>& qOut) const;

  std::shared_ptr<const materials::ElasticPlasticSolid> model_;
  SolidOptions opt_;
  Real absentQ_[kNumPrim];
  Real absentA_[kNumAux];
};

static_assert(hydro::GodunovPhysics<SolidPhysics, 1>);
static_assert(hydro::GodunovPhysics<SolidPhysics, 2>);
static_assert(hydro::GodunovPhysics<SolidPhysics, 3>);
static_assert(hydro::TracedAux<SolidPhysics, 3>);

/// The aux of one cell: σ, P, and for each of the first `dims` directions whose bit is set
/// in `waves` the acoustic decomposition and ρλ₀² (NaN for a direction < dims without its
/// bit, 0 beyond dims). RunError naming the state when 𝒜_dd is not positive definite.
void solidAux(const materials::ElasticPlasticSolid& m, const materials::SolidState& s, int dims, Real* a,
              std::ptrdiff_t stride = 1, unsigned waves = 7u);

}  // namespace cesf::solid
