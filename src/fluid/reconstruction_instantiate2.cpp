// Reconstruction kernels for D = 2.
#include "fluid/ReconstructionInstantiate.hpp"
CESF_INSTANTIATE_RECONSTRUCTION(2)
