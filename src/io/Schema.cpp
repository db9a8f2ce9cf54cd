/// \file Schema.cpp
/// \brief Key specifications, tables, diagnostics and the schema registry
/// (validation: SchemaValidate.cpp; the Markdown reference: SchemaMarkdown.cpp).

#include "io/Schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "io/SchemaDetail.hpp"

namespace cesf::io {

// ---------------------------------------------------------------------------
// Small helpers
// ---------------------------------------------------------------------------

std::string typeName(ValueType t) {
  switch (t) {
    case ValueType::Bool: return "boolean";
    case ValueType::Int: return "integer";
    case ValueType::Real: return "real";
    case ValueType::String: return "string";
    case ValueType::IntArray: return "array of integers";
    case ValueType::RealArray: return "array of reals";
    case ValueType::StringArray: return "array of strings";
    case ValueType::Table: return "table";
    case ValueType::TableArray: return "array of tables";
  }
  return "?";
}

namespace detail {

bool isArrayType(ValueType t) {
  return t == ValueType::IntArray || t == ValueType::RealArray || t == ValueType::StringArray ||
         t == ValueType::TableArray;
}

ValueType elementType(ValueType t) {
  switch (t) {
    case ValueType::IntArray: return ValueType::Int;
    case ValueType::RealArray: return ValueType::Real;
    case ValueType::StringArray: return ValueType::String;
    case ValueType::TableArray: return ValueType::Table;
    default: return t;
  }
}

std::string nodeTypeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a real";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date/time";
    default: return "nothing";
  }
}

std::string formatNumber(double x, bool integer) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (integer) return fmt::format("{}", static_cast<long long>(x));
  if (x == std::floor(x) && std::fabs(x) < 1e15) return fmt::format("{:.1f}", x);
  return fmt::format("{}", x);
}

std::string quoted(std::string_view s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    if (c == '\n') {
      r += "\\n";
      continue;
    }
    r += c;
  }
  return r + "\"";
}

std::string joinQuoted(const std::vector<std::string>& v) {
  std::string r;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) r += ", ";
    r += quoted(v[i]);
  }
  return r;
}

std::string joinPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

/// Copies any node into table `t` under `key`.
void insertCopy(toml::table& t, std::string_view key, const toml::node& n) {
  n.visit([&](const auto& v) { t.insert_or_assign(key, v); });
}

/// The largest edit distance still offered as a "did you mean".
std::size_t suggestionLimit(std::string_view word) {
  return word.size() <= 3 ? 1 : word.size() <= 8 ? 2 : 3;
}

std::optional<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates) {
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::optional<std::string> r;
  for (const auto& c : candidates) {
    std::size_t d = editDistance(word, c);
    if (d < best) {
      best = d;
      r = c;
    }
  }
  if (r && best <= suggestionLimit(word)) return r;
  return std::nullopt;
}

}  // namespace detail

using namespace detail;


std::string formatReal(double x) { return formatNumber(x, false); }

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance: insertions, deletions, substitutions, and
  // transpositions of neighbours each cost one.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string renderValue(const toml::node& n) {
  if (auto s = n.as_string()) return quoted(s->get());
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto f = n.as_floating_point()) return formatNumber(f->get(), false);
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    std::string r = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i == 8) {
        r += ", ...";
        break;
      }
      if (i) r += ", ";
      r += renderValue(*a->get(i));
    }
    return r + "]";
  }
  if (auto t = n.as_table()) {
    if (t->empty()) return "{}";
    std::string r = "{ ";
    std::size_t i = 0;
    for (const auto& [k, v] : *t) {
      if (i == 4) {
        r += ", ...";
        break;
      }
      if (i++) r += ", ";
      r += std::string(k.str()) + " = " + renderValue(v);
    }
    return r + " }";
  }
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });  // dates and times
  return os.str();
}

