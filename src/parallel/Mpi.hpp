#pragma once
/// \file Mpi.hpp
/// \brief Thin helpers over MPI: the communicator, rank, size, and deterministic
/// reductions (results that do not depend on the number of ranks).

#include <mpi.h>

#include <vector>

#include "core/Real.hpp"

namespace cesf::mpi {

/// The communicator of the run (MPI_COMM_WORLD unless set otherwise).
MPI_Comm comm();
void setComm(MPI_Comm c);
int rank();
int size();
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

/// Global minimum and maximum (exact, so deterministic).
Real allMin(Real x);
Real allMax(Real x);
long allSumInt(long x);

/// Deterministic global sum of per-item partial values: `values[i]` is the
/// contribution of global item `ids[i]` (e.g. a box number) owned by this rank;
/// `nItems` is the number of items over all ranks. The items' values are gathered
/// and summed in item order on every rank, so the result is bitwise the same for
/// any number of ranks and any distribution of the items.
std::vector<Real> orderedSum(const std::vector<int>& ids, const std::vector<std::vector<Real>>& values,
                             int nItems, int width);

}  // namespace cesf::mpi
