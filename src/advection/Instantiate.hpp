#pragma once
/// \file Instantiate.hpp
/// \brief The explicit instantiations of the advection templates for one dimension
/// (expanded once each by instantiate{1,2,3}.cpp).
#include "advection/ScalarAdvectionImpl.hpp"

#define CESF_INSTANTIATE_ADVECTION(D)                                                                        \
  template void ::cesf::advection::fillFaceVelocity<D>(::cesf::advection::FaceVelocity<D>&,                 \
                                                       const ::cesf::advection::VelocityField&,             \
                                                       const ::cesf::ProblemDomain<D>&, ::cesf::Real);      \
  template ::cesf::FArray<D> cesf::advection::faceDivergence<D>(const ::cesf::advection::FaceVelocity<D>&, \
                                                                const ::cesf::ProblemDomain<D>&,           \
                                                                const ::cesf::Box<D>&);                    \
  template void ::cesf::advection::upwindAdvanceBox<D>(                                                     \
      const ::cesf::Box<D>&, ::cesf::View, int, const std::array<::cesf::ConstView, D>&,                    \
      const std::array<::cesf::Real, D>&, ::cesf::Real, ::cesf::advection::AdvectionWorkspace&,            \
      const std::array<::cesf::View, D>*);                                                                  \
  template void ::cesf::advection::ctuAdvanceBox<D>(                                                        \
      const ::cesf::Box<D>&, ::cesf::View, int, const std::array<::cesf::ConstView, D>&,                    \
      const std::array<::cesf::Real, D>&, ::cesf::Real, ::cesf::advection::Limiter,                         \
      ::cesf::advection::AdvectionWorkspace&, const std::array<::cesf::View, D>*);                          \
  template class ::cesf::advection::ScalarAdvection<D>;
