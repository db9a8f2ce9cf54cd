#pragma once
/// \file Schema.hpp
/// \brief The description of every deck key (type, default, range, units) and the
/// validator that checks a parsed TOML deck against it.
///
/// ## How a module adds its own keys
/// The schema is one process-wide object, `globalSchema()`. The keys of the first
/// integrator (run, grid, boundary, advection, scalar, region, output, shapes) are
/// registered in DeckSchema.cpp. A later module (fluid, solid, materials, AMR) adds its
/// sections from its *own* source file, without editing a central list:
///
/// \code
///   // in src/fluid/FluidDeck.cpp
///   static void registerFluidKeys(cesf::io::Schema& s) {
///     cesf::io::TableSpec& t = s.addSection("fluid", "Compressible gas dynamics.");
///     t.add(cesf::io::KeySpec::real("gamma", "ratio of specific heats [-]")
///               .byDefault(1.4).in(cesf::io::NumRange::greaterThan(1.0)));
///     s.allowValue("run.physics", "fluid");
///     s.addRule({"fluid-needs-gamma", "…", [](cesf::io::RuleContext& c) { … }});
///   }
///   static const cesf::io::SchemaRegistrar fluidRegistrar(registerFluidKeys);
/// \endcode
///
/// Caveat: cesf_lib is a static library, so the linker drops an object file nobody
/// references, and with it its static registrar. cesf therefore calls each module's
/// registration function explicitly from app::registerModuleSchemas()
/// (src/app/ModuleSchemas.cpp), which every executable runs before its first deck. Adding a section,
/// key, variant or rule twice is a LogicError.
///
/// ## What validation does
/// `Schema::validate` walks the parsed table and collects *all* problems: unknown keys
/// (with a "did you mean" suggestion), wrong types (an integer where a real is expected
/// is accepted and converted; a real where an integer is expected is an error), values
/// out of range or not in the allowed set, array-length rules (`dim`, 3-vector), keys
/// for directions beyond `run.dim`, missing required keys, polymorphic tables whose
/// discriminator selects the set of keys, and finally the cross-key consistency rules.
/// Every message starts with `file:line:` of the offending value (or `--set k=v:` for a
/// command-line override) and names the full key path, e.g.
/// `deck.toml:7: grid.max_box_size = 0 is out of range: allowed integer in [4, 4096]`.
/// Defaults are filled into the table as it goes, so after a clean validation the table
/// is the complete ("resolved") deck.

#include <toml++/toml.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Registry.hpp"

namespace cesf::io {

/// The type of a deck value.
enum class ValueType { Bool, Int, Real, String, IntArray, RealArray, StringArray, Table, TableArray };

/// A human name for the type ("integer", "array of reals", "table", ...).
std::string typeName(ValueType t);

/// Whether a key must be given, has a default, or may be absent.
enum class Presence {
  Required,  ///< must be in the deck
  Default,   ///< filled from the default when absent (a Table key: created with its defaults)
  Optional   ///< may be absent; then it has no value
};

/// A closed, open or half-open interval for numeric values (and array elements).
struct NumRange {
  double lo = -std::numeric_limits<double>::infinity();  ///< lower end
  double hi = std::numeric_limits<double>::infinity();   ///< upper end
  bool loOpen = false;                                   ///< true: lo itself excluded
  bool hiOpen = false;                                   ///< true: hi itself excluded

  /// [a, b].
  static NumRange closed(double a, double b) { return {a, b, false, false}; }
  /// [a, b).
  static NumRange closedOpen(double a, double b) { return {a, b, false, true}; }
  /// (a, b].
  static NumRange openClosed(double a, double b) { return {a, b, true, false}; }
  /// x >= a.
  static NumRange atLeast(double a) { return {a, std::numeric_limits<double>::infinity(), false, false}; }
  /// x > a.
  static NumRange greaterThan(double a) { return {a, std::numeric_limits<double>::infinity(), true, false}; }
  /// True when x lies in the range.
  bool contains(double x) const;
  /// True when the range is the whole real line.
  bool unbounded() const;
  /// "in [4, 4096]", "> 0", ">= 1", ... (`integer` only affects number formatting).
  std::string describe(bool integer) const;
};

/// The length rule of an array value.
struct Length {
  /// Kinds of rule.
  enum class Kind {
    Any,      ///< any length
    Dim,      ///< exactly run.dim entries
    Point,    ///< a physical 3-vector; run.dim entries are accepted and padded with zeros
    Exact,    ///< exactly n entries
    AtLeast   ///< n or more entries
  };
  Kind kind = Kind::Any;  ///< the rule
  std::size_t n = 0;      ///< the count for Exact and AtLeast

