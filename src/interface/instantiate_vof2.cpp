// Volume-of-fluid advection templates for D = 2.
#include "interface/VofAdvectionImpl.hpp"

namespace cesf::interface {
template void vofFaceFluxes<2>(int, const Box<2>&, const VofFluxInput<2>&, FArray<2>&);
template void markActiveCells<2>(ConstView, int, const Box<2>&, int, FArray<2>&);
template class VofAdvection<2>;
}  // namespace cesf::interface
