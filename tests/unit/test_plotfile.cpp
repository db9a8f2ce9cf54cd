// Unit tests of the Chombo-layout plotfile writer and reader, and of atomic writes.
#include <hdf5.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "grid/LevelData.hpp"
#include "io/AtomicFile.hpp"
#include "io/Plotfile.hpp"

using namespace cesf;
namespace fs = std::filesystem;

namespace {

std::string outDir() {
  const fs::path d = fs::path(CESF_BINARY_DIR) / "test_output" / "plotfile";
  fs::create_directories(d);
  return d.string();
}

/// The known value of component n at global cell (i, j, k) on level `lev`: distinct
/// for every cell, component and level, and not a short binary fraction.
Real known(int lev, int i, int j, int k, int n) {
  return 1000.0 * n + 100.0 * lev + i + 0.01 * j + 1e-4 * k + 1.0 / 7.0;
}

/// Sets every cell of every local FArray (ghost cells included) to `known`.
template <int D>
void fillKnown(LevelData<D>& ld, int lev) {
  for (int l = 0; l < ld.numLocal(); ++l) {
    View v = ld[l].view();
    for (int n = 0; n < ld.nComp(); ++n)
      forEachCell(ld[l].box(), [&](int i, int j, int k) { v(i, j, k, n) = known(lev, i, j, k, n); });
  }
}

/// What the file must hold for box `b` grown by `og`: component-major, i fastest.
template <int D>
std::vector<double> expectedBox(const Box<D>& b, int og, int ncomp, int lev) {
  std::vector<double> r;
  for (int n = 0; n < ncomp; ++n)
    forEachCell(grow(b, og), [&](int i, int j, int k) { r.push_back(known(lev, i, j, k, n)); });
  return r;
}

template <int D>
std::array<int, 6> padded(const Box<D>& b) {
  std::array<int, 6> r{0, 0, 0, 0, 0, 0};
  for (int d = 0; d < D; ++d) {
    r[d] = b.lo(d);
    r[3 + d] = b.hi(d);
  }
  return r;
}

/// A domain of n[d] cells with a cell size 0.5 and lower corner `lo`.
template <int D>
ProblemDomain<D> makeDomain(const std::array<int, 3>& n, Real xlo, bool periodic0) {
  IntVect<D> hi;
  std::array<bool, D> per{};
  std::array<Real, D> lo{}, dx{};
  for (int d = 0; d < D; ++d) {
    hi[d] = n[d] - 1;
    lo[d] = xlo;
    dx[d] = 0.5;
  }
  per[0] = periodic0;
  return ProblemDomain<D>(Box<D>(IntVect<D>::zero(), hi), per, lo, dx);
}

/// Writes a two-level file with multi-box levels and reads it back; every value,
/// box and attribute must come back exactly.
template <int D>
void roundTrip(int og) {
  const ProblemDomain<D> dom0 = makeDomain<D>({12, 8, 6}, 0.0, true);
  const BoxLayout<D> lay0(dom0, 4, 1);  // 3 x 2 x 2 boxes of 4 cells
  REQUIRE(lay0.size() >= 3);
  LevelData<D> ld0(lay0, 2, 2);
  fillKnown(ld0, 0);
  // Level 1: two boxes refining part of level 0 by 2.
  const ProblemDomain<D> dom1 = dom0.refined(2);
  IntVect<D> a0, a1, b0, b1;
  for (int d = 0; d < D; ++d) {
    a0[d] = 2; a1[d] = 5; b0[d] = 6; b1[d] = 9;
  }
  b0[0] = 8; b1[0] = 15;
  const BoxLayout<D> lay1(dom1, {Box<D>(a0, a1), Box<D>(b0, b1)}, {0, 0});
  LevelData<D> ld1(lay1, 2, IntVect<D>::uniform(og + 1));
  fillKnown(ld1, 1);

  const std::string path = outDir() + "/rt" + std::to_string(D) + "d_g" + std::to_string(og) + ".hdf5";
  std::vector<io::PlotLevel<D>> levels{{&ld0, 0.25, 2}, {&ld1, 0.125, 1}};
  io::writePlotfile<D>(path, levels, {"density", "energy"}, 1.5, 42, og);
  REQUIRE(fs::exists(path));
  CHECK_FALSE(fs::exists(path + ".tmp." + std::to_string(::getpid())));

  const io::PlotfileContents c = io::readPlotfile(path);
  CHECK(c.spaceDim == D);
  CHECK(c.numLevels == 2);
  CHECK(c.components == std::vector<std::string>{"density", "energy"});
  CHECK(c.time == 1.5);
  CHECK(c.iteration == 42);
  for (int d = 0; d < 3; ++d) {
    CHECK(c.outputGhost[d] == (d < D ? og : 0));
    CHECK(c.probLo[d] == 0.0);
  }
  REQUIRE(c.levels.size() == 2);
  const LevelData<D>* lds[2] = {&ld0, &ld1};
  for (int lev = 0; lev < 2; ++lev) {
    const auto& L = c.levels[lev];
    const BoxLayout<D>& lay = lds[lev]->layout();
    CHECK(L.dx == lay.domain().dx(0));
    CHECK(L.dt == (lev == 0 ? 0.25 : 0.125));
    CHECK(L.time == 1.5);
    CHECK(L.refRatio == (lev == 0 ? 2 : 1));
    CHECK(L.probDomain == padded(lay.domain().box()));
    for (int d = 0; d < 3; ++d) {
      CHECK(L.periodic[d] == (d == 0 ? 1 : 0));
      CHECK(L.indexShift[d] == 0);
      CHECK(L.physicalLo[d] == 0.0);
      CHECK(L.vecDx[d] == (d < D ? lay.domain().dx(d) : 0.0));
    }
    REQUIRE(static_cast<int>(L.boxes.size()) == lay.size());
    REQUIRE(L.data.size() == L.boxes.size());
    REQUIRE(L.processors.size() == L.boxes.size());
    for (int b = 0; b < lay.size(); ++b) {
      CHECK(L.boxes[b] == padded(lay.box(b)));
      CHECK(L.processors[b] == 0);
      const std::vector<double> e = expectedBox(lay.box(b), og, 2, lev);
      REQUIRE(L.data[b].size() == e.size());
      CHECK(L.data[b] == e);  // exact: doubles are copied, never computed
    }
  }
}

/// Reads a string attribute's HDF5 type class details: (fixed length?, size).
std::pair<bool, std::size_t> stringAttrKind(hid_t loc, const char* name) {
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  const bool fixed = H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) == 0;
  const std::size_t size = H5Tget_size(t);
  H5Tclose(t);
  H5Aclose(a);
  return {fixed, size};
}

