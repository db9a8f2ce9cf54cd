#pragma once
/// \file Reconstruction.hpp
/// \brief Per-box reconstruction kernels of the fluid phase (§4.2.2–4.2.3): the
/// multidimensional flattening coefficient χ of eqs. (74)–(78), and the time-centred
/// face states of one direction by first-order Godunov, PLM (eqs. 64–65 with the
/// characteristic tracing of eq. 86) or PPM (eqs. 66–73 with the tracing of eqs. 89–90).
///
/// Data layout (FluidVars.hpp): q holds the primitive vector (ρ, v_x, v_y, v_z, ρ𝓔, P, Q)
/// in components QRHO..QQ (kNumPrim = 7); aux holds the EOS auxiliaries (ACS = c,
/// AKS = ρc², ...). Every view is indexed (i, j, k, n) with i of unit stride.
///
/// Ghost widths (cells beyond `cells` that must hold valid data):
/// | call                            | q                          | aux            | chi   |
/// |---------------------------------|----------------------------|----------------|-------|
/// | flattening                      | 3 in every direction d < D | 1 (AKS)        | —     |
/// | traceDirection Godunov          | 0                          | —              | —     |
/// | traceDirection PLM              | 1 in direction d           | 0 (ACS)        | 0     |
/// | traceDirection PPM              | 2 in direction d           | 0 (ACS)        | 0     |
/// Where they come from: the PPM face value (66) at c+½ uses q_{c−1..c+2} (through δq_{c+1},
/// eq. 64) and the one at c−½ uses q_{c−2..c+1}, so a cell's two faces read ±2; PLM's
/// slope reads ±1. χ(c) is the minimum of χ̃ over c ± 1 (78), and χ̃ reads P two cells
/// further (74), so ±3; K_S (76) is read at c ± 1. χ is needed on the traced cells only:
/// tracing a region R by PPM with flattening needs q on R grown by 3 and aux on R grown
/// by 1. qm and qp must not overlap q, aux or chi.

#include <string_view>

#include "core/Real.hpp"
#include "core/Registry.hpp"
#include "fluid/FluidVars.hpp"
#include "grid/Box.hpp"
#include "grid/FArray.hpp"

