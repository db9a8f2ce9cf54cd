/// \file Norms.cpp
/// \brief The plain-array error norms (the LevelData ones are in NormsImpl.hpp).

#include "convergence/NormsImpl.hpp"

namespace cesf::convergence {

ErrorNorms errorNorms(const std::vector<double>& u, const std::vector<double>& ref,
                      const std::vector<double>& cellVolume, const std::vector<double>* weight) {
  // Step 1. Sizes must agree; volumes > 0, weights >= 0, all finite.
  const std::size_t n = u.size();
  if (ref.size() != n || cellVolume.size() != n || (weight && weight->size() != n))
    throw InputError(fmt::format("errorNorms: array sizes differ (solution {}, reference {}, volumes {}{}{})", n,
                                 ref.size(), cellVolume.size(), weight ? ", weights " : "",
                                 weight ? std::to_string(weight->size()) : std::string()));
  detail::NormSums s;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = cellVolume[i];
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(fmt::format("errorNorms: cell volume {} of cell {} must be finite and > 0", v, i));
    const double w = weight ? (*weight)[i] : 1.0;
    if (!(w >= 0.0) || !std::isfinite(w))
      throw InputError(fmt::format("errorNorms: weight {} of cell {} must be finite and >= 0", w, i));
    if (w == 0.0) continue;
    // Step 2. The same exact sums as on a level, a = w V.
    s.add(w * v, u[i] - ref[i]);
  }
  return s.finish();
}

}  // namespace cesf::convergence
