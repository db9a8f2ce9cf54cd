/// \file SchemaValidate.cpp
/// \brief Validation of a parsed deck against the schema: types, ranges, unknown keys, defaults, rules.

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
// Validation
// ---------------------------------------------------------------------------

namespace {

class Validator {
 public:
  Validator(const Schema& schema, toml::table& root, Diagnostics& diags, int dim)
      : schema_(schema), diags_(diags), dim_(dim), ctx_(root, dim, diags) {}

  void table(const TableSpec& spec, toml::table& tbl, const std::string& path) {
    std::vector<const KeySpec*> active;
    for (const auto& k : spec.keys) active.push_back(&k);
    const Variant* variant = nullptr;
    bool variantUnknown = false;
    if (!spec.discriminator.empty()) {
      const toml::node* d = tbl.get(spec.discriminator);
      if (d && d->is_string()) variant = spec.findVariant(d->as_string()->get());
      variantUnknown = (variant == nullptr);
      if (variant)
        for (const auto& k : variant->keys) active.push_back(&k);
    }

    // Keys in the deck that the schema does not know.
    for (auto& [key, node] : tbl) {
      const std::string name(key.str());
      bool known = std::any_of(active.begin(), active.end(), [&](const KeySpec* k) { return k->name == name; });
      if (known) continue;
      if (variantUnknown && spec.findAnyKey(name)) continue;  // cannot judge without a valid kind
      const std::string full = joinPath(path, name);
      if (variant && spec.findAnyKey(name)) {
        std::vector<std::string> names;
        for (const auto& k : variant->keys) names.push_back(k.name);
        std::string list;
        for (std::size_t i = 0; i < names.size(); ++i) {
          if (i) list += ", ";
          list += names[i];
        }
        diags_.add(&node, fmt::format("{} is not a key of {}.{} = \"{}\" (its keys: {})", full,
                                      path.empty() ? "" : path, spec.discriminator, variant->value, list));
        continue;
      }
      std::vector<std::string> names;
      for (const KeySpec* k : active) names.push_back(k->name);
      std::string hint;
      if (auto s = nearest(name, names)) {
        hint = fmt::format(" (did you mean {}?)", joinPath(path, *s));
      } else if (auto g = globalSuggestion(name)) {
        hint = fmt::format(" (did you mean {}?)", *g);
      }
      if (path.empty() && node.is_table()) {
        if (auto s = nearest(name, names)) hint = fmt::format(" (did you mean [{}]?)", *s);
        diags_.add(&node, fmt::format("unknown section [{}]{}", full, hint));
      } else {
        diags_.add(&node, fmt::format("unknown key {}{}", full, hint));
      }
    }

    for (const KeySpec* k : active) key(*k, tbl, path);

    for (const auto& c : spec.checks) c.check(ctx_, path);
    if (variant)
      for (const auto& c : variant->checks) c.check(ctx_, path);
  }

 private:
  /// A key elsewhere in the schema whose name matches (a key put in the wrong table).
  std::optional<std::string> globalSuggestion(const std::string& name) {
    if (allPaths_.empty()) collect(schema_.root(), "", 0);
    std::optional<std::string> best;
    std::size_t bestD = 2;  // only exact or one-edit matches of the leaf name
    for (const auto& [full, leaf] : allPaths_) {
      std::size_t d = editDistance(name, leaf);
      if (d < bestD) {
        bestD = d;
        best = full;
      }
    }
    return best;
  }

  void collect(const TableSpec& spec, const std::string& prefix, int depth) {
    if (depth > 4) return;
    auto one = [&](const KeySpec& k) {
      std::string full = prefix.empty() ? k.name : prefix + "." + k.name;
      allPaths_.emplace_back(full, k.name);
      if (k.sub && (k.sub->name.empty() || depth < 2))
        collect(*k.sub, k.type == ValueType::TableArray ? full + "[i]" : full, depth + 1);
    };
    for (const auto& k : spec.keys) one(k);
    for (const auto& v : spec.variants)
      for (const auto& k : v.keys) one(k);
  }

