/// \file instantiate3.cpp
/// \brief The convergence templates (errorNorms, averageDown) for D = 3.
#include "convergence/NormsImpl.hpp"

namespace cesf::convergence {
template ErrorNorms errorNorms<3>(const LevelData<3>&, int, const LevelData<3>&, int, const LevelData<3>*, int);
template void averageDown<3>(const LevelData<3>&, LevelData<3>&, int);
}  // namespace cesf::convergence
