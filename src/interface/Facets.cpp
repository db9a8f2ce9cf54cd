/// \file Facets.cpp
/// \brief FacetSet, the gathering of the ranks' facets on rank 0, and the VTK and
/// gnuplot writers (see Facets.hpp).

#include "interface/Facets.hpp"

#include <mpi.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <numeric>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::interface {

// ---------------------------------------------------------------------------------
// FacetSet

void FacetSet::requireDim(int d) {
  CESF_REQUIRE(d >= 1 && d <= 3, "FacetSet: dimension must be 1, 2 or 3");
  if (dim == 0) dim = d;
  CESF_REQUIRE(dim == d, "FacetSet: polygons of " + std::to_string(d) + "D cells added to a set of " +
                             std::to_string(dim) + "D ones");
}

void FacetSet::addPolygon(const std::array<Real, 3>* x, int count, int phaseIndex, Real cellFraction,
                          const std::array<int, 3>& cellIndex, FacetKind what) {
  CESF_REQUIRE(dim != 0, "FacetSet::addPolygon before the dimension is set (requireDim)");
  CESF_REQUIRE(dim == 3 ? count >= 3 : count == dim, "FacetSet::addPolygon: vertex count does not match the dimension");
  const auto first = static_cast<std::int64_t>(points.size());
  for (int q = 0; q < count; ++q) {
    points.push_back(x[q]);
    indices.push_back(first + q);
  }
  offsets.push_back(static_cast<std::int64_t>(indices.size()));
  phase.push_back(phaseIndex);
  fraction.push_back(cellFraction);
  cell.push_back(cellIndex);
  kind.push_back(static_cast<int>(what));
}

namespace {
/// Capacity for `extra` more elements, at least doubling when it has to grow.
template <typename V>
void growFor(V& v, std::size_t extra) {
  const std::size_t need = v.size() + extra;
  if (need > v.capacity()) v.reserve(std::max(need, 2 * v.capacity()));
}
}  // namespace

void FacetSet::reserveMore(std::size_t polygons, std::size_t vertices) {
  growFor(points, vertices);
  growFor(indices, vertices);
  growFor(offsets, polygons);
  growFor(phase, polygons);
  growFor(fraction, polygons);
  growFor(cell, polygons);
  growFor(kind, polygons);
}

void FacetSet::append(const FacetSet& other) {
  if (other.numPolygons() == 0) return;
  requireDim(other.dim);
  const auto shift = static_cast<std::int64_t>(points.size());
  const std::int64_t base = offsets.back();
  points.insert(points.end(), other.points.begin(), other.points.end());
  for (std::int64_t i : other.indices) indices.push_back(i + shift);
  for (std::size_t p = 1; p < other.offsets.size(); ++p) offsets.push_back(base + other.offsets[p]);
  phase.insert(phase.end(), other.phase.begin(), other.phase.end());
  fraction.insert(fraction.end(), other.fraction.begin(), other.fraction.end());
  cell.insert(cell.end(), other.cell.begin(), other.cell.end());
  kind.insert(kind.end(), other.kind.begin(), other.kind.end());
}

void FacetSet::clear() { *this = FacetSet{}; }

void FacetSet::validate() const {
  CESF_REQUIRE(!offsets.empty() && offsets.front() == 0, "FacetSet: offsets must start with 0");
  const std::size_t np = numPolygons();
  CESF_REQUIRE(phase.size() == np && fraction.size() == np && cell.size() == np && kind.size() == np,
               "FacetSet: one phase, fraction, cell and kind per polygon");
  CESF_REQUIRE(static_cast<std::size_t>(offsets.back()) == indices.size(), "FacetSet: offsets do not end at indices.size()");
  CESF_REQUIRE(np == 0 || (dim >= 1 && dim <= 3), "FacetSet: polygons without a dimension");
  for (std::size_t p = 0; p < np; ++p) {
    const int nv = numVertices(p);
    CESF_REQUIRE(dim == 3 ? nv >= 3 : nv == dim,
                 "FacetSet: polygon " + std::to_string(p) + " has " + std::to_string(nv) + " vertices in " +
                     std::to_string(dim) + "D");
  }
  for (std::int64_t i : indices)
    CESF_REQUIRE(i >= 0 && static_cast<std::size_t>(i) < points.size(), "FacetSet: point index out of range");
}

