// Explicit instantiation of the coupled level for D = 3.
#include "coupling/CoupledLevelImpl.hpp"

template class cesf::coupling::CoupledLevel<3>;
