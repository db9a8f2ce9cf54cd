#include "solid/CurlCorrection.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "core/Error.hpp"
#include "grid/FArray.hpp"
#include "solid/SolidVars.hpp"

namespace cesf::solid {

namespace {

/// The 2^(D−1) pairs of cells across a corner in direction a, as offsets in a view's
/// linear index from the cell whose index is the corner's node index n (the corner
/// n + ½): pair m is (n + s_m, n + s_m + e_a), s_m running over the other directions'
/// 0/1 shifts with the first other direction in bit 0.
template <int D>
struct CornerPairs {
  static constexpr int kCount = 1 << (D - 1);
  std::ptrdiff_t lo[kCount], hi[kCount];
};

template <int D, class T>
CornerPairs<D> cornerPairs(int a, const ArrayView<T>& v) {
  const std::ptrdiff_t stride[3] = {1, v.sj, v.sk};
  CornerPairs<D> pr;
  for (int m = 0; m < CornerPairs<D>::kCount; ++m) {
    std::ptrdiff_t o = 0;
    int bit = 0;
    for (int b = 0; b < D; ++b) {
      if (b == a) continue;
      if ((m >> bit++) & 1) o += stride[b];
    }
    pr.lo[m] = o;
    pr.hi[m] = o + stride[a];
  }
  return pr;
}

/// ∂_a f at the corners n .. n + len − 1 of a row: the mean over the pairs across each
/// corner of (f(hi) − f(lo))/Δx_a, f pointing at the cell of the first corner's node
/// index (denom = 2^(D−1) Δx_a).
template <int D>
void cornerDerivativeRow(const Real* __restrict f, const CornerPairs<D>& pr, Real denom, int len,
                         Real* __restrict out) {
  for (int i = 0; i < len; ++i) {
    Real s = 0;
    for (int m = 0; m < CornerPairs<D>::kCount; ++m) s += f[i + pr.hi[m]] - f[i + pr.lo[m]];
    out[i] = s / denom;
  }
}

/// The correction on the valid cells of U where `keep(l, i, j, k)` holds (called once per
/// valid cell, i innermost).
template <int D, class Keep>
void curlCorrectionWhere(LevelData<D>& U, Real nu, Keep&& keep) {
  if (nu == 0 || D == 1) return;
  for (int d = 0; d < D; ++d) CESF_REQUIRE(U.ghost()[d] >= 1, "curlCorrection: U needs at least one ghost cell");
  const ProblemDomain<D>& dom = U.domain();
  Real h = dom.dx(0);
  for (int d = 1; d < D; ++d) h = std::min(h, dom.dx(d));
  const Real coef = nu * h * h;
  Real denom[3] = {0, 0, 0};
  for (int a = 0; a < D; ++a) denom[a] = CornerPairs<D>::kCount * dom.dx(a);
  FArray<D> omega;           // (scratch from box to box: Step 1 writes every value Step 2 reads)
  std::vector<Real> rows;    // 27 rows of derivatives ∂_α (·)_μβ, and one row of zeros
  for (int l = 0; l < U.numLocal(); ++l) {
    const Box<D> valid = U.validBox(l);
    const View u = U[l].view();
    const Box<D> nodes(valid.lo() - IntVect<D>::unit(), valid.hi());
    omega.reshape(nodes, 9);
    const View w = omega.view();
    int lo[3], hi[3];
    boxBounds3(nodes, lo, hi);
    const int len = hi[0] - lo[0] + 1;
    rows.assign(static_cast<std::size_t>(28) * static_cast<std::size_t>(len), 0.0);
    // d(α, μ, β): the row of ∂_α of entry (μ, β); the zero row for α ≥ D.
    const auto d = [&](int a, int mu, int beta) -> Real* {
      return rows.data() + static_cast<std::size_t>(a < D ? 9 * a + 3 * mu + beta : 27) * len;
    };
    CornerPairs<D> pu[3], pw[3];
    for (int a = 0; a < D; ++a) {
      pu[a] = cornerPairs<D>(a, u);
      pw[a] = cornerPairs<D>(a, w);
    }
    // Step 1. ω_μγ = ε_γαβ ∂_α g_μβ at the corners around the valid cells: node index n
    // is the corner (n + ½); nodes lo − 1 .. hi in each grid direction.
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int a = 0; a < D; ++a)
          for (int beta = 0; beta < 3; ++beta)
            for (int mu = 0; mu < 3; ++mu)
              cornerDerivativeRow<D>(u.rowAt(lo[0], j, k, UG + tensorEntry(mu, beta)), pu[a], denom[a], len,
                                     d(a, mu, beta));
        for (int mu = 0; mu < 3; ++mu) {
          Real* __restrict w0 = w.rowAt(lo[0], j, k, 3 * mu + 0);
          Real* __restrict w1 = w.rowAt(lo[0], j, k, 3 * mu + 1);
          Real* __restrict w2 = w.rowAt(lo[0], j, k, 3 * mu + 2);
          const Real *d12 = d(1, mu, 2), *d21 = d(2, mu, 1), *d20 = d(2, mu, 0), *d02 = d(0, mu, 2),
                     *d01 = d(0, mu, 1), *d10 = d(1, mu, 0);
          for (int i = 0; i < len; ++i) {
            w0[i] = d12[i] - d21[i];
            w1[i] = d20[i] - d02[i];
            w2[i] = d01[i] - d10[i];
          }
        }
      }
    // Step 2. (∇×ω_μ)_β = ε_βαγ ∂_α ω_μγ at the cell centres from the corners around
    // them (cell i lies between the nodes i − 1 and i), and g_μβ −= ν h² (∇×ω_μ)_β.
    int vlo[3], vhi[3];
    boxBounds3(valid, vlo, vhi);
    const int n = vhi[0] - vlo[0] + 1;
    for (int k = vlo[2]; k <= vhi[2]; ++k)
      for (int j = vlo[1]; j <= vhi[1]; ++j) {
        const int nj = j - (D > 1), nk = k - (D > 2);
        for (int a = 0; a < D; ++a)
          for (int c = 0; c < 9; ++c)
            cornerDerivativeRow<D>(w.rowAt(vlo[0] - 1, nj, nk, c), pw[a], denom[a], n, d(a, c / 3, c % 3));
        for (int i = 0; i < n; ++i) {
          if (!keep(l, vlo[0] + i, j, k)) continue;
          for (int mu = 0; mu < 3; ++mu) {
            const Real r[3] = {d(1, mu, 2)[i] - d(2, mu, 1)[i], d(2, mu, 0)[i] - d(0, mu, 2)[i],
                               d(0, mu, 1)[i] - d(1, mu, 0)[i]};
            for (int beta = 0; beta < 3; ++beta) u(vlo[0] + i, j, k, UG + tensorEntry(mu, beta)) -= coef * r[beta];
          }
        }
      }
  }
}

}  // namespace

