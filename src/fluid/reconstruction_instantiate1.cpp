// Reconstruction kernels for D = 1.
#include "fluid/ReconstructionInstantiate.hpp"
CESF_INSTANTIATE_RECONSTRUCTION(1)
