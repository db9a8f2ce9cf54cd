// Grid templates for D = 2.
#include "grid/Instantiate.hpp"
CESF_INSTANTIATE_GRID(2)
