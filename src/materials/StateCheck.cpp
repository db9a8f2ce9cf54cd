/// \file StateCheck.cpp
/// \brief Messages for invalid material states and parameters.

#include "materials/StateCheck.hpp"

#include <fmt/format.h>


namespace cesf::materials {

void throwInvalidState(const std::string& model, const std::string& what, const std::string& state) {
  throw RunError(fmt::format("{}: invalid state: {} ({})", model, what, state));
}

void throwBadParameter(const std::string& model, const std::string& name, Real value, const std::string& allowed) {
  throw InputError(fmt::format("{} parameter {} = {} is out of range: allowed {}", model, name,
                               fmt::format("{}", value), allowed));
}

void requirePositiveParameter(const std::string& model, const std::string& name, Real value) {
  if (!(std::isfinite(value) && value > 0.0)) throwBadParameter(model, name, value, "> 0");
}

void requireNonNegativeParameter(const std::string& model, const std::string& name, Real value) {
  if (!(std::isfinite(value) && value >= 0.0)) throwBadParameter(model, name, value, ">= 0");
}

void requireGreaterParameter(const std::string& model, const std::string& name, Real value, Real lo) {
  if (!(std::isfinite(value) && value > lo)) throwBadParameter(model, name, value, fmt::format("> {:g}", lo));
}

void requireParameterIn(const std::string& model, const std::string& name, Real value, Real lo, Real hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi))
    throwBadParameter(model, name, value, fmt::format("in [{:g}, {:g}]", lo, hi));
}

void requireNonZeroParameter(const std::string& model, const std::string& name, Real value) {
  if (!(std::isfinite(value) && value != 0.0)) throwBadParameter(model, name, value, "finite and != 0");
}

}  // namespace cesf::materials
