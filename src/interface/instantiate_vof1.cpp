// Volume-of-fluid advection templates for D = 1.
#include "interface/VofAdvectionImpl.hpp"

namespace cesf::interface {
template void vofFaceFluxes<1>(int, const Box<1>&, const VofFluxInput<1>&, FArray<1>&);
template void markActiveCells<1>(ConstView, int, const Box<1>&, int, FArray<1>&);
template class VofAdvection<1>;
}  // namespace cesf::interface