std::optional<std::vector<PathSegment>> parsePath(std::string_view path) {
  std::vector<PathSegment> segs;
  std::size_t i = 0;
  if (path.empty()) return std::nullopt;
  while (i <= path.size()) {
    std::size_t j = i;
    while (j < path.size() && path[j] != '.' && path[j] != '[') ++j;
    PathSegment s;
    s.key = std::string(path.substr(i, j - i));
    if (s.key.empty()) return std::nullopt;
    if (j < path.size() && path[j] == '[') {
      std::size_t close = path.find(']', j);
      if (close == std::string_view::npos || close == j + 1) return std::nullopt;
      std::size_t idx = 0;
      for (std::size_t k = j + 1; k < close; ++k) {
        if (path[k] < '0' || path[k] > '9') return std::nullopt;
        idx = idx * 10 + static_cast<std::size_t>(path[k] - '0');
      }
      s.index = idx;
      j = close + 1;
    }
    segs.push_back(std::move(s));
    if (j == path.size()) break;
    if (path[j] != '.') return std::nullopt;
    i = j + 1;
    if (i == path.size()) return std::nullopt;
  }
  return segs;
}

namespace {

/// The chain of nodes along a path (as far as it exists).
std::vector<const toml::node*> nodeChain(const toml::table& t, std::string_view path) {
  std::vector<const toml::node*> chain;
  auto segs = parsePath(path);
  if (!segs) return chain;
  const toml::node* cur = &t;
  for (const auto& s : *segs) {
    const toml::table* tt = cur->as_table();
    if (!tt) break;
    const toml::node* next = tt->get(s.key);
    if (!next) break;
    chain.push_back(next);
    if (s.index) {
      const toml::array* a = next->as_array();
      if (!a || *s.index >= a->size()) break;
      next = a->get(*s.index);
      chain.push_back(next);
    }
    cur = next;
  }
  return chain;
}

}  // namespace

const toml::node* findNode(const toml::table& t, std::string_view path) {
  auto segs = parsePath(path);
  if (!segs) return nullptr;
  const toml::node* cur = &t;
  for (const auto& s : *segs) {
    const toml::table* tt = cur->as_table();
    if (!tt) return nullptr;
    cur = tt->get(s.key);
    if (!cur) return nullptr;
    if (s.index) {
      const toml::array* a = cur->as_array();
      if (!a || *s.index >= a->size()) return nullptr;
      cur = a->get(*s.index);
    }
  }
  return cur;
}

// ---------------------------------------------------------------------------
// NumRange, Length
// ---------------------------------------------------------------------------