  /// Any length.
  static Length any() { return {Kind::Any, 0}; }
  /// run.dim entries.
  static Length dim() { return {Kind::Dim, 0}; }
  /// A 3-vector (or a dim-vector, padded with zeros).
  static Length point() { return {Kind::Point, 0}; }
  /// Exactly n entries.
  static Length exactly(std::size_t n) { return {Kind::Exact, n}; }
  /// At least n entries.
  static Length atLeast(std::size_t n) { return {Kind::AtLeast, n}; }
  /// Human text, e.g. "dim = 2 entries"; `dim` = 0 when unknown.
  std::string describe(int dim) const;
};

/// A check of one value beyond type and range: returns "" when fine, else the reason
/// (e.g. "must be a non-zero vector").
struct ValueCheck {
  std::string description;                                ///< for the reference manual
  std::function<std::string(const toml::node&)> check;    ///< the test
};

class RuleContext;

/// A check of one whole table (e.g. a box's lo < hi). Receives the full path of the
/// table (e.g. "region[1].shape") and reports through the context.
struct TableCheck {
  std::string description;                                               ///< for the manual
  std::function<void(RuleContext&, const std::string& tablePath)> check;  ///< the test
};

class TableSpec;

/// The specification of one key: name, type, presence/default, allowed values and a
/// one-line description with units. Built with the chainable helpers, e.g.
/// `KeySpec::integer("max_box_size", "largest box edge [cells]").byDefault(32).in(NumRange::closed(4, 4096))`.
struct KeySpec {
  std::string name;                       ///< leaf name ("max_box_size")
  ValueType type = ValueType::String;     ///< value type
  std::string description;                ///< one line, with units
  Presence presence = Presence::Optional; ///< required / default / optional
  toml::table defaultHolder;              ///< the default value, stored under key "v"
  bool defaultPerComponent = false;       ///< the default is one element, repeated to the length rule
  NumRange range;                         ///< numeric range (each element of numeric arrays)
  std::vector<std::string> allowed;       ///< allowed strings (each element of string arrays); empty = any
  /// The allowed strings and their descriptions read from a scheme registry when the
  /// key is validated or documented (fromRegistry), so that a scheme registered after
  /// the schema was built is allowed and documented too.
  std::function<std::vector<std::string>()> allowedFrom;
  std::function<std::string()> choicesFrom;
  Length length;                          ///< array length rule
  std::vector<ValueCheck> checks;         ///< extra per-value checks
  int minDim = 1;                         ///< the key is only allowed when run.dim >= minDim
  std::shared_ptr<TableSpec> sub;         ///< Table / TableArray: the (element) table spec

  /// A boolean key.
  static KeySpec boolean(std::string name, std::string description);
  /// An integer key.
  static KeySpec integer(std::string name, std::string description);
  /// A real key (integers are accepted and converted).
  static KeySpec real(std::string name, std::string description);
  /// A string key.
  static KeySpec string(std::string name, std::string description);
  /// An array of integers.
  static KeySpec integers(std::string name, std::string description);
  /// An array of reals (integer elements are accepted and converted).
  static KeySpec reals(std::string name, std::string description);
  /// An array of strings.
  static KeySpec strings(std::string name, std::string description);
  /// A sub-table with the given spec.
  static KeySpec table(std::string name, std::shared_ptr<TableSpec> spec, std::string description);
  /// An array of tables, each element following `spec`.
  static KeySpec tables(std::string name, std::shared_ptr<TableSpec> spec, std::string description);

  /// Marks the key required.
  KeySpec& required();
  /// Marks the key optional without default.
  KeySpec& optional();
  /// Gives a default (and marks the key Presence::Default). Table keys: `byDefault()`.
  template <class T>
  KeySpec& byDefault(T value) {
    defaultHolder.insert_or_assign("v", std::move(value));
    presence = Presence::Default;
    return *this;
  }
  /// A Table key that is created with its defaults when absent.
  KeySpec& byDefault();
  /// For arrays: the default is `value` repeated to the length rule (dim or 3 entries).
  template <class T>
  KeySpec& byDefaultEach(T value) {
    defaultHolder.insert_or_assign("v", std::move(value));
    defaultPerComponent = true;
    presence = Presence::Default;
    return *this;
  }
  /// Sets the numeric range (for arrays: of each element).
  KeySpec& in(NumRange r);
  /// Sets the allowed strings.
  KeySpec& oneOf(std::vector<std::string> values);
  /// The allowed strings are the names of `r`'s entries, and the description ends with
  /// each one's line ("name: what it is; ..."), both read from `r` when they are needed.
  template <RegistryEntry E>
  KeySpec& fromRegistry(const Registry<E>& r) {
    allowedFrom = [&r] { return r.names(); };
    choicesFrom = [&r] { return r.choices(); };
    return *this;
  }
  /// The allowed strings: the registry's names if the key has one, else `allowed`.
  std::vector<std::string> allowedValues() const { return allowedFrom ? allowedFrom() : allowed; }
  /// The description, with the registry's choices if the key has one.
  std::string descriptionText() const { return choicesFrom ? description + " — " + choicesFrom() : description; }
  /// Sets the array length rule.
  KeySpec& withLength(Length l);
  /// Adds an extra value check.
  KeySpec& check(std::string description, std::function<std::string(const toml::node&)> fn);
  /// The key only exists when run.dim >= d (e.g. boundary.z_lo: 3).
  KeySpec& onlyForDim(int d);