/// The member names of a compound attribute or dataset type.
std::vector<std::string> memberNames(hid_t t) {
  std::vector<std::string> r;
  for (int m = 0; m < H5Tget_nmembers(t); ++m) {
    char* s = H5Tget_member_name(t, m);
    r.emplace_back(s);
    H5free_memory(s);
  }
  return r;
}

}  // namespace

TEST_CASE("Plotfile: 1D, 2D, 3D multi-box, two levels, round trip exact", "[io][plotfile]") {
  for (int og : {0, 1}) {
    roundTrip<1>(og);
    roundTrip<2>(og);
    roundTrip<3>(og);
  }
}

TEST_CASE("Plotfile: the layout details yt and VisIt depend on", "[io][plotfile]") {
  const ProblemDomain<3> dom = makeDomain<3>({8, 4, 4}, 0.0, false);
  const BoxLayout<3> lay(dom, 4, 1);
  LevelData<3> ld(lay, 2, 1);
  fillKnown(ld, 0);
  const std::string path = outDir() + "/layout3d.hdf5";
  io::writePlotfile<3>(path, {{&ld, 0.1, 1}}, {"rho", "fraction-0"}, 0.0, 0, 1);

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  // Component names: fixed-length ASCII strings (h5py hands yt bytes to decode).
  const auto [fixed, size] = stringAttrKind(f, "component_1");
  CHECK(fixed);
  CHECK(size == std::string("fraction-0").size() + 1);
  CHECK(stringAttrKind(f, "filetype").first);
  const hid_t g = H5Gopen2(f, "level_0", H5P_DEFAULT);
  {
    const hid_t a = H5Aopen(g, "prob_domain", H5P_DEFAULT);
    const hid_t t = H5Aget_type(a);
    CHECK(memberNames(t) == std::vector<std::string>{"lo_i", "lo_j", "lo_k", "hi_i", "hi_j", "hi_k"});
    CHECK(H5Tget_member_class(t, 0) == H5T_INTEGER);
    const hid_t mt = H5Tget_member_type(t, 0);
    CHECK(H5Tget_size(mt) == 4);
    H5Tclose(mt);
    H5Tclose(t);
    H5Aclose(a);
  }
  {
    const hid_t ds = H5Dopen2(g, "boxes", H5P_DEFAULT);
    const hid_t t = H5Dget_type(ds);
    CHECK(memberNames(t) == std::vector<std::string>{"lo_i", "lo_j", "lo_k", "hi_i", "hi_j", "hi_k"});
    H5Tclose(t);
    H5Dclose(ds);
  }
  {
    const hid_t ds = H5Dopen2(g, "data:offsets=0", H5P_DEFAULT);
    const hid_t t = H5Dget_type(ds);
    CHECK(H5Tget_class(t) == H5T_INTEGER);
    CHECK(H5Tget_size(t) == 8);
    const hid_t sp = H5Dget_space(ds);
    CHECK(H5Sget_simple_extent_npoints(sp) == lay.size() + 1);
    H5Sclose(sp);
    H5Tclose(t);
    H5Dclose(ds);
  }
  {
    const hid_t da = H5Gopen2(g, "data_attributes", H5P_DEFAULT);
    const hid_t a = H5Aopen(da, "outputGhost", H5P_DEFAULT);
    const hid_t t = H5Aget_type(a);
    CHECK(memberNames(t) == std::vector<std::string>{"intvecti", "intvectj", "intvectk"});
    H5Tclose(t);
    H5Aclose(a);
    H5Gclose(da);
  }
  for (const char* name : {"dx", "dt", "time", "ref_ratio", "is_periodic_0", "is_periodic_1", "is_periodic_2"})
    CHECK(H5Aexists(g, name) > 0);
  CHECK(H5Lexists(g, "Processors", H5P_DEFAULT) > 0);
  H5Gclose(g);
  for (const char* name : {"num_levels", "num_components", "time", "iteration", "filetype"}) CHECK(H5Aexists(f, name) > 0);
  // Nothing else at the root may look like a field to yt.
  const hid_t root = H5Gopen2(f, "/", H5P_DEFAULT);
  int fieldLike = 0;
  for (int i = 0; i < H5Aget_num_attrs(root); ++i) {
    const hid_t a = H5Aopen_by_idx(root, ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT, H5P_DEFAULT);
    char buf[256];
    H5Aget_name(a, sizeof buf, buf);
    const std::string n(buf);
    if (n.rfind("component", 0) == 0 || n.rfind("particle", 0) == 0) ++fieldLike;
    H5Aclose(a);
  }
  H5Gclose(root);
  CHECK(fieldLike == 2);
  H5Fclose(f);
}

