// Unit tests of the deck layer: schema validation, error messages, defaults,
// overrides, typed getters, the resolved round trip and the reference manual.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "io/Deck.hpp"
#include "io/DeckSchema.hpp"
#include "io/Schema.hpp"

using cesf::InputError;
using cesf::LogicError;
using cesf::io::Deck;
namespace fs = std::filesystem;

namespace {

const fs::path kDecks = fs::path(CESF_SOURCE_DIR) / "tests" / "decks";

/// The message of the InputError that `f` throws ("" if none).
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

bool contains(const std::string& s, const std::string& sub) { return s.find(sub) != std::string::npos; }

const char* kMinimal2d = R"(
[run]
dim = 2
t_end = 1

[grid]
cells = [16, 16]

[advection.velocity]
kind = "uniform"
value = [1, 0]

[[scalar]]
name = "a"

[[scalar]]
name = "b"
background = 2

[[region]]
scalar = "a"
value = 1
[region.shape]
type = "sphere"
center = [0.5, 0.5]
radius = 0.25
)";

}  // namespace

TEST_CASE("Deck: every bad deck fails with its key and line", "[deck]") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kDecks / "bad"))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 15);
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string first, second;
    std::getline(in, first);
    std::getline(in, second);
    const std::string tag = "# expect: ";
    REQUIRE(first.rfind(tag, 0) == 0);
    const std::string expect = first.substr(tag.size());
    std::string line;
    if (second.rfind("# expect-line: ", 0) == 0) line = second.substr(15);
    INFO("deck " << f.filename().string());
    const std::string msg = inputErrorOf([&] { Deck::fromFile(f.string()); });
    INFO("message:\n" << msg);
    REQUIRE_FALSE(msg.empty());
    CHECK(contains(msg, expect));
    if (!line.empty()) CHECK(contains(msg, ":" + line + ":"));
    // One problem per deck: one message (a syntax error stops the parse anyway).
    CHECK(std::count(msg.begin(), msg.end(), '\n') == 0);
  }
}

TEST_CASE("Deck: the good decks parse and resolve their defaults", "[deck]") {
  for (const char* name : {"advect_1d.toml", "rotation_2d.toml", "cylinder_3d.toml"}) {
    INFO(name);
    const std::string path = (kDecks / "good" / name).string();
    std::string err = inputErrorOf([&] { Deck::fromFile(path); });
    INFO(err);
    REQUIRE(err.empty());
  }
  Deck d1 = Deck::fromFile((kDecks / "good" / "advect_1d.toml").string());
  CHECK(d1.dim() == 1);
  CHECK(d1.getReal("run.cfl") == 0.8);
  CHECK(d1.getInt("run.max_steps") == 1000000);
  CHECK(d1.getReals("advection.velocity.value") == std::vector<double>{1.0, 0.0, 0.0});  // padded
  CHECK(d1.getReals("scalar[0].profile.center") == std::vector<double>{0.25, 0.0, 0.0});
  CHECK(d1.getReal("scalar[0].profile.amplitude") == 1.0);  // default inside an optional table
  CHECK(d1.getReal("region[0].value") == 1.0);               // integer given, real resolved
  CHECK(d1.resolved()["region"][0]["value"].is_floating_point());
  CHECK(d1.count("scalar") == 2);
  CHECK(d1.getString("scalar[1].name") == "square");

  Deck d2 = Deck::fromFile((kDecks / "good" / "rotation_2d.toml").string());
  CHECK(d2.dim() == 2);
  CHECK(d2.getString("advection.scheme") == "ctu");
  CHECK(d2.getString("advection.limiter") == "van-leer");
  CHECK(d2.getString("boundary.y_hi") == "outflow");
  CHECK_FALSE(d2.resolved()["boundary"]["z_lo"]);  // no z faces in 2D
  CHECK(d2.getInt("output.plot_interval") == 0);
  CHECK(d2.getInt("output.lineout_points") == 200);
  CHECK(d2.getString("output.prefix") == "disk");
  CHECK(d2.getString("run.physics") == "advection");
  CHECK(d2.count("region[0].shape.of") == 2);
  CHECK(d2.getString("region[0].shape.of[1].type") == "box");
  CHECK(d2.getReals("region[0].shape.of[0].center") == std::vector<double>{0.0, 0.5, 0.0});
  CHECK(d2.getReals("scalar[1].profile.wavevector") == std::vector<double>{1.0, 2.0, 0.0});
  CHECK(d2.getInts("grid.cells") == std::vector<long>{128, 128});
  CHECK(d2.has("grid.max_box_size"));
  CHECK_FALSE(d2.has("run.cfl"));
  CHECK(d2.has("region[0].shape.of[1].lo"));
  CHECK_FALSE(d2.has("output.lineout_start"));

  Deck d3 = Deck::fromFile((kDecks / "good" / "cylinder_3d.toml").string());
  CHECK(d3.dim() == 3);
  CHECK(d3.getReals("grid.lo") == std::vector<double>{0.0, 0.0, 0.0});
  CHECK(d3.getReals("grid.hi") == std::vector<double>{1.0, 1.0, 1.0});
  CHECK(d3.getString("boundary.z_lo") == "reflecting");
  CHECK(d3.getString("run.title").empty());
  CHECK(d3.count("region[0].shape.of[1].of") == 2);
  CHECK(d3.getReal("region[0].shape.of[1].of[1].offset") == 0.5);
}

