/// \file Deck.cpp
/// \brief Deck parsing, overrides, validation and typed access.

#include "io/Deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"

namespace cesf::io {

namespace {

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
  return std::string(s.substr(a, b - a));
}

std::string tomlBasicString(std::string_view s) {
  std::string r = "\"";
  for (char c : s) {
    switch (c) {
      case '"': r += "\\\""; break;
      case '\\': r += "\\\\"; break;
      case '\t': r += "\\t"; break;
      case '\n': r += "\\n"; break;
      default: r += c;
    }
  }
  return r + "\"";
}

/// Parses an override value into a one-key table {v = value} whose node carries the
/// source name `where`. Returns false (and reports) when it cannot.
bool parseOverrideValue(const std::string& value, const std::string& where, toml::table& out, Diagnostics& diags) {
  try {
    out = toml::parse("v = " + value, where);
    if (out.size() == 1 && out.get("v")) return true;
  } catch (const toml::parse_error& e) {
    const char c = value.empty() ? '\0' : value.front();
    if (c == '[' || c == '{' || c == '"' || c == '\'') {
      diags.add(where, 0, fmt::format("cannot parse the value as TOML: {}", e.description()));
      return false;
    }
  }
  // A bare word: take it as a string.
  try {
    out = toml::parse("v = " + tomlBasicString(value), where);
    return true;
  } catch (const toml::parse_error& e) {
    diags.add(where, 0, fmt::format("cannot use the value: {}", e.description()));
    return false;
  }
}

/// Moves node `n` into table `t` under `key` (keeping its source location).
void moveInto(toml::table& t, const std::string& key, toml::node& n) {
  n.visit([&](auto& v) { t.insert_or_assign(key, std::move(v)); });
}

/// Moves node `n` into element `i` of array `a`.
void moveInto(toml::array& a, std::size_t i, toml::node& n) {
  n.visit([&](auto& v) { a.replace(a.begin() + static_cast<std::ptrdiff_t>(i), std::move(v)); });
}

}  // namespace

void applyOverrides(toml::table& deck, const std::vector<std::string>& overrides, Diagnostics& diags) {
  for (const std::string& o : overrides) {
    const std::string where = "--set " + o;
    const std::size_t eq = o.find('=');
    if (eq == std::string::npos) {
      diags.add(where, 0, "expected key=value, e.g. --set run.cfl=0.4");
      continue;
    }
    const std::string key = trim(std::string_view(o).substr(0, eq));
    const std::string value = trim(std::string_view(o).substr(eq + 1));
    auto segs = parsePath(key);
    if (!segs) {
      diags.add(where, 0, fmt::format("'{}' is not a key path (expected e.g. grid.cells or region[0].value)", key));
      continue;
    }
    toml::table parsed;
    if (!parseOverrideValue(value, where, parsed, diags)) continue;

    toml::table* cur = &deck;
    std::string done;  // the path walked so far, for messages
    bool ok = true;
    for (std::size_t s = 0; s < segs->size() && ok; ++s) {
      const PathSegment& seg = (*segs)[s];
      const bool last = s + 1 == segs->size();
      done += (done.empty() ? "" : ".") + seg.key;
      toml::node* n = cur->get(seg.key);
      if (seg.index) {
        toml::array* a = n ? n->as_array() : nullptr;
        if (!a) {
          diags.add(where, 0, fmt::format("{} is not an array in the deck, cannot index it", done));
          ok = false;
          break;
        }
        if (*seg.index >= a->size()) {
          diags.add(where, 0, fmt::format("{}[{}] does not exist: {} has {} element{}", done, *seg.index, done,
                                          a->size(), a->size() == 1 ? "" : "s"));
          ok = false;
          break;
        }
        done += fmt::format("[{}]", *seg.index);
        if (last) {
          moveInto(*a, *seg.index, *parsed.get("v"));
          break;
        }
        cur = a->get(*seg.index)->as_table();
        if (!cur) {
          diags.add(where, 0, fmt::format("{} is not a table", done));
          ok = false;
        }
        continue;
      }
      if (last) {
        moveInto(*cur, seg.key, *parsed.get("v"));
        break;
      }
      if (!n) {
        cur->insert_or_assign(seg.key, toml::table{});
        n = cur->get(seg.key);
      }
      cur = n->as_table();
      if (!cur) {
        diags.add(where, 0, fmt::format("{} is not a table in the deck", done));
        ok = false;
      }
    }
  }
}

Deck Deck::fromFile(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the deck file", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return fromString(ss.str(), path, overrides);
}