bool NumRange::contains(double x) const {
  if (std::isnan(x)) return false;
  if (loOpen ? !(x > lo) : !(x >= lo)) return false;
  if (hiOpen ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

bool NumRange::unbounded() const { return std::isinf(lo) && lo < 0 && std::isinf(hi) && hi > 0; }

std::string NumRange::describe(bool integer) const {
  const bool hasLo = !(std::isinf(lo) && lo < 0);
  const bool hasHi = !(std::isinf(hi) && hi > 0);
  if (hasLo && hasHi)
    return fmt::format("in {}{}, {}{}", loOpen ? "(" : "[", formatNumber(lo, integer), formatNumber(hi, integer),
                       hiOpen ? ")" : "]");
  if (hasLo) return fmt::format("{} {}", loOpen ? ">" : ">=", formatNumber(lo, integer));
  if (hasHi) return fmt::format("{} {}", hiOpen ? "<" : "<=", formatNumber(hi, integer));
  return "any value";
}

std::string Length::describe(int dim) const {
  switch (kind) {
    case Kind::Any: return "any number of entries";
    case Kind::Dim: return dim > 0 ? fmt::format("run.dim = {} entries", dim) : "run.dim entries";
    case Kind::Point:
      return dim > 0 && dim < 3 ? fmt::format("3 entries (or run.dim = {}, padded with zeros)", dim)
                                : "3 entries (a dim-vector is padded with zeros)";
    case Kind::Exact: return fmt::format("{} entries", n);
    case Kind::AtLeast: return fmt::format("at least {} entr{}", n, n == 1 ? "y" : "ies");
  }
  return "";
}

// ---------------------------------------------------------------------------
// KeySpec
// ---------------------------------------------------------------------------

namespace {
KeySpec makeKey(std::string name, ValueType t, std::string description) {
  KeySpec k;
  k.name = std::move(name);
  k.type = t;
  k.description = std::move(description);
  return k;
}
}  // namespace

KeySpec KeySpec::boolean(std::string n, std::string d) { return makeKey(std::move(n), ValueType::Bool, std::move(d)); }
KeySpec KeySpec::integer(std::string n, std::string d) { return makeKey(std::move(n), ValueType::Int, std::move(d)); }
KeySpec KeySpec::real(std::string n, std::string d) { return makeKey(std::move(n), ValueType::Real, std::move(d)); }
KeySpec KeySpec::string(std::string n, std::string d) { return makeKey(std::move(n), ValueType::String, std::move(d)); }
KeySpec KeySpec::integers(std::string n, std::string d) {
  return makeKey(std::move(n), ValueType::IntArray, std::move(d));
}
KeySpec KeySpec::reals(std::string n, std::string d) {
  return makeKey(std::move(n), ValueType::RealArray, std::move(d));
}
KeySpec KeySpec::strings(std::string n, std::string d) {
  return makeKey(std::move(n), ValueType::StringArray, std::move(d));
}
KeySpec KeySpec::table(std::string n, std::shared_ptr<TableSpec> spec, std::string d) {
  CESF_REQUIRE(spec, "KeySpec::table needs a spec");
  KeySpec k = makeKey(std::move(n), ValueType::Table, std::move(d));
  k.sub = std::move(spec);
  return k;
}
KeySpec KeySpec::tables(std::string n, std::shared_ptr<TableSpec> spec, std::string d) {
  CESF_REQUIRE(spec, "KeySpec::tables needs a spec");
  KeySpec k = makeKey(std::move(n), ValueType::TableArray, std::move(d));
  k.sub = std::move(spec);
  return k;
}

KeySpec& KeySpec::required() {
  presence = Presence::Required;
  return *this;
}
KeySpec& KeySpec::optional() {
  presence = Presence::Optional;
  defaultHolder.clear();
  return *this;
}
KeySpec& KeySpec::byDefault() {
  CESF_REQUIRE(type == ValueType::Table, "byDefault() without a value is for table keys");
  presence = Presence::Default;
  return *this;
}
KeySpec& KeySpec::in(NumRange r) {
  range = r;
  return *this;
}
KeySpec& KeySpec::oneOf(std::vector<std::string> values) {
  allowed = std::move(values);
  return *this;
}
KeySpec& KeySpec::withLength(Length l) {
  length = l;
  return *this;
}
KeySpec& KeySpec::check(std::string description, std::function<std::string(const toml::node&)> fn) {
  checks.push_back({std::move(description), std::move(fn)});
  return *this;
}
KeySpec& KeySpec::onlyForDim(int d) {
  minDim = d;
  return *this;
}

const toml::node* KeySpec::defaultNode(int dim, toml::table& scratch) const {
  const toml::node* v = defaultHolder.get("v");
  if (!v) return nullptr;
  if (!defaultPerComponent) return v;
  std::size_t n = 0;
  switch (length.kind) {
    case Length::Kind::Dim: n = dim > 0 ? static_cast<std::size_t>(dim) : 0; break;
    case Length::Kind::Point: n = 3; break;
    case Length::Kind::Exact:
    case Length::Kind::AtLeast: n = length.n; break;
    case Length::Kind::Any: n = 1; break;
  }
  if (n == 0) return nullptr;
  toml::array a;
  for (std::size_t i = 0; i < n; ++i) v->visit([&](const auto& x) { a.push_back(x); });
  scratch.insert_or_assign("v", std::move(a));
  return scratch.get("v");
}

std::string KeySpec::defaultText() const {
  if (presence == Presence::Required) return "required";
  if (type == ValueType::Table) return presence == Presence::Default ? "(defaults)" : "optional";
  if (type == ValueType::TableArray) return "none";
  const toml::node* v = defaultHolder.get("v");
  if (presence == Presence::Optional || !v) return "optional";
  if (defaultPerComponent) {
    std::string e = renderValue(*v);
    return length.kind == Length::Kind::Dim ? fmt::format("{} in each of dim entries", e)
                                            : fmt::format("[{0}, {0}, {0}]", e);
  }
  std::string r = renderValue(*v);
  return r;
}

std::string KeySpec::allowedText(int dim) const {
  std::vector<std::string> parts;
  const ValueType et = elementType(type);
  if (et == ValueType::Int || et == ValueType::Real) {
    if (!range.unbounded()) parts.push_back(range.describe(et == ValueType::Int));
  }
  if (const auto a = allowedValues(); !a.empty()) parts.push_back("one of " + joinQuoted(a));
  if (isArrayType(type) && length.kind != Length::Kind::Any) parts.push_back(length.describe(dim));
  for (const auto& c : checks) parts.push_back(c.description);
  if (minDim > 1) parts.push_back(fmt::format("only when run.dim >= {}", minDim));
  std::string r;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) r += "; ";
    r += parts[i];
  }
  return r;
}