TEST_CASE("Deck: resolvedToml re-parses to the same deck", "[deck]") {
  for (const char* name : {"advect_1d.toml", "rotation_2d.toml", "cylinder_3d.toml"}) {
    INFO(name);
    Deck d = Deck::fromFile((kDecks / "good" / name).string());
    const std::string text = d.resolvedToml();
    Deck again = Deck::fromString(text, "resolved.toml");
    CHECK(again.resolved() == d.resolved());
    CHECK(again.resolvedToml() == text);
    // Everything is explicit now.
    CHECK(again.has("run.cfl"));
    CHECK(again.has("advection.scheme"));
  }
}

TEST_CASE("Deck: typed getters reject keys outside the schema as bugs", "[deck]") {
  Deck d = Deck::fromString(kMinimal2d, "min.toml");
  CHECK(d.sourceName() == "min.toml");
  CHECK(d.getReal("run.t_end") == 1.0);
  CHECK(d.getReals("grid.lo") == std::vector<double>{0.0, 0.0});
  CHECK(d.getReal("scalar[1].background") == 2.0);
  CHECK_THROWS_AS(d.getReal("run.no_such_key"), LogicError);
  CHECK_THROWS_AS(d.getReal("grid.max_box_size.x"), LogicError);
  CHECK_THROWS_AS(d.getString("region.scalar"), LogicError);  // needs an index
  CHECK_THROWS_AS(d.getInt("run.cfl"), LogicError);           // a real
  CHECK_THROWS_AS(d.getReals("output.lineout_start"), LogicError);  // optional, not set
  CHECK_THROWS_AS(d.getString("region[3].scalar"), LogicError);     // no such element, no default
  CHECK_THROWS_AS(d.has("nope"), LogicError);
  CHECK_THROWS_AS(d.count("run"), LogicError);
  CHECK(d.count("region") == 1);
  CHECK(d.count("region[0].shape.of") == 0);
  CHECK(d.table("region[0].shape")["type"].value_or(std::string{}) == "sphere");
}

TEST_CASE("Deck: all problems are reported, each with its line", "[deck]") {
  const char* text = R"([run]
dim = 2
t_end = -1
cfl = "fast"

[grid]
cells = [16, 16, 16]
max_box_size = 2
colour = "red"

[advection.velocity]
kind = "uniform"
value = [1, 0]

[[scalar]]
name = "a"
)";
  const std::string msg = inputErrorOf([&] { Deck::fromString(text, "deck.toml"); });
  INFO(msg);
  CHECK(contains(msg, "deck.toml:3: run.t_end = -1 is out of range: allowed real > 0"));
  CHECK(contains(msg, "deck.toml:4: run.cfl = \"fast\" has the wrong type: expected a real number, got a string"));
  CHECK(contains(msg, "deck.toml:7: grid.cells = [16, 16, 16] has the wrong length"));
  CHECK(contains(msg, "deck.toml:8: grid.max_box_size = 2 is out of range: allowed integer in [4, 4096]"));
  CHECK(contains(msg, "deck.toml:9: unknown key grid.colour"));
  CHECK(std::count(msg.begin(), msg.end(), '\n') == 4);  // five lines, sorted by line
  CHECK(msg.find("deck.toml:3:") < msg.find("deck.toml:9:"));
}

