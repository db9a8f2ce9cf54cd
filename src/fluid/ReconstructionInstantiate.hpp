#pragma once
/// \file ReconstructionInstantiate.hpp
/// \brief The explicit instantiations of the reconstruction kernels for one dimension
/// (expanded once each by reconstruction_instantiate{1,2,3}.cpp).
#include "fluid/ReconstructionImpl.hpp"

#define CESF_INSTANTIATE_RECONSTRUCTION(D)                                                                            \
  template void ::cesf::fluid::flattening<D>(const ::cesf::Box<D>&, ::cesf::ConstView, ::cesf::ConstView,             \
                                             ::cesf::View, const ::cesf::fluid::FlatteningParams&);                   \
  template void ::cesf::fluid::flatteningFrom<D>(const ::cesf::Box<D>&, ::cesf::ConstView, int, ::cesf::ConstView, int, \
                                                 ::cesf::ConstView, int, int, ::cesf::View,                           \
                                                 const ::cesf::fluid::FlatteningParams&);                             \
  template void ::cesf::fluid::traceDirection<D>(int, const ::cesf::Box<D>&, ::cesf::Real, ::cesf::Real,              \
                                                 ::cesf::fluid::Reconstruction, ::cesf::ConstView, ::cesf::ConstView, \
                                                 ::cesf::ConstView, ::cesf::View, ::cesf::View, ::cesf::Real);
