/// \file main.cpp
/// \brief `cesf-exact`: the exact solution of a deck's [riemann] problem at time t, as
/// CSV point values and exact cell averages, with its wave structure (text and JSON).

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "Problem.hpp"
#include "Sampling.hpp"
#include "app/ExitStatus.hpp"
#include "app/ModuleSchemas.hpp"
#include "core/Error.hpp"
#include "core/Version.hpp"
#include "io/AtomicFile.hpp"
#include "io/Deck.hpp"
#include "parallel/Mpi.hpp"

namespace {

using cesf::Real;
using namespace cesf::reference;

using cesf::app::kExitBadInput;
using cesf::app::kExitOk;

std::string num(Real x) {
  if (std::isnan(x)) return "nan";
  return fmt::format("{:.15g}", x);
}

std::string csvHeader(const cesf::io::Deck& deck, const RiemannSolution& sol, Real t, const std::string& what) {
  std::string h;
  h += fmt::format("# cesf-exact {} ({}): {} of the exact Riemann solution\n", cesf::kVersion,
                   cesf::kGitDescribe, what);
  h += fmt::format("# deck: {}  t = {}  x0 = {}\n", deck.sourceName(), num(t), num(sol.x0()));
  h += fmt::format("# interface: u* = {} km/s, sigma* = {} GPa\n", num(sol.interfaceVelocity()),
                   num(sol.interfaceStress()));
  h += "# units: mm, us, g/cc, km/s, kJ/g, GPa, K; material 0 = left, 1 = right, -1 = vacuum\n";
  return h;
}

std::string pointsCsv(const cesf::io::Deck& deck, const RiemannSolution& sol, Real t, Real lo, Real hi, int n) {
  std::string out = csvHeader(deck, sol, t, "point values");
  out += "x";
  for (const auto& c : primitiveColumns()) out.append(",").append(c);
  out += "\n";
  for (int i = 0; i < n; ++i) {
    const Real x = n == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * i / (n - 1);
    out += num(x);
    for (Real v : primitiveValues(sol.at(x, t))) out.append(",").append(num(v));
    out += "\n";
  }
  return out;
}

std::string cellsCsv(const cesf::io::Deck& deck, const RiemannSolution& sol, Real t, Real lo, Real hi, int n) {
  std::string out = csvHeader(deck, sol, t, "exact cell averages");
  out += "x_lo,x_hi,x";
  for (const auto& c : primitiveColumns()) out.append(",").append(c);
  out += ",alpha_left,alpha_right";
  for (const auto& c : conservedNames()) out.append(",avg_").append(c);
  out += "\n";
  for (const CellAverage& a : cellAverages(sol, lo, hi, n, t)) {
    out.append(num(a.xLo)).append(",").append(num(a.xHi)).append(",").append(num(0.5 * (a.xLo + a.xHi)));
    for (Real v : a.primitiveValues()) out.append(",").append(num(v));
    out.append(",").append(num(a.fraction[0]) + "," + num(a.fraction[1]));
    for (Real u : a.U) out.append(",").append(num(u));
    out += "\n";
  }
  return out;
}

std::string stateJson(const PointState& s) {
  const auto names = primitiveColumns();
  const auto vals = primitiveValues(s);
  std::string o = "{";
  for (size_t k = 0; k < names.size(); ++k)
    o += fmt::format("{}\"{}\": {}", k ? ", " : "", names[k], std::isnan(vals[k]) ? "null" : num(vals[k]));
  return o + "}";
}

std::string wavesJson(const RiemannSolution& sol, Real t) {
  std::string o = "{\n";
  o += fmt::format("  \"t\": {},\n  \"x0\": {},\n", num(t), num(sol.x0()));
  o += fmt::format("  \"interface_velocity\": {},\n  \"interface_stress\": {},\n",
                   std::isnan(sol.interfaceVelocity()) ? "null" : num(sol.interfaceVelocity()),
                   num(sol.interfaceStress()));
  o += "  \"waves\": [\n";
  const auto& w = sol.waves();
  for (size_t k = 0; k < w.size(); ++k) {
    o += fmt::format("    {{\"kind\": \"{}\", \"family\": {}, \"head\": {}, \"tail\": {},\n", toString(w[k].kind),
                     w[k].family, num(w[k].head), num(w[k].tail));
    o += fmt::format("     \"ahead\": {},\n     \"behind\": {}}}{}\n", stateJson(w[k].ahead),
                     stateJson(w[k].behind), k + 1 < w.size() ? "," : "");
  }
  return o + "  ]\n}\n";
}

int run(const std::string& deckPath, const std::vector<std::string>& sets, std::string outDir, double tArg,
        int points, int cells, bool printWaves) {
  // Step 1. Validate the deck and pose the problem (every error before any work).
  const cesf::io::Deck deck = cesf::io::Deck::fromFile(deckPath, sets);
  const ExactProblem problem = problemFromDeck(deck);
  const Real t = tArg > 0 ? tArg : deck.getReal("run.t_end");
  const Real lo = deck.getReals("grid.lo")[0], hi = deck.getReals("grid.hi")[0];
  if (cells <= 0) cells = static_cast<int>(deck.getInts("grid.cells")[0]);
  if (points <= 0) points = 10 * cells + 1;
  if (outDir.empty())
    outDir = (std::filesystem::path("out") / (std::filesystem::path(deckPath).stem().string() + "-exact")).string();
  // Step 2. Solve the interface problem and assemble the waves.
  const RiemannSolution sol = problem.solve();
  // Step 3. Sample and write, every file under a temporary name then renamed.
  std::filesystem::create_directories(outDir);
  const std::filesystem::path dir(outDir);
  cesf::io::writeFileAtomic((dir / "exact-points.csv").string(), pointsCsv(deck, sol, t, lo, hi, points));
  cesf::io::writeFileAtomic((dir / "exact-cells.csv").string(), cellsCsv(deck, sol, t, lo, hi, cells));
  cesf::io::writeFileAtomic((dir / "waves.txt").string(), sol.describeWaves());
  cesf::io::writeFileAtomic((dir / "waves.json").string(), wavesJson(sol, t));
  if (printWaves) std::fputs(sol.describeWaves().c_str(), stdout);
  std::printf("cesf-exact: t = %.6g, %d points, %d cells; output in %s\n", t, points, cells, outDir.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  cesf::mpi::Environment env(&argc, &argv);  // the deck and file layers may call MPI (one rank)
  cesf::app::registerModuleSchemas();
  CLI::App cli{"cesf-exact: exact solution of a deck's [riemann] problem (ideal and reacting gas, "
               "elastic-plastic solid in uniaxial strain, vacuum)"};
  cli.set_version_flag("--version", fmt::format("cesf-exact {} ({})", cesf::kVersion, cesf::kGitDescribe));
  std::string deckPath, outDir;
  std::vector<std::string> sets;
  double t = 0;
  int points = 0, cells = 0;
  bool printWaves = false;
  cli.add_option("deck", deckPath, "The deck (TOML) with [[material]] and [riemann]")->required()->check(CLI::ExistingFile);
  cli.add_option("--set", sets, "Override a deck key: --set key=value (repeatable), e.g. --set riemann.left.v=[1,0,0]");
  cli.add_option("-t,--time", t, "Time of the solution [us] (default: run.t_end)")->check(CLI::PositiveNumber);
  cli.add_option("--points", points, "Number of equally spaced points on [grid.lo, grid.hi] (default: 10 cells + 1)")
      ->check(CLI::Range(1, 100000000));
  cli.add_option("--cells", cells, "Number of cells for the exact averages (default: grid.cells)")
      ->check(CLI::Range(1, 100000000));
  cli.add_option("--out", outDir, "Output folder (default: out/<deck name>-exact)");
  cli.add_flag("--waves", printWaves, "Print the wave structure to stdout");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  return cesf::app::guardedMain("cesf-exact", [&] { return run(deckPath, sets, outDir, t, points, cells, printWaves); });
}