// ---------------------------------------------------------------------------------
// Gathering

namespace {

/// Integers per polygon in the gather buffer: vertex count, phase, kind, i, j, k.
constexpr int kIntsPerPolygon = 6;

/// MPI counts are int: a buffer larger than that cannot be gathered in one call.
int checkedCount(std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw RunError(std::string("facets: too many ") + what + " to gather on one rank");
  return static_cast<int>(n);
}

/// Gathers a vector of T (as MPI type `type`) from every rank on rank 0, in rank order.
template <typename T>
std::vector<T> gatherOnRoot(const std::vector<T>& mine, MPI_Datatype type, const char* what) {
  MPI_Comm comm = mpi::comm();
  const int np = mpi::size(), me = mpi::rank();
  int count = checkedCount(mine.size(), what);
  std::vector<int> counts(me == 0 ? np : 0), displs(me == 0 ? np : 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<T> all;
  std::size_t total = 0;
  if (me == 0) {
    for (int r = 0; r < np; ++r) {
      displs[r] = checkedCount(total, what);
      total += static_cast<std::size_t>(counts[r]);
    }
    checkedCount(total, what);
    all.resize(std::max<std::size_t>(total, 1));  // never a null receive buffer
  }
  MPI_Gatherv(mine.data(), count, type, all.data(), counts.data(), displs.data(), type, 0, comm);
  all.resize(total);
  return all;
}

}  // namespace

FacetSet gatherFacets(const FacetSet& local) {
  // Step 1. Every rank's set is valid, and the dimension is the same on every rank that
  // has polygons; both found collectively, so that all ranks throw together.
  std::string invalid;
  try {
    local.validate();
  } catch (const LogicError& e) {
    invalid = e.what();
  }
  const int myDim = invalid.empty() && local.numPolygons() > 0 ? local.dim : 0;
  int probe[2] = {invalid.empty() ? 1 : 0, myDim > 0 ? myDim : INT_MAX}, lows[2] = {0, 0}, maxDim = 0;
  MPI_Allreduce(probe, lows, 2, MPI_INT, MPI_MIN, mpi::comm());
  MPI_Allreduce(&myDim, &maxDim, 1, MPI_INT, MPI_MAX, mpi::comm());
  if (lows[0] == 0)
    throw LogicError(invalid.empty() ? "gatherFacets: another rank holds an invalid FacetSet" : invalid);
  CESF_REQUIRE(maxDim == 0 || lows[1] == maxDim, "gatherFacets: the ranks hold facets of different dimensions");

  // Step 2. Serialize: per polygon its integers, and its fraction then its vertices.
  std::vector<long long> ints;
  std::vector<double> reals;
  ints.reserve(local.numPolygons() * kIntsPerPolygon);
  reals.reserve(local.numPolygons() + 3 * local.indices.size());
  for (std::size_t p = 0; p < local.numPolygons(); ++p) {
    const int nv = local.numVertices(p);
    ints.insert(ints.end(), {nv, local.phase[p], local.kind[p], local.cell[p][0], local.cell[p][1], local.cell[p][2]});
    reals.push_back(local.fraction[p]);
    for (int q = 0; q < nv; ++q) {
      const std::array<Real, 3>& x = local.vertex(p, q);
      reals.insert(reals.end(), x.begin(), x.end());
    }
  }
  const std::vector<long long> allInts = gatherOnRoot(ints, MPI_LONG_LONG, "polygons");
  const std::vector<double> allReals = gatherOnRoot(reals, MPI_DOUBLE, "vertices");
  FacetSet out;
  if (!mpi::isRoot()) return out;

  // Step 3. Locate every polygon's record, then order them by cell (k, j, i) and phase;
  // the stable sort keeps the order of appending within a cell.
  const std::size_t np = allInts.size() / kIntsPerPolygon;
  std::vector<std::size_t> realStart(np);
  for (std::size_t p = 0, r = 0; p < np; ++p) {
    realStart[p] = r;
    r += 1 + 3 * static_cast<std::size_t>(allInts[p * kIntsPerPolygon]);
  }
  std::vector<std::size_t> order(np);
  std::iota(order.begin(), order.end(), std::size_t(0));
  auto key = [&](std::size_t p) {
    const long long* a = allInts.data() + p * kIntsPerPolygon;
    return std::array<long long, 4>{a[5], a[4], a[3], a[1]};
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });

