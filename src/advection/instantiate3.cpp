// Advection templates for D = 3.
#include "advection/Instantiate.hpp"
CESF_INSTANTIATE_ADVECTION(3)
