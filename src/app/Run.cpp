#include "app/Run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>

#include <fmt/format.h>

#include "app/RunSetup.hpp"
#include "core/Error.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::app {

double ConservedTotal::drift() const {
  // Relative to nothing is undefined: a total that starts at 0 (momentum at rest) has
  // no relative drift (NaN, written as null); its final value says how far it moved.
  if (initial == 0) return std::numeric_limits<double>::quiet_NaN();
  return (final - initial) / std::abs(initial);
}

namespace {
std::string jsonString(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      r += fmt::format("\\u{:04x}", static_cast<int>(c));
      continue;
    }
    r += c;
  }
  return r + "\"";
}
std::string jsonNumber(double x) { return std::isfinite(x) ? fmt::format("{:.17g}", x) : "null"; }
}  // namespace

std::string FailureRecord::json() const {
  std::string s = "{";
  s += fmt::format("\n    \"step\": {},\n    \"t\": {},\n    \"dt\": {},", step, jsonNumber(t), jsonNumber(dt));
  s += fmt::format("\n    \"message\": {},\n    \"phase\": {},", jsonString(message),
                   phase.empty() ? std::string("null") : jsonString(phase));
  if (hasCell)
    s += fmt::format("\n    \"cell\": [{}, {}, {}],\n    \"position\": [{}, {}, {}],", cell[0], cell[1], cell[2],
                     jsonNumber(position[0]), jsonNumber(position[1]), jsonNumber(position[2]));
  else
    s += "\n    \"cell\": null,\n    \"position\": null,";
  s += fmt::format("\n    \"state\": {},\n    \"plotfile\": {}\n  }}", state.empty() ? std::string("null") : jsonString(state),
                   plotfile.empty() ? std::string("null") : jsonString(plotfile));
  return s;
}

std::string RunSummary::json() const {
  std::string s = "{\n";
  s += fmt::format("  \"status\": {},\n", jsonString(status));
  s += fmt::format("  \"failure\": {},\n", failure ? failure->json() : std::string("null"));
  s += fmt::format("  \"dim\": {},\n  \"ranks\": {},\n  \"cells\": {},\n", dim, ranks, cells);
  s += fmt::format("  \"steps\": {},\n  \"t_final\": {},\n", steps, jsonNumber(tFinal));
  s += fmt::format("  \"wall_seconds\": {},\n", jsonNumber(wallSeconds));
  s += fmt::format("  \"cell_updates\": {},\n", jsonNumber(cellUpdates));
  s += fmt::format("  \"cell_updates_per_second\": {},\n", jsonNumber(cellUpdatesPerSecond()));
  s += "  \"conservation\": {";
  for (std::size_t i = 0; i < totals.size(); ++i) {
    s += fmt::format("{}\n    {}: {{\"initial\": {}, \"final\": {}, \"relative_drift\": {}}}", i ? "," : "",
                     jsonString(totals[i].name), jsonNumber(totals[i].initial), jsonNumber(totals[i].final),
                     jsonNumber(totals[i].drift()));
  }
  s += totals.empty() ? "},\n" : "\n  },\n";
  s += "  \"metrics\": {";
  for (std::size_t i = 0; i < metrics.size(); ++i)
    s += fmt::format("{}\n    {}: {}", i ? "," : "", jsonString(metrics[i].first), jsonNumber(metrics[i].second));
  s += metrics.empty() ? "},\n" : "\n  },\n";
  s += "  \"timers\": {";
  for (std::size_t i = 0; i < timers.size(); ++i)
    s += fmt::format("{}\n    {}: {}", i ? "," : "", jsonString(timers[i].first), jsonNumber(timers[i].second));
  s += timers.empty() ? "},\n" : "\n  },\n";
  s += "  \"series\": {";
  for (std::size_t i = 0; i < series.size(); ++i) {
    s += fmt::format("{}\n    {}: [", i ? "," : "", jsonString(series[i].first));
    for (std::size_t k = 0; k < series[i].second.size(); ++k) s += (k ? ", " : "") + jsonNumber(series[i].second[k]);
    s += "]";
  }
  s += series.empty() ? "},\n" : "\n  },\n";
  s += "  \"files\": [";
  for (std::size_t i = 0; i < files.size(); ++i) s += (i ? ", " : "") + jsonString(files[i]);
  s += "]\n}\n";
  return s;
}

advection::VelocitySpec velocitySpec(const io::Deck& deck) {
  advection::VelocitySpec v;
  auto vec3 = [&](const std::string& key, std::array<Real, 3>& out) {
    if (!deck.has(key) && key.find("center") == std::string::npos) return;
    const auto x = deck.getReals(key);
    for (std::size_t d = 0; d < 3 && d < x.size(); ++d) out[d] = x[d];
  };
  v.kind = deck.getString("advection.velocity.kind");
  if (v.kind == "uniform") vec3("advection.velocity.value", v.value);
  if (v.kind == "rotation") {
    vec3("advection.velocity.center", v.center);
    vec3("advection.velocity.omega", v.omega);
  }
  if (v.kind == "analytic") {
    v.name = deck.getString("advection.velocity.name");
    v.period = deck.getReal("advection.velocity.period");
  }
  return v;
}

