// Reconstruction kernels for D = 3.
#include "fluid/ReconstructionInstantiate.hpp"
CESF_INSTANTIATE_RECONSTRUCTION(3)
