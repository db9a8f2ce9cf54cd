#pragma once
/// \file Progress.hpp
/// \brief A one-line progress bar with ETA, drawn only when stdout is a terminal.

#include <chrono>
#include <cstdio>
#include <string>

namespace cesf::app {

/// Draws `[#####.....]  42%  t = ...  ETA 1m05s` on stdout with carriage returns.
/// Inactive (draws nothing) when stdout is not a terminal (io::stdoutIsTerminal: never
/// under an MPI launcher, whose forwarding hides where the output goes) or on ranks other
/// than 0; the run log's lines are echoed instead.
class ProgressBar {
 public:
  explicit ProgressBar(bool active);
  /// `fraction` of the run done (by simulated time), current time and step.
  void update(double fraction, double t, long step);
  /// Clears the line (call before other output and at the end).
  void finish();
  bool active() const { return active_; }

 private:
  bool active_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

/// Formats seconds as "1h02m", "3m05s" or "12.3s".
std::string formatDuration(double seconds);

}  // namespace cesf::app
