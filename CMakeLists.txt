cmake_minimum_required(VERSION 3.25)
project(cesf VERSION 0.1.0 LANGUAGES CXX C)

# Release by default: this is a numerical code, and its tests run real problems.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CESF_WERROR "Treat warnings as errors" OFF)
option(CESF_BUILD_BENCH "Build the Google Benchmark kernels" ON)
option(CESF_NATIVE "Compile for the building machine's processor (-march=native: wider SIMD)" ON)
option(CESF_SANITIZE "AddressSanitizer and UndefinedBehaviorSanitizer, and the CESF_DEBUG checks" OFF)

add_compile_options(-Wall -Wextra)
# No code reads errno or floating-point exception flags: without errno, sqrt is one
# instruction (no library call for a negative argument); without trapping math, the
# compiler may evaluate both arms of a select (if-conversion), so the row kernels' loops
# vectorize. Neither changes a result (no -ffast-math: the arithmetic stays IEEE).
add_compile_options(-fno-math-errno -fno-trapping-math)
# -march=native widens the SIMD lanes of the row kernels (4 doubles with AVX2). Fused
# multiply-adds stay off, so that a native build gives bit for bit the results of a
# portable one (CESF_NATIVE=OFF).
add_compile_options(-ffp-contract=off)
if(CESF_NATIVE)
  add_compile_options(-march=native)
endif()
if(CESF_WERROR)
  add_compile_options(-Werror)
endif()
# The debug checks (CESF_ASSERT, the bounds checks of ArrayView and FArray, libstdc++'s
# container assertions) are on in the Debug build type and with CESF_SANITIZE; Release
# compiles them out. `make test-debug` uses both (the Makefile sets its optimization level).
# A UBSan report stops the program (no recovery), so that a test fails on it.
if(CESF_SANITIZE)
  set(CESF_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${CESF_SANITIZE_FLAGS})
  add_link_options(${CESF_SANITIZE_FLAGS})
  add_compile_definitions(CESF_DEBUG _GLIBCXX_ASSERTIONS)
else()
  add_compile_definitions($<$<CONFIG:Debug>:CESF_DEBUG> $<$<CONFIG:Debug>:_GLIBCXX_ASSERTIONS>)
endif()

# --- Dependencies (Debian packages; see deps/debian-packages.txt) -------------
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "cesf needs the MPI build of HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
# Debian 12 ships Catch2 v2 (header-only): tests include <catch2/catch.hpp>.
find_package(Catch2 2 REQUIRED)

# --- Version ------------------------------------------------------------------
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE CESF_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CESF_GIT_DESCRIBE)
  set(CESF_GIT_DESCRIBE "unknown")
endif()
configure_file(src/core/Version.hpp.in ${CMAKE_BINARY_DIR}/generated/core/Version.hpp @ONLY)

# --- The library: every source under src/ except the executable's main ---------
file(GLOB_RECURSE CESF_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER CESF_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(cesf_lib STATIC ${CESF_SOURCES})
target_include_directories(cesf_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_include_directories(cesf_lib SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(cesf_lib PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(cesf_lib PUBLIC MPI::MPI_CXX ${HDF5_C_LIBRARIES} Eigen3::Eigen GSL::gsl
  fmt::fmt CLI11::CLI11 PkgConfig::TOMLPP)

add_executable(cesf src/app/main.cpp)
target_link_libraries(cesf PRIVATE cesf_lib)

# --- The exact Riemann solutions (the oracles) and cesf-exact -----------------
file(GLOB CESF_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/reference/*.cpp)
add_library(cesf_reference STATIC ${CESF_REFERENCE_SOURCES})
target_include_directories(cesf_reference PUBLIC ${CMAKE_SOURCE_DIR}/reference)
target_link_libraries(cesf_reference PUBLIC cesf_lib GSL::gsl)
add_executable(cesf-exact reference/app/main.cpp)
target_link_libraries(cesf-exact PRIVATE cesf_reference)

# --- Verification numerics: error norms, order fits, averaging (convergence/) ---
file(GLOB CESF_CONVERGENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/convergence/*.cpp)
add_library(cesf_convergence STATIC ${CESF_CONVERGENCE_SOURCES})
target_include_directories(cesf_convergence PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(cesf_convergence PUBLIC cesf_lib)

# --- Tests ----------------------------------------------------------------------
enable_testing()
add_subdirectory(tests)

# --- Benchmarks -----------------------------------------------------------------
if(CESF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