  void key(const KeySpec& k, toml::table& tbl, const std::string& path) {
    const std::string full = joinPath(path, k.name);
    toml::node* n = tbl.get(k.name);
    if (k.minDim > 1 && dim_ > 0 && dim_ < k.minDim) {
      if (n)
        diags_.add(n, fmt::format("{} is not allowed with run.dim = {} (only when run.dim >= {})", full, dim_,
                                  k.minDim));
      return;
    }
    if (!n) {
      switch (k.presence) {
        case Presence::Required: {
          const toml::node* at = path.empty() ? nullptr : static_cast<const toml::node*>(&tbl);
          if (k.type == ValueType::Table && path.empty())
            diags_.add(at, fmt::format("missing required table [{}] ({})", full, k.description));
          else
            diags_.add(at, fmt::format("missing required key {} ({}: {})", full, typeName(k.type), k.description));
          break;
        }
        case Presence::Default: {
          if (k.type == ValueType::Table) {
            tbl.insert_or_assign(k.name, toml::table{});
            table(*k.sub, *tbl.get(k.name)->as_table(), full);
          } else if (k.type != ValueType::TableArray) {
            toml::table scratch;
            if (const toml::node* d = k.defaultNode(dim_, scratch)) insertCopy(tbl, k.name, *d);
          }
          break;
        }
        case Presence::Optional: break;
      }
      return;
    }
    value(k, *n, full);
  }

  void typeError(const toml::node& n, const std::string& full, const std::string& expected) {
    diags_.add(&n, fmt::format("{} = {} has the wrong type: expected {}, got {}", full, renderValue(n), expected,
                               nodeTypeName(n)));
  }

  /// Checks one scalar (or array element) of type t. True when its type is right.
  bool scalar(const KeySpec& k, ValueType t, const toml::node& n, const std::string& full) {
    switch (t) {
      case ValueType::Bool:
        if (!n.is_boolean()) return typeError(n, full, "a boolean (true or false)"), false;
        return true;
      case ValueType::Int: {
        if (!n.is_integer()) return typeError(n, full, "an integer"), false;
        double x = static_cast<double>(n.as_integer()->get());
        if (!k.range.contains(x))
          diags_.add(&n, fmt::format("{} = {} is out of range: allowed integer {}", full, renderValue(n),
                                     k.range.describe(true)));
        return true;
      }
      case ValueType::Real: {
        if (!n.is_number()) return typeError(n, full, "a real number"), false;
        double x = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
        if (!std::isfinite(x))
          diags_.add(&n, fmt::format("{} = {} is not a finite number", full, renderValue(n)));
        else if (!k.range.contains(x))
          diags_.add(&n, fmt::format("{} = {} is out of range: allowed real {}", full, renderValue(n),
                                     k.range.describe(false)));
        return true;
      }
      case ValueType::String: {
        if (!n.is_string()) return typeError(n, full, "a string"), false;
        const std::string& s = n.as_string()->get();
        const std::vector<std::string> allowed = k.allowedValues();
        if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
          std::string hint;
          if (auto sug = nearest(s, allowed)) hint = fmt::format(" (did you mean \"{}\"?)", *sug);
          diags_.add(&n, fmt::format("{} = {} is not allowed: allowed one of {}{}", full, renderValue(n),
                                     joinQuoted(allowed), hint));
        }
        return true;
      }
      default: return false;
    }
  }