advection::AdvectionOptions advectionOptions(const io::Deck& deck) {
  advection::AdvectionOptions o;
  o.scheme = advection::parseScheme(deck.getString("advection.scheme"));
  o.limiter = advection::parseLimiter(deck.getString("advection.limiter"));
  return o;
}

void makeOutputFolder(const std::string& dir, const std::function<void()>& thenOnRoot) {
  // Rank 0 makes the folder (and writes what it is asked to); every rank learns whether
  // that worked, so that a bad path is an input error on every rank (exit 2) and no rank
  // waits in a collective for a rank that failed.
  std::string why;
  if (mpi::isRoot()) {
    try {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec) why = ec.message();
      else if (!std::filesystem::is_directory(dir)) why = "it exists and is not a folder";
      else if (thenOnRoot) thenOnRoot();
    } catch (const std::exception& e) {
      why = e.what();
    }
  }
  if (mpi::allSumInt(why.empty() ? 0 : 1) > 0)
    throw InputError(fmt::format("--out {}: cannot create or write the output folder{}{}", dir,
                                 mpi::isRoot() ? ": " : "", mpi::isRoot() ? why : std::string()));
}

OutputSchedule::OutputSchedule(const io::Deck& deck, const std::string& dir) : dir_(dir) {
  prefix_ = deck.getString("output.prefix");
  interval_ = deck.getInt("output.plot_interval");
  plotDt_ = deck.getReal("output.plot_dt");
  nextPlot_ = plotDt_;
  if (deck.has("output.plot_times")) times_ = deck.getReals("output.plot_times");
  hasLine_ = deck.has("output.lineout_start") && deck.has("output.lineout_end");
  if (hasLine_) {
    const auto a = deck.getReals("output.lineout_start"), b = deck.getReals("output.lineout_end");
    for (std::size_t d = 0; d < 3 && d < a.size(); ++d) start_[d] = a[d];
    for (std::size_t d = 0; d < 3 && d < b.size(); ++d) end_[d] = b[d];
    npts_ = static_cast<int>(deck.getInt("output.lineout_points"));
  }
  makeOutputFolder(dir_);
}

std::optional<double> OutputSchedule::nextPlotTime(double t) const {
  for (double tp : times_)
    if (tp > t * (1 + 1e-12)) return tp;
  return std::nullopt;
}

bool OutputSchedule::plotDue(long step, double t) {
  if (interval_ > 0 && step % interval_ == 0) return true;
  for (double tp : times_)
    if (t > 0 && std::abs(t - tp) <= 1e-12 * tp) return true;
  if (plotDt_ > 0 && t >= nextPlot_ * (1 - 1e-12)) {
    while (nextPlot_ <= t * (1 + 1e-12)) nextPlot_ += plotDt_;
    return true;
  }
  return false;
}

RunSummary runDeck(const io::Deck& deck, const RunOptions& opts) {
  const std::string physics = deck.getString("run.physics");
  if (physics == "riemann")
    throw InputError("run.physics = \"riemann\" poses the problem for cesf-exact (its exact solution); to run it, "
                     "set run.physics = \"coupled\" (the two sides as phases of one grid)");
  if (physics == "coupled") {
    switch (deck.dim()) {
      case 1: return runCoupled<1>(deck, opts);
      case 2: return runCoupled<2>(deck, opts);
      case 3: return runCoupled<3>(deck, opts);
    }
  }
  if (physics == "fluid") {
    switch (deck.dim()) {
      case 1: return runFluid<1>(deck, opts);
      case 2: return runFluid<2>(deck, opts);
      case 3: return runFluid<3>(deck, opts);
    }
  }
  if (physics == "solid") {
    switch (deck.dim()) {
      case 1: return runSolid<1>(deck, opts);
      case 2: return runSolid<2>(deck, opts);
      case 3: return runSolid<3>(deck, opts);
    }
  }
  if (physics == "vof") {
    switch (deck.dim()) {
      case 1: return runVof<1>(deck, opts);
      case 2: return runVof<2>(deck, opts);
      case 3: return runVof<3>(deck, opts);
    }
  }
  if (physics != "advection") throw InputError("run.physics = \"" + physics + "\" is not available in this build");
  switch (deck.dim()) {
    case 1: return runAdvection<1>(deck, opts);
    case 2: return runAdvection<2>(deck, opts);
    case 3: return runAdvection<3>(deck, opts);
  }
  throw LogicError("run.dim outside 1..3 passed validation");
}

}  // namespace cesf::app
