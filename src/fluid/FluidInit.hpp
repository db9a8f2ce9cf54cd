#pragma once
/// \file FluidInit.hpp
/// \brief Initial data of the fluid from `[fluid.init]`: cell averages of the conserved
/// variables (eqs. 91–92) of a Riemann problem, a linear wave, or shapes over a background.

#include "grid/LevelData.hpp"
#include "io/Deck.hpp"
#include "materials/MaterialModel.hpp"
#include "materials/Tensor.hpp"

namespace cesf::fluid {

/// A primitive gas state of the deck.
struct GasState {
  Real rho = 1, p = 1, Q = 0;
  materials::Vec3 v = materials::Vec3::Zero();
};

/// The conserved vector of a gas state: ρ, ρv, ρ(𝓔 + ½v·v + Q) with 𝓔 = 𝓔(ρ, P), ρQ.
void conservedOf(const materials::FluidEos& eos, const GasState& s, Real* U);

/// A small-amplitude plane wave on a uniform background (the `wave` init).
struct LinearWave {
  GasState background;
  bool sound = true;       ///< the u + c sound wave; false: an entropy (density) wave
  Real amplitude = 1e-5;   ///< relative density amplitude ε
  materials::Vec3 k = materials::Vec3::Zero();  ///< physical wavevector 2π (k_d / L_d) [1/mm]
  materials::Vec3 lo = materials::Vec3::Zero(); ///< phase origin (the domain's lower corner)
  Real c0 = 0;             ///< background sound speed

  /// The linearised exact solution at (x, t): ρ = ρ₀(1 + ε s), and for sound
  /// v = v₀ + ε c₀ s k̂, P = P₀ + ε ρ₀ c₀² s, with s = sin(k·(x − lo) − ω t),
  /// ω = k·v₀ + |k| c₀ (sound) or k·v₀ (entropy).
  GasState at(const materials::Vec3& x, Real t) const;
};

/// The wave of a deck's `fluid.init` (kind = "wave").
LinearWave linearWave(const io::Deck& deck, const materials::FluidEos& eos);

/// Fills the valid cells of U (kNumCons components) with the cell averages of the deck's
/// `fluid.init`: exact for the planar Riemann interface (linear volume fraction), by a
/// 3-point Gauss rule per direction for waves (error O(Δx⁶)), by the shapes' cell
/// fractions for regions.
template <int D>
void fillFluidInit(LevelData<D>& U, const io::Deck& deck, const materials::FluidEos& eos);

/// Averages of a pointwise state over every valid cell by an n-point Gauss rule per
/// direction (used by fillFluidInit and by the convergence tests).
template <int D, class F>
void fillCellAverages(LevelData<D>& U, const materials::FluidEos& eos, F&& stateAt, int nGauss = 3);

}  // namespace cesf::fluid
