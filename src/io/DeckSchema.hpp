#pragma once
/// \file DeckSchema.hpp
/// \brief Reusable pieces of the cesf deck schema, for modules that register their
/// own sections (see Schema.hpp).

#include <memory>
#include <string>

#include "io/Schema.hpp"

namespace cesf::io {

/// The spec of a shape table (`type` = half-space, box, sphere, cylinder, union,
/// intersection, difference). Use it for any key that holds a region of space, e.g.
/// `KeySpec::table("shape", shapeSpec(), "where the material is")`.
std::shared_ptr<TableSpec> shapeSpec();

/// A ValueCheck function: the string is an identifier ([A-Za-z_][A-Za-z0-9_]*).
std::string checkIdentifier(const toml::node& n);

/// A ValueCheck function: the numeric array is not all zeros.
std::string checkNonZeroVector(const toml::node& n);

}  // namespace cesf::io
