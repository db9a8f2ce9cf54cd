// MPI tests of the collective facet writers (run on 1 and 2 ranks): the VTK and gnuplot
// files written from distributed boxes are byte for byte those of the whole set
// appended on one rank, including ranks that own no box; the dimension check is
// collective.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "grid/LevelData.hpp"
#include "interface/Facets.hpp"
#include "parallel/Mpi.hpp"

using namespace cesf;
using namespace cesf::interface;
namespace fs = std::filesystem;

namespace {

std::string outDir() {
  const fs::path d = fs::path(CESF_BINARY_DIR) / "test_output" / ("mpi_facets_np" + std::to_string(mpi::size()));
  if (mpi::isRoot()) fs::create_directories(d);
  MPI_Barrier(mpi::comm());
  return d.string();
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The plane n·x <= alpha in the cells of `box`, in local coordinates, and the exact
/// fractions.
void fillPlane(const ProblemDomain<3>& dom, const Box<3>& box, FArray<3>& planes, FArray<3>& frac) {
  const RVec<3> n{0.36, -0.48, 0.8};
  const Real alpha = 0.3;
  View pv = planes.view(), fv = frac.view();
  forEachCell(box, [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    Real a = alpha;
    for (int d = 0; d < 3; ++d) {
      a -= n[d] * dom.faceCoord(d, idx[d]);
      pv(i, j, k, d) = n[d];
    }
    pv(i, j, k, 3) = a;
    fv(i, j, k, 0) = volumeFraction<3>(n, a, dom.dx());
  });
}

/// The outlines of the cells of `boxes` of `layout` owned here.
FacetSet localOutlines(const BoxLayout<3>& layout) {
  LevelData<3> planes(layout, 4, IntVect<3>::zero()), frac(layout, 1, IntVect<3>::zero());
  FacetSet s;
  for (int l = 0; l < planes.numLocal(); ++l) {
    fillPlane(layout.domain(), planes.validBox(l), planes[l], frac[l]);
    appendCellOutlines<3>(planes.validBox(l), planes[l], frac[l], 0, layout.domain(), 1, s);
  }
  return s;
}

}  // namespace

TEST_CASE("MPI facets: files from distributed boxes equal the whole set's", "[mpi][interface][facets]") {
  const int np = mpi::size(), me = mpi::rank();
  const ProblemDomain<3> dom(Box<3>(IntVect<3>::zero(), IntVect<3>{7, 5, 9}), {false, false, false}, {-1, -1, -1},
                             {0.25, 0.25, 0.25});
  // The reference: every cell appended on rank 0 alone, as one box.
  const BoxLayout<3> onRoot(dom, {dom.box()}, {0});
  const FacetSet whole = localOutlines(onRoot);
  const FacetSet sorted = gatherFacets(whole);
  std::string refVtk, refGnuplot;
  if (me == 0) {
    REQUIRE(sorted.numPolygons() > 50);
    refVtk = formatVtkPolyData(sorted);
    refGnuplot = formatGnuplotPolygons(sorted);
  }
  const std::string dir = outDir();
  SECTION("many boxes over all ranks") {
    const FacetSet mine = localOutlines(BoxLayout<3>(dom, 4, np));
    writeVtkPolyData(dir + "/many.vtk", mine);
    writeGnuplotPolygons(dir + "/many.gnuplot", mine);
    if (me == 0) {
      CHECK(slurp(dir + "/many.vtk") == refVtk);
      CHECK(slurp(dir + "/many.gnuplot") == refGnuplot);
    }
  }
  SECTION("one box on the last rank (rank 0 holds nothing when np > 1)") {
    const FacetSet mine = localOutlines(BoxLayout<3>(dom, {dom.box()}, {np - 1}));
    writeVtkPolyData(dir + "/last.vtk", mine);
    CHECK(fs::exists(dir + "/last.vtk"));  // on every rank after the collective call
    if (me == 0) CHECK(slurp(dir + "/last.vtk") == refVtk);
  }
  SECTION("dimension mismatch is found on every rank") {
    FacetSet mine;
    const std::array<Real, 3> seg[2] = {{0, 0, 0}, {1, 0, 0}};
    const std::array<Real, 3> tri[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    if (me == np - 1) {
      mine.requireDim(2);
      mine.addPolygon(seg, 2, 0, 0.5, {0, 0, 0}, FacetKind::Interface);
    } else {
      mine.requireDim(3);
      mine.addPolygon(tri, 3, 0, 0.5, {0, 0, 0}, FacetKind::Interface);
    }
    if (np > 1)
      CHECK_THROWS_AS(gatherFacets(mine), LogicError);
    else
      CHECK(gatherFacets(mine).numPolygons() == 1);
  }
}
