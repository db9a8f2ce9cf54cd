// Volume-of-fluid advection templates for D = 3.
#include "interface/VofAdvectionImpl.hpp"

namespace cesf::interface {
template void vofFaceFluxes<3>(int, const Box<3>&, const VofFluxInput<3>&, FArray<3>&);
template void markActiveCells<3>(ConstView, int, const Box<3>&, int, FArray<3>&);
template class VofAdvection<3>;
}  // namespace cesf::interface