  /// The default as a node, or nullptr. Per-component defaults are expanded to
  /// `dim` (Length::Dim) or 3 (Length::Point) entries into `scratch`.
  const toml::node* defaultNode(int dim, toml::table& scratch) const;
  /// The default as text for the manual ("required", "—", "0.5", ...).
  std::string defaultText() const;
  /// The allowed values as text ("integer in [4, 4096]", "one of \"a\", \"b\"", ...).
  std::string allowedText(int dim = 0) const;
};

/// One alternative of a polymorphic table (e.g. shape `type = "sphere"`).
struct Variant {
  std::string value;               ///< discriminator value ("sphere")
  std::string description;         ///< one line
  std::vector<KeySpec> keys;       ///< the keys of this alternative
  std::vector<TableCheck> checks;  ///< whole-table checks of this alternative

  /// Adds a key; returns *this for chaining.
  Variant& add(KeySpec k);
  /// Adds a whole-table check.
  Variant& addCheck(TableCheck c);
};

/// The keys of a table. A polymorphic table has a discriminator key (e.g. `type`) whose
/// value selects one Variant; the table's keys are then the common keys plus those
/// of that variant. A *named* table spec (e.g. "shape") is documented once in the
/// manual and referred to by name wherever it is used.
class TableSpec {
 public:
  std::string name;                ///< non-empty: a reusable, separately documented table
  std::string description;         ///< one line
  std::vector<KeySpec> keys;       ///< common keys (the discriminator is the first, if any)
  std::string discriminator;       ///< "" for a plain table
  std::vector<Variant> variants;   ///< alternatives (polymorphic tables)
  std::vector<TableCheck> checks;  ///< whole-table checks

  /// A new, empty spec.
  static std::shared_ptr<TableSpec> make(std::string description = {}, std::string name = {});
  /// Adds a key (LogicError on a duplicate name); returns *this.
  TableSpec& add(KeySpec k);
  /// Adds a whole-table check.
  TableSpec& addCheck(TableCheck c);
  /// Makes the table polymorphic on the string key `key`.
  TableSpec& setDiscriminator(std::string key, std::string description);
  /// Adds an alternative (its value joins the discriminator's allowed set).
  Variant& addVariant(std::string value, std::string description);
  /// A common key by name, or nullptr.
  KeySpec* findKey(std::string_view key);
  /// A common key by name, or nullptr.
  const KeySpec* findKey(std::string_view key) const;
  /// A variant by value, or nullptr.
  const Variant* findVariant(std::string_view value) const;
  /// Looks a key up among the common keys and, failing that, in every variant.
  const KeySpec* findAnyKey(std::string_view key) const;
};

/// One problem found in a deck, with where it is.
struct Diagnostic {
  std::string where;    ///< source name, or "--set key=value"
  long line = 0;        ///< 1-based line, 0 when unknown
  std::string message;  ///< the text after the location
  /// "where:line: message" (or "where: message").
  std::string str() const;
};

/// The list of problems found so far.
class Diagnostics {
 public:
  /// `fallbackSource` names the deck for problems without a source location.
  explicit Diagnostics(std::string fallbackSource) : fallback_(std::move(fallbackSource)) {}
  /// Adds a problem located at `at` (its source file and line; nullptr: no location).
  void add(const toml::node* at, std::string message);
  /// Adds a problem with an explicit location.
  void add(std::string where, long line, std::string message);
  /// True when nothing was found.
  bool empty() const { return list_.empty(); }
  /// The problems, in the order found.
  const std::vector<Diagnostic>& list() const { return list_; }
  /// All problems, sorted by line (unlocated ones last), one per line.
  std::string str() const;
  /// The deck's name used when a node has no source.
  const std::string& fallbackSource() const { return fallback_; }

