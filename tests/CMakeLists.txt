include(Catch)
# NOTE: Catch2 is v2 on Debian 12: write `#include <catch2/catch.hpp>` (not the v3
# headers). The serial binary's main is tests/unit/main.cpp; the MPI one's is tests/mpi/main.cpp.

# Serial unit tests: every tests/unit/*.cpp goes into one binary.
file(GLOB CESF_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(cesf_tests ${CESF_UNIT_TESTS})
target_link_libraries(cesf_tests PRIVATE cesf_lib cesf_reference cesf_convergence Catch2::Catch2)
target_compile_definitions(cesf_tests PRIVATE
  CESF_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CESF_BINARY_DIR="${CMAKE_BINARY_DIR}")
# --warn NoTests: a ctest entry whose name matches no test case fails (CMake splits a
# discovered name at ';', and the halves would otherwise pass without running anything).
catch_discover_tests(cesf_tests EXTRA_ARGS --warn NoTests)

# The environment of the tests that start ranks with mpiexec. The sanitized build adds
# the LeakSanitizer suppressions of Open MPI's progress threads (sanitizer/lsan.supp),
# which only the full unwinder can match.
set(CESF_MPIEXEC_ENV OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
if(CESF_SANITIZE)
  list(APPEND CESF_MPIEXEC_ENV ASAN_OPTIONS=fast_unwind_on_malloc=0
       LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp)
endif()

# MPI tests: tests/mpi/*.cpp, one binary with its own main (MPI_Init), run on 1 and 2 ranks.
file(GLOB CESF_MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)
add_executable(cesf_mpi_tests ${CESF_MPI_TESTS})
target_link_libraries(cesf_mpi_tests PRIVATE cesf_lib cesf_convergence Catch2::Catch2)
target_compile_definitions(cesf_mpi_tests PRIVATE
  CESF_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CESF_BINARY_DIR="${CMAKE_BINARY_DIR}")
foreach(np 1 2)
  add_test(NAME mpi_np${np}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe --allow-run-as-root
            $<TARGET_FILE:cesf_mpi_tests>)
  set_tests_properties(mpi_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 600
    ENVIRONMENT "${CESF_MPIEXEC_ENV}")
endforeach()

# Integration tests: scripts and whole runs of the cesf executable.
file(GLOB CESF_INTEGRATION CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cmake)
foreach(f ${CESF_INTEGRATION})
  include(${f})
endforeach()

# A Physics that lacks a hook must fail to compile, with the concept named in the
# message: the test builds a target that is not part of `all` and passes when the
# compiler's output names hydro::GodunovPhysics (a successful build prints no such name).
add_library(hydro_compile_fail OBJECT EXCLUDE_FROM_ALL compile_fail/physics_missing_hook.cpp)
target_link_libraries(hydro_compile_fail PRIVATE cesf_lib)
add_test(NAME hydro_concept_compile_fail
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target hydro_compile_fail)
set_tests_properties(hydro_concept_compile_fail PROPERTIES
  PASS_REGULAR_EXPRESSION "constraint[^\n]*GodunovPhysics")
