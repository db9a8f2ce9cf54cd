#include <cmath>
#include <numbers>

#include "setup/InitialScalars.hpp"

namespace cesf::setup {

namespace {
std::array<Real, 3> vec3(const io::Deck& deck, const std::string& path) {
  std::array<Real, 3> v{0, 0, 0};
  const auto x = deck.getReals(path);
  for (std::size_t d = 0; d < x.size() && d < 3; ++d) v[d] = x[d];
  return v;
}
}  // namespace

Profile makeProfile(const io::Deck& deck, std::size_t s) {
  const std::string p = "scalar[" + std::to_string(s) + "]";
  const Real background = deck.getReal(p + ".background");
  if (!deck.has(p + ".profile")) return [background](const std::array<Real, 3>&) { return background; };
  const std::string type = deck.getString(p + ".profile.type");
  if (type == "constant") {
    const Real c = background + deck.getReal(p + ".profile.value");
    return [c](const std::array<Real, 3>&) { return c; };
  }
  if (type == "gaussian") {
    const auto c = vec3(deck, p + ".profile.center");
    const Real w = deck.getReal(p + ".profile.width"), a = deck.getReal(p + ".profile.amplitude");
    // φ = background + a exp(−|x − c|² / w²)
    return [=](const std::array<Real, 3>& x) {
      Real r2 = 0;
      for (int d = 0; d < 3; ++d) r2 += (x[d] - c[d]) * (x[d] - c[d]);
      return background + a * std::exp(-r2 / (w * w));
    };
  }
  if (type == "sine") {
    // φ = background + offset + a sin(2π Σ_d k_d (x_d − lo_d) / L_d): k_d waves per domain length.
    const auto k = vec3(deck, p + ".profile.wavevector");
    const Real a = deck.getReal(p + ".profile.amplitude"), off = deck.getReal(p + ".profile.offset");
    const auto lo = deck.getReals("grid.lo"), hi = deck.getReals("grid.hi");
    std::array<Real, 3> x0{0, 0, 0}, len{1, 1, 1};
    for (std::size_t d = 0; d < lo.size() && d < 3; ++d) {
      x0[d] = lo[d];
      len[d] = hi[d] - lo[d];
    }
    return [=](const std::array<Real, 3>& x) {
      Real arg = 0;
      for (int d = 0; d < 3; ++d) arg += k[d] * (x[d] - x0[d]) / len[d];
      return background + off + a * std::sin(2 * std::numbers::pi * arg);
    };
  }
  throw LogicError("makeProfile: profile type '" + type + "' passed validation but is not known");
}

}  // namespace cesf::setup
