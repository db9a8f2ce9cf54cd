#include "app/ExitStatus.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "core/Error.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::app {

int guardedMain(const char* program, const std::function<int()>& body, bool rootOnlyInput) {
  try {
    return body();
  } catch (const InputError& e) {
    if (!rootOnlyInput || mpi::rank() == 0) std::fprintf(stderr, "%s: invalid input:\n%s\n", program, e.what());
    return kExitBadInput;
  } catch (const RunError& e) {
    // An error every rank holds (mpi::shareFailure names the rank it came from) is
    // printed once; one of this rank's own, with the rank.
    if (e.shared() && mpi::rank() != 0) return kExitRunFailed;
    const std::string where = mpi::size() > 1 && !e.shared() ? fmt::format(" on rank {}", mpi::rank()) : std::string();
    std::fprintf(stderr, "%s: run failed%s: %s\n", program, where.c_str(), e.what());
    return kExitRunFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return kExitRunFailed;
  }
}

}  // namespace cesf::app