Deck Deck::fromString(std::string_view text, const std::string& sourceName, const std::vector<std::string>& overrides) {
  toml::table t;
  try {
    t = toml::parse(text, sourceName);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", sourceName, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  Diagnostics diags(sourceName);
  applyOverrides(t, overrides, diags);
  Deck d;
  d.source_ = sourceName;
  d.given_ = t;
  globalSchema().validate(t, diags);
  if (!diags.empty()) throw InputError(diags.str());
  d.resolved_ = std::move(t);
  d.dim_ = static_cast<int>(d.resolved_["run"]["dim"].value_or(0L));
  return d;
}

namespace {

const KeySpec& schemaKey(std::string_view path, const char* getter) {
  const KeySpec* k = globalSchema().findKey(path);
  if (!k) throw LogicError(fmt::format("Deck::{}(\"{}\"): not a key of the deck schema", getter, path));
  return *k;
}

[[noreturn]] void wrongType(std::string_view path, const char* getter, const toml::node& n) {
  throw LogicError(fmt::format("Deck::{}(\"{}\"): the value {} has another type", getter, path, renderValue(n)));
}

}  // namespace

bool Deck::has(std::string_view path) const {
  schemaKey(path, "has");
  return findNode(given_, path) != nullptr;
}

// The getters find the node in the resolved deck; when it is absent (e.g. a key of an
// optional table that is not there) they fall back to the schema default.
#define CESF_DECK_NODE(getter)                                                              \
  const KeySpec& spec = schemaKey(path, getter);                                            \
  toml::table scratch;                                                                      \
  const toml::node* n = findNode(resolved_, path);                                          \
  if (!n) n = spec.defaultNode(dim_, scratch);                                              \
  if (!n) throw LogicError(fmt::format("Deck::{}(\"{}\"): the key has no value (optional, " \
                                       "not set; test has() first)", getter, path))

double Deck::getReal(std::string_view path) const {
  CESF_DECK_NODE("getReal");
  if (auto f = n->as_floating_point()) return f->get();
  if (auto i = n->as_integer()) return static_cast<double>(i->get());
  wrongType(path, "getReal", *n);
}

long Deck::getInt(std::string_view path) const {
  CESF_DECK_NODE("getInt");
  if (auto i = n->as_integer()) return static_cast<long>(i->get());
  wrongType(path, "getInt", *n);
}

bool Deck::getBool(std::string_view path) const {
  CESF_DECK_NODE("getBool");
  if (auto b = n->as_boolean()) return b->get();
  wrongType(path, "getBool", *n);
}

std::string Deck::getString(std::string_view path) const {
  CESF_DECK_NODE("getString");
  if (auto s = n->as_string()) return s->get();
  wrongType(path, "getString", *n);
}

std::vector<double> Deck::getReals(std::string_view path) const {
  CESF_DECK_NODE("getReals");
  const toml::array* a = n->as_array();
  if (!a) wrongType(path, "getReals", *n);
  std::vector<double> r;
  for (const auto& e : *a) {
    if (auto f = e.as_floating_point()) r.push_back(f->get());
    else if (auto i = e.as_integer()) r.push_back(static_cast<double>(i->get()));
    else wrongType(path, "getReals", *n);
  }
  return r;
}

std::vector<long> Deck::getInts(std::string_view path) const {
  CESF_DECK_NODE("getInts");
  const toml::array* a = n->as_array();
  if (!a) wrongType(path, "getInts", *n);
  std::vector<long> r;
  for (const auto& e : *a) {
    if (auto i = e.as_integer()) r.push_back(static_cast<long>(i->get()));
    else wrongType(path, "getInts", *n);
  }
  return r;
}

std::vector<std::string> Deck::getStrings(std::string_view path) const {
  CESF_DECK_NODE("getStrings");
  const toml::array* a = n->as_array();
  if (!a) wrongType(path, "getStrings", *n);
  std::vector<std::string> r;
  for (const auto& e : *a) {
    if (auto s = e.as_string()) r.push_back(s->get());
    else wrongType(path, "getStrings", *n);
  }
  return r;
}

#undef CESF_DECK_NODE

std::size_t Deck::count(std::string_view path) const {
  const KeySpec& k = schemaKey(path, "count");
  if (k.type != ValueType::TableArray)
    throw LogicError(fmt::format("Deck::count(\"{}\"): not an array of tables", path));
  const toml::node* n = findNode(resolved_, path);
  return n && n->is_array() ? n->as_array()->size() : 0;
}

const toml::table& Deck::table(std::string_view path) const {
  schemaKey(path, "table");
  const toml::node* n = findNode(resolved_, path);
  if (!n || !n->is_table()) throw LogicError(fmt::format("Deck::table(\"{}\"): no such table in the deck", path));
  return *n->as_table();
}

namespace {

// A small TOML writer for the resolved deck: keys in schema order, reals in their
// shortest round-trip form, top-level arrays of tables as [[name]] blocks and deeper
// ones (CSG `of`) inline.

std::string tomlKey(std::string_view k) {
  bool bare = !k.empty();
  for (char c : k) bare = bare && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  return bare ? std::string(k) : tomlBasicString(k);
}

const TableSpec* subSpec(const TableSpec* spec, const toml::table& t, const std::string& key);
std::vector<std::string> orderedKeys(const toml::table& t, const TableSpec* spec);

/// A value as TOML text; tables inline, keys in the order of `spec` (may be null).
std::string tomlValue(const toml::node& n, const TableSpec* spec = nullptr) {
  if (auto s = n.as_string()) return tomlBasicString(s->get());
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto f = n.as_floating_point()) {
    const double x = f->get();
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    std::string r = fmt::format("{}", x);
    if (r.find_first_of(".e") == std::string::npos) r += ".0";
    return r;
  }
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    std::string r = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i) r += ", ";
      r += tomlValue(*a->get(i), spec);
    }
    return r + "]";
  }
  if (auto t = n.as_table()) {
    std::string r = "{";
    std::size_t i = 0;
    for (const auto& k : orderedKeys(*t, spec))
      r += (i++ ? ", " : " ") + tomlKey(k) + " = " + tomlValue(*t->get(k), subSpec(spec, *t, k));
    return r + (t->empty() ? "}" : " }");
  }
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });  // dates and times
  return os.str();
}

