#pragma once
/// \file Deck.hpp
/// \brief The input deck: a TOML file, command-line overrides, validated against the
/// schema (Schema.hpp) and resolved (every default filled in).

#include <toml++/toml.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/Schema.hpp"

namespace cesf::io {

/// A validated, resolved deck. Paths are dotted keys; arrays of tables are indexed,
/// e.g. "region[1].shape.radius", "scalar[0].name", "region[0].shape.of[1].center".
///
/// Physical points and vectors (centres, velocities, normals) are always 3-vectors;
/// in 1D/2D the unused coordinates are 0 (a dim-vector in the deck is padded).
/// Grid-direction arrays (grid.cells, grid.lo, grid.hi, lineouts) have run.dim entries.
class Deck {
 public:
  /// Reads the file, applies the `--set key=value` overrides, validates. Throws
  /// cesf::InputError with ALL problems, one per line, each starting with
  /// `file:line:` (or `--set key=value:` for an override).
  static Deck fromFile(const std::string& path, const std::vector<std::string>& overrides = {});
  /// As fromFile, from text; `sourceName` is used in messages.
  static Deck fromString(std::string_view text, const std::string& sourceName,
                         const std::vector<std::string>& overrides = {});

  /// run.dim.
  int dim() const { return dim_; }
  /// True when the key is in the deck (after overrides), false when absent or only defaulted.
  bool has(std::string_view path) const;

  /// The resolved real value (deck value or schema default); integers convert.
  /// A path that is not in the schema, or has no value, or another type: cesf::LogicError.
  double getReal(std::string_view path) const;
  /// The resolved integer value.
  long getInt(std::string_view path) const;
  /// The resolved boolean value.
  bool getBool(std::string_view path) const;
  /// The resolved string value.
  std::string getString(std::string_view path) const;
  /// The resolved array of reals (integers convert).
  std::vector<double> getReals(std::string_view path) const;
  /// The resolved array of integers.
  std::vector<long> getInts(std::string_view path) const;
  /// The resolved array of strings.
  std::vector<std::string> getStrings(std::string_view path) const;
  /// Number of elements of an array of tables ([[region]], region[0].shape.of); 0 when absent.
  std::size_t count(std::string_view arrayOfTablesPath) const;
  /// The resolved sub-table at path (e.g. "region[0].shape"); LogicError when absent.
  const toml::table& table(std::string_view path) const;

  /// The whole deck with every default filled in.
  const toml::table& resolved() const { return resolved_; }
  /// The resolved deck as TOML text (written as deck.resolved.toml in each run folder).
  std::string resolvedToml() const;
  /// The name the deck was read from (file path or the name given to fromString).
  const std::string& sourceName() const { return source_; }

 private:
  Deck() = default;
  const toml::node& resolvedNode(std::string_view path, const char* getter) const;

  std::string source_;
  toml::table given_;     // the deck as given (after overrides), before defaults
  toml::table resolved_;  // with defaults
  int dim_ = 0;
};

/// Applies `--set key=value` overrides to a parsed deck. The value is parsed as a TOML
/// value (`[128,128]`, `0.4`, `"upwind"`); if that fails and it does not look like
/// TOML (no leading `[`, `{`, quote), it is taken as a bare string (`upwind`).
/// `region[0].value=2` sets into an existing element of an array of tables.
/// Problems go to `diags` located at "--set key=value".
void applyOverrides(toml::table& deck, const std::vector<std::string>& overrides, Diagnostics& diags);

/// The deck reference manual (Markdown) of the global schema.
std::string schemaMarkdown();

}  // namespace cesf::io
