// Unit tests of line-outs: the cell lookup (faces, the domain end), values of a
// known linear field, coverage of every box, and the CSV file.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/Error.hpp"
#include "grid/LevelData.hpp"
#include "io/LineOut.hpp"

using namespace cesf;
namespace fs = std::filesystem;

namespace {

/// A linear field of the position: its cell average is its value at the centre.
Real linear(const std::array<Real, 3>& x, int n) { return (n + 1) * (2.0 + 3.0 * x[0] - 5.0 * x[1] + 7.0 * x[2]); }

template <int D>
void fillLinear(LevelData<D>& ld) {
  const ProblemDomain<D>& dom = ld.domain();
  for (int l = 0; l < ld.numLocal(); ++l) {
    View v = ld[l].view();
    for (int n = 0; n < ld.nComp(); ++n)
      forEachCell(ld[l].box(), [&](int i, int j, int k) { v(i, j, k, n) = linear(dom.cellCentre(i, j, k), n); });
  }
}

/// A domain of `n` cells per direction over [xlo, xlo + 1) (dx = 1/n: not a binary
/// fraction for n = 12, so face positions carry round-off).
template <int D>
ProblemDomain<D> unitDomain(int n, Real xlo) {
  std::array<bool, D> per{};
  std::array<Real, D> lo{}, dx{};
  for (int d = 0; d < D; ++d) {
    lo[d] = xlo;
    dx[d] = 1.0 / n;
  }
  return ProblemDomain<D>(Box<D>(IntVect<D>::zero(), IntVect<D>::uniform(n - 1)), per, lo, dx);
}

/// For every box, a line along x through the centre of the box's lowest cell in the
/// other directions, spanning the domain with one point per face (npoints = n + 1):
/// every point lies on a face (or the domain's ends), so each tests the face rule.
template <int D>
void everyBoxFound() {
  const int n = 12;
  const Real xlo = -0.5;
  const ProblemDomain<D> dom = unitDomain<D>(n, xlo);
  const BoxLayout<D> lay(dom, 4, 1);
  LevelData<D> ld(lay, 2, 1);
  fillLinear(ld);
  std::set<int> hit;
  for (int b = 0; b < lay.size(); ++b) {
    const std::array<Real, 3> c = dom.cellCentre(lay.box(b).lo(0), D > 1 ? lay.box(b).lo(1) : 0, D > 2 ? lay.box(b).lo(2) : 0);
    std::array<Real, 3> start = c, end = c;
    start[0] = dom.xlo(0);
    end[0] = dom.xlo(0) + dom.length(0);
    const io::LineOutSamples s = io::sampleLineOut(ld, start, end, n + 1);
    REQUIRE(s.npoints == n + 1);
    for (int p = 0; p <= n; ++p) {
      // Expected cell: the face p belongs to the cell above it; the last face clamps.
      const int i = std::min(p, n - 1);
      CHECK(s.cells[p][0] == i);
      REQUIRE(s.box[p] >= 0);
      hit.insert(s.box[p]);
      IntVect<D> iv;
      for (int d = 0; d < D; ++d) iv[d] = s.cells[p][d];
      CHECK(lay.box(s.box[p]).contains(iv));
      const std::array<Real, 3> xc = dom.cellCentre(i, s.cells[p][1], s.cells[p][2]);
      for (int m = 0; m < 2; ++m) CHECK(s.values[p * 2 + m] == linear(xc, m));  // a copy of the cell value: exact
      CHECK(s.s[p] == Approx(p * (1.0 / n)).epsilon(1e-14));  // s = (p/n) * 1: a few ulps
    }
  }
  CHECK(static_cast<int>(hit.size()) == lay.size());
}

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> r;
  for (std::string l; std::getline(in, l);) r.push_back(l);
  return r;
}

}  // namespace

TEST_CASE("LineOut: every box is found, faces belong to the upper cell (1D, 2D, 3D)", "[io][lineout]") {
  everyBoxFound<1>();
  everyBoxFound<2>();
  everyBoxFound<3>();
}

