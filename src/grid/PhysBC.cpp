#include "grid/PhysBC.hpp"

#include "core/Error.hpp"

namespace cesf {

BCKind parseBCKind(const std::string& s) {
  if (s == "periodic") return BCKind::Periodic;
  if (s == "outflow") return BCKind::Outflow;
  if (s == "reflecting") return BCKind::Reflecting;
  if (s == "symmetry") return BCKind::Symmetry;
  throw InputError("unknown boundary condition \"" + s + "\": allowed periodic, outflow, reflecting, symmetry");
}

const char* toString(BCKind k) {
  switch (k) {
    case BCKind::Periodic: return "periodic";
    case BCKind::Outflow: return "outflow";
    case BCKind::Reflecting: return "reflecting";
    case BCKind::Symmetry: return "symmetry";
  }
  return "?";
}

}  // namespace cesf
