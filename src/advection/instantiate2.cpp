// Advection templates for D = 2.
#include "advection/Instantiate.hpp"
CESF_INSTANTIATE_ADVECTION(2)
