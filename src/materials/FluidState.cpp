/// \file FluidState.cpp
/// \brief Fluid primitive ↔ conserved conversions (eqs. 91–92).

#include "materials/FluidState.hpp"

#include <fmt/format.h>

#include <cmath>

#include "materials/StateCheck.hpp"

namespace cesf::materials {

namespace {

std::string describe(const FluidConserved& u) {
  return fmt::format("rho = {:.17g}, rho v = {}, rho E = {:.17g}, rho Q = {:.17g}", u.rho, formatVec3(u.mom), u.rhoE,
                     u.rhoQ);
}

std::string describe(const FluidPrimitive& w) {
  return fmt::format("rho = {:.17g}, v = {}, p = {:.17g}, Q = {:.17g}", w.rho, formatVec3(w.v), w.p, w.Q);
}

}  // namespace

FluidConserved toConserved(const FluidEos& eos, const FluidPrimitive& w) {
  if (!(std::isfinite(w.rho) && w.rho > 0.0) || !w.v.allFinite() || !std::isfinite(w.p) || !std::isfinite(w.Q))
    throwInvalidState(eos.modelName(), "primitive state needs finite values and rho > 0", describe(w));
  const Real e = eos.energyFromPressure(w.rho, w.p);
  FluidConserved u;
  u.rho = w.rho;
  u.mom = w.rho * w.v;
  u.rhoE = w.rho * (e + 0.5 * w.v.squaredNorm() + w.Q);  // eq. (92)
  u.rhoQ = w.rho * w.Q;
  return u;
}

Real internalEnergy(const FluidConserved& u) {
  if (!(std::isfinite(u.rho) && u.rho > 0.0) || !u.mom.allFinite() || !std::isfinite(u.rhoE) ||
      !std::isfinite(u.rhoQ))
    throwInvalidState("fluid", "conserved state needs finite values and rho > 0", describe(u));
  const Vec3 v = u.mom / u.rho;
  return u.rhoE / u.rho - 0.5 * v.squaredNorm() - u.rhoQ / u.rho;  // eq. (92)
}

FluidPrimitive toPrimitive(const FluidEos& eos, const FluidConserved& u) {
  const Real e = internalEnergy(u);
  FluidPrimitive w;
  w.rho = u.rho;
  w.v = u.mom / u.rho;
  w.Q = u.rhoQ / u.rho;
  try {
    w.p = eos.pressure(u.rho, e);
  } catch (const RunError& err) {
    throwInvalidState(eos.modelName(), fmt::format("internal energy e = {:.17g} from the conserved state: {}", e, err.what()),
                      describe(u));
  }
  return w;
}

}  // namespace cesf::materials
