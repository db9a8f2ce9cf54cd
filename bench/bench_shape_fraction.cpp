// Initial volume fractions from deck shapes (Shape::exactFraction) on one core: the
// paper's notched block (Fig. 5) on its 100^3 grid of 0.1 (target: a small part of a
// 10-minute run, < 2 s), and curved shapes on the same grid at the default tolerance.
// Each iteration computes the fraction of every cell of the grid.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "setup/Shape.hpp"

using namespace cesf::setup;

namespace {

/// The sum of the fractions of the n^3 cells of edge h from the origin.
double gridFractions(const Shape& s, int n, double h) {
  double sum = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        sum += s.exactFraction({i * h, j * h, k * h}, {(i + 1) * h, (j + 1) * h, (k + 1) * h}, 3);
  return sum;
}

/// The 3 x 4 x 5 block with four 1 x 1 x 1 notches off its +z side, corners off the grid.
std::unique_ptr<Shape> notchedBlock() {
  const Point o{3.0317, 3.1234, 2.2777};
  std::vector<std::unique_ptr<Shape>> p;
  p.push_back(std::make_unique<BoxShape>(o, Point{o[0] + 3, o[1] + 4, o[2] + 5}));
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const Point lo{o[0] + 2 * a, o[1] + 3 * b, o[2] + 4};
      p.push_back(std::make_unique<BoxShape>(lo, Point{lo[0] + 1, lo[1] + 1, lo[2] + 1}));
    }
  return std::make_unique<Csg>(Csg::Op::Difference, std::move(p));
}

void runGrid(benchmark::State& state, const Shape& s) {
  const int n = 100;
  for (auto _ : state) benchmark::DoNotOptimize(gridFractions(s, n, 0.1));
  state.SetItemsProcessed(static_cast<long>(state.iterations()) * n * n * n);  // cells
}

/// The notched block, exact (polyhedral inclusion–exclusion).
void BM_NotchedBlock100(benchmark::State& state) {
  const auto s = notchedBlock();
  runGrid(state, *s);
}
BENCHMARK(BM_NotchedBlock100)->Unit(benchmark::kMillisecond);

/// A sphere of radius 3 (about 17 000 cut cells), tolerance 1e-10.
void BM_Sphere100(benchmark::State& state) {
  const Sphere s({5.01, 4.98, 5.003}, 3.0);
  runGrid(state, s);
}
BENCHMARK(BM_Sphere100)->Unit(benchmark::kMillisecond);

/// A tilted finite cylinder of radius 1.5 and length 4 (lateral surface and rims).
void BM_Cylinder100(benchmark::State& state) {
  const Cylinder s({3.1, 2.9, 3.05}, {1.0, 1.1, 0.9}, 1.5, 4.0);
  runGrid(state, s);
}
BENCHMARK(BM_Cylinder100)->Unit(benchmark::kMillisecond);

}  // namespace
