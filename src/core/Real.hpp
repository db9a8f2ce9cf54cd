#pragma once
/// \file Real.hpp
/// \brief The floating-point type and small numeric helpers used everywhere.

namespace cesf {

/// Floating-point type of all field data. Double precision: the interface
/// geometry and the conservation ledgers need it.
using Real = double;

/// Number of physical vector components, whatever the grid dimension D
/// (physics is always three-dimensional; D only counts the cell directions).
inline constexpr int kSpaceDim = 3;

}  // namespace cesf
