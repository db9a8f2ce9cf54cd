// ELVIRA interface reconstruction (paper §3.1) on one core: calls per second of the 3D
// algorithm (5×5×5 stencils, 72–144 candidate planes; target >= 20 000 calls/s) and of
// the 2D one (3×3, 6–12 candidates), on pregenerated stencils of two kinds: random
// planes through the centre cell (isotropic and anisotropic cells), and balls whose
// surface crosses the centre cell, with radii in a range given in cells (2–8: barely
// resolved, every candidate far from the data; 8–32 and 32–128: resolved, many
// candidates nearly tied, the costly case for the pruned search). Plus the box loop
// reconstructInterfaces on a ball of radius 12 cells in a 32³ box (mixed cells/s).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "grid/Box.hpp"
#include "grid/FArray.hpp"
#include "interface/Elvira.hpp"
#include "interface/PlaneCell.hpp"

using namespace cesf;
using namespace cesf::interface;

namespace {

/// 512 stencils per set: more than the branch predictor can learn, few enough to stay
/// in cache (512 × 1 kB in 3D), so that the kernel is measured, not memory.
constexpr std::size_t kCount = 512;

template <int D>
int offsetOf(int c, int d) {
  for (int e = 0; e < d; ++e) c /= kElviraWidth<D>;
  return c % kElviraWidth<D> - kElviraRadius<D>;
}

template <int D>
RVec<D> randomUnit(std::mt19937& gen) {
  std::normal_distribution<Real> N;
  RVec<D> n;
  Real s = 0;
  for (int d = 0; d < D; ++d) {
    n[d] = N(gen);
    s += n[d] * n[d];
  }
  for (int d = 0; d < D; ++d) n[d] /= std::sqrt(s);
  return n;
}

/// A stencil of fractions and its cell size.
template <int D>
struct Case {
  FractionStencil<D> f;
  RVec<D> h;
};

/// Random planes through a random point of the centre cell.
template <int D>
std::vector<Case<D>> planeCases(bool aniso) {
  std::mt19937 gen(17 + aniso);
  std::uniform_real_distribution<Real> U(0, 1);
  std::vector<Case<D>> v;
  while (v.size() < kCount) {
    Case<D> c;
    for (int d = 0; d < D; ++d) c.h[d] = aniso ? 0.4 + 1.2 * U(gen) : 1.0;
    const RVec<D> n = randomUnit<D>(gen);
    Real alpha = 0;
    for (int d = 0; d < D; ++d) alpha += n[d] * U(gen) * c.h[d];
    for (int k = 0; k < kElviraCells<D>; ++k) {
      Real a = alpha;
      for (int d = 0; d < D; ++d) a -= n[d] * offsetOf<D>(k, d) * c.h[d];
      c.f[k] = volumeFraction<D>(n, a, c.h);
    }
    const Real fc = c.f[(kElviraCells<D> - 1) / 2];
    if (fc > 0 && fc < 1) v.push_back(c);
  }
  return v;
}

/// Balls of radius in [rmin, rmax] cells whose surface crosses the centre cell;
/// fractions by midpoint sampling (q^D points) of the cells the sphere cuts.
template <int D>
std::vector<Case<D>> ballCases(Real rmin, Real rmax) {
  std::mt19937 gen(29);
  std::uniform_real_distribution<Real> U(0, 1);
  const int q = D == 3 ? 12 : 48;
  std::vector<Case<D>> v;
  while (v.size() < kCount) {
    Case<D> c;
    for (int d = 0; d < D; ++d) c.h[d] = 1.0;
    const Real R = rmin + (rmax - rmin) * U(gen);
    const RVec<D> u = randomUnit<D>(gen);
    RVec<D> centre;
    for (int d = 0; d < D; ++d) centre[d] = U(gen) - R * u[d];
    for (int k = 0; k < kElviraCells<D>; ++k) {
      Real dc = 0;
      for (int d = 0; d < D; ++d) dc += std::pow(offsetOf<D>(k, d) + 0.5 - centre[d], 2);
      dc = std::sqrt(dc) - R;
      const Real halfDiag = 0.5 * std::sqrt(Real(D));
      if (std::abs(dc) >= halfDiag) {
        c.f[k] = dc < 0 ? 1 : 0;
        continue;
      }
      long in = 0, total = 0;
      const int nk = D >= 3 ? q : 1, nj = D >= 2 ? q : 1;
      for (int kk = 0; kk < nk; ++kk)
        for (int j = 0; j < nj; ++j)
          for (int i = 0; i < q; ++i) {
            const int idx[3] = {i, j, kk};
            Real r2 = 0;
            for (int d = 0; d < D; ++d) r2 += std::pow(offsetOf<D>(k, d) + (idx[d] + 0.5) / q - centre[d], 2);
            in += r2 <= R * R;
            ++total;
          }
      c.f[k] = Real(in) / Real(total);
    }
    const Real fc = c.f[(kElviraCells<D> - 1) / 2];
    if (fc > 0.01 && fc < 0.99) v.push_back(c);
  }
  return v;
}

template <int D>
void runCases(benchmark::State& state, const std::vector<Case<D>>& v) {
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(elvira<D>(v[k].f, v[k].h));
    k = (k + 1) % kCount;
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}

/// 3D, random planes; range(0) = 1 for anisotropic cells.
void BM_Elvira3D_Planes(benchmark::State& state) { runCases<3>(state, planeCases<3>(state.range(0) != 0)); }
BENCHMARK(BM_Elvira3D_Planes)->ArgName("aniso")->Arg(0)->Arg(1);

/// 3D, balls with radii in [range(0), range(1)] cells.
void BM_Elvira3D_Balls(benchmark::State& state) {
  runCases<3>(state, ballCases<3>(Real(state.range(0)), Real(state.range(1))));
}
BENCHMARK(BM_Elvira3D_Balls)->ArgNames({"rmin", "rmax"})->Args({2, 8})->Args({8, 32})->Args({32, 128});

/// 2D, random lines; range(0) = 1 for anisotropic cells.
void BM_Elvira2D_Lines(benchmark::State& state) { runCases<2>(state, planeCases<2>(state.range(0) != 0)); }
BENCHMARK(BM_Elvira2D_Lines)->ArgName("aniso")->Arg(0)->Arg(1);

/// 2D, disks with radii in [range(0), range(1)] cells.
void BM_Elvira2D_Disks(benchmark::State& state) {
  runCases<2>(state, ballCases<2>(Real(state.range(0)), Real(state.range(1))));
}
BENCHMARK(BM_Elvira2D_Disks)->ArgNames({"rmin", "rmax"})->Args({2, 8})->Args({8, 32});

/// reconstructInterfaces over a 32³ box holding a ball of radius 12 cells (fractions by
/// 8³-point sampling of the cut cells); items = mixed cells reconstructed.
void BM_ReconstructInterfaces3D(benchmark::State& state) {
  const int n = 32;
  const Box<3> box(IntVect<3>::zero(), IntVect<3>::uniform(n - 1));
  Box<3> ghosted = box;
  ghosted.grow(kElviraRadius<3>);
  FArray<3> frac(ghosted, 1, 0.0), planes(box, 4);
  const RVec<3> h{1, 1, 1};
  const Real R = 12, c0 = 0.5 * n + 0.21;
  long mixed = 0;
  forEachCell(ghosted, [&](int i, int j, int k) {
    const int q = 8;
    long in = 0;
    for (int a = 0; a < q; ++a)
      for (int b = 0; b < q; ++b)
        for (int e = 0; e < q; ++e) {
          const Real x = i + (a + 0.5) / q - c0, y = j + (b + 0.5) / q - c0, z = k + (e + 0.5) / q - c0;
          in += x * x + y * y + z * z <= R * R;
        }
    frac(IntVect<3>{i, j, k}) = Real(in) / (q * q * q);
    if (box.contains(IntVect<3>{i, j, k}) && in > 0 && in < q * q * q) ++mixed;
  });
  for (auto _ : state) {
    reconstructInterfaces<3>(frac, 0, box, h, planes);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()) * mixed);
  state.counters["mixed_cells"] = static_cast<double>(mixed);
}
BENCHMARK(BM_ReconstructInterfaces3D)->Unit(benchmark::kMillisecond);

}  // namespace
