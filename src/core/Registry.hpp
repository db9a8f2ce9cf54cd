#pragma once
/// \file Registry.hpp
/// \brief One table per kind of scheme (Riemann solver, reconstruction, material model,
/// interface reconstruction, velocity field): each entry a name, a one-line description
/// and what makes the scheme (a function, a factory, an option value). The deck parser,
/// its error messages, the deck schema (`oneOf` and the key's description), the generated
/// reference (docs/deck-reference.md) and the shared tests all read the same table, so a
/// new scheme is one file and one registration line (docs/adding-a-scheme.md).

#include <concepts>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "core/Error.hpp"

namespace cesf {

/// What a registry entry has: a deck name and a one-line description.
template <class Entry>
concept RegistryEntry = requires(const Entry& e) {
  { e.name } -> std::convertible_to<std::string_view>;
  { e.description } -> std::convertible_to<std::string_view>;
};

/// The schemes of one kind, in registration order (the order of the deck reference).
/// Entries stay where they are when others are added (references remain valid).
template <RegistryEntry Entry>
class Registry {
 public:
  /// `kind` names the kind in messages ("Riemann solver"); `builtins` are the schemes
  /// cesf ships, registered in order.
  Registry(std::string kind, std::vector<Entry> builtins) : kind_(std::move(kind)) {
    for (Entry& e : builtins) add(std::move(e));
  }
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// Registers `e`. LogicError when its name is empty, not lower-case letters, digits
  /// and '-', or already taken (a second scheme of the same name is a bug).
  const Entry& add(Entry e) {
    const std::string_view n = e.name;
    bool ok = !n.empty();
    for (char c : n) ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-');
    if (!ok) throw LogicError(fmt::format("{} registry: the name \"{}\" is not lower-case letters, digits and '-'", kind_, n));
    if (find(n)) throw LogicError(fmt::format("{} registry: \"{}\" is registered twice", kind_, n));
    entries_.push_back(std::move(e));
    return entries_.back();
  }

  /// Removes the entry named `name` (for tests that register a scheme of their own).
  void remove(std::string_view name) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (std::string_view(it->name) == name) {
        entries_.erase(it);
        return;
      }
  }

  /// The entry named `name`, or nullptr.
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (std::string_view(e.name) == name) return &e;
    return nullptr;
  }

  /// The entry named `name`; InputError naming the value and the allowed names otherwise.
  const Entry& get(std::string_view name) const {
    if (const Entry* e = find(name)) return *e;
    throw InputError(fmt::format("unknown {} \"{}\": allowed {}", kind_, name, allowed()));
  }

  /// The names, in registration order (a deck key's `oneOf`).
  std::vector<std::string> names() const {
    std::vector<std::string> v;
    for (const Entry& e : entries_) v.emplace_back(e.name);
    return v;
  }

  /// `"a", "b", "c"`: the names for an error message.
  std::string allowed() const {
    std::string s;
    for (const Entry& e : entries_) s += fmt::format("{}\"{}\"", s.empty() ? "" : ", ", std::string_view(e.name));
    return s;
  }

  /// `a: what a is; b: what b is`: the choices for a deck key's description.
  std::string choices() const {
    std::string s;
    for (const Entry& e : entries_)
      s += fmt::format("{}{}: {}", s.empty() ? "" : "; ", std::string_view(e.name), std::string_view(e.description));
    return s;
  }

  const std::deque<Entry>& entries() const { return entries_; }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::deque<Entry> entries_;
};

/// An entry that names a value of an option (an enumerator the scheme's kernels switch
/// on): a reconstruction, a limiter.
template <class T>
struct OptionEntry {
  std::string name;
  std::string description;
  T value;
};

/// The name of the entry of `r` whose value is `v` ("?" if none: a bug).
template <class T>
std::string_view nameOf(const Registry<OptionEntry<T>>& r, T v) {
  for (const auto& e : r.entries())
    if (e.value == v) return e.name;
  return "?";
}

/// Registers `e` in `r` for the lifetime of this object (tests: a scheme of their own,
/// gone again when the test ends).
template <RegistryEntry Entry>
class ScopedRegistration {
 public:
  ScopedRegistration(Registry<Entry>& r, Entry e) : r_(r), name_(e.name) { r_.add(std::move(e)); }
  ~ScopedRegistration() { r_.remove(name_); }
  ScopedRegistration(const ScopedRegistration&) = delete;
  ScopedRegistration& operator=(const ScopedRegistration&) = delete;

 private:
  Registry<Entry>& r_;
  std::string name_;
};

}  // namespace cesf
