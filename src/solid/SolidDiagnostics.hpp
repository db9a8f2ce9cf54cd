#pragma once
/// \file SolidDiagnostics.hpp
/// \brief What a solid run shows and checks: plotfile fields (the conserved variables of
/// eq. 93, velocity, stress of eq. 101, pressure, 𝓔, κ) and the constraints of §6.2.3–
/// 6.2.4 that the discrete update keeps only approximately: det g = ρ/ρ₀ (eq. 96),
/// ∇×gᵀ = 0 (g is a gradient, eq. 94), det Fᵖ = 1.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/Error.hpp"
#include "grid/LevelData.hpp"
#include "materials/ElasticSolid.hpp"
#include "parallel/Mpi.hpp"
#include "solid/SolidVars.hpp"

namespace cesf::solid {

/// Names of the conserved components for plotfiles: density, momentum_x..z,
/// energy_density, g11, g21, g31, g12, … (g_μβ, stored by columns), rhoFp11, …, rhoKappa.
inline std::vector<std::string> conservedNames() {
  std::vector<std::string> n = {"density", "momentum_x", "momentum_y", "momentum_z", "energy_density"};
  for (const char* t : {"g", "rhoFp"})
    for (int beta = 0; beta < 3; ++beta)
      for (int mu = 0; mu < 3; ++mu) n.push_back(fmt::format("{}{}{}", t, mu + 1, beta + 1));
  n.push_back("rhoKappa");
  return n;
}

/// The derived plot fields that follow the conserved ones.
inline std::vector<std::string> derivedNames() {
  return {"velocity_x", "velocity_y", "velocity_z", "pressure", "sigma_xx", "sigma_yy", "sigma_zz",
          "sigma_xy",   "sigma_yz",   "sigma_xz",   "specific_internal_energy", "kappa", "detg_error"};
}

/// Conserved fields, then derivedNames(): v, P = −tr σ/3, σ (eq. 101), 𝓔 (eq. 99), κ and
/// det g − ρ/ρ₀ (eq. 96). `plot` has conservedNames() + derivedNames() components.
template <int D>
void fillPlotFields(const LevelData<D>& U, LevelData<D>& plot, const materials::ElasticPlasticSolid& m) {
  const Real rho0 = m.referenceDensity();
  for (int l = 0; l < U.numLocal(); ++l) {
    const ConstView u = U[l].constView();
    const View p = plot[l].view();
    forEachCell(U.validBox(l), [&](int i, int j, int k) {
      for (int n = 0; n < kNumCons; ++n) p(i, j, k, n) = u(i, j, k, n);
      const materials::SolidState s = materials::toPrimitive(conservedFrom(&u(i, j, k, 0), u.sn));
      // A state without a stress (det g ≤ 0, 𝓔 out of range: the state of a failed step)
      // is plotted with NaN stresses; the next step's primitives stop the run there.
      materials::Mat3 sig;
      try {
        sig = m.stress(s);
      } catch (const RunError&) {
        sig.setConstant(std::numeric_limits<Real>::quiet_NaN());
      }
      Real* out = &p(i, j, k, kNumCons);
      const std::ptrdiff_t st = p.sn;
      const Real vals[13] = {s.v(0),    s.v(1),    s.v(2),    -sig.trace() / 3,       sig(0, 0),
                             sig(1, 1), sig(2, 2), sig(0, 1), sig(1, 2),              sig(0, 2),
                             s.e,       s.kappa,   s.g.determinant() - s.rho / rho0};
      for (int c = 0; c < 13; ++c) out[c * st] = vals[c];
    });
  }
}

/// The constraint errors of a solid level.
struct SolidConstraints {
  Real detgError = 0;  ///< max |det g − ρ/ρ₀| / (ρ/ρ₀) (eq. 96), relative
  Real curlL1 = 0;     ///< Σ V |∇×gᵀ|_F / Σ V, the volume mean of the Frobenius norm [1/mm]
  Real detFpError = 0; ///< max |det Fᵖ − 1|
};

/// The constraints over the valid cells of U, whose ghosts must be filled (∇×gᵀ by
/// centred differences, the components ε_γαβ ∂_α g_μβ with α over the grid's D
/// directions). Deterministic: per-box sums added in box order; maxima are exact.
template <int D>
SolidConstraints solidConstraints(const LevelData<D>& U, const materials::ElasticPlasticSolid& m) {
  const Real rho0 = m.referenceDensity();
  std::vector<int> ids;
  std::vector<std::vector<Real>> sums;
  Real detg = 0, detFp = 0;
  const ProblemDomain<D>& dom = U.domain();
  for (int l = 0; l < U.numLocal(); ++l) {
    const ConstView u = U[l].constView();
    Real curl = 0;
    forEachCell(U.validBox(l), [&](int i, int j, int k) {
      const Real rho = u(i, j, k, URHO);
      const materials::Mat3 g = loadMat3(&u(i, j, k, UG), u.sn);
      const materials::Mat3 rFp = loadMat3(&u(i, j, k, UFP), u.sn);
      detg = std::max(detg, std::fabs(g.determinant() / (rho / rho0) - 1));
      detFp = std::max(detFp, std::fabs((rFp / rho).determinant() - 1));
      // ∂_α g_μβ for α < D by centred differences; (curl g_μ·)_γ = ε_γαβ ∂_α g_μβ.
      Real dg[3][3][3] = {};  // dg[alpha][mu][beta]
      const int idx[3] = {i, j, k};
      for (int a = 0; a < D; ++a) {
        int up[3] = {idx[0], idx[1], idx[2]}, dn[3] = {idx[0], idx[1], idx[2]};
        ++up[a];
        --dn[a];
        for (int beta = 0; beta < 3; ++beta)
          for (int mu = 0; mu < 3; ++mu) {
            const int c = UG + tensorEntry(mu, beta);
            dg[a][mu][beta] = (u(up[0], up[1], up[2], c) - u(dn[0], dn[1], dn[2], c)) / (2 * dom.dx(a));
          }
      }
      Real f2 = 0;
      for (int mu = 0; mu < 3; ++mu) {
        const Real c0 = dg[1][mu][2] - dg[2][mu][1], c1 = dg[2][mu][0] - dg[0][mu][2],
                   c2 = dg[0][mu][1] - dg[1][mu][0];
        f2 += c0 * c0 + c1 * c1 + c2 * c2;
      }
      curl += std::sqrt(f2);
    });
    ids.push_back(U.globalIndex(l));
    sums.push_back({curl, static_cast<Real>(U.validBox(l).numPts())});
  }
  const std::vector<Real> tot = mpi::orderedSum(ids, sums, U.layout().size(), 2);
  SolidConstraints c;
  c.detgError = mpi::allMax(detg);
  c.detFpError = mpi::allMax(detFp);
  c.curlL1 = tot[1] > 0 ? tot[0] / tot[1] : 0;
  return c;
}

}  // namespace cesf::solid
