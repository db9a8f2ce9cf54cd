// Facet templates for D = 2.
#include "interface/FacetsInstantiate.hpp"
CESF_INSTANTIATE_FACETS(2)
