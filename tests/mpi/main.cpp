// The main of the MPI test binary (run on 1 and 2 ranks) (Catch2 v2). MPI is initialized because
// the grid and I/O code call MPI even on one rank.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "parallel/Mpi.hpp"

int main(int argc, char** argv) {
  cesf::mpi::Environment env(&argc, &argv);
  return Catch::Session().run(argc, argv);
}
