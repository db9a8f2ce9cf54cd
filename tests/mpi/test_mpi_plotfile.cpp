// MPI tests of the collective plotfile writer and of line-outs (run on 1 and 2
// ranks): the file read back is the same whatever the distribution of the boxes,
// including layouts where a rank owns no box.
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "grid/LevelData.hpp"
#include "io/LineOut.hpp"
#include "io/Plotfile.hpp"
#include "parallel/Mpi.hpp"

using namespace cesf;
namespace fs = std::filesystem;

namespace {

std::string outDir() {
  const fs::path d = fs::path(CESF_BINARY_DIR) / "test_output" / ("mpi_plotfile_np" + std::to_string(mpi::size()));
  if (mpi::isRoot()) fs::create_directories(d);
  MPI_Barrier(mpi::comm());
  return d.string();
}

Real known(int i, int j, int k, int n) { return 1000.0 * n + i + 0.01 * j + 1e-4 * k + 1.0 / 3.0; }

template <int D>
void fillKnown(LevelData<D>& ld) {
  for (int l = 0; l < ld.numLocal(); ++l) {
    View v = ld[l].view();
    for (int n = 0; n < ld.nComp(); ++n)
      forEachCell(ld[l].box(), [&](int i, int j, int k) { v(i, j, k, n) = known(i, j, k, n); });
  }
}

template <int D>
ProblemDomain<D> domain(const std::array<int, 3>& n) {
  IntVect<D> hi;
  std::array<bool, D> per{};
  std::array<Real, D> lo{}, dx{};
  for (int d = 0; d < D; ++d) {
    hi[d] = n[d] - 1;
    lo[d] = -1.0;
    dx[d] = 0.25;
  }
  return ProblemDomain<D>(Box<D>(IntVect<D>::zero(), hi), per, lo, dx);
}

/// Writes the same data twice — all boxes on rank 0 (what one rank writes), and
/// distributed with `owners` — and checks that the files read back the same.
template <int D>
void compareDistributions(const std::string& tag, const BoxLayout<D>& distributed, int og) {
  const int nb = distributed.size();
  const BoxLayout<D> onRoot(distributed.domain(), distributed.boxes(), std::vector<int>(nb, 0));
  LevelData<D> a(onRoot, 3, 1), b(distributed, 3, 1);
  fillKnown(a);
  fillKnown(b);
  const std::string dir = outDir();
  const std::string pa = dir + "/" + tag + "_root.hdf5", pb = dir + "/" + tag + "_dist.hdf5";
  io::writePlotfile<D>(pa, {{&a, 0.5, 1}}, {"u", "v", "w"}, 2.0, 7, og);
  io::writePlotfile<D>(pb, {{&b, 0.5, 1}}, {"u", "v", "w"}, 2.0, 7, og);
  // Every rank reads both (serial HDF5) after the collective writes returned.
  const io::PlotfileContents ca = io::readPlotfile(pa), cb = io::readPlotfile(pb);
  REQUIRE(ca.levels.size() == 1);
  REQUIRE(cb.levels.size() == 1);
  const auto &la = ca.levels[0], &lb = cb.levels[0];
  CHECK(la.boxes == lb.boxes);
  CHECK(la.probDomain == lb.probDomain);
  CHECK(la.indexShift == lb.indexShift);
  CHECK(lb.indexShift[0] == -4);  // xlo = -1 = -4 cells of 0.25
  CHECK(ca.outputGhost == cb.outputGhost);
  REQUIRE(la.data.size() == static_cast<std::size_t>(nb));
  CHECK(la.data == lb.data);  // bitwise the same values
  REQUIRE(lb.processors.size() == static_cast<std::size_t>(nb));
  for (int i = 0; i < nb; ++i) {
    CHECK(lb.processors[i] == distributed.owner(i));
    // And the values are the known ones (not just equal to each other).
    std::vector<double> e;
    for (int n = 0; n < 3; ++n)
      forEachCell(grow(distributed.box(i), og), [&](int x, int y, int z) { e.push_back(known(x, y, z, n)); });
    CHECK(lb.data[i] == e);
  }
}

}  // namespace

TEST_CASE("MPI plotfile: same contents for any distribution, ranks without boxes", "[mpi][io][plotfile]") {
  const int np = mpi::size();
  SECTION("2D, many boxes, Morton distribution") {
    const ProblemDomain<2> dom = domain<2>({12, 8, 1});
    compareDistributions<2>("many2d", BoxLayout<2>(dom, 4, np), 1);
  }
  SECTION("3D, one box owned by the last rank (rank 0 owns none when np > 1)") {
    const ProblemDomain<3> dom = domain<3>({6, 4, 4});
    compareDistributions<3>("one3d", BoxLayout<3>(dom, {dom.box()}, {np - 1}), 0);
  }
  SECTION("1D, boxes interleaved over ranks (non-contiguous file ranges)") {
    const ProblemDomain<1> dom = domain<1>({16, 1, 1});
    std::vector<Box<1>> boxes;
    std::vector<int> owners;
    for (int b = 0; b < 4; ++b) {
      boxes.emplace_back(IntVect<1>{4 * b}, IntVect<1>{4 * b + 3});
      owners.push_back(b % np);
    }
    compareDistributions<1>("interleaved1d", BoxLayout<1>(dom, boxes, owners), 1);
  }
}

TEST_CASE("MPI line-out: the root gathers every point from every rank", "[mpi][io][lineout]") {
  const int np = mpi::size();
  const ProblemDomain<2> dom = domain<2>({16, 4, 1});
  const BoxLayout<2> lay(dom, 4, np);  // 4 boxes along x
  LevelData<2> ld(lay, 3, 0);
  fillKnown(ld);
  // Along x through the centres of row j = 1, one point per cell centre.
  const io::LineOutSamples s = io::sampleLineOut(ld, {-1.0 + 0.125, -1.0 + 0.375, 0}, {3.0 - 0.125, -1.0 + 0.375, 0}, 16);
  if (mpi::isRoot()) {
    std::set<int> hit;
    for (int p = 0; p < 16; ++p) {
      REQUIRE(s.box[p] >= 0);
      hit.insert(s.box[p]);
      CHECK(s.cells[p] == std::array<int, 3>{p, 1, 0});
      for (int n = 0; n < 3; ++n) CHECK(s.values[p * 3 + n] == known(p, 1, 0, n));
    }
    CHECK(static_cast<int>(hit.size()) == lay.size());
  }
  const std::string path = outDir() + "/line.csv";
  io::writeLineOut(path, ld, {"u", "v", "w"}, {-1.0, -0.5, 0}, {3.0, -0.5, 0}, 9, 1.0);
  CHECK(fs::exists(path));  // on every rank, after the collective call returned
}