TEST_CASE("LineOut: diagonal through cell corners on a linear field", "[io][lineout]") {
  // 16 x 8 cells of 0.125 x 0.125 over [-1, 1] x [0.5, 1.5]: the diagonal's 17 points
  // sit on x faces and, every other one, on y faces.
  std::array<Real, 2> lo{-1.0, 0.5}, dx{0.125, 0.125};
  const ProblemDomain<2> dom(Box<2>({0, 0}, {15, 7}), {false, false}, lo, dx);
  const BoxLayout<2> lay(dom, 4, 1);
  LevelData<2> ld(lay, 2, 0);
  fillLinear(ld);
  const io::LineOutSamples s = io::sampleLineOut(ld, {-1.0, 0.5, 0.0}, {1.0, 1.5, 0.0}, 17);
  for (int m = 0; m <= 16; ++m) {
    const int i = std::min(m, 15), j = std::min(m / 2, 7);
    CHECK(s.cells[m] == std::array<int, 3>{i, j, 0});
    for (int c = 0; c < 2; ++c) CHECK(s.values[m * 2 + c] == linear(dom.cellCentre(i, j, 0), c));
  }
  CHECK(s.points[16] == std::array<Real, 3>{1.0, 1.5, 0.0});  // the end point exactly
  CHECK(s.s[16] == Approx(std::sqrt(5.0)).epsilon(1e-15));    // |(2, 1)|: round-off of sqrt
  // A point outside the domain is an input error.
  CHECK_THROWS_AS(io::sampleLineOut(ld, {-1.0, 0.5, 0.0}, {1.1, 1.5, 0.0}, 5), InputError);
}

TEST_CASE("LineOut: a partial level gives NaN where no box covers the point", "[io][lineout]") {
  const ProblemDomain<1> dom = unitDomain<1>(8, 0.0);
  const BoxLayout<1> lay(dom, {Box<1>({0}, {3})}, {0});
  LevelData<1> ld(lay, 1, 0);
  fillLinear(ld);
  const io::LineOutSamples s = io::sampleLineOut(ld, {0.0625, 0, 0}, {0.9375, 0, 0}, 8);  // the 8 centres
  for (int p = 0; p < 8; ++p) {
    CHECK(s.cells[p][0] == p);
    if (p < 4) {
      CHECK(s.box[p] == 0);
      CHECK(s.values[p] == linear(dom.cellCentre(p, 0, 0), 0));
    } else {
      CHECK(s.box[p] == -1);
      CHECK(std::isnan(s.values[p]));
    }
  }
}

TEST_CASE("LineOut: CSV header, columns and full-precision rows", "[io][lineout]") {
  const ProblemDomain<2> dom = unitDomain<2>(12, 0.0);
  const BoxLayout<2> lay(dom, 4, 1);
  LevelData<2> ld(lay, 2, 0);
  fillLinear(ld);
  const fs::path dir = fs::path(CESF_BINARY_DIR) / "test_output" / "lineout";
  fs::create_directories(dir);
  const std::string path = (dir / "line.csv").string();
  const std::array<Real, 3> a{0.01, 0.3, 0.0}, b{0.97, 0.71, 0.0};
  const double time = 0.1 + 0.2;  // not short in decimal: needs all 17 digits
  io::writeLineOut(path, ld, {"rho", "p"}, a, b, 25, time);
  const io::LineOutSamples s = io::sampleLineOut(ld, a, b, 25);

  const std::vector<std::string> lines = readLines(path);
  std::size_t h = 0;
  while (h < lines.size() && lines[h].rfind("# ", 0) == 0) ++h;
  REQUIRE(h >= 2);
  bool timeFound = false;
  for (std::size_t i = 0; i < h; ++i) timeFound |= lines[i] == "# time = 0.30000000000000004";
  CHECK(timeFound);
  REQUIRE(lines.size() == h + 1 + 25);
  CHECK(lines[h] == "s,x,y,z,rho,p");
  for (int p = 0; p < 25; ++p) {
    std::stringstream row(lines[h + 1 + p]);
    std::vector<double> v;
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
    REQUIRE(v.size() == 6);
    CHECK(v[0] == s.s[p]);  // %.17g round-trips a double exactly
    for (int d = 0; d < 3; ++d) CHECK(v[1 + d] == s.points[p][d]);
    CHECK(v[4] == s.values[p * 2]);
    CHECK(v[5] == s.values[p * 2 + 1]);
  }
  CHECK_FALSE(fs::exists(path + ".tmp"));
  CHECK_THROWS_AS(io::writeLineOut(path, ld, {"a,b", "c"}, a, b, 3, 0.0), LogicError);
}