  void value(const KeySpec& k, toml::node& n, const std::string& full) {
    bool typeOk = true;
    switch (k.type) {
      case ValueType::Bool:
      case ValueType::Int:
      case ValueType::Real:
      case ValueType::String: typeOk = scalar(k, k.type, n, full); break;
      case ValueType::IntArray:
      case ValueType::RealArray:
      case ValueType::StringArray: {
        toml::array* a = n.as_array();
        if (!a) {
          typeError(n, full, typeName(k.type));
          typeOk = false;
          break;
        }
        for (std::size_t i = 0; i < a->size(); ++i)
          typeOk &= scalar(k, elementType(k.type), *a->get(i), fmt::format("{}[{}]", full, i));
        typeOk &= lengthOk(k, *a, full);
        break;
      }
      case ValueType::Table: {
        toml::table* t = n.as_table();
        if (!t) {
          typeError(n, full, "a table");
          typeOk = false;
          break;
        }
        table(*k.sub, *t, full);
        break;
      }
      case ValueType::TableArray: {
        toml::array* a = n.as_array();
        if (!a) {
          typeError(n, full, fmt::format("an array of tables ([[{}]] or [{{...}}, ...])", full));
          typeOk = false;
          break;
        }
        for (std::size_t i = 0; i < a->size(); ++i) {
          toml::node& e = *a->get(i);
          const std::string ef = fmt::format("{}[{}]", full, i);
          if (toml::table* et = e.as_table()) table(*k.sub, *et, ef);
          else {
            typeError(e, ef, "a table");
            typeOk = false;
          }
        }
        typeOk &= lengthOk(k, *a, full);
        break;
      }
    }
    if (!typeOk) return;
    for (const auto& c : k.checks) {
      std::string reason = c.check(n);
      if (!reason.empty()) diags_.add(&n, fmt::format("{} = {} is invalid: {}", full, renderValue(n), reason));
    }
  }

  bool lengthOk(const KeySpec& k, toml::array& a, const std::string& full) {
    const std::size_t n = a.size();
    bool ok = true;
    switch (k.length.kind) {
      case Length::Kind::Any: break;
      case Length::Kind::Dim: ok = dim_ == 0 || n == static_cast<std::size_t>(dim_); break;
      case Length::Kind::Point:
        if (dim_ == 0) ok = n >= 1 && n <= 3;
        else ok = n == 3 || n == static_cast<std::size_t>(dim_);
        if (ok && dim_ > 0 && n < 3)
          while (a.size() < 3) a.push_back(0.0);  // physical points are always 3-vectors
        break;
      case Length::Kind::Exact: ok = n == k.length.n; break;
      case Length::Kind::AtLeast: ok = n >= k.length.n; break;
    }
    if (!ok)
      diags_.add(&a, fmt::format("{} = {} has the wrong length: expected {}, got {}", full, renderValue(a),
                                 k.length.describe(dim_), n));
    return ok;
  }

  const Schema& schema_;
  Diagnostics& diags_;
  int dim_;
  RuleContext ctx_;
  std::vector<std::pair<std::string, std::string>> allPaths_;
};

/// Converts integers given for real keys into reals (after all checks).
void normalize(const TableSpec& spec, toml::table& tbl) {
  std::vector<const KeySpec*> active;
  for (const auto& k : spec.keys) active.push_back(&k);
  if (!spec.discriminator.empty()) {
    if (auto d = tbl.get_as<std::string>(spec.discriminator))
      if (const Variant* v = spec.findVariant(d->get()))
        for (const auto& k : v->keys) active.push_back(&k);
  }
  for (const KeySpec* k : active) {
    toml::node* n = tbl.get(k->name);
    if (!n) continue;
    switch (k->type) {
      case ValueType::Real:
        if (auto i = n->as_integer()) tbl.insert_or_assign(k->name, static_cast<double>(i->get()));
        break;
      case ValueType::RealArray:
        if (auto a = n->as_array())
          for (std::size_t j = 0; j < a->size(); ++j)
            if (auto i = a->get(j)->as_integer()) a->replace(a->begin() + static_cast<std::ptrdiff_t>(j),
                                                             static_cast<double>(i->get()));
        break;
      case ValueType::Table:
        if (auto t = n->as_table()) normalize(*k->sub, *t);
        break;
      case ValueType::TableArray:
        if (auto a = n->as_array())
          for (auto& e : *a)
            if (auto t = e.as_table()) normalize(*k->sub, *t);
        break;
      default: break;
    }
  }
}

}  // namespace


void Schema::validate(toml::table& deck, Diagnostics& diags) const {
  int dim = 0;
  if (auto d = findNode(deck, "run.dim"); d && d->is_integer()) {
    long v = d->as_integer()->get();
    if (v >= 1 && v <= 3) dim = static_cast<int>(v);
  }
  Validator v(*this, deck, diags, dim);
  v.table(*root_, deck, "");
  RuleContext ctx(deck, dim, diags);
  for (const auto& r : rules_) r.check(ctx);
  if (diags.empty()) normalize(*root_, deck);
}

}  // namespace cesf::io
