#include "coupling/InterfaceFrame.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace cesf::coupling {

Mat3 interfaceRotation(const Vec3& n) {
  if (!(std::fabs(n.norm() - 1) <= 1e-12))
    throw LogicError("interfaceRotation: the normal " + materials::formatVec3(n) + " is not a unit vector");
  const Real x = n(0), y = n(1), z = n(2);
  Vec3 tau, omega;
  if (std::fabs(y + z) <= std::fabs(y - z)) {
    // Eq. (123).
    const Real s = 1 / std::sqrt(2 * (1 - x * y - x * z - y * z));
    tau = s * Vec3(y - z, z - x, x - y);
    omega = s * Vec3(x * (y + z) - y * y - z * z, y * (x + z) - x * x - z * z, z * (x + y) - x * x - y * y);
  } else {
    // Eq. (124).
    const Real s = 1 / std::sqrt(2 * (1 + z * (y - x) + x * y));
    tau = s * Vec3(y + z, z - x, -(x + y));
    omega = s * Vec3(x * (z - y) - y * y - z * z, y * (x + z) + x * x + z * z, z * (x - y) - x * x - y * y);
  }
  // Eq. (125): R = (n τ ω)ᵀ.
  Mat3 R;
  R.row(0) = n.transpose();
  R.row(1) = tau.transpose();
  R.row(2) = omega.transpose();
  return R;
}

}  // namespace cesf::coupling
