#include "fluid/Reconstruction.hpp"

#include <cmath>
#include <string>

#include "core/Error.hpp"

namespace cesf::fluid {

Reconstruction parseReconstruction(std::string_view name) {
  if (name == "godunov") return Reconstruction::Godunov;
  if (name == "plm") return Reconstruction::PLM;
  if (name == "ppm") return Reconstruction::PPM;
  throw InputError("unknown reconstruction \"" + std::string(name) + "\": allowed godunov, plm, ppm");
}

std::string_view reconstructionName(Reconstruction r) {
  switch (r) {
    case Reconstruction::Godunov:
      return "godunov";
    case Reconstruction::PLM:
      return "plm";
    case Reconstruction::PPM:
      return "ppm";
  }
  return "unknown";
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
