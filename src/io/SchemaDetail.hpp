#pragma once
/// \file SchemaDetail.hpp
/// \brief Helpers shared by Schema.cpp, SchemaValidate.cpp and SchemaMarkdown.cpp
/// (not part of the public deck API).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/Schema.hpp"

namespace cesf::io::detail {

/// True for the array value types (arrays of ints, reals, strings, tables).
bool isArrayType(ValueType t);
/// The element type of an array type.
ValueType elementType(ValueType t);
/// The TOML type of a node, in words ("integer", "array", ...).
std::string nodeTypeName(const toml::node& n);
/// A number as a deck would write it.
std::string formatNumber(double x, bool integer);
/// `s` in double quotes, with escapes.
std::string quoted(std::string_view s);
/// "a", "b" and "c" → `"a", "b", "c"`.
std::string joinQuoted(const std::vector<std::string>& v);
/// "grid" + "cells" → "grid.cells" (no dot when the parent is empty).
std::string joinPath(const std::string& parent, std::string_view key);
/// Inserts a copy of node `n` under `key` of `t`.
void insertCopy(toml::table& t, std::string_view key, const toml::node& n);
/// The largest edit distance at which `word` still gets a suggestion.
std::size_t suggestionLimit(std::string_view word);
/// The candidate nearest to `word` by edit distance, if near enough.
std::optional<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace cesf::io::detail