  // Step 4. Rebuild the set in that order.
  if (np > 0) out.requireDim(maxDim);
  std::vector<std::array<Real, 3>> x;
  for (std::size_t p : order) {
    const long long* a = allInts.data() + p * kIntsPerPolygon;
    const int nv = static_cast<int>(a[0]);
    const double* r = allReals.data() + realStart[p];
    x.resize(static_cast<std::size_t>(nv));
    for (int q = 0; q < nv; ++q) x[q] = {r[1 + 3 * q], r[2 + 3 * q], r[3 + 3 * q]};
    out.addPolygon(x.data(), nv, static_cast<int>(a[1]), r[0],
                   {static_cast<int>(a[3]), static_cast<int>(a[4]), static_cast<int>(a[5])},
                   static_cast<FacetKind>(a[2]));
  }
  return out;
}

// ---------------------------------------------------------------------------------
// Formatting

namespace {

/// Appends the shortest decimal form of v that reads back exactly.
void appendNumber(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void appendInt(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

/// One vertex line of the gnuplot file: x y z phase fraction kind i j k.
void appendGnuplotVertex(std::string& out, const FacetSet& s, std::size_t p, int q) {
  const std::array<Real, 3>& x = s.vertex(p, q);
  for (int d = 0; d < 3; ++d) {
    appendNumber(out, x[d]);
    out += ' ';
  }
  appendInt(out, s.phase[p]);
  out += ' ';
  appendNumber(out, s.fraction[p]);
  out += ' ';
  appendInt(out, s.kind[p]);
  for (int d = 0; d < 3; ++d) {
    out += ' ';
    appendInt(out, s.cell[p][d]);
  }
  out += '\n';
}

/// Collective: gathers `local`, formats it on rank 0 with `format` and writes it
/// atomically; every rank learns whether that worked.
template <typename Format>
void writeGathered(const std::string& path, const FacetSet& local, Format format) {
  const FacetSet all = gatherFacets(local);
  int ok = 1;
  std::string err;
  if (mpi::isRoot()) {
    try {
      io::writeFileAtomic(path, format(all));
    } catch (const std::exception& e) {
      ok = 0;
      err = e.what();
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, mpi::comm());
  if (!ok) throw RunError(mpi::isRoot() ? err : "facet file '" + path + "' could not be written");
}

}  // namespace

std::string formatVtkPolyData(const FacetSet& set) {
  set.validate();
  const std::size_t np = set.numPolygons();
  std::string out;
  out.reserve(128 + set.points.size() * 60 + set.indices.size() * 8 + np * 40);
  out += "# vtk DataFile Version 3.0\n";
  out += "cesf PLIC facets (";
  out += std::to_string(set.dim);
  out += "D cells): kind 0 = interface facet, 1 = truncated cell face\n";
  out += "ASCII\nDATASET POLYDATA\n";
  out += "POINTS " + std::to_string(set.points.size()) + " double\n";
  for (const std::array<Real, 3>& x : set.points) {
    appendNumber(out, x[0]);
    out += ' ';
    appendNumber(out, x[1]);
    out += ' ';
    appendNumber(out, x[2]);
    out += '\n';
  }
  if (np == 0) return out;
  // Cells: the section by dimension; size = the number of integers that follow.
  const char* section = set.dim == 3 ? "POLYGONS" : (set.dim == 2 ? "LINES" : "VERTICES");
  out += std::string(section) + ' ' + std::to_string(np) + ' ' + std::to_string(np + set.indices.size()) + '\n';
  for (std::size_t p = 0; p < np; ++p) {
    appendInt(out, set.numVertices(p));
    for (std::int64_t i = set.offsets[p]; i < set.offsets[p + 1]; ++i) {
      out += ' ';
      appendInt(out, set.indices[static_cast<std::size_t>(i)]);
    }
    out += '\n';
  }
  out += "CELL_DATA " + std::to_string(np) + '\n';
  out += "SCALARS phase int 1\nLOOKUP_TABLE default\n";
  for (int v : set.phase) {
    appendInt(out, v);
    out += '\n';
  }
  out += "SCALARS fraction double 1\nLOOKUP_TABLE default\n";
  for (Real v : set.fraction) {
    appendNumber(out, v);
    out += '\n';
  }
  out += "SCALARS kind int 1\nLOOKUP_TABLE default\n";
  for (int v : set.kind) {
    appendInt(out, v);
    out += '\n';
  }
  out += "FIELD FieldData 1\ncell 3 " + std::to_string(np) + " int\n";
  for (const std::array<int, 3>& c : set.cell) {
    appendInt(out, c[0]);
    out += ' ';
    appendInt(out, c[1]);
    out += ' ';
    appendInt(out, c[2]);
    out += '\n';
  }
  return out;
}

std::string formatGnuplotPolygons(const FacetSet& set) {
  set.validate();
  const std::size_t np = set.numPolygons();
  std::string out;
  out.reserve(512 + (set.indices.size() + np) * 90);
  out += "# cesf PLIC facets of " + std::to_string(set.dim) + "D cells: " + std::to_string(np) +
         " polygons, one block of vertex lines each, blank line between blocks\n";
  out += "# columns: x y z phase fraction kind i j k   (kind 0 = interface facet, 1 = truncated cell face;\n";
  out += "#          fraction = the cell's volume fraction of the phase; i j k = the cell's index)\n";
  if (set.dim == 3) {
    out += "# 3D, first vertex repeated at the end: set pm3d depthorder; splot 'file' with polygons\n";
    out += "# by kind (gnuplot 5.4: with a using spec the colour is fc, without it lc):\n";
    out += "#   splot 'file' using ($6 == 0 ? $1 : NaN):2:3 with polygons fs solid fc rgb 'orange', \\\n";
    out += "#         ''     using ($6 == 1 ? $1 : NaN):2:3 with polygons fs solid fc rgb 'grey'\n";
  }
  else if (set.dim == 2)
    out += "# 2D segments: plot 'file' using 1:2 with lines\n";
  else
    out += "# 1D points: plot 'file' using 1:5 with points\n";
  for (std::size_t p = 0; p < np; ++p) {
    if (p > 0) out += '\n';
    const int nv = set.numVertices(p);
    for (int q = 0; q < nv; ++q) appendGnuplotVertex(out, set, p, q);
    if (set.dim == 3) appendGnuplotVertex(out, set, p, 0);
  }
  return out;
}

void writeVtkPolyData(const std::string& path, const FacetSet& local) {
  writeGathered(path, local, [](const FacetSet& s) { return formatVtkPolyData(s); });
}

void writeGnuplotPolygons(const std::string& path, const FacetSet& local) {
  writeGathered(path, local, [](const FacetSet& s) { return formatGnuplotPolygons(s); });
}

}  // namespace cesf::interface
