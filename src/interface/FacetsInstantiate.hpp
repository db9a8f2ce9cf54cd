#pragma once
/// \file FacetsInstantiate.hpp
/// \brief The explicit instantiations of the facet templates for one dimension
/// (expanded once each by facets_instantiate{1,2,3}.cpp).
#include "interface/FacetsImpl.hpp"

#define CESF_INSTANTIATE_FACETS(D)                                                                                  \
  template ::cesf::interface::CellPolygon<D> cesf::interface::cellFacet<D>(                                         \
      const ::cesf::interface::RVec<D>&, ::cesf::Real, const ::cesf::interface::RVec<D>&);                          \
  template ::cesf::interface::CellOutline<D> cesf::interface::cellOutline<D>(                                       \
      const ::cesf::interface::RVec<D>&, ::cesf::Real, const ::cesf::interface::RVec<D>&);                          \
  template void cesf::interface::appendFacets<D>(const ::cesf::Box<D>&, const ::cesf::FArray<D>&,                    \
                                                 const ::cesf::FArray<D>&, int, const ::cesf::ProblemDomain<D>&,    \
                                                 int, ::cesf::interface::FacetSet&);                                \
  template void cesf::interface::appendCellOutlines<D>(                                                             \
      const ::cesf::Box<D>&, const ::cesf::FArray<D>&, const ::cesf::FArray<D>&, int,                               \
      const ::cesf::ProblemDomain<D>&, int, ::cesf::interface::FacetSet&, const ::cesf::interface::OutlineOptions&);
