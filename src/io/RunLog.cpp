#include "io/RunLog.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include "core/Error.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::io {

RunLog::RunLog(const std::string& path, bool echo) {
  if (!mpi::isRoot()) return;
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw RunError("cannot open the run log " + path + " for writing");
  echo_ = echo && !stdoutIsTerminal();
}

bool stdoutIsTerminal() { return isatty(fileno(stdout)) && !mpi::launchedByLauncher(); }

RunLog::~RunLog() {
  if (file_) std::fclose(file_);
}

void RunLog::line(const std::string& text) {
  if (!file_) return;
  std::fprintf(file_, "%s\n", text.c_str());
  std::fflush(file_);
  if (echo_) {
    std::fprintf(stdout, "%s\n", text.c_str());
    std::fflush(stdout);
  }
}

void RunLog::header(const std::string& text) {
  line("# " + text);
  line(fmt::format("# {:>8} {:>14} {:>12} {:>7} {:>12} {:>12}", "step", "t", "dt", "cfl", "cells", "wall/step"));
}

void RunLog::step(long step, double t, double dt, double cfl, long long cells, double wall) {
  line(fmt::format("  {:>8} {:>14.7e} {:>12.5e} {:>7.4f} {:>12} {:>10.3f}ms", step, t, dt, cfl, cells, 1e3 * wall));
}

void RunLog::footer(const std::string& text) { line("# " + text); }

}  // namespace cesf::io
