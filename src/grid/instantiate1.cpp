// Grid templates for D = 1.
#include "grid/Instantiate.hpp"
CESF_INSTANTIATE_GRID(1)
