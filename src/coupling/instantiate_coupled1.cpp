// Explicit instantiation of the coupled level for D = 1.
#include "coupling/CoupledLevelImpl.hpp"

template class cesf::coupling::CoupledLevel<1>;
