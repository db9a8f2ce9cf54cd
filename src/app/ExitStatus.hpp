#pragma once
/// \file ExitStatus.hpp
/// \brief Exit statuses of the cesf executables and the one place that maps exceptions
/// to them with a message.

#include <functional>

namespace cesf::app {

inline constexpr int kExitOk = 0;         ///< success
inline constexpr int kExitRunFailed = 1;  ///< a computation failed (RunError) or a bug
inline constexpr int kExitBadInput = 2;   ///< bad input (InputError), before any work started

/// Runs `body` and turns its exceptions into an exit status with a message on stderr
/// prefixed by `program`: InputError → "invalid input" (2), RunError → "run failed"
/// (1, naming the rank when there are several), anything else → "internal error" (1).
/// With `rootOnlyInput`, only rank 0 prints input errors (every rank sees the same deck).
int guardedMain(const char* program, const std::function<int()>& body, bool rootOnlyInput = true);

}  // namespace cesf::app
