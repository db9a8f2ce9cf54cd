// Facet templates for D = 1.
#include "interface/FacetsInstantiate.hpp"
CESF_INSTANTIATE_FACETS(1)
