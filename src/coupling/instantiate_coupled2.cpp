// Explicit instantiation of the coupled level for D = 2.
#include "coupling/CoupledLevelImpl.hpp"

template class cesf::coupling::CoupledLevel<2>;
