#pragma once
/// \file RunLog.hpp
/// \brief The run log: a header, one line per step, a footer; in the run folder's
/// run.log and, when stdout is not a terminal, on stdout too. Rank 0 writes.

#include <cstdio>
#include <string>

namespace cesf::io {

/// True when stdout is a terminal a person watches: a tty, and not the forwarding of an
/// MPI launcher (mpi::launchedByLauncher). The progress bar is drawn then; otherwise the
/// log lines are echoed.
bool stdoutIsTerminal();

/// One line per step: step, t, dt, CFL number, cells, wall time of the step.
class RunLog {
 public:
  /// Opens `path` for writing (rank 0 only); `echo`: also print lines on stdout
  /// when stdout is not a terminal (on a terminal the progress bar shows instead).
  RunLog(const std::string& path, bool echo);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  void header(const std::string& text);
  void step(long step, double t, double dt, double cfl, long long cells, double wallSeconds);
  void footer(const std::string& text);
  /// A free-form line (warnings, diagnoses).
  void line(const std::string& text);

 private:
  std::FILE* file_ = nullptr;
  bool echo_ = false;
};

}  // namespace cesf::io