/// The keys of `t` in schema order (discriminator, common keys, variant keys), then any others.
std::vector<std::string> orderedKeys(const toml::table& t, const TableSpec* spec) {
  std::vector<std::string> order;
  auto addIfPresent = [&](const std::string& k) {
    if (t.contains(k) && std::find(order.begin(), order.end(), k) == order.end()) order.push_back(k);
  };
  if (spec) {
    for (const auto& k : spec->keys) addIfPresent(k.name);
    if (!spec->discriminator.empty())
      if (auto d = t.get_as<std::string>(spec->discriminator))
        if (const Variant* v = spec->findVariant(d->get()))
          for (const auto& k : v->keys) addIfPresent(k.name);
  }
  for (const auto& [k, v] : t) addIfPresent(std::string(k.str()));
  return order;
}

const TableSpec* subSpec(const TableSpec* spec, const toml::table& t, const std::string& key) {
  if (!spec) return nullptr;
  const KeySpec* k = spec->findKey(key);
  if (!k && !spec->discriminator.empty())
    if (auto d = t.get_as<std::string>(spec->discriminator))
      if (const Variant* v = spec->findVariant(d->get()))
        for (const auto& vk : v->keys)
          if (vk.name == key) k = &vk;
  return k ? k->sub.get() : nullptr;
}

bool isTableArray(const toml::node& n) {
  const toml::array* a = n.as_array();
  return a && !a->empty() && std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_table(); });
}

/// Writes table `t` whose header path is `path` ("" at the top level, where arrays of
/// tables become [[name]] blocks; below they are written inline).
void writeTable(std::ostringstream& os, const toml::table& t, const TableSpec* spec, const std::string& path) {
  const std::vector<std::string> keys = orderedKeys(t, spec);
  const bool top = path.empty();
  for (const auto& k : keys) {
    const toml::node& n = *t.get(k);
    if (n.is_table() || (top && isTableArray(n))) continue;
    if (isTableArray(n)) {  // one element a line
      os << tomlKey(k) << " = [\n";
      for (const auto& e : *n.as_array()) os << "  " << tomlValue(e, subSpec(spec, t, k)) << ",\n";
      os << "]\n";
      continue;
    }
    os << tomlKey(k) << " = " << tomlValue(n, subSpec(spec, t, k)) << "\n";
  }
  for (const auto& k : keys) {
    const toml::node& n = *t.get(k);
    if (!n.is_table()) continue;
    const std::string full = top ? tomlKey(k) : path + "." + tomlKey(k);
    os << "\n[" << full << "]\n";
    writeTable(os, *n.as_table(), subSpec(spec, t, k), full);
  }
  if (!top) return;
  for (const auto& k : keys) {
    const toml::node& n = *t.get(k);
    if (!isTableArray(n)) continue;
    for (const auto& e : *n.as_array()) {
      os << "\n[[" << tomlKey(k) << "]]\n";
      writeTable(os, *e.as_table(), subSpec(spec, t, k), tomlKey(k));
    }
  }
}

}  // namespace

std::string Deck::resolvedToml() const {
  std::ostringstream os;
  os << "# cesf deck with every default filled in\n";
  writeTable(os, resolved_, &globalSchema().root(), "");
  return os.str();
}

std::string schemaMarkdown() { return globalSchema().markdown(); }

}  // namespace cesf::io