TEST_CASE("Plotfile: lower corner off zero: index shift or prob_lo", "[io][plotfile]") {
  // x from -3 (= -6 cells of 0.5: an integer shift); y from 0.2 (0.4 cell: not).
  std::array<Real, 2> lo{-3.0, 0.2}, dx{0.5, 0.5};
  const ProblemDomain<2> dom(Box<2>({0, 0}, {7, 3}), {false, false}, lo, dx);
  const BoxLayout<2> lay(dom, 4, 1);
  LevelData<2> ld(lay, 1, 0);
  fillKnown(ld, 0);
  const ProblemDomain<2> dom1 = dom.refined(2);
  const BoxLayout<2> lay1(dom1, {Box<2>({4, 2}, {9, 5})}, {0});
  LevelData<2> ld1(lay1, 1, 0);
  fillKnown(ld1, 1);
  const std::string path = outDir() + "/shifted2d.hdf5";
  io::writePlotfile<2>(path, {{&ld, 0.1, 2}, {&ld1, 0.05, 1}}, {"q"}, 0.0, 3);
  const io::PlotfileContents c = io::readPlotfile(path);
  CHECK(c.probLo[0] == 0.0);
  CHECK(c.probLo[1] == 0.2);  // xlo - lo * dx with lo = 0: exact
  CHECK(c.levels[0].indexShift == std::array<int, 3>{-6, 0, 0});
  CHECK(c.levels[1].indexShift == std::array<int, 3>{-12, 0, 0});  // scaled by the ratio 2
  // The reader removes the shift: boxes come back in the code's index space.
  CHECK(c.levels[0].probDomain == std::array<int, 6>{0, 0, 0, 7, 3, 0});
  CHECK(c.levels[1].boxes[0] == std::array<int, 6>{4, 2, 0, 9, 5, 0});
  // The physical lower corner as a reader sees it, on both levels.
  for (int l = 0; l < 2; ++l) {
    CHECK(c.levels[l].physicalLo[0] == -3.0);  // -6 * 0.5 and -12 * 0.25 are exact
    CHECK(c.levels[l].physicalLo[1] == c.probLo[1]);
  }
  CHECK(c.levels[1].data[0] == expectedBox(lay1.box(0), 0, 1, 1));
}