 private:
  std::string fallback_;
  std::vector<Diagnostic> list_;
};

/// Read access to the (default-filled) deck for consistency rules and table checks.
/// The typed accessors return nothing when the key is absent or has the wrong type
/// (that was reported already), so a rule never has to re-check types.
class RuleContext {
 public:
  /// A context over `deck` with run.dim = `dim` (0 when unknown) reporting into `diags`.
  RuleContext(const toml::table& deck, int dim, Diagnostics& diags) : deck_(deck), dim_(dim), diags_(diags) {}
  /// run.dim, or 0 when it is missing or invalid.
  int dim() const { return dim_; }
  /// The whole deck.
  const toml::table& deck() const { return deck_; }
  /// The node at a path like "region[1].shape.radius", or nullptr.
  const toml::node* node(std::string_view path) const;
  /// A real (or integer) value.
  std::optional<double> real(std::string_view path) const;
  /// An integer value.
  std::optional<long> integer(std::string_view path) const;
  /// A string value.
  std::optional<std::string> string(std::string_view path) const;
  /// A numeric array (all elements numeric).
  std::optional<std::vector<double>> reals(std::string_view path) const;
  /// Number of elements of an array at path (0 when absent or not an array).
  std::size_t count(std::string_view path) const;
  /// Reports a problem located at the node of `path` (or its nearest located parent).
  void error(std::string_view path, std::string message);

 private:
  const toml::table& deck_;
  int dim_;
  Diagnostics& diags_;
};

/// A cross-key consistency rule, listed in the manual.
struct Rule {
  std::string name;                           ///< short id, e.g. "grid-extent"
  std::string description;                    ///< what it requires
  std::function<void(RuleContext&)> check;    ///< the test
};

/// The whole deck schema: top-level sections plus consistency rules.
class Schema {
 public:
  Schema();
  /// Adds a top-level table `[name]` and returns its spec to fill. `presence`:
  /// Default = created with its defaults when absent.
  TableSpec& addSection(std::string name, std::string description, Presence presence = Presence::Default);
  /// Adds a top-level array of tables `[[name]]` (optional: zero elements allowed).
  TableSpec& addArraySection(std::string name, std::string description);
  /// Adds any top-level key (LogicError on a duplicate).
  void addKey(KeySpec k);
  /// Adds a consistency rule.
  void addRule(Rule r);
  /// Adds a value to the allowed set of the string key at `path` (e.g. "run.physics").
  void allowValue(std::string_view path, std::string value);
  /// The key spec at a dotted path (array indices allowed and ignored; polymorphic
  /// tables: any variant), or nullptr.
  const KeySpec* findKey(std::string_view path) const;
  /// Mutable version of findKey.
  KeySpec* findKey(std::string_view path);
  /// The top-level table spec.
  const TableSpec& root() const { return *root_; }
  /// The rules.
  const std::vector<Rule>& rules() const { return rules_; }
  /// Validates `deck` in place: fills defaults, pads 3-vectors, converts integers
  /// given for reals, checks everything and runs the rules. Problems go to `diags`.
  void validate(toml::table& deck, Diagnostics& diags) const;
  /// The reference manual as Markdown: one table per section, then the rules.
  std::string markdown() const;

 private:
  std::shared_ptr<TableSpec> root_;
  std::vector<Rule> rules_;
};

/// The process-wide schema, with the core cesf keys registered on first use.
Schema& globalSchema();

/// Registers keys into globalSchema() at static-initialisation time:
/// `static const SchemaRegistrar r(myRegisterFunction);` (see the file comment).
struct SchemaRegistrar {
  /// Calls fn(globalSchema()).
  explicit SchemaRegistrar(void (*fn)(Schema&));
};

/// A parsed path segment: key, and an optional array index ("region[2]").
struct PathSegment {
  std::string key;                   ///< the key
  std::optional<std::size_t> index;  ///< the array index, if any
};

/// Splits "region[2].shape.radius" into segments; nullopt when malformed.
std::optional<std::vector<PathSegment>> parsePath(std::string_view path);

/// The node at a path in `t`, or nullptr (nullptr also when the path is malformed).
const toml::node* findNode(const toml::table& t, std::string_view path);

/// A short rendering of a value for messages: 0, 2.0, "text", [1, 2], {...}.
std::string renderValue(const toml::node& n);

/// A real for messages: shortest round-trip form, integral values with ".0" (2.0, 0.1, 1e-08).
std::string formatReal(double x);

/// Edit distance (with transpositions) between two words.
std::size_t editDistance(std::string_view a, std::string_view b);

}  // namespace cesf::io
