// Plane–cell geometry kernels of the volume-of-fluid interface on one core: the analytic
// inverse planeAlpha (the intercept from a volume fraction, called for every candidate
// plane of ELVIRA, target >= 10 million calls per second) and the forward volumeFraction
// (called for every cell of the 5x5x5 sum-of-squares error), on pregenerated random
// normals, anisotropic cells and fractions; plus the clipped hexahedron of the advection.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "interface/PlaneCell.hpp"

using namespace cesf;
using namespace cesf::interface;

namespace {

/// 65536 random cases (normal in [-1,1]^3, cell sizes in [0.5, 2], fraction or intercept
/// uniform over the cell): a power of two so the index wraps with a mask, large enough
/// that the branch predictor cannot learn the sequence (4096 cases ran 2-3x faster, i.e.
/// were partly learnt), read in order so that the prefetcher hides the memory.
struct Cases {
  static constexpr std::size_t kCount = 1 << 16;
  std::vector<RVec<3>> n, h;
  std::vector<Real> frac, alpha;

  Cases() : n(kCount), h(kCount), frac(kCount), alpha(kCount) {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<Real> u(-1, 1), s(0.5, 2), f(0, 1);
    for (std::size_t k = 0; k < kCount; ++k) {
      for (int i = 0; i < 3; ++i) {
        n[k][i] = u(rng);
        h[k][i] = s(rng);
      }
      frac[k] = f(rng);
      alpha[k] = planeAlpha<3>(n[k], f(rng), h[k]);
    }
  }
};

/// planeAlpha<3>: intercept from a volume fraction.
void BM_PlaneAlpha3D(benchmark::State& state) {
  const Cases c;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planeAlpha<3>(c.n[k], c.frac[k], c.h[k]));
    k = (k + 1) & (Cases::kCount - 1);
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_PlaneAlpha3D);

/// volumeFraction<3>: volume fraction below a plane.
void BM_VolumeFraction3D(benchmark::State& state) {
  const Cases c;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(volumeFraction<3>(c.n[k], c.alpha[k], c.h[k]));
    k = (k + 1) & (Cases::kCount - 1);
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_VolumeFraction3D);

/// planeAlpha<2>: the 2D inverse.
void BM_PlaneAlpha2D(benchmark::State& state) {
  const Cases c;
  std::size_t k = 0;
  for (auto _ : state) {
    const RVec<2> n{c.n[k][0], c.n[k][1]}, h{c.h[k][0], c.h[k][1]};
    benchmark::DoNotOptimize(planeAlpha<2>(n, c.frac[k], h));
    k = (k + 1) & (Cases::kCount - 1);
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_PlaneAlpha2D);

/// volumeBelow of a hexahedron (6 clipped tetrahedra), the unit of the flux volumes.
void BM_HexVolumeBelow(benchmark::State& state) {
  const Cases c;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto tets = hexSimplices(boxCorners<3>(RVec<3>{0, 0, 0}, c.h[k]));
    benchmark::DoNotOptimize(volumeBelow<3>(tets, c.n[k], c.alpha[k]));
    k = (k + 1) & (Cases::kCount - 1);
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_HexVolumeBelow);

}  // namespace
