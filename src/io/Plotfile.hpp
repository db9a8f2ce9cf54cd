#pragma once
/// \file Plotfile.hpp
/// \brief Plotfiles in the Chombo HDF5 layout (read natively by yt and VisIt),
/// written collectively with parallel HDF5 over MPI-IO, and a reader for tests and
/// restarts.
///
/// ## What is in the file
/// Root: `num_levels`, `num_components`, `component_<n>` (fixed-length ASCII),
/// `time`, `iteration`, `max_level`, `filetype = "VanillaAMRFileType"`, `prob_lo`;
/// group `Chombo_global` with `SpaceDim`. Group `level_<l>` per level: attributes
/// `dx`, `vec_dx`, `dt`, `time`, `ref_ratio` (this level to the next finer; 1 on the
/// finest), `prob_domain`, `is_periodic_<d>`, `cesf_index_shift`; datasets `boxes`,
/// `Processors` (owner rank of each box), `data:offsets=0` (int64, nboxes + 1) and
/// `data:datatype=0` (doubles: box after box in box order; in each box component 0,
/// 1, … over the box grown by the output ghost width, i fastest); subgroup
/// `data_attributes` with `comps`, `objectType`, `ghost` and `outputGhost`.
///
/// ## Coordinates
/// A Chombo file has no origin: yt places cell index i at [i dx, (i+1) dx) (it reads
/// only `dx` and the indices), VisIt at `prob_lo + i dx` (it reads the root
/// `prob_lo` and `vec_dx` when present). cesf domains have an arbitrary physical lower
/// corner `xlo` at index `lo` of the domain box, so the writer shifts the index space
/// in the file: in each direction d where `xlo_d / dx_d - lo_d` is an integer s_d (to
/// 1e-6 of a cell), every box and `prob_domain` of level l is written shifted by
/// s_d · R_l (R_l: the product of the refinement ratios of the coarser levels) and
/// `prob_lo_d = 0`; then yt and VisIt both show the true positions (to round-off).
/// In a direction where it is not an integer (a lower corner that is not a whole
/// number of cells from 0), no shift is applied and `prob_lo_d = xlo_d - lo_d dx_d`:
/// VisIt positions are right, yt positions are offset by `prob_lo_d` (a yt
/// limitation: it has no origin for Chombo data). The shift of each level is stored
/// in `level_<l>/cesf_index_shift` and `readPlotfile` removes it, so what it returns
/// is in the code's own index space. yt uses one `dx` for every direction: with
/// unequal cell sizes (`vec_dx` differs from `dx`) yt stretches the picture; VisIt
/// reads `vec_dx` and is right.

#include <array>
#include <string>
#include <vector>

#include "core/Real.hpp"
#include "grid/LevelData.hpp"

namespace cesf::io {

/// One level of a plotfile: its data (valid cells; and ghost cells if output with
/// ghosts — the caller fills them first with `exchange()` and the physical BCs), the
/// level's time step, and the refinement ratio from this level to the next finer
/// one (Chombo's `ref_ratio`; 1 on the finest level).
template <int D>
struct PlotLevel {
  const LevelData<D>* data = nullptr;
  Real dt = 0;
  int refRatio = 1;
};

/// Writes `levels` (level 0 first) with one name per component to `path`.
/// Collective over `mpi::comm()`: every rank calls it with the same arguments (the
/// layouts are replicated metadata); each rank writes the hyperslabs of its own
/// boxes of `data:datatype=0` in one collective MPI-IO write per level
/// (H5FD_MPIO_COLLECTIVE); a rank that owns no box takes part with empty selections.
/// `outputGhost` cells around every box are written (0: valid cells only; must not
/// exceed any level's ghost width). The file appears atomically (temporary name,
/// rename on rank 0 after every rank has closed it). Component names must be
/// non-empty printable ASCII; every level must have the same number of components
/// (= names.size()). Throws LogicError on inconsistent arguments (on every rank,
/// before any file is touched) and RunError on I/O failure.
template <int D>
void writePlotfile(const std::string& path, const std::vector<PlotLevel<D>>& levels,
                   const std::vector<std::string>& componentNames, Real time, long iteration, int outputGhost = 0);

/// Everything `readPlotfile` finds in a Chombo plotfile. Index triples and boxes are
/// padded to three directions with 0 (a box is {lo_0, lo_1, lo_2, hi_0, hi_1, hi_2},
/// inclusive), in the code's index space (the file's `cesf_index_shift` removed).
struct PlotfileContents {
  int spaceDim = 0;
  int numLevels = 0;
  std::vector<std::string> components;
  double time = 0;
  long iteration = 0;
  /// Root `prob_lo` (0 when absent).
  std::array<double, 3> probLo{0, 0, 0};
  /// Ghost width of the data in the file (level_0 `data_attributes/outputGhost`).
  std::array<int, 3> outputGhost{0, 0, 0};
  /// One refinement level.
  struct Level {
    double dx = 0, dt = 0, time = 0;
    /// Cell size per direction (`vec_dx`, or `dx` in every direction when absent).
    std::array<double, 3> vecDx{0, 0, 0};
    int refRatio = 1;
    std::vector<std::array<int, 6>> boxes;
    /// Per box: ncomp × cells of the box grown by `outputGhost`, component-major,
    /// i fastest (the file's order).
    std::vector<std::vector<double>> data;
    /// Owner rank of each box when written (`Processors`; empty when absent).
    std::vector<int> processors;
    std::array<int, 6> probDomain{0, 0, 0, 0, 0, 0};
    std::array<int, 3> periodic{0, 0, 0};
    /// The shift the writer added to the indices (0 when absent).
    std::array<int, 3> indexShift{0, 0, 0};
    /// Physical position of the lower corner of `probDomain` as VisIt shows it:
    /// prob_lo + (probDomain.lo + indexShift) · vecDx.
    std::array<double, 3> physicalLo{0, 0, 0};
  };
  std::vector<Level> levels;
};

/// Reads a Chombo-layout plotfile (serial HDF5; any rank may call it, alone or all
/// together). Throws RunError if the file is missing or not in the layout.
PlotfileContents readPlotfile(const std::string& path);

namespace detail {

/// A dimension-independent description of one level to write (built by the
/// template, written by the non-template HDF5 code). Boxes padded as in
/// PlotfileContents, already shifted into the file's index space.
struct PlotLevelDesc {
  double dx = 0, dt = 0, time = 0;
  std::array<double, 3> vecDx{0, 0, 0};
  int refRatio = 1;
  std::array<int, 6> probDomain{};
  std::array<int, 3> periodic{};
  std::array<int, 3> shift{};
  std::array<int, 3> dataGhost{};
  std::vector<std::array<int, 6>> boxes;
  std::vector<int> owners;
  /// nboxes + 1 offsets into `data:datatype=0`.
  std::vector<long long> offsets;
  /// This rank's contiguous ranges of `data:datatype=0` (start, count), increasing.
  std::vector<std::array<long long, 2>> localRanges;
  /// This rank's values for `localRanges`, concatenated.
  std::vector<double> localData;
};

/// The whole file to write.
struct PlotfileDesc {
  int spaceDim = 0;
  std::vector<std::string> components;
  double time = 0;
  long iteration = 0;
  std::array<double, 3> probLo{0, 0, 0};
  std::array<int, 3> outputGhost{0, 0, 0};
  std::vector<PlotLevelDesc> levels;
};

/// Collective: writes `desc` to `path` in the Chombo layout, atomically.
void writeChomboFile(const std::string& path, const PlotfileDesc& desc);

}  // namespace detail

}  // namespace cesf::io
