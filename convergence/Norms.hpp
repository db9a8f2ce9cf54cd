#pragma once
/// \file Norms.hpp
/// \brief Error norms of a field against a reference (volume-weighted, optionally
/// restricted to one phase by its volume fraction), and conservative averaging of a
/// fine solution onto a coarse layout for self-convergence studies.

#include <vector>

#include "grid/LevelData.hpp"

namespace cesf::convergence {

/// Error norms of e = u - ref over the cells of a level.
///
/// With V the cell volume and w >= 0 a per-cell weight (a phase's volume fraction
/// Λ; w = 1 for a single phase):
///
///   volume = Σ w V
///   L1     = Σ w V |e| / Σ w V               (volume-weighted mean of |e|)
///   L2     = sqrt( Σ w V e² / Σ w V )        (volume-weighted root mean square)
///   Linf   = max |e| over the cells with w > 0
///
/// Degenerate cases: when no cell is occupied (volume == 0) L1, L2 and Linf are NaN,
/// meaning "no occupied cell, no error defined". A non-finite e in an occupied cell
/// makes all three norms NaN (or +inf when every such e is infinite), so a blown-up
/// run cannot pass as converged.
///
/// The sums are exact (a fixed-point accumulator), rounded once at the end, so the
/// norms are bitwise the same for any box decomposition and any number of ranks.
struct ErrorNorms {
  double L1 = 0.0;
  double L2 = 0.0;
  double Linf = 0.0;
  double volume = 0.0;
};

/// Norms of u(comp) - ref(refComp) over the valid cells of the level, weighted by
/// weight(weightComp) when `weight` is given. All fields must share one layout
/// (InputError otherwise); a negative or non-finite weight is an InputError.
/// Collective: every rank calls it.
template <int D>
ErrorNorms errorNorms(const LevelData<D>& u, int comp, const LevelData<D>& ref, int refComp,
                      const LevelData<D>* weight = nullptr, int weightComp = 0);

/// Norms of u - ref for plain arrays of cell values with per-cell volumes
/// (same definitions). Sizes must agree, volumes must be > 0 and weights >= 0
/// (InputError otherwise). Not collective: the arrays are this process's data.
ErrorNorms errorNorms(const std::vector<double>& u, const std::vector<double>& ref,
                      const std::vector<double>& cellVolume, const std::vector<double>* weight = nullptr);

/// Conservative averaging: every coarse valid cell gets the mean of the ratio^D fine
/// cells it covers, for all components. The fine domain must be the coarse domain
/// refined by `ratio` (InputError otherwise); both levels must have the same number
/// of components. Ghost cells of `coarse` are not touched.
///
/// On one rank the fine cells are read in place. On several ranks the fine level is
/// gathered onto every rank first (gatherToRoot, then a broadcast), which costs the
/// memory of the whole fine level per rank: meant for verification-size grids.
/// Collective.
template <int D>
void averageDown(const LevelData<D>& fine, LevelData<D>& coarse, int ratio);

}  // namespace cesf::convergence
