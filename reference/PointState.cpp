#include "PointState.hpp"

#include <fmt/format.h>

namespace cesf::reference {

const std::array<std::string, kNumConserved>& conservedNames() {
  static const std::array<std::string, kNumConserved> names = [] {
    std::array<std::string, kNumConserved> n;
    n[0] = "rho";
    n[1] = "mom_x";
    n[2] = "mom_y";
    n[3] = "mom_z";
    n[4] = "rhoE";
    n[5] = "rhoQ";
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        n[6 + 3 * a + b] = fmt::format("g{}{}", a + 1, b + 1);
        n[15 + 3 * a + b] = fmt::format("rhoFp{}{}", a + 1, b + 1);
      }
    n[24] = "rhoKappa";
    return n;
  }();
  return names;
}

Conserved conserved(const PointState& s) {
  Conserved c{};
  if (s.isVacuum()) return c;
  c[0] = s.rho;
  for (int a = 0; a < 3; ++a) c[1 + a] = s.rho * s.v(a);
  c[4] = s.rho * (s.e + 0.5 * s.v.squaredNorm() + s.Q);  // E, eqs. (92), (99)
  c[5] = s.rho * s.Q;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      c[6 + 3 * a + b] = s.g(a, b);
      c[15 + 3 * a + b] = s.rho * s.Fp(a, b);
    }
  c[24] = s.rho * s.kappa;
  return c;
}

Conserved flux(const PointState& s) {
  Conserved f{};
  if (s.isVacuum()) return f;
  const Real u = s.u();
  const Conserved c = conserved(s);
  f[0] = c[0] * u;
  for (int a = 0; a < 3; ++a) f[1 + a] = c[1 + a] * u - s.sigma(0, a);
  f[4] = c[4] * u - (s.sigma * s.v)(0);
  f[5] = c[5] * u;
  f[24] = c[24] * u;
  return f;
}

materials::SolidState toSolidState(const PointState& s) {
  materials::SolidState m;
  m.rho = s.rho;
  m.v = s.v;
  m.e = s.e;
  m.g = s.g;
  m.Fp = s.Fp;
  m.kappa = s.kappa;
  return m;
}

std::string describe(const PointState& s) {
  if (s.isVacuum()) return "vacuum";
  auto z = [](Real x) { return x + 0.0; };  // prints −0 as 0
  return fmt::format("material={} rho={:.10g} u={:.10g} e={:.10g} Q={:.6g} sigma_xx={:.10g} "
                     "sigma_yy={:.10g} T={:.6g}",
                     s.material, z(s.rho), z(s.u()), z(s.e), z(s.Q), z(s.sigma(0, 0)), z(s.sigma(1, 1)), z(s.T));
}

}  // namespace cesf::reference
