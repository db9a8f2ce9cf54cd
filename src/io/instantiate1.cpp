// io templates for D = 1.
#include "io/Instantiate.hpp"
CESF_INSTANTIATE_IO(1)