TEST_CASE("Plotfile: inconsistent arguments are rejected before any file exists", "[io][plotfile]") {
  const ProblemDomain<2> dom = makeDomain<2>({4, 4, 1}, 0.0, false);
  const BoxLayout<2> lay(dom, 4, 1);
  LevelData<2> ld(lay, 2, 1);
  const std::string path = outDir() + "/bad.hdf5";
  fs::remove(path);
  CHECK_THROWS_AS(io::writePlotfile<2>(path, {{&ld, 0, 1}}, {"only-one"}, 0, 0), LogicError);
  CHECK_THROWS_AS(io::writePlotfile<2>(path, {{&ld, 0, 1}}, {"a", "b"}, 0, 0, 2), LogicError);  // ghost 1 < 2
  CHECK_THROWS_AS(io::writePlotfile<2>(path, {{nullptr, 0, 1}}, {"a", "b"}, 0, 0), LogicError);
  CHECK_THROWS_AS(io::writePlotfile<2>(path, {{&ld, 0, 1}}, {"a", ""}, 0, 0), LogicError);
  CHECK_FALSE(fs::exists(path));
  CHECK_THROWS_AS(io::writePlotfile<2>(outDir() + "/no/such/dir/x.hdf5", {{&ld, 0, 1}}, {"a", "b"}, 0, 0), RunError);
  CHECK_THROWS_AS(io::readPlotfile(outDir() + "/missing.hdf5"), RunError);
  // The message names the file and quotes HDF5's reason.
  CHECK_THROWS_WITH(io::readPlotfile(outDir() + "/missing.hdf5"),
                    Catch::Contains("missing.hdf5") && Catch::Contains("No such file"));
}

TEST_CASE("AtomicFile: write, replace, and no leftovers on failure", "[io][atomic]") {
  const std::string path = outDir() + "/atomic.txt";
  io::writeFileAtomic(path, "first\n");
  io::writeFileAtomic(path, "second line\n");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str() == "second line\n");
  CHECK_FALSE(fs::exists(path + ".tmp." + std::to_string(::getpid())));
  CHECK_THROWS_AS(io::writeFileAtomic(outDir() + "/no/such/dir/a.txt", "x"), RunError);

  // Collective helper on one rank: a failed commit publishes nothing.
  const std::string p2 = outDir() + "/collective.txt";
  fs::remove(p2);
  {
    io::CollectiveAtomicFile f(p2);
    std::ofstream(f.tempPath()) << "partial";
    CHECK_THROWS_AS(f.commit(false), RunError);
    CHECK_FALSE(fs::exists(f.tempPath()));
  }
  CHECK_FALSE(fs::exists(p2));
  {  // destroyed without commit: the temporary goes too
    io::CollectiveAtomicFile f(p2);
    std::ofstream(f.tempPath()) << "partial";
  }
  CHECK_FALSE(fs::exists(p2 + ".tmp." + std::to_string(::getpid())));
  {
    io::CollectiveAtomicFile f(p2);
    std::ofstream(f.tempPath()) << "whole";
    f.commit();
  }
  std::ifstream in2(p2);
  std::string s;
  in2 >> s;
  CHECK(s == "whole");
}
