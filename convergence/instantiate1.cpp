/// \file instantiate1.cpp
/// \brief The convergence templates (errorNorms, averageDown) for D = 1.
#include "convergence/NormsImpl.hpp"

namespace cesf::convergence {
template ErrorNorms errorNorms<1>(const LevelData<1>&, int, const LevelData<1>&, int, const LevelData<1>*, int);
template void averageDown<1>(const LevelData<1>&, LevelData<1>&, int);
}  // namespace cesf::convergence
