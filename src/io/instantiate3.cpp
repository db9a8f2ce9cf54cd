// io templates for D = 3.
#include "io/Instantiate.hpp"
CESF_INSTANTIATE_IO(3)
