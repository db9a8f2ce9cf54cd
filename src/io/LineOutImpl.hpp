#pragma once
/// \file LineOutImpl.hpp
/// \brief Definitions of the line-out sampler and writer.

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/LineOut.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::io {

template <int D>
LineOutSamples sampleLineOut(const LevelData<D>& ld, const std::array<Real, 3>& start, const std::array<Real, 3>& end,
                             int npoints) {
  CESF_REQUIRE(npoints >= 1, "line-out: npoints must be at least 1");
  const ProblemDomain<D>& dom = ld.domain();
  const int nc = ld.nComp();
  LineOutSamples out;
  out.npoints = npoints;
  out.ncomp = nc;
  Real len2 = 0;
  for (int d = 0; d < 3; ++d) len2 += (end[d] - start[d]) * (end[d] - start[d]);
  const Real len = std::sqrt(len2);

  // Positions and containing cells: the same on every rank.
  constexpr Real kFaceTol = 1e-10;  // in cells: a point this close to a face is on it
  for (int p = 0; p < npoints; ++p) {
    const Real f = npoints == 1 ? Real(0) : Real(p) / Real(npoints - 1);
    std::array<Real, 3> x = start;
    if (p == npoints - 1 && npoints > 1) x = end;
    else
      for (int d = 0; d < 3; ++d) x[d] = start[d] + f * (end[d] - start[d]);
    std::array<int, 3> cell{0, 0, 0};
    for (int d = 0; d < D; ++d) {
      const Real t = (x[d] - dom.xlo(d)) / dom.dx(d);
      const int n = dom.box().size(d);
      if (t < -kFaceTol || t > n + kFaceTol)
        throw InputError("line-out point (" + std::to_string(x[0]) + ", " + std::to_string(x[1]) + ", " +
                         std::to_string(x[2]) + ") lies outside the domain in direction " + std::to_string(d));
      int i = static_cast<int>(std::floor(t + kFaceTol));
      i = std::clamp(i, 0, n - 1);
      cell[d] = i + dom.box().lo(d);
    }
    out.points.push_back(x);
    out.s.push_back(f * len);
    out.cells.push_back(cell);
  }

  // Local sampling: records (point, box, values...).
  const int width = 2 + nc;
  std::vector<double> mine;
  for (int p = 0; p < npoints; ++p) {
    IntVect<D> iv;
    for (int d = 0; d < D; ++d) iv[d] = out.cells[p][d];
    for (int l = 0; l < ld.numLocal(); ++l) {
      if (!ld.validBox(l).contains(iv)) continue;
      mine.push_back(p);
      mine.push_back(ld.globalIndex(l));
      for (int n = 0; n < nc; ++n) mine.push_back(ld[l](iv, n));
      break;
    }
  }

  // Gather on the root.
  MPI_Comm comm = mpi::comm();
  const int np = mpi::size(), me = mpi::rank();
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(me == 0 ? np : 0), displs(me == 0 ? np : 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<double> all;
  if (me == 0) {
    int total = 0;
    for (int r = 0; r < np; ++r) {
      displs[r] = total;
      total += counts[r];
    }
    all.resize(std::max(total, 1));
  }
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, comm);
  out.box.assign(npoints, -1);
  if (me == 0) {
    out.values.assign(static_cast<std::size_t>(npoints) * nc, std::numeric_limits<Real>::quiet_NaN());
    const std::size_t nrec = (displs.empty() ? 0 : static_cast<std::size_t>(displs.back() + counts.back())) / width;
    for (std::size_t r = 0; r < nrec; ++r) {
      const double* rec = all.data() + r * width;
      const int p = static_cast<int>(rec[0]);
      out.box[p] = static_cast<int>(rec[1]);
      for (int n = 0; n < nc; ++n) out.values[static_cast<std::size_t>(p) * nc + n] = rec[2 + n];
    }
  }
  return out;
}

template <int D>
void writeLineOut(const std::string& path, const LevelData<D>& ld, const std::vector<std::string>& names,
                  const std::array<Real, 3>& start, const std::array<Real, 3>& end, int npoints, Real time) {
  CESF_REQUIRE(static_cast<int>(names.size()) == ld.nComp(), "line-out: one name per component is needed");
  for (const std::string& n : names)
    CESF_REQUIRE(!n.empty() && n.find_first_of(",\n\r") == std::string::npos,
                 "line-out: column name '" + n + "' is empty or holds a comma or line break");
  const LineOutSamples s = sampleLineOut(ld, start, end, npoints);
  int ok = 1;
  std::string err;
  if (mpi::isRoot()) {
    try {
      writeFileAtomic(path, formatLineOutCsv(s, names, start, end, time));
    } catch (const std::exception& e) {
      ok = 0;
      err = e.what();
    }
  }
  // Every rank learns whether the file was written, so all fail together.
  MPI_Bcast(&ok, 1, MPI_INT, 0, mpi::comm());
  if (!ok) throw RunError(mpi::isRoot() ? err : "line-out '" + path + "' could not be written");
}

}  // namespace cesf::io
