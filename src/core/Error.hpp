#pragma once
/// \file Error.hpp
/// \brief Exceptions with a message meant for a person, and the checked-assert macros
/// (CESF_REQUIRE in every build, CESF_ASSERT in the debug build only).

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace cesf {

/// A user-facing error in the input (deck, command line). The command line turns it
/// into exit status 2 before any work starts.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a run went wrong, as far as the code that found it knows: the phase, the cell
/// (global index) and its state in words. The time loop adds the step, the time and the
/// position, and writes it all to summary.json and run.log (the failure record).
struct FailureSite {
  std::string phase;               ///< "fluid", "solid", … ("" when not known where it was thrown)
  bool hasCell = false;            ///< whether `cell` names a cell
  std::array<int, 3> cell{0, 0, 0};  ///< the cell's global index (unused directions 0)
  std::string state;               ///< the cell's state in words ("" when not known)
};

/// A run that went wrong while computing (NaN, negative density, lost conservation).
/// The driver keeps the last good checkpoint and reports this diagnosis; `site()` says
/// where, when the code that threw knew it.
class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& what) : std::runtime_error(what) {}
  RunError(const std::string& what, FailureSite site, bool shared = false)
      : std::runtime_error(what), site_(std::move(site)), shared_(shared) {}
  /// The same failure with `prefix` in front of the message (the site kept).
  RunError withPrefix(const std::string& prefix) const { return RunError(prefix + what(), site_, shared_); }
  const FailureSite& site() const { return site_; }
  /// True when every rank holds this same error (so that one rank reports it).
  bool shared() const { return shared_; }

 private:
  FailureSite site_;
  bool shared_ = false;
};

/// The site of a failure in cell (i, j, k) of `phase`, its state `state`.
inline FailureSite cellSite(const std::string& phase, int i, int j, int k, std::string state = {}) {
  return FailureSite{phase, true, {i, j, k}, std::move(state)};
}

/// An internal invariant was broken: a bug in cesf, not in the input.
class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace cesf

/// Checks an internal invariant in every build type (cheap checks only).
#define CESF_REQUIRE(cond, msg)                                                   \
  do {                                                                            \
    if (!(cond))                                                                  \
      throw ::cesf::LogicError(std::string(__FILE__) + ":" +                      \
                               std::to_string(__LINE__) + ": " + (msg));          \
  } while (0)

/// Checks an internal invariant in the debug build only (CESF_DEBUG defined: the Debug
/// build type and CESF_SANITIZE, `make test-debug`), for checks too costly for Release,
/// such as one per element access. It fails like CESF_REQUIRE (a LogicError naming
/// file:line and `msg`). Otherwise it compiles to nothing: `cond` and `msg` are not
/// evaluated (they sit in an unevaluated `sizeof`, so the variables they name still count
/// as used), so they must have no side effects the program relies on.
#ifdef CESF_DEBUG
#define CESF_ASSERT(cond, msg) CESF_REQUIRE(cond, msg)
#else
#define CESF_ASSERT(cond, msg)  \
  do {                          \
    (void)sizeof(!(cond));      \
    (void)sizeof(msg);          \
  } while (0)
#endif
