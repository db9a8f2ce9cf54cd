#pragma once
/// \file Instantiate.hpp
/// \brief The explicit instantiations of the grid templates for one dimension.
/// `instantiate1.cpp`, `instantiate2.cpp`, `instantiate3.cpp` each expand it once,
/// so D = 1, 2, 3 compile in separate translation units.
#include "grid/BoxLayoutImpl.hpp"
#include "grid/CopierImpl.hpp"
#include "grid/LevelDataImpl.hpp"
#include "grid/PhysBCImpl.hpp"

#define CESF_INSTANTIATE_GRID(D)                                          \
  template class ::cesf::BoxLayout<D>;                                    \
  template std::uint64_t cesf::mortonKey<D>(const ::cesf::IntVect<D>&);   \
  template class ::cesf::Copier<D>;                                       \
  template class ::cesf::LevelData<D>;                                    \
  template ::cesf::FArray<D> cesf::gatherToRoot<D>(const ::cesf::LevelData<D>&, int); \
  template class ::cesf::PhysBC<D>;
