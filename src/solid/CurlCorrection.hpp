#pragma once
/// \file CurlCorrection.hpp
/// \brief The diffusion-like correction that keeps g a gradient (eq. 95, ∇×gᵀ = 0),
/// applied as a level pass after the step (§6.2.3: "a diffusive term to enforce
/// ∇×gᵀ = 0").
///
/// Each row g_μ· of g is the gradient of the material coordinate a_μ (eq. 94). Its
/// numerical errors have a solenoidal part; the correction diffuses that part only:
///
///   g_μ· ← g_μ· − ν h² ∇×(∇×g_μ·),   h = min_d Δx_d,
///
/// since ∇×∇×w = ∇(∇·w) − ∇²w is zero on gradients (w = ∇a) and is −∇²w on the
/// curl-carrying part. ν is `solid.curl_diffusion`: the correction per step is a filter
/// of strength ν at the grid scale, independent of Δt, and leaves ρ, ρv, ρE untouched
/// (g is not a conserved quantity of the physics; eq. 93 conserves it only where
/// ∇×gᵀ = 0). The discrete operator is compact: the curl ω_μ = ∇×g_μ· at the cell
/// corners (derivatives averaged over the 2^(D−1) cell pairs across the corner), then
/// ∇×ω_μ back at the cell centres (averaged over the corners' pairs): a 3^D stencil with
/// no odd–even null space, zero for D = 1 (x-only data has no curl that the 1D equations
/// can create). Explicit diffusion is stable for ν ≤ 1/(2D) (the operator's spectral
/// radius is at most 4 Σ_d 1/Δx_d² ≤ 4D/h²); the deck allows ν ∈ [0, 1/6] for every D.

#include "grid/LevelData.hpp"

namespace cesf::solid {

/// Applies the correction with strength ν to the valid cells of every local box of U
/// (solid::kNumCons components), whose ghosts (≥ 1) must be filled. ν = 0 does nothing.
template <int D>
void curlCorrection(LevelData<D>& U, Real nu);

/// The same on the cells of a phase in a coupled level: only the valid cells whose 3^D
/// neighbourhood is all this phase (component `comp` of `fractions` equal to 1, ghosts
/// filled), the stencil then reading the phase's own states only (no extended or absent
/// state). Returns nothing; the corrected cells are those of `corrected` (set to 1, the
/// others 0; one component, on U's layout) so that the caller relaxes det g there.
template <int D>
void curlCorrection(LevelData<D>& U, Real nu, const LevelData<D>& fractions, int comp, LevelData<D>& corrected);

}  // namespace cesf::solid