template <int D>
void curlCorrection(LevelData<D>& U, Real nu) {
  curlCorrectionWhere<D>(U, nu, [](int, int, int, int) { return true; });
}

template <int D>
void curlCorrection(LevelData<D>& U, Real nu, const LevelData<D>& fractions, int comp, LevelData<D>& corrected) {
  for (int l = 0; l < corrected.numLocal(); ++l) corrected[l].setVal(0);
  if (nu == 0 || D == 1) return;
  for (int d = 0; d < D; ++d)
    CESF_REQUIRE(fractions.ghost()[d] >= 1, "curlCorrection: the fractions need at least one ghost cell");
  curlCorrectionWhere<D>(U, nu, [&](int l, int i, int j, int k) {
    const ConstView f = fractions[l].constView();
    const int r1 = D > 1 ? 1 : 0, r2 = D > 2 ? 1 : 0;
    for (int c = -r2; c <= r2; ++c)
      for (int b = -r1; b <= r1; ++b)
        for (int a = -1; a <= 1; ++a)
          if (f(i + a, j + b, k + c, comp) < 1) return false;
    corrected[l].view()(i, j, k, 0) = 1;
    return true;
  });
}

template void curlCorrection<1>(LevelData<1>&, Real);
template void curlCorrection<2>(LevelData<2>&, Real);
template void curlCorrection<3>(LevelData<3>&, Real);
template void curlCorrection<1>(LevelData<1>&, Real, const LevelData<1>&, int, LevelData<1>&);
template void curlCorrection<2>(LevelData<2>&, Real, const LevelData<2>&, int, LevelData<2>&);
template void curlCorrection<3>(LevelData<3>&, Real, const LevelData<3>&, int, LevelData<3>&);

}  // namespace cesf::solid
