// io templates for D = 2.
#include "io/Instantiate.hpp"
CESF_INSTANTIATE_IO(2)
