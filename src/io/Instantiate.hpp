#pragma once
/// \file Instantiate.hpp
/// \brief The explicit instantiations of the io templates for one dimension
/// (`instantiate1.cpp`, `instantiate2.cpp`, `instantiate3.cpp` expand it once each).
#include "io/LineOutImpl.hpp"
#include "io/PlotfileImpl.hpp"

#define CESF_INSTANTIATE_IO(D)                                                                               \
  template void cesf::io::writePlotfile<D>(const std::string&, const std::vector<cesf::io::PlotLevel<D>>&,     \
                                           const std::vector<std::string>&, cesf::Real, long, int);            \
  template cesf::io::LineOutSamples cesf::io::sampleLineOut<D>(                                              \
      const cesf::LevelData<D>&, const std::array<cesf::Real, 3>&, const std::array<cesf::Real, 3>&, int);   \
  template void cesf::io::writeLineOut<D>(const std::string&, const cesf::LevelData<D>&,                     \
                                          const std::vector<std::string>&, const std::array<cesf::Real, 3>&, \
                                          const std::array<cesf::Real, 3>&, int, cesf::Real);
