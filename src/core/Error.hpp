#pragma once
/// \file Error.hpp
/// \brief Exceptions with a message meant for a person, and a checked-assert macro.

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
