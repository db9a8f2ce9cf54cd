#pragma once
/// \file StateCheck.hpp
/// \brief Checks of material states and parameters that throw with a message naming
/// the offending quantity (RunError for states, InputError for parameters).

#include <cmath>
#include <string>

#include "core/Error.hpp"
#include "core/Real.hpp"

namespace cesf::materials {

/// Throws RunError "<model>: invalid state: <what> (<state>)".
[[noreturn]] void throwInvalidState(const std::string& model, const std::string& what, const std::string& state);

/// Throws InputError "<model> parameter <name> = <value> is out of range: allowed <range>".
[[noreturn]] void throwBadParameter(const std::string& model, const std::string& name, Real value,
                                    const std::string& allowed);

/// InputError unless `value` is finite and > 0.
void requirePositiveParameter(const std::string& model, const std::string& name, Real value);
/// InputError unless `value` is finite and >= 0.
void requireNonNegativeParameter(const std::string& model, const std::string& name, Real value);
/// InputError unless `value` is finite and > lo.
void requireGreaterParameter(const std::string& model, const std::string& name, Real value, Real lo);
/// InputError unless `value` is finite and in [lo, hi].
void requireParameterIn(const std::string& model, const std::string& name, Real value, Real lo, Real hi);
/// InputError unless `value` is finite and non-zero.
void requireNonZeroParameter(const std::string& model, const std::string& name, Real value);

}  // namespace cesf::materials
