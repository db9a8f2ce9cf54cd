#include "app/Commands.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app/ExitStatus.hpp"
#include "app/ModuleSchemas.hpp"
#include "app/Run.hpp"
#include "app/RunSetup.hpp"
#include "core/Error.hpp"
#include "core/Version.hpp"
#include "io/AtomicFile.hpp"
#include "io/Deck.hpp"
#include "materials/MaterialsSchema.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::app {

namespace {


/// Prints on rank 0 only (every rank computes the same message).
void rootPrint(std::FILE* f, const std::string& s) {
  if (mpi::isRoot()) {
    std::fputs(s.c_str(), f);
    std::fflush(f);
  }
}

std::string defaultOutDir(const std::string& deckPath) {
  return (std::filesystem::path("out") / std::filesystem::path(deckPath).stem()).string();
}

int cmdCheck(const std::string& deckPath, const std::vector<std::string>& sets) {
  const io::Deck deck = io::Deck::fromFile(deckPath, sets);
  // The models validate their own parameters too (e.g. q != 0), before any work starts.
  const auto materials = materials::buildMaterials(deck.resolved());
  const auto cells = deck.getInts("grid.cells");
  long long n = 1;
  for (long c : cells) n *= c;
  rootPrint(stdout, fmt::format("{}: valid deck (dim {}, {} cells, physics {}, {} materials)\n", deckPath,
                                deck.dim(), n, deck.getString("run.physics"), materials.size()));
  return kExitOk;
}

int cmdRun(const std::string& deckPath, const std::vector<std::string>& sets, std::string outDir, bool quiet) {
  // Step 1. Validate everything before any work starts.
  const io::Deck deck = io::Deck::fromFile(deckPath, sets);
  (void)materials::buildMaterials(deck.resolved());
  if (outDir.empty()) outDir = defaultOutDir(deckPath);
  // Step 2. The run folder gets the deck as resolved (every default filled in).
  makeOutputFolder(outDir, [&] {
    io::writeFileAtomic((std::filesystem::path(outDir) / "deck.resolved.toml").string(), deck.resolvedToml());
  });
  RunOptions opts;
  opts.outDir = outDir;
  opts.progress = !quiet;
  opts.echoLog = !quiet;
  // Step 3. Run; a failed run keeps what it wrote and says why.
  const RunSummary s = runDeck(deck, opts);
  rootPrint(stdout, fmt::format("cesf: {} steps to t = {:.6g}{} in {:.3g} s ({:.3g} cell-updates/s); output in {}\n",
                                s.steps, s.tFinal, s.status == "stopped" ? " (stopped by run.max_steps before run.t_end)" : "",
                                s.wallSeconds, s.cellUpdatesPerSecond(), outDir));
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  mpi::Environment env(&argc, &argv);
  registerModuleSchemas();
  CLI::App cli{"cesf: conservative Eulerian solid-fluid shock physics (Miller & Colella 2002)"};
  cli.set_version_flag("--version", fmt::format("cesf {} ({})", kVersion, kGitDescribe));
  cli.require_subcommand(1);

  std::string deckPath, outDir;
  std::vector<std::string> sets;
  bool quiet = false;

  CLI::App* run = cli.add_subcommand("run", "Run a deck: writes plotfiles, line-outs, run.log and summary.json");
  run->add_option("deck", deckPath, "The deck (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--set", sets, "Override a deck key: --set key=value (repeatable), e.g. --set grid.cells=[128,128]");
  run->add_option("--out", outDir, "Output folder of the run (default: out/<deck name>)");
  run->add_flag("-q,--quiet", quiet, "No progress bar and no log lines on stdout");

  CLI::App* check = cli.add_subcommand("check", "Validate a deck and exit (status 2 if it is invalid)");
  check->add_option("deck", deckPath, "The deck (TOML)")->required()->check(CLI::ExistingFile);
  check->add_option("--set", sets, "Override a deck key: --set key=value (repeatable)");

  CLI::App* ref = cli.add_subcommand("deck-reference", "Print every deck key as Markdown (docs/deck-reference.md)");

  // A first word that is no option and no subcommand: say which it is and which there
  // are (the parser alone reports "A subcommand is required").
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    std::vector<std::string> names;
    for (const CLI::App* sub : cli.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      rootPrint(stderr, fmt::format("cesf: unknown subcommand \"{}\": allowed {}\n", word, fmt::join(names, ", ")));
      return kExitBadInput;
    }
  }

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; a bad command line is bad input.
    const int code = cli.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  return guardedMain("cesf", [&] {
    if (*ref) {
      rootPrint(stdout, io::schemaMarkdown());
      return kExitOk;
    }
    if (*check) return cmdCheck(deckPath, sets);
    return cmdRun(deckPath, sets, outDir, quiet);
  });
}

}  // namespace cesf::app
