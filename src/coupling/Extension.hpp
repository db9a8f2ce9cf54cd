#pragma once
/// \file Extension.hpp
/// \brief Single-phase extended states (§4.1): a phase's conserved data extended into the
/// two-cell border of cells where it is absent (Λ^α = 0), by the volume-weighted average
/// of eq. (48) into the first border and the simple average of eq. (49) into the second,
/// with Pilliod's renormalized averaging of vectors and tensor rows; the
/// interface-velocity correction of eqs. (50)–(52); and the rescaling of g and Fᵖ in
/// extended solid cells (§6.2.4).
///
/// References: G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, §4.1, §6.2.4;
/// J. E. Pilliod, E. G. Puckett (the paper's [33]) for the vector averaging.
///
/// Readings of the paper (docs/method.md, "Extended states"):
///  - a cell is present when Λ^α > 0, in the first border when it is absent and one of
///    its 3^D neighbours is present, in the second when it is absent, not in the first
///    border, and one of its neighbours is present or in the first border;
///  - eq. (48) sums over the present neighbours (the absent ones have Λ = 0); eq. (49)
///    over the neighbours that hold data after the first pass (present or first border);
///    on a uniform grid the cell volumes V cancel;
///  - Pilliod's scheme averages each vector's components and its length with the same
///    weights and rescales the averaged vector to the averaged length (after each pass);
///    when the averaged vector is zero (opposite vectors) it stays zero;
///  - eq. (52): the sums and the count |nbh| run over the neighbours that contain an
///    interface (Δv is defined only there); (52c) as printed divides by the average of
///    Δv·Δv, which would make the result's length |Δṽ|~/rms(|Δv|) · |Δṽ| — not a
///    Pilliod renormalization; it is read as Δv̄ = (|Δv|~/|Δṽ|) Δṽ, the length of
///    (52b) in the direction of (52a);
///  - the correction (51) changes the velocity at fixed density and internal energy:
///    ρv += ρΔv̄, ρE += ρ(v·Δv̄ + ½|Δv̄|²).
///
/// Ghosts: extending on `cells` reads Λ and U on `cells` grown by 2 and writes U on
/// `cells` grown by 1 (the first border there is needed by the second pass in `cells`);
/// the velocity correction reads its inputs on `cells` grown by 2.

#include <array>
#include <vector>

#include "core/Real.hpp"
#include "grid/Box.hpp"
#include "grid/FArray.hpp"

namespace cesf::coupling {

/// The class of a cell for one phase after extension.
enum CellClass : int {
  kAbsent = 0,     ///< no data
  kPresent = 1,    ///< Λ > 0: the phase's own state
  kExtended1 = 2,  ///< first border: eq. (48)
  kExtended2 = 3   ///< second border: eq. (49)
};

/// What the extension must know of a phase's conserved vector.
struct ExtensionSpec {
  int ncomp = 0;                              ///< components of U
  std::vector<std::array<int, 3>> vectors;    ///< component triples averaged by Pilliod's scheme
  bool pilliod = true;                        ///< false: every component averaged alone
};

/// The fluid's (ρ, ρv, ρE, ρQ): the momentum is a vector.
ExtensionSpec fluidExtensionSpec();
/// The solid's (ρ, ρv, ρE, g, ρFᵖ, ρκ): the momentum and the three rows of g and of ρFᵖ.
ExtensionSpec solidExtensionSpec();

/// Eqs. (48)–(49) on `cells`: U of the present cells (frac > 0) is kept, the first and
/// second borders are filled; cls receives the class of every cell of `cells` grown by 1.
/// See the file comment for the ghost widths.
template <int D>
void extendStates(const Box<D>& cells, ConstView frac, View U, View cls, const ExtensionSpec& spec);

/// Eqs. (50)–(52) on the extended cells of `cells`: dv (3 components) holds
/// Δv = [n·(v_interface − v_material)] n in the cells where `hasInterface` > 0; each
/// extended cell's velocity gets the Pilliod average of the Δv of the interface cells
/// among its 3^D (first border) or 5^D (second border) neighbours. umx, uener: the
/// momentum and energy components of U.
template <int D>
void correctExtendedVelocity(const Box<D>& cells, ConstView cls, ConstView dv, ConstView hasInterface, View U,
                             int umx, int uener);

/// §6.2.4 on the extended cells of `cells` of a solid's U: g rescaled to det g = ρ/ρ₀,
/// ρFᵖ to det Fᵖ = 1 (Fᵖ = ρFᵖ/ρ). A cell with det g ≤ 0 or det Fᵖ ≤ 0 after averaging
/// is left as it is (the solid's primitives report it if it is ever used).
template <int D>
void rescaleExtendedSolid(const Box<D>& cells, ConstView cls, View U, Real rho0);

}  // namespace cesf::coupling