// ---------------------------------------------------------------------------
// TableSpec
// ---------------------------------------------------------------------------

Variant& Variant::add(KeySpec k) {
  for (const auto& e : keys)
    CESF_REQUIRE(e.name != k.name, "duplicate key '" + k.name + "' in variant " + value);
  keys.push_back(std::move(k));
  return *this;
}

Variant& Variant::addCheck(TableCheck c) {
  checks.push_back(std::move(c));
  return *this;
}

std::shared_ptr<TableSpec> TableSpec::make(std::string description, std::string name) {
  auto t = std::make_shared<TableSpec>();
  t->description = std::move(description);
  t->name = std::move(name);
  return t;
}

TableSpec& TableSpec::add(KeySpec k) {
  CESF_REQUIRE(!findKey(k.name), "duplicate schema key '" + k.name + "'");
  keys.push_back(std::move(k));
  return *this;
}

TableSpec& TableSpec::addCheck(TableCheck c) {
  checks.push_back(std::move(c));
  return *this;
}

TableSpec& TableSpec::setDiscriminator(std::string key, std::string desc) {
  CESF_REQUIRE(discriminator.empty(), "table already has a discriminator");
  discriminator = key;
  KeySpec k = KeySpec::string(std::move(key), std::move(desc)).required();
  keys.insert(keys.begin(), std::move(k));
  return *this;
}

Variant& TableSpec::addVariant(std::string value, std::string desc) {
  CESF_REQUIRE(!discriminator.empty(), "addVariant on a table without discriminator");
  CESF_REQUIRE(!findVariant(value), "duplicate variant '" + value + "'");
  findKey(discriminator)->allowed.push_back(value);
  variants.push_back(Variant{std::move(value), std::move(desc), {}, {}});
  return variants.back();
}

KeySpec* TableSpec::findKey(std::string_view key) {
  for (auto& k : keys)
    if (k.name == key) return &k;
  return nullptr;
}

const KeySpec* TableSpec::findKey(std::string_view key) const {
  for (const auto& k : keys)
    if (k.name == key) return &k;
  return nullptr;
}

const Variant* TableSpec::findVariant(std::string_view value) const {
  for (const auto& v : variants)
    if (v.value == value) return &v;
  return nullptr;
}

const KeySpec* TableSpec::findAnyKey(std::string_view key) const {
  if (const KeySpec* k = findKey(key)) return k;
  for (const auto& v : variants)
    for (const auto& k : v.keys)
      if (k.name == key) return &k;
  return nullptr;
}

// ---------------------------------------------------------------------------
// Diagnostics, RuleContext
// ---------------------------------------------------------------------------

std::string Diagnostic::str() const {
  return line > 0 ? fmt::format("{}:{}: {}", where, line, message) : fmt::format("{}: {}", where, message);
}

namespace {
/// True when the node carries a usable location (a file line, or an override).
bool located(const toml::node& n) {
  const auto& s = n.source();
  if (s.path && s.path->rfind("--set ", 0) == 0) return true;
  return s.begin.line > 0;
}
}  // namespace

void Diagnostics::add(const toml::node* at, std::string message) {
  if (!at || !located(*at)) {
    add(fallback_, 0, std::move(message));
    return;
  }
  const auto& s = at->source();
  if (s.path && s.path->rfind("--set ", 0) == 0) {
    add(*s.path, 0, std::move(message));
    return;
  }
  add(s.path ? *s.path : fallback_, static_cast<long>(s.begin.line), std::move(message));
}

void Diagnostics::add(std::string where, long line, std::string message) {
  list_.push_back({std::move(where), line, std::move(message)});
}

std::string Diagnostics::str() const {
  std::vector<Diagnostic> sorted = list_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    // Overrides first (they are what the person just typed), then by line, unlocated last.
    auto key = [](const Diagnostic& d) {
      if (d.where.rfind("--set ", 0) == 0) return 0L;
      return d.line > 0 ? d.line : std::numeric_limits<long>::max();
    };
    return key(a) < key(b);
  });
  std::string r;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i) r += "\n";
    r += sorted[i].str();
  }
  return r;
}

