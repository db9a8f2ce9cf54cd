// Writes two sample plotfiles for the yt round-trip test — 2D (24 x 16 cells, 6
// boxes, valid cells only) and 3D (12 x 8 x 6 cells, 12 boxes, one ghost layer in the
// file) — each with two components that are known functions of the cell centre and
// a lower corner away from the origin, plus `samples.json` listing what was written:
// geometry, field names and every valid-cell value (%.17g, i fastest).
// Usage: write_sample_plotfile OUTDIR   (on any number of MPI ranks)
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "grid/LevelData.hpp"
#include "io/AtomicFile.hpp"
#include "io/Plotfile.hpp"
#include "parallel/Mpi.hpp"

using namespace cesf;

namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// The two fields, functions of the cell centre x (a 3-vector).
Real density(const std::array<Real, 3>& x) { return 1.0 + 0.5 * x[0] - 0.25 * x[1] + 2.0 * x[2]; }
Real pressure(const std::array<Real, 3>& x) { return std::sin(x[0]) * std::cos(2.0 * x[1]) + std::exp(0.1 * x[2]); }

/// Writes one sample and returns its JSON object (complete on rank 0).
template <int D>
std::string writeSample(const std::string& dir, const std::string& name, const IntVect<D>& cells,
                        const std::array<Real, D>& xlo, Real dx, int maxBox, int outputGhost) {
  std::array<bool, D> per{};
  std::array<Real, D> h{};
  h.fill(dx);
  const ProblemDomain<D> dom(Box<D>(IntVect<D>::zero(), cells - IntVect<D>::unit()), per, xlo, h);
  const BoxLayout<D> lay(dom, maxBox, mpi::size());
  LevelData<D> ld(lay, 2, outputGhost);
  for (int l = 0; l < ld.numLocal(); ++l) {
    View v = ld[l].view();
    forEachCell(ld[l].box(), [&](int i, int j, int k) {  // ghosts too: the same functions outside
      const auto x = dom.cellCentre(i, j, k);
      v(i, j, k, 0) = density(x);
      v(i, j, k, 1) = pressure(x);
    });
  }
  const Real time = 0.75;
  io::writePlotfile<D>(dir + "/" + name, {{&ld, 0.01, 1}}, {"density", "pressure"}, time, 12, outputGhost);
  const FArray<D> all = gatherToRoot(ld);
  if (!mpi::isRoot()) return {};
  std::string j = "{\"file\": \"" + name + "\", \"dim\": " + std::to_string(D) + ", \"num_boxes\": " +
                  std::to_string(lay.size()) + ", \"output_ghost\": " + std::to_string(outputGhost) +
                  ", \"time\": " + num(time) + ", \"dx\": " + num(dx) + ", \"domain_dimensions\": [";
  for (int d = 0; d < D; ++d) j += (d ? ", " : "") + std::to_string(cells[d]);
  j += "], \"left_edge\": [";
  for (int d = 0; d < D; ++d) j += (d ? ", " : "") + num(xlo[d]);
  j += "], \"fields\": [\"density\", \"pressure\"], \"values\": {";
  const ConstView v = all.view();
  for (int n = 0; n < 2; ++n) {
    j += std::string(n ? ", " : "") + (n == 0 ? "\"density\": [" : "\"pressure\": [");
    bool first = true;
    forEachCell(dom.box(), [&](int i, int jj, int k) {
      if (!first) j += ',';
      j += num(v(i, jj, k, n));
      first = false;
    });
    j += "]";
  }
  j += "}}";
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  mpi::Environment env(&argc, &argv);
  if (argc != 2) {
    if (mpi::isRoot()) std::cerr << "usage: write_sample_plotfile OUTDIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  try {
    if (mpi::isRoot()) std::filesystem::create_directories(dir);
    MPI_Barrier(mpi::comm());
    // 2D: lower corner (-1.5, 0.25) = (-12, 2) cells of 0.125: positions exact in yt.
    const std::string a = writeSample<2>(dir, "sample2d.hdf5", IntVect<2>{24, 16}, {-1.5, 0.25}, 0.125, 8, 0);
    // 3D: lower corner (0, -1, 0.5) = (0, -4, 2) cells of 0.25; one ghost layer.
    const std::string b = writeSample<3>(dir, "sample3d.hdf5", IntVect<3>{12, 8, 6}, {0.0, -1.0, 0.5}, 0.25, 4, 1);
    if (mpi::isRoot()) io::writeFileAtomic(dir + "/samples.json", "{\"samples\": [" + a + ",\n" + b + "]}\n");
  } catch (const std::exception& e) {
    std::cerr << "write_sample_plotfile: " << e.what() << "\n";
    MPI_Abort(mpi::comm(), 1);
  }
  return 0;
}
