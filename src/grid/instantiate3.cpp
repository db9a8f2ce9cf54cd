// Grid templates for D = 3.
#include "grid/Instantiate.hpp"
CESF_INSTANTIATE_GRID(3)
