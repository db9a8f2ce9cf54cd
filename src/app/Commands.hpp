#pragma once
/// \file Commands.hpp
/// \brief The `cesf` command line: run, check, deck-reference, --version.
namespace cesf::app {
/// Entry point of the `cesf` executable; returns the process exit status
/// (0 success, 2 bad input, 1 a run that failed).
int main(int argc, char** argv);
}  // namespace cesf::app
