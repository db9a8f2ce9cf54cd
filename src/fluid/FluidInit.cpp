/// \file FluidInit.cpp
/// \brief Conserved variables of a gas state and the linear waves of `[fluid.init]`.

#include "fluid/FluidInit.hpp"

#include <cmath>

#include "fluid/FluidVars.hpp"

namespace cesf::fluid {

void conservedOf(const materials::FluidEos& eos, const GasState& s, Real* U) {
  const Real e = eos.energyFromPressure(s.rho, s.p);
  U[URHO] = s.rho;
  for (int c = 0; c < 3; ++c) U[UMX + c] = s.rho * s.v(c);
  U[UENER] = s.rho * (e + 0.5 * s.v.squaredNorm() + s.Q);  // E = 𝓔 + ½v·v + Q (eq. 92)
  U[URHOQ] = s.rho * s.Q;
}

GasState LinearWave::at(const materials::Vec3& x, Real t) const {
  const Real kn = k.norm();
  const materials::Vec3 khat = kn > 0 ? materials::Vec3(k / kn) : materials::Vec3::Zero();
  const Real omega = k.dot(background.v) + (sound ? kn * c0 : 0.0);
  const Real s = std::sin(k.dot(x - lo) - omega * t);
  GasState g = background;
  g.rho = background.rho * (1 + amplitude * s);
  if (sound) {
    g.v = background.v + amplitude * c0 * s * khat;
    g.p = background.p + amplitude * background.rho * c0 * c0 * s;
  }
  return g;
}

LinearWave linearWave(const io::Deck& deck, const materials::FluidEos& eos) {
  LinearWave w;
  const std::string p = "fluid.init";
  w.background.rho = deck.getReal(p + ".rho");
  w.background.p = deck.getReal(p + ".p");
  w.background.Q = deck.getReal(p + ".Q");
  const auto v = deck.getReals(p + ".v");
  w.background.v = materials::Vec3(v[0], v[1], v[2]);
  w.sound = deck.getString(p + ".wave") == "sound";
  w.amplitude = deck.getReal(p + ".amplitude");
  const auto kk = deck.getInts(p + ".wavevector");
  const auto lo = deck.getReals("grid.lo"), hi = deck.getReals("grid.hi");
  for (int d = 0; d < 3; ++d) {
    const bool inGrid = d < static_cast<int>(lo.size());
    const Real L = inGrid ? hi[static_cast<size_t>(d)] - lo[static_cast<size_t>(d)] : 1.0;
    w.k(d) = inGrid ? 2 * M_PI * static_cast<Real>(kk[static_cast<size_t>(d)]) / L : 0.0;
    w.lo(d) = inGrid ? lo[static_cast<size_t>(d)] : 0.0;
  }
  w.c0 = eos.soundSpeed(w.background.rho, eos.energyFromPressure(w.background.rho, w.background.p));
  return w;
}

}  // namespace cesf::fluid
