#pragma once
/// \file Error.hpp
/// \brief Exceptions with a message meant for a person, and the checked-assert macros
/// (CESF_REQUIRE in every build, CESF_ASSERT in the debug build only).

#include <stdexcept>
#include <string>

namespace cesf {

/// A user-facing error in the input (deck, command line). The command line turns it
/// into exit status 2 before any work starts.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run that went wrong while computing (NaN, negative density, lost conservation).
/// The driver keeps the last good checkpoint and reports this diagnosis.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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
