/// \file SchemaMarkdown.cpp
/// \brief The schema as Markdown (cesf deck-reference, docs/deck-reference.md).

#include "io/Schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "io/SchemaDetail.hpp"

namespace cesf::io {

using namespace detail;

// ---------------------------------------------------------------------------
// Markdown
// ---------------------------------------------------------------------------

namespace {

std::string cell(std::string s) {
  std::string r;
  for (char c : s) {
    if (c == '|') r += "\\|";
    else if (c == '\n') r += ' ';
    else r += c;
  }
  return r;
}

class MarkdownWriter {
 public:
  std::string out;
  std::vector<const TableSpec*> named;

  void keyTable(const std::vector<const KeySpec*>& keys, const std::string& prefix) {
    if (keys.empty()) return;
    out += "| Key | Type | Default | Allowed | Description |\n|---|---|---|---|---|\n";
    for (const KeySpec* k : keys) {
      std::string type = typeName(k->type);
      if (k->sub && !k->sub->name.empty()) {
        type = k->type == ValueType::TableArray ? fmt::format("array of {} tables", k->sub->name)
                                                : fmt::format("{} table", k->sub->name);
        noteNamed(k->sub.get());
      }
      std::string allowed = k->allowedText();
      if (k->sub && !k->sub->name.empty()) allowed += (allowed.empty() ? "" : "; ") + std::string("see ") + k->sub->name;
      out += fmt::format("| `{}` | {} | {} | {} | {} |\n", joinPath(prefix, k->name), cell(type),
                         cell(k->defaultText()), cell(allowed), cell(k->descriptionText()));
    }
    out += "\n";
  }

  void noteNamed(const TableSpec* t) {
    if (std::find(named.begin(), named.end(), t) == named.end()) named.push_back(t);
  }

  void spec(const TableSpec& t, const std::string& prefix, int level) {
    std::vector<const KeySpec*> keys;
    for (const auto& k : t.keys) keys.push_back(&k);
    if (!t.discriminator.empty()) {
      std::vector<std::string> values;
      for (const auto& v : t.variants) values.push_back(v.value);
      out += fmt::format("Polymorphic: `{}` selects the kind, one of {}.\n\n", joinPath(prefix, t.discriminator),
                         joinQuoted(values));
    }
    keyTable(keys, prefix);
    checks(t.checks);
    nested(keys, prefix, level);
    for (const auto& v : t.variants) {
      out += fmt::format("{} `{} = \"{}\"`\n\n{}\n\n", std::string(static_cast<std::size_t>(level), '#'),
                         joinPath(prefix, t.discriminator), v.value, v.description);
      std::vector<const KeySpec*> vk;
      for (const auto& k : v.keys) vk.push_back(&k);
      keyTable(vk, prefix);
      checks(v.checks);
      nested(vk, prefix, level + 1);
    }
  }

  void checks(const std::vector<TableCheck>& c) {
    for (const auto& e : c) out += "- Check: " + e.description + "\n";
    if (!c.empty()) out += "\n";
  }

  void nested(const std::vector<const KeySpec*>& keys, const std::string& prefix, int level) {
    for (const KeySpec* k : keys) {
      if (!k->sub || !k->sub->name.empty()) continue;
      const std::string full = joinPath(prefix, k->name);
      out += fmt::format("{} `{}{}{}`\n\n{}\n\n", std::string(static_cast<std::size_t>(std::min(level, 6)), '#'),
                         k->type == ValueType::TableArray ? "[[" : "[", full,
                         k->type == ValueType::TableArray ? "]]" : "]", k->description);
      spec(*k->sub, k->type == ValueType::TableArray ? full + "[i]" : full, level + 1);
    }
  }
};

}  // namespace

std::string Schema::markdown() const {
  MarkdownWriter w;
  w.out +=
      "# cesf deck reference\n\n"
      "A deck is a TOML file. This reference is generated from the schema the code validates against "
      "(`cesf deck-reference`).\n\n"
      "General rules:\n\n"
      "- Unknown keys are errors (a likely typo gets a \"did you mean\").\n"
      "- An integer is accepted where a real is expected; a real where an integer is expected is an error.\n"
      "- Keys marked \"run.dim entries\" take exactly `run.dim` values, one per grid direction.\n"
      "- Physical points and vectors are always 3-vectors (x, y, z); in 1D and 2D the unused coordinates are "
      "zero. A key marked \"3 entries\" also accepts `run.dim` entries, padded with zeros.\n"
      "- Keys marked \"only when run.dim >= d\" are errors in lower dimensions.\n"
      "- Polymorphic tables pick their keys by a discriminator (`type` or `kind`).\n"
      "- Any key can be overridden on the command line: `--set grid.cells=[128,128]`, `--set run.cfl=0.4`, "
      "`--set advection.scheme=upwind`, `--set region[0].value=2`.\n\n";
  for (const auto& k : root_->keys) {
    const bool arr = k.type == ValueType::TableArray;
    if (!k.sub) continue;
    w.out += fmt::format("## `{}{}{}`\n\n{}", arr ? "[[" : "[", k.name, arr ? "]]" : "]", k.description);
    if (k.presence == Presence::Required) w.out += " Required.";
    else if (arr) w.out += " Any number of elements, in order.";
    else if (k.presence == Presence::Optional) w.out += " Optional.";
    w.out += "\n\n";
    w.spec(*k.sub, arr ? k.name + "[i]" : k.name, 3);
  }
  std::vector<const KeySpec*> loose;
  for (const auto& k : root_->keys)
    if (!k.sub) loose.push_back(&k);
  if (!loose.empty()) {
    w.out += "## Top-level keys\n\n";
    w.keyTable(loose, "");
  }
  for (std::size_t i = 0; i < w.named.size(); ++i) {  // named may grow while writing
    const TableSpec* t = w.named[i];
    w.out += fmt::format("## Table kind `{}`\n\n{}\n\n", t->name, t->description);
    w.spec(*t, "", 3);
  }
  w.out += "## Consistency rules\n\n| Rule | Requirement |\n|---|---|\n";
  for (const auto& r : rules_) w.out += fmt::format("| `{}` | {} |\n", r.name, cell(r.description));
  w.out += "\n";
  return w.out;
}


}  // namespace cesf::io