TEST_CASE("Deck: syntax errors name line and column", "[deck]") {
  const std::string msg = inputErrorOf([] { Deck::fromString("[run]\ndim = = 2\n", "s.toml"); });
  CHECK(contains(msg, "s.toml:2:"));
  CHECK(contains(msg, "TOML syntax error"));
}

TEST_CASE("Deck: a missing file is an input error", "[deck]") {
  CHECK_THROWS_AS(Deck::fromFile((kDecks / "no-such-deck.toml").string()), InputError);
}

TEST_CASE("Deck: command-line overrides", "[deck]") {
  Deck d = Deck::fromString(kMinimal2d, "min.toml",
                            {"grid.cells=[64,32]", "run.cfl=0.4", "advection.scheme=upwind",
                             "advection.limiter=\"none\"", "region[0].value=2", "region[0].shape.radius = 0.1",
                             "run.title=a run", "boundary.x_lo=periodic", "boundary.x_hi=periodic"});
  CHECK(d.getInts("grid.cells") == std::vector<long>{64, 32});
  CHECK(d.getReal("run.cfl") == 0.4);
  CHECK(d.has("run.cfl"));
  CHECK(d.getString("advection.scheme") == "upwind");
  CHECK(d.getString("advection.limiter") == "none");
  CHECK(d.getReal("region[0].value") == 2.0);
  CHECK(d.getReal("region[0].shape.radius") == 0.1);
  CHECK(d.getString("run.title") == "a run");
  CHECK(d.getString("boundary.x_hi") == "periodic");

  // Errors in an override name the override, not a file line.
  std::string msg = inputErrorOf([] { Deck::fromString(kMinimal2d, "min.toml", {"run.cfl=2"}); });
  CHECK(contains(msg, "--set run.cfl=2: run.cfl = 2 is out of range: allowed real in (0.0, 1.0]"));
  msg = inputErrorOf([] { Deck::fromString(kMinimal2d, "min.toml", {"grid.cels=[8,8]"}); });
  CHECK(contains(msg, "--set grid.cels=[8,8]: unknown key grid.cels (did you mean grid.cells?)"));
  msg = inputErrorOf([] { Deck::fromString(kMinimal2d, "min.toml", {"region[4].value=1"}); });
  CHECK(contains(msg, "--set region[4].value=1: region[4] does not exist: region has 1 element"));
  msg = inputErrorOf([] { Deck::fromString(kMinimal2d, "min.toml", {"run.cfl"}); });
  CHECK(contains(msg, "--set run.cfl: expected key=value"));
  msg = inputErrorOf([] { Deck::fromString(kMinimal2d, "min.toml", {"grid.cells=[8,"}); });
  CHECK(contains(msg, "--set grid.cells=[8,: cannot parse the value as TOML"));
  msg = inputErrorOf([] { Deck::fromString(kMinimal2d, "min.toml", {"grid.max_box_size=8.5"}); });
  CHECK(contains(msg, "--set grid.max_box_size=8.5: grid.max_box_size = 8.5 has the wrong type"));
  // A periodic override on one side only: the rule names the override.
  msg = inputErrorOf([] { Deck::fromString(kMinimal2d, "min.toml", {"boundary.y_lo=periodic"}); });
  CHECK(contains(msg, "--set boundary.y_lo=periodic: boundary.y_lo = \"periodic\" but boundary.y_hi = \"outflow\""));
}

TEST_CASE("Deck: integers are accepted for reals, reals are not accepted for integers", "[deck]") {
  Deck d = Deck::fromString(kMinimal2d, "min.toml", {"run.t_end=3"});
  CHECK(d.resolved()["run"]["t_end"].is_floating_point());
  CHECK(d.getReal("run.t_end") == 3.0);
  CHECK(d.resolved()["grid"]["hi"][0].is_floating_point());
  CHECK_THROWS_AS(Deck::fromString(kMinimal2d, "min.toml", {"run.max_steps=10.0"}), InputError);
}

TEST_CASE("Deck: the reference manual lists sections, keys and rules", "[deck]") {
  const std::string md = cesf::io::schemaMarkdown();
  CHECK(contains(md, "## `[run]`"));
  CHECK(contains(md, "## `[[region]]`"));
  CHECK(contains(md, "| `grid.max_box_size` | integer | 32 | in [4, 4096] |"));
  CHECK(contains(md, "| `run.cfl` | real | 0.5 | in (0.0, 1.0] |"));
  CHECK(contains(md, "`advection.velocity.kind = \"rotation\"`"));
  CHECK(contains(md, "## Table kind `shape`"));
  CHECK(contains(md, "`type = \"cylinder\"`"));
  CHECK(contains(md, "## Consistency rules"));
  CHECK(contains(md, "| `periodic-pairs` |"));
  CHECK(contains(md, "only when run.dim >= 3"));
}

