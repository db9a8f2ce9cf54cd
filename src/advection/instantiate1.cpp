// Advection templates for D = 1.
#include "advection/Instantiate.hpp"
CESF_INSTANTIATE_ADVECTION(1)
