// The main of the serial unit-test binary (Catch2 v2). MPI is initialized because
// the grid and I/O code call MPI even on one rank.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "app/ModuleSchemas.hpp"
#include "parallel/Mpi.hpp"

int main(int argc, char** argv) {
  cesf::mpi::Environment env(&argc, &argv);
  cesf::app::registerModuleSchemas();  // the decks the tests read may use any module
  return Catch::Session().run(argc, argv);
}
