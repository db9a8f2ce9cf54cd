#pragma once
/// \file Mpi.hpp
/// \brief Thin helpers over MPI: the communicator, rank, size, and deterministic
/// reductions (results that do not depend on the number of ranks).

#include <mpi.h>

#include <vector>

#include "core/Error.hpp"
#include "core/Real.hpp"

namespace cesf::mpi {

/// The communicator of the run (MPI_COMM_WORLD unless set otherwise).
MPI_Comm comm();
/// Makes `c` the communicator of every later call (grid, I/O, reductions).
void setComm(MPI_Comm c);
/// This process's rank in `comm()`.
int rank();
/// Number of ranks of `comm()`.
int size();
/// True on rank 0 of `comm()`.
inline bool isRoot() { return rank() == 0; }

/// Initializes MPI if nobody has, and finalizes it in the destructor if it did.
class Environment {
 public:
  Environment(int* argc, char*** argv);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

 private:
  bool owns_ = false;
};

/// True when an MPI launcher (mpirun, mpiexec, srun) started this process: its stdout
/// is then the launcher's forwarding (OpenMPI gives it a pseudo-terminal even when the
/// launcher's own output goes to a file), so it says nothing about a terminal.
bool launchedByLauncher();

/// Global minimum and maximum (exact, so deterministic).
Real allMin(Real x);
Real allMax(Real x);
/// Global sum of an integer (exact, so deterministic).
long allSumInt(long x);
/// Global element-wise sum of an integer vector of the same length on every rank (exact):
/// with each rank writing only its own entries and 0 elsewhere, every rank gets them all.
void allSumInts(std::vector<long>& v);

/// If any rank fails (`failed`), every rank throws the lowest failing rank's `error`
/// (message and site), marked shared; otherwise returns. Collective.
void shareFailure(const RunError* failed);

/// Runs `f` on this rank; if it throws a RunError on any rank, every rank throws the
/// lowest failing rank's error (message and site, shareFailure), so that no rank waits
/// forever in the next collective and the root can write the failure record. Collective.
template <class F>
void collectively(F&& f) {
  try {
    f();
  } catch (const RunError& e) {
    shareFailure(&e);
  }
  shareFailure(nullptr);
}

/// Deterministic global sum of per-item partial values: `values[i]` is the
/// contribution of global item `ids[i]` (e.g. a box number) owned by this rank;
/// `nItems` is the number of items over all ranks. The items' values are gathered
/// and summed in item order on every rank, so the result is bitwise the same for
/// any number of ranks and any distribution of the items. Every `values[i]` has
/// `width` entries; ids lie in [0, nItems) and each item is given by one rank only.
/// Collective.
std::vector<Real> orderedSum(const std::vector<int>& ids, const std::vector<std::vector<Real>>& values,
                             int nItems, int width);

}  // namespace cesf::mpi