const toml::node* RuleContext::node(std::string_view path) const { return findNode(deck_, path); }

std::optional<double> RuleContext::real(std::string_view path) const {
  const toml::node* n = node(path);
  if (!n) return std::nullopt;
  if (auto f = n->as_floating_point()) return f->get();
  if (auto i = n->as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

std::optional<long> RuleContext::integer(std::string_view path) const {
  const toml::node* n = node(path);
  if (!n) return std::nullopt;
  if (auto i = n->as_integer()) return static_cast<long>(i->get());
  return std::nullopt;
}

std::optional<std::string> RuleContext::string(std::string_view path) const {
  const toml::node* n = node(path);
  if (!n) return std::nullopt;
  if (auto s = n->as_string()) return s->get();
  return std::nullopt;
}

std::optional<std::vector<double>> RuleContext::reals(std::string_view path) const {
  const toml::node* n = node(path);
  if (!n || !n->is_array()) return std::nullopt;
  std::vector<double> r;
  for (const auto& e : *n->as_array()) {
    if (auto f = e.as_floating_point()) r.push_back(f->get());
    else if (auto i = e.as_integer()) r.push_back(static_cast<double>(i->get()));
    else return std::nullopt;
  }
  return r;
}

std::size_t RuleContext::count(std::string_view path) const {
  const toml::node* n = node(path);
  return n && n->is_array() ? n->as_array()->size() : 0;
}

void RuleContext::error(std::string_view path, std::string message) {
  auto chain = nodeChain(deck_, path);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    if (located(**it)) {
      diags_.add(*it, std::move(message));
      return;
    }
  }
  diags_.add(nullptr, std::move(message));
}

// ---------------------------------------------------------------------------
// Schema
// ---------------------------------------------------------------------------

Schema::Schema() : root_(TableSpec::make("the deck")) {}

TableSpec& Schema::addSection(std::string name, std::string description, Presence presence) {
  auto spec = TableSpec::make(description);
  KeySpec k = KeySpec::table(std::move(name), spec, std::move(description));
  k.presence = presence;
  addKey(std::move(k));
  return *spec;
}

TableSpec& Schema::addArraySection(std::string name, std::string description) {
  auto spec = TableSpec::make(description);
  addKey(KeySpec::tables(std::move(name), spec, std::move(description)));
  return *spec;
}

void Schema::addKey(KeySpec k) { root_->add(std::move(k)); }

void Schema::addRule(Rule r) {
  for (const auto& e : rules_) CESF_REQUIRE(e.name != r.name, "duplicate rule '" + r.name + "'");
  rules_.push_back(std::move(r));
}

void Schema::allowValue(std::string_view path, std::string value) {
  KeySpec* k = findKey(path);
  CESF_REQUIRE(k && k->type == ValueType::String, "allowValue: no string key " + std::string(path));
  if (std::find(k->allowed.begin(), k->allowed.end(), value) == k->allowed.end()) k->allowed.push_back(value);
}

const KeySpec* Schema::findKey(std::string_view path) const {
  auto segs = parsePath(path);
  if (!segs) return nullptr;
  const TableSpec* t = root_.get();
  const KeySpec* k = nullptr;
  for (std::size_t i = 0; i < segs->size(); ++i) {
    if (!t) return nullptr;
    k = t->findAnyKey((*segs)[i].key);
    if (!k) return nullptr;
    if ((*segs)[i].index && !isArrayType(k->type)) return nullptr;
    const bool last = i + 1 == segs->size();
    if (!last && k->type != ValueType::Table && k->type != ValueType::TableArray) return nullptr;
    if (!last && k->type == ValueType::TableArray && !(*segs)[i].index) return nullptr;
    t = k->sub.get();
  }
  return k;
}

KeySpec* Schema::findKey(std::string_view path) {
  return const_cast<KeySpec*>(static_cast<const Schema*>(this)->findKey(path));
}

SchemaRegistrar::SchemaRegistrar(void (*fn)(Schema&)) { fn(globalSchema()); }

}  // namespace cesf::io