TEST_CASE("Schema: a module can add its own section and rules", "[deck]") {
  using namespace cesf::io;
  Schema s;
  TableSpec& t = s.addSection("eos", "equation of state");
  t.setDiscriminator("model", "which model");
  t.addVariant("ideal", "ideal gas").add(KeySpec::real("gamma", "ratio of specific heats [-]").byDefault(1.4).in(
      NumRange::greaterThan(1.0)));
  t.addVariant("stiffened", "stiffened gas")
      .add(KeySpec::real("gamma", "[-]").required().in(NumRange::greaterThan(1.0)))
      .add(KeySpec::real("p_inf", "[pressure]").required().in(NumRange::atLeast(0)));
  s.addArraySection("material", "materials").add(KeySpec::string("name", "name").required());
  s.addRule({"one-material", "at least one material", [](RuleContext& c) {
               if (c.count("material") == 0) c.error("eos", "at least one [[material]] is needed");
             }});
  CHECK_THROWS_AS(s.addSection("eos", "again"), LogicError);

  auto check = [&](const char* text) {
    toml::table tbl = toml::parse(std::string_view(text), std::string_view("x.toml"));
    Diagnostics diags("x.toml");
    s.validate(tbl, diags);
    return std::make_pair(tbl, diags.str());
  };
  auto [ok, none] = check("[eos]\nmodel = \"ideal\"\n[[material]]\nname = \"air\"\n");
  CHECK(none.empty());
  CHECK(ok["eos"]["gamma"].value_or(0.0) == 1.4);
  auto [bad, msg] = check("[eos]\nmodel = \"stiffened\"\ngamma = 4\n");
  CHECK(contains(msg, "x.toml:1: missing required key eos.p_inf"));
  CHECK(contains(msg, "x.toml:1: at least one [[material]] is needed"));
  auto [bad2, msg2] = check("[eos]\nmodel = \"idael\"\n[[material]]\nname = \"air\"\n");
  CHECK(contains(msg2, "x.toml:2: eos.model = \"idael\" is not allowed: allowed one of \"ideal\", \"stiffened\" "
                       "(did you mean \"ideal\"?)"));
  CHECK(s.findKey("eos.p_inf") != nullptr);
  CHECK(s.findKey("material[0].name") != nullptr);
  CHECK(s.findKey("eos.nothing") == nullptr);
  CHECK(contains(s.markdown(), "`eos.model = \"stiffened\"`"));
}

TEST_CASE("Schema helpers: paths, edit distance, values", "[deck]") {
  using namespace cesf::io;
  auto p = parsePath("region[12].shape.of[0].radius");
  REQUIRE(p);
  REQUIRE(p->size() == 4);
  CHECK((*p)[0].key == "region");
  CHECK((*p)[0].index == 12u);
  CHECK_FALSE((*p)[2].key.empty());
  CHECK((*p)[3].key == "radius");
  CHECK_FALSE((*p)[3].index);
  CHECK_FALSE(parsePath("a..b"));
  CHECK_FALSE(parsePath("a[x]"));
  CHECK_FALSE(parsePath("a."));
  CHECK_FALSE(parsePath(""));
  CHECK(editDistance("max_boxsize", "max_box_size") == 1);
  CHECK(editDistance("sheme", "scheme") == 1);
  CHECK(editDistance("ab", "ba") == 1);
  CHECK(editDistance("kitten", "sitting") == 3);
  toml::table t = toml::parse("a = 2.0\nb = [1, 2.5]\nc = 'x'\n");
  CHECK(renderValue(*t.get("a")) == "2.0");
  CHECK(renderValue(*t.get("b")) == "[1, 2.5]");
  CHECK(renderValue(*t.get("c")) == "\"x\"");
  CHECK(NumRange::openClosed(0, 1).describe(false) == "in (0.0, 1.0]");
  CHECK(NumRange::atLeast(1).describe(true) == ">= 1");
  CHECK_FALSE(NumRange::greaterThan(0).contains(0.0));
  CHECK(NumRange::closed(4, 4096).contains(4096));
}
