#include "fluid/Reconstruction.hpp"

#include <cmath>
#include <string>

#include "core/Error.hpp"

namespace cesf::fluid {

Registry<OptionEntry<Reconstruction>>& fluidReconstructions() {
  static Registry<OptionEntry<Reconstruction>> r(
      "reconstruction", {
                            {"ppm", "piecewise parabolic (§4.2.2, eqs. 66-73), traced by eqs. (89)-(90)", Reconstruction::PPM},
                            {"plm", "piecewise linear, van Leer slopes (eqs. 64-65), traced by eq. (86)", Reconstruction::PLM},
                            {"godunov", "first order (piecewise constant)", Reconstruction::Godunov},
                        });
  return r;
}

void FlatteningParams::validate() const {
  if (!(std::isfinite(a0) && std::isfinite(a1) && a0 < a1))
    throw InputError("flattening: need a0 < a1 (eq. 75), got a0 = " + std::to_string(a0) +
                     ", a1 = " + std::to_string(a1));
  if (!(std::isfinite(Z0) && std::isfinite(Z1) && Z0 < Z1))
    throw InputError("flattening: need Z0 < Z1 (eq. 77), got Z0 = " + std::to_string(Z0) +
                     ", Z1 = " + std::to_string(Z1));
}

}  // namespace cesf::fluid
