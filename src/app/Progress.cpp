#include "app/Progress.hpp"

#include "io/RunLog.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cesf::app {

ProgressBar::ProgressBar(bool active)
    : active_(active && io::stdoutIsTerminal()), start_(std::chrono::steady_clock::now()), last_(start_) {}

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s >= 3600) return fmt::format("{}h{:02d}m", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  if (s >= 60) return fmt::format("{}m{:02d}s", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  return fmt::format("{:.1f}s", s);
}

void ProgressBar::update(double fraction, double t, long step) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  // Redraw at most ten times a second: a terminal is slow next to a small step.
  if (drawn_ && std::chrono::duration<double>(now - last_).count() < 0.1 && fraction < 1.0) return;
  last_ = now;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : NAN;
  const int width = 30, filled = static_cast<int>(fraction * width);
  std::fprintf(stdout, "\r[%s%s] %3d%%  step %ld  t = %.5g  ETA %s   ", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), static_cast<int>(100 * fraction), step, t,
               formatDuration(eta).c_str());
  std::fflush(stdout);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!active_ || !drawn_) return;
  std::fprintf(stdout, "\r%80s\r", "");
  std::fflush(stdout);
  drawn_ = false;
}

}  // namespace cesf::app
