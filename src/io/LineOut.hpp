#pragma once
/// \file LineOut.hpp
/// \brief Line-outs: the fields of a level sampled at equally spaced points of a
/// segment, written as CSV for gnuplot (`set datafile separator ","`).
///
/// Sampling rule: a point takes the cell-average value of the cell that contains it;
/// a point on a cell face (to 1e-10 of a cell) belongs to the upper cell, except on
/// the upper face of the domain, where it clamps into the last cell (so a segment
/// may end exactly on the domain boundary). A point further than that outside the
/// domain is an InputError. For D < 3 the coordinates beyond D are carried into the
/// output (and into the arc length) but do not select cells. A point that no box of
/// the level covers (a partial, refined level) gets NaN values.

#include <array>
#include <string>
#include <vector>

#include "core/Real.hpp"
#include "grid/LevelData.hpp"

namespace cesf::io {

/// The samples of one line-out, complete on the root rank (rank 0).
struct LineOutSamples {
  int npoints = 0;
  int ncomp = 0;
  /// Sample positions (3-vectors) and arc lengths from the start.
  std::vector<std::array<Real, 3>> points;
  std::vector<Real> s;
  /// The containing cell of each point (padded with 0) and the global index of the
  /// box that holds it (-1 when no box of the level covers it).
  std::vector<std::array<int, 3>> cells;
  std::vector<int> box;
  /// values[p * ncomp + n]: component n at point p (NaN when box[p] == -1).
  std::vector<Real> values;
};

/// Samples `npoints` (>= 1; 1 means the start point only) equally spaced points from
/// `start` to `end` inclusive. Collective over `mpi::comm()`: each rank samples the
/// points in its own boxes' valid cells, and the root gathers them. The result is
/// complete on rank 0 only (other ranks get the points and cells, no values).
template <int D>
LineOutSamples sampleLineOut(const LevelData<D>& ld, const std::array<Real, 3>& start, const std::array<Real, 3>& end,
                             int npoints);

/// Samples as `sampleLineOut` and writes `path` (atomically, from rank 0) as CSV: a
/// `# ` comment header (time, segment, sampling rule), then the column names
/// `s,x,y,z,<names...>`, then one row per point with every number in `%.17g`.
/// `names` (one per component, no commas or line breaks) label the value columns.
/// Collective.
template <int D>
void writeLineOut(const std::string& path, const LevelData<D>& ld, const std::vector<std::string>& names,
                  const std::array<Real, 3>& start, const std::array<Real, 3>& end, int npoints, Real time);

/// The CSV text of a line-out (what `writeLineOut` writes on the root).
std::string formatLineOutCsv(const LineOutSamples& samples, const std::vector<std::string>& names,
                             const std::array<Real, 3>& start, const std::array<Real, 3>& end, Real time);

}  // namespace cesf::io
