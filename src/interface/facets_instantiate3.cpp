// Facet templates for D = 3.
#include "interface/FacetsInstantiate.hpp"
CESF_INSTANTIATE_FACETS(3)
