/// \file instantiate2.cpp
/// \brief The convergence templates (errorNorms, averageDown) for D = 2.
#include "convergence/NormsImpl.hpp"

namespace cesf::convergence {
template ErrorNorms errorNorms<2>(const LevelData<2>&, int, const LevelData<2>&, int, const LevelData<2>*, int);
template void averageDown<2>(const LevelData<2>&, LevelData<2>&, int);
}  // namespace cesf::convergence