namespace cesf::fluid {

/// The spatial reconstruction of the fluid predictor states.
enum class Reconstruction {
  Godunov,  ///< piecewise constant: q_L = q_R = q_i (first order)
  PLM,      ///< piecewise linear, van Leer slopes (eqs. 64–65), tracing (eq. 86)
  PPM       ///< piecewise parabolic (eqs. 66–73), tracing (eqs. 89–90)
};

/// The fluid reconstructions by deck name (fluid.reconstruction), in the order of the
/// deck reference.
Registry<OptionEntry<Reconstruction>>& fluidReconstructions();

/// The reconstruction named `name`; InputError naming the value and the allowed names
/// otherwise.
inline Reconstruction parseReconstruction(std::string_view name) { return fluidReconstructions().get(name).value; }

/// The deck name of `r` ("godunov", "plm", "ppm").
inline std::string_view reconstructionName(Reconstruction r) { return nameOf(fluidReconstructions(), r); }

/// Cells of q beyond `cells`, in the traced direction, that traceDirection reads.
constexpr int traceGhost(Reconstruction r) { return r == Reconstruction::PPM ? 2 : (r == Reconstruction::PLM ? 1 : 0); }

/// Cells of q beyond `cells`, in every direction, that flattening reads (eq. 74 at
/// the neighbours ±1 that eq. 78 takes the minimum over).
inline constexpr int kFlatteningGhost = 3;
/// Cells of aux (K_S) beyond `cells` that flattening reads (eq. 76 at the neighbours).
inline constexpr int kFlatteningAuxGhost = 1;

/// Parameters of the flattening coefficient, eqs. (75) and (77); the defaults are the
/// paper's values. With `enabled` false, χ = 1 everywhere (no flattening).
struct FlatteningParams {
  Real a0 = 0.75;       ///< β at or below which χ_min = 1 (eq. 75)
  Real a1 = 0.85;       ///< β at or above which χ_min = 0 (eq. 75)
  Real Z0 = 0.25;       ///< shock strength at or below which no flattening (eq. 77)
  Real Z1 = 0.75;       ///< shock strength at or above which full flattening (eq. 77)
  bool enabled = true;  ///< false: χ = 1
  /// InputError unless a0 < a1 and Z0 < Z1 (finite); names the values.
  void validate() const;
};

/// The flattening coefficient χ ∈ [0, 1] of eqs. (74)–(78) on `cells`, written to
/// component 0 of `chi` (which must hold `cells`).
///
/// For each direction e < D and cell c: β_e = |P_{c+e} − P_{c−e}| / |P_{c+2e} − P_{c−2e}|
/// (74), χ_min (75), Z_e = |P_{c+e} − P_{c−e}| / K_S(c) (76), χ̃_e (77, only where
/// v_e(c+e) < v_e(c−e)); then χ(c) = min over e and over c−e, c, c+e of χ̃_e (78).
/// The denominator of (74) is floored at the smallest normal double: when the 4-cell
/// pressure difference vanishes but the 2-cell one does not, β = ∞ and χ_min = 0, so
/// the shock-strength test (76)–(77) alone decides (a pressure spike in compression is
/// flattened); when both vanish β = 0 and Z = 0, so χ̃ = 1.
///
/// Reads q (QPRES, QU+e) on `cells` grown by 3 in each direction e and aux (AKS) on
/// `cells` grown by 1; with `p.enabled` false only writes χ = 1. K_S must be > 0.
template <int D>
void flattening(const Box<D>& cells, ConstView q, ConstView aux, View chi, const FlatteningParams& p);

/// The same χ from any rows: P is component pc of pv, u_e component uc + e of uv (both on
/// `cells` grown by 3 in e, each with its own strides), K_S of direction e component
/// kc + kcStep·e of kv (on `cells` grown by 1). `flattening` is this with the fluid's
/// components (kcStep = 0); the solid passes −tr σ/3, v_e and ρλ₀² of direction e.
template <int D>
void flatteningFrom(const Box<D>& cells, ConstView pv, int pc, ConstView uv, int uc, ConstView kv, int kc, int kcStep,
                    View chi, const FlatteningParams& p);

/// The time-centred face states of direction d (0 <= d < D) for every cell c of
/// `cells`, all kNumPrim components:
///   qm(c) = q_{R,c−½}^{n+½}, the state at the LOW d-face of c (the right state of that face),
///   qp(c) = q_{L,c+½}^{n+½}, the state at the HIGH d-face of c (the left state of that face).
/// The Riemann problem at the face between c − e_d and c is thus (qp(c − e_d), qm(c)).
///
/// `kind` Godunov: qm = qp = q. PLM: van Leer slopes (64–65) scaled by χ (the piecewise
/// linear flattening of [25], which eq. 78 cites), traced with eq. (86). PPM: face values (66)
/// with van Leer slopes, the quadratic limiter (69), flattening (70), the parabola
/// (71–72), the domain-of-dependence averages (90) for λ ∈ {u−c, u, u+c} and the
/// tracing (89) with reference states q⁺ (u+c wave) for qp and q⁻ (u−c wave) for qm.
/// The van Leer slope is 0 where the one-sided differences differ in sign (van Leer's
/// limiter; the printed eq. 65 omits that case). Eigenvectors (81)–(82) are evaluated
/// at the state of cell c (ρ, c = aux ACS, ρ𝓔 + P), with v_x the normal component
/// QU+d; the two tangential components and Q travel with u. Source term s = 0.
///
/// As in the paper, only the waves moving toward a face (λ >= 0 for qp, λ <= 0 for qm)
/// are traced: along the others a state keeps its reference value (q_i for PLM, q⁺ or
/// q⁻ for PPM), which the upwind Riemann solution discards. So dt = 0 gives the
/// reconstruction's edge values at tⁿ only where every wave reaches both faces (PLM:
/// u = 0; PPM: |u| < c). The averages (90) assume |λ| dt <= dx (CFL number <= 1).
///
/// Safeguard: a traced state whose ρ is not > 0 or whose P is not > pMin (NaN included)
/// is replaced by the cell value q(c) (first order) — all components, that state only.
/// pMin = 0 suits gases; a stiffened gas admits P > −P∞.
///
/// Reads q on `cells` grown by traceGhost(kind) in direction d; aux (ACS) and chi
/// (component 0) on `cells` for PLM and PPM. A chi view with a null data pointer means
/// χ = 1. Writes qm and qp (kNumPrim components) on `cells`.
template <int D>
void traceDirection(int d, const Box<D>& cells, Real dt, Real dx, Reconstruction kind, ConstView q, ConstView aux,
                    ConstView chi, View qm, View qp, Real pMin = 0);

}  // namespace cesf::fluid
