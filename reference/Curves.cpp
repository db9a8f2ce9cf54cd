#include "GasCurve.hpp"
#include "Riemann.hpp"
#include "SolidCurve.hpp"
#include "core/Error.hpp"

namespace cesf::reference {

std::unique_ptr<RightWaveCurve> makeRightCurve(const MaterialSpec& m, const PointState& ahead) {
  switch (m.kind) {
    case MaterialSpec::Kind::Gas: return std::make_unique<GasCurve>(m.gas, ahead);
    case MaterialSpec::Kind::Solid: return std::make_unique<SolidCurve>(m.solid, ahead);
    case MaterialSpec::Kind::Vacuum: break;
  }
  throw InputError("a wave curve needs a material, not vacuum");
}

}  // namespace cesf::reference
