#include "advection/AdvectionKernels.hpp"

namespace cesf::advection {

void AdvectionWorkspace::define(const int vlo[3], const int vhi[3], int D, bool ctu) {
  for (int d = 0; d < 3; ++d) {
    lo[d] = d < D ? vlo[d] - 2 : 0;
    n[d] = d < D ? vhi[d] - vlo[d] + 1 + 5 : 1;  // 2 ghosts each side, 1 more face
  }
  off[0] = 1;
  off[1] = n[0];
  off[2] = static_cast<std::ptrdiff_t>(n[0]) * n[1];
  const std::size_t total = static_cast<std::size_t>(off[2]) * n[2];
  auto need = [total](std::vector<Real>& v) {
    if (v.size() < total) v.resize(total);
  };
  need(phi);
  for (int d = 0; d < D; ++d) {
    need(u[d]);
    need(ft[d]);
    if (ctu) {
      need(sm[d]);
      need(sp[d]);
      need(fl[d]);
    }
  }
  if (ctu && D == 3)
    for (auto& v : ft2) need(v);
}

}  // namespace cesf::advection
