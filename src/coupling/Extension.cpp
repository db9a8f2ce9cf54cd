#include "coupling/Extension.hpp"

#include <cmath>

#include "core/Error.hpp"
#include "fluid/FluidVars.hpp"
#include "materials/Tensor.hpp"
#include "solid/SolidVars.hpp"

namespace cesf::coupling {

namespace {

/// The length of the vector group v of U at a cell.
inline Real groupLength(ConstView U, int i, int j, int k, const std::array<int, 3>& v) {
  return std::sqrt(U(i, j, k, v[0]) * U(i, j, k, v[0]) + U(i, j, k, v[1]) * U(i, j, k, v[1]) +
                   U(i, j, k, v[2]) * U(i, j, k, v[2]));
}

template <int D, class T>
void require(const ArrayView<T>& v, const Box<D>& b, int nc, const char* what) {
  CESF_REQUIRE(holdsBox(v, b, nc), what);
}

/// One averaging pass into the cells of `target` with class `into`: the weighted mean of
/// the neighbours' U (weight(i, j, k) > 0 for the cells that hold data), with Pilliod's
/// renormalization of the vector groups. Writes into U (the sources are never targets).
template <int D, class W>
void averagePass(const Box<D>& target, ConstView cls, int into, View U, const ExtensionSpec& spec, const W& weight) {
  std::vector<Real> sum(spec.ncomp), len(spec.vectors.size());
  forEachCell(target, [&](int i, int j, int k) {
    if (int(cls(i, j, k)) != into) return;
    std::fill(sum.begin(), sum.end(), 0);
    std::fill(len.begin(), len.end(), 0);
    Real wsum = 0;
    forNeighbours<D>(i, j, k, 1, [&](int a, int b, int c) {
      const Real w = weight(a, b, c);
      if (!(w > 0)) return;
      wsum += w;
      for (int n = 0; n < spec.ncomp; ++n) sum[n] += w * U(a, b, c, n);
      for (std::size_t g = 0; g < spec.vectors.size(); ++g) len[g] += w * groupLength(U, a, b, c, spec.vectors[g]);
    });
    // Eq. (48) or (49): the weighted mean.
    for (int n = 0; n < spec.ncomp; ++n) U(i, j, k, n) = sum[n] / wsum;
    if (!spec.pilliod) return;
    // Pilliod: each vector group rescaled to the mean of its neighbours' lengths.
    for (std::size_t g = 0; g < spec.vectors.size(); ++g) {
      const auto& v = spec.vectors[g];
      const Real m = groupLength(U, i, j, k, v);
      if (!(m > 0)) continue;  // opposite vectors average to zero: no direction to rescale
      const Real s = (len[g] / wsum) / m;
      for (int c = 0; c < 3; ++c) U(i, j, k, v[c]) *= s;
    }
  });
}

}  // namespace

ExtensionSpec fluidExtensionSpec() {
  ExtensionSpec s;
  s.ncomp = fluid::kNumCons;
  s.vectors.push_back({fluid::UMX, fluid::UMY, fluid::UMZ});
  return s;
}

ExtensionSpec solidExtensionSpec() {
  ExtensionSpec s;
  s.ncomp = solid::kNumCons;
  s.vectors.push_back({solid::UMX, solid::UMY, solid::UMZ});
  for (int base : {solid::UG, solid::UFP})
    for (int mu = 0; mu < 3; ++mu)  // row μ of the tensor: entries (μ, β), β = 0, 1, 2
      s.vectors.push_back({base + solid::tensorEntry(mu, 0), base + solid::tensorEntry(mu, 1),
                           base + solid::tensorEntry(mu, 2)});
  return s;
}

template <int D>
void extendStates(const Box<D>& cells, ConstView frac, View U, View cls, const ExtensionSpec& spec) {
  const Box<D> g1 = grow(cells, 1), g2 = grow(cells, 2);
  require(frac, g2, 1, "extendStates: the fractions must cover the cells grown by 2");
  require(ConstView(U), g2, spec.ncomp, "extendStates: U must cover the cells grown by 2");
  require(ConstView(cls), g1, 1, "extendStates: the classes must cover the cells grown by 1");
  auto present = [&](int i, int j, int k) { return frac(i, j, k) > 0; };
  // Step 1. The classes on the cells grown by 1: present, first border, second border.
  forEachCell(g1, [&](int i, int j, int k) {
    if (present(i, j, k)) {
      cls(i, j, k) = kPresent;
      return;
    }
    bool near = false;
    forNeighbours<D>(i, j, k, 1, [&](int a, int b, int c) { near = near || present(a, b, c); });
    cls(i, j, k) = near ? kExtended1 : kAbsent;
  });
  forEachCell(cells, [&](int i, int j, int k) {
    if (int(cls(i, j, k)) != kAbsent) return;
    bool near = false;
    forNeighbours<D>(i, j, k, 1, [&](int a, int b, int c) { near = near || int(cls(a, b, c)) == kExtended1; });
    if (near) cls(i, j, k) = kExtended2;
  });
  // Step 2. Eq. (48) into the first border (on the cells grown by 1): weights V Λ of the
  // present neighbours (V uniform, so Λ).
  averagePass(g1, ConstView(cls), kExtended1, U, spec, [&](int a, int b, int c) { return frac(a, b, c); });
  // Step 3. Eq. (49) into the second border (on the cells): equal weights of the
  // neighbours that hold data.
  averagePass(cells, ConstView(cls), kExtended2, U, spec, [&](int a, int b, int c) {
    const int k = int(cls(a, b, c));
    return (k == kPresent || k == kExtended1) ? Real(1) : Real(0);
  });
}

template <int D>
void correctExtendedVelocity(const Box<D>& cells, ConstView cls, ConstView dv, ConstView hasInterface, View U,
                             int umx, int uener) {
  const Box<D> g2 = grow(cells, 2);
  require(dv, g2, 3, "correctExtendedVelocity: dv must cover the cells grown by 2");
  require(hasInterface, g2, 1, "correctExtendedVelocity: hasInterface must cover the cells grown by 2");
  forEachCell(cells, [&](int i, int j, int k) {
    const int c = int(cls(i, j, k));
    if (c != kExtended1 && c != kExtended2) return;
    // Eqs. (52a), (52b): the mean of Δv and of |Δv| over the interface cells of nbh
    // (27 neighbours for the first border, 125 for the second).
    Real sx = 0, sy = 0, sz = 0, sl = 0;
    int count = 0;
    forNeighbours<D>(i, j, k, c == kExtended1 ? 1 : 2, [&](int a, int b, int e) {
      if (!(hasInterface(a, b, e) > 0)) return;
      const Real x = dv(a, b, e, 0), y = dv(a, b, e, 1), z = dv(a, b, e, 2);
      sx += x;
      sy += y;
      sz += z;
      sl += std::sqrt(x * x + y * y + z * z);
      ++count;
    });
    if (count == 0) return;
    const Real m = std::sqrt(sx * sx + sy * sy + sz * sz) / count;
    if (!(m > 0)) return;
    // Eq. (52c), read as the length (52b) in the direction (52a).
    const Real s = (sl / count) / m / count;
    const Real d[3] = {sx * s, sy * s, sz * s};
    // Eq. (51) at fixed ρ and internal energy: ρv += ρΔv̄, ρE += ρ(v·Δv̄ + ½|Δv̄|²).
    const Real rho = U(i, j, k, 0);
    Real vd = 0, dd = 0;
    for (int a = 0; a < 3; ++a) {
      vd += U(i, j, k, umx + a) / rho * d[a];
      dd += d[a] * d[a];
      U(i, j, k, umx + a) += rho * d[a];
    }
    U(i, j, k, uener) += rho * (vd + 0.5 * dd);
  });
}

template <int D>
void rescaleExtendedSolid(const Box<D>& cells, ConstView cls, View U, Real rho0) {
  forEachCell(cells, [&](int i, int j, int k) {
    const int c = int(cls(i, j, k));
    if (c != kExtended1 && c != kExtended2) return;
    const Real rho = U(i, j, k, solid::URHO);
    materials::Mat3 g, Fp;
    for (int n = 0; n < 9; ++n) {
      g.data()[n] = U(i, j, k, solid::UG + n);
      Fp.data()[n] = U(i, j, k, solid::UFP + n) / rho;
    }
    const Real dg = g.determinant(), dF = Fp.determinant();
    if (dg > 0 && rho > 0) {
      const Real s = std::cbrt(rho / (rho0 * dg));  // det(s g) = s³ det g = ρ/ρ₀
      for (int n = 0; n < 9; ++n) U(i, j, k, solid::UG + n) *= s;
    }
    if (dF > 0) {
      const Real s = 1 / std::cbrt(dF);
      for (int n = 0; n < 9; ++n) U(i, j, k, solid::UFP + n) *= s;
    }
  });
}

#define CESF_INSTANTIATE_EXTENSION(D)                                                                               \
  template void extendStates<D>(const Box<D>&, ConstView, View, View, const ExtensionSpec&);                        \
  template void correctExtendedVelocity<D>(const Box<D>&, ConstView, ConstView, ConstView, View, int, int);         \
  template void rescaleExtendedSolid<D>(const Box<D>&, ConstView, View, Real);
CESF_INSTANTIATE_EXTENSION(1)
CESF_INSTANTIATE_EXTENSION(2)
CESF_INSTANTIATE_EXTENSION(3)
#undef CESF_INSTANTIATE_EXTENSION

}  // namespace cesf::coupling
