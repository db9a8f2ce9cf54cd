/// \file Tensor.cpp
/// \brief Text forms of vectors and tensors for error messages.

#include "materials/Tensor.hpp"

#include <fmt/format.h>

namespace cesf::materials {

std::string formatVec3(const Vec3& v) { return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v(0), v(1), v(2)); }

std::string formatMat3(const Mat3& a) {
  return fmt::format("[[{:.17g}, {:.17g}, {:.17g}], [{:.17g}, {:.17g}, {:.17g}], [{:.17g}, {:.17g}, {:.17g}]]",
                     a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2), a(2, 0), a(2, 1), a(2, 2));
}

}  // namespace cesf::materials
