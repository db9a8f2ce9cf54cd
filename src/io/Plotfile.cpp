// The HDF5 half of the Chombo-layout plotfile: the collective writer of a
// dimension-independent description, and the serial reader.
#include <hdf5.h>

#include <exception>
#include <utility>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Plotfile.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::io {

namespace {

/// An HDF5 identifier closed by the right function when it goes out of scope.
class H5Id {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Id() = default;
  H5Id(hid_t id, Closer c) : id_(id), close_(c) {}
  H5Id(H5Id&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
  H5Id& operator=(H5Id&& o) noexcept {
    reset();
    id_ = std::exchange(o.id_, -1);
    close_ = o.close_;
    return *this;
  }
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  ~H5Id() { reset(); }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  /// Closes now, reporting failure (the file close is where buffered data goes out).
  herr_t close() {
    herr_t r = 0;
    if (id_ >= 0 && close_) r = close_(id_);
    id_ = -1;
    return r;
  }

 private:
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

/// While alive, HDF5 does not print its error stack to stderr: failures become
/// RunErrors that quote the innermost HDF5 message instead.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// The most specific message on HDF5's error stack (then clears the stack).
std::string hdf5Reason() {
  std::string r;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &r);
  H5Eclear2(H5E_DEFAULT);
  return r;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  const std::string why = hdf5Reason();
  throw RunError("plotfile '" + file + "': " + what + (why.empty() ? "" : " (" + why + ")"));
}

H5Id check(hid_t id, H5Id::Closer c, const std::string& file, const std::string& what) {
  if (id < 0) fail(file, what);
  return H5Id(id, c);
}
void check(herr_t r, const std::string& file, const std::string& what) {
  if (r < 0) fail(file, what);
}

const char* const kAxes = "ijk";
const char* const kRealAxes[3] = {"x", "y", "z"};

/// Chombo's box type: compound `lo_i, lo_j[, lo_k], hi_i, hi_j[, hi_k]` of int32,
/// laid out in memory as int[2 dim].
H5Id boxType(int dim) {
  H5Id t(H5Tcreate(H5T_COMPOUND, 2 * dim * sizeof(int)), H5Tclose);
  for (int s = 0; s < 2; ++s)
    for (int d = 0; d < dim; ++d) {
      const std::string name = std::string(s == 0 ? "lo_" : "hi_") + kAxes[d];
      H5Tinsert(t, name.c_str(), (s * dim + d) * sizeof(int), H5T_NATIVE_INT);
    }
  return t;
}
/// Chombo's IntVect type: compound `intvecti, intvectj[, intvectk]` of int32.
H5Id intVectType(int dim) {
  H5Id t(H5Tcreate(H5T_COMPOUND, dim * sizeof(int)), H5Tclose);
  for (int d = 0; d < dim; ++d) {
    const std::string name = std::string("intvect") + kAxes[d];
    H5Tinsert(t, name.c_str(), d * sizeof(int), H5T_NATIVE_INT);
  }
  return t;
}
/// Chombo's RealVect type: compound `x, y[, z]` of doubles.
H5Id realVectType(int dim) {
  H5Id t(H5Tcreate(H5T_COMPOUND, dim * sizeof(double)), H5Tclose);
  for (int d = 0; d < dim; ++d) H5Tinsert(t, kRealAxes[d], d * sizeof(double), H5T_NATIVE_DOUBLE);
  return t;
}

/// Packs a padded box into Chombo's int[2 dim] order.
void unpadBox(const std::array<int, 6>& b, int dim, int* out) {
  for (int d = 0; d < dim; ++d) {
    out[d] = b[d];
    out[dim + d] = b[3 + d];
  }
}

// ---- writing -------------------------------------------------------------------

/// Writes attributes; in parallel HDF5 every rank makes the same calls with the
/// same values (attributes are metadata, written collectively).
class AttrWriter {
 public:
  AttrWriter(hid_t loc, const std::string& file) : loc_(loc), file_(file) {}
  void raw(const char* name, hid_t type, const void* value) {
    H5Id space = check(H5Screate(H5S_SCALAR), H5Sclose, file_, "dataspace");
    H5Id a = check(H5Acreate2(loc_, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file_,
                   std::string("cannot create attribute ") + name);
    check(H5Awrite(a, type, value), file_, std::string("cannot write attribute ") + name);
  }
  void integer(const char* name, int v) { raw(name, H5T_NATIVE_INT, &v); }
  void real(const char* name, double v) { raw(name, H5T_NATIVE_DOUBLE, &v); }
  /// A fixed-length, NUL-terminated ASCII string (yt decodes bytes, not str).
  void string(const char* name, const std::string& v) {
    H5Id t(H5Tcopy(H5T_C_S1), H5Tclose);
    check(H5Tset_size(t, v.size() + 1), file_, "string type");
    check(H5Tset_strpad(t, H5T_STR_NULLTERM), file_, "string type");
    check(H5Tset_cset(t, H5T_CSET_ASCII), file_, "string type");
    raw(name, t, v.c_str());
  }

 private:
  hid_t loc_;
  const std::string& file_;
};

/// Collective write of a small 1-D dataset that rank 0 holds in full.
void writeSmallDataset(hid_t loc, const char* name, hid_t type, hsize_t n, const void* buf, hid_t dxpl,
                       const std::string& file) {
  H5Id space = check(H5Screate_simple(1, &n, nullptr), H5Sclose, file, "dataspace");
  H5Id ds = check(H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose, file,
                  std::string("cannot create dataset ") + name);
  H5Id mem = check(H5Screate_simple(1, &n, nullptr), H5Sclose, file, "dataspace");
  if (!mpi::isRoot()) {
    check(H5Sselect_none(space), file, "selection");
    check(H5Sselect_none(mem), file, "selection");
  }
  check(H5Dwrite(ds, type, mem, space, dxpl, buf), file, std::string("cannot write dataset ") + name);
}

void writeLevel(hid_t fileId, int l, const detail::PlotfileDesc& desc, hid_t dxpl, const std::string& file) {
  const detail::PlotLevelDesc& lv = desc.levels[l];
  const int dim = desc.spaceDim;
  const std::string gname = "level_" + std::to_string(l);
  H5Id g = check(H5Gcreate2(fileId, gname.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, file,
                 "cannot create group " + gname);
  AttrWriter a(g, file);
  a.real("dx", lv.dx);
  H5Id rv = realVectType(dim);
  a.raw("vec_dx", rv, lv.vecDx.data());
  a.real("dt", lv.dt);
  a.real("time", lv.time);
  a.integer("ref_ratio", lv.refRatio);
  H5Id bt = boxType(dim);
  int pd[6];
  unpadBox(lv.probDomain, dim, pd);
  a.raw("prob_domain", bt, pd);
  for (int d = 0; d < dim; ++d) a.integer(("is_periodic_" + std::to_string(d)).c_str(), lv.periodic[d]);
  H5Id iv = intVectType(dim);
  a.raw("cesf_index_shift", iv, lv.shift.data());

  const hsize_t nb = lv.boxes.size();
  std::vector<int> boxes(2 * dim * nb);
  for (hsize_t b = 0; b < nb; ++b) unpadBox(lv.boxes[b], dim, boxes.data() + 2 * dim * b);
  writeSmallDataset(g, "boxes", bt, nb, boxes.data(), dxpl, file);
  writeSmallDataset(g, "Processors", H5T_NATIVE_INT, nb, lv.owners.data(), dxpl, file);
  writeSmallDataset(g, "data:offsets=0", H5T_NATIVE_LLONG, nb + 1, lv.offsets.data(), dxpl, file);

  // The field data: every rank its own hyperslabs, in one collective write.
  const hsize_t total = static_cast<hsize_t>(lv.offsets.back());
  H5Id fspace = check(H5Screate_simple(1, &total, nullptr), H5Sclose, file, "dataspace");
  H5Id ds = check(H5Dcreate2(g, "data:datatype=0", H5T_NATIVE_DOUBLE, fspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Dclose, file, "cannot create dataset data:datatype=0");
  const hsize_t nLocal = lv.localData.size();
  const hsize_t memLen = nLocal > 0 ? nLocal : 1;
  H5Id mspace = check(H5Screate_simple(1, &memLen, nullptr), H5Sclose, file, "dataspace");
  if (lv.localRanges.empty()) {
    check(H5Sselect_none(fspace), file, "selection");
    check(H5Sselect_none(mspace), file, "selection");
  } else {
    bool first = true;
    for (const auto& r : lv.localRanges) {
      const hsize_t start = static_cast<hsize_t>(r[0]), count = static_cast<hsize_t>(r[1]);
      check(H5Sselect_hyperslab(fspace, first ? H5S_SELECT_SET : H5S_SELECT_OR, &start, nullptr, &count, nullptr),
            file, "hyperslab selection");
      first = false;
    }
  }
  const double dummy = 0;
  check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, mspace, fspace, dxpl, nLocal > 0 ? lv.localData.data() : &dummy), file,
        "cannot write data:datatype=0");

  H5Id da = check(H5Gcreate2(g, "data_attributes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, file,
                  "cannot create group data_attributes");
  AttrWriter dat(da, file);
  dat.integer("comps", static_cast<int>(desc.components.size()));
  dat.string("objectType", "FArrayBox");
  dat.raw("ghost", iv, lv.dataGhost.data());
  dat.raw("outputGhost", iv, desc.outputGhost.data());
}

/// Creates, fills and closes the file `temp` (collective).
void writeFileContents(const std::string& temp, const detail::PlotfileDesc& desc, const std::string& file) {
  const QuietHdf5 quiet;  // first: outlives every handle below
  H5Id fapl = check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, file, "property list");
  check(H5Pset_fapl_mpio(fapl, mpi::comm(), MPI_INFO_NULL), file, "MPI-IO driver");
  H5Id f = check(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose, file,
                 "cannot create '" + temp + "'");
  H5Id dxpl = check(H5Pcreate(H5P_DATASET_XFER), H5Pclose, file, "property list");
  check(H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE), file, "collective transfer");

  const int dim = desc.spaceDim;
  {
    AttrWriter a(f, file);
    a.integer("num_levels", static_cast<int>(desc.levels.size()));
    a.integer("max_level", static_cast<int>(desc.levels.size()) - 1);
    a.integer("num_components", static_cast<int>(desc.components.size()));
    for (std::size_t n = 0; n < desc.components.size(); ++n)
      a.string(("component_" + std::to_string(n)).c_str(), desc.components[n]);
    a.real("time", desc.time);
    a.integer("iteration", static_cast<int>(desc.iteration));
    a.string("filetype", "VanillaAMRFileType");
    H5Id rv = realVectType(dim);
    a.raw("prob_lo", rv, desc.probLo.data());
  }
  {
    H5Id g = check(H5Gcreate2(f, "Chombo_global", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, file,
                   "cannot create group Chombo_global");
    AttrWriter(g, file).integer("SpaceDim", dim);
  }
  for (std::size_t l = 0; l < desc.levels.size(); ++l) writeLevel(f, static_cast<int>(l), desc, dxpl, file);
  check(f.close(), file, "cannot close '" + temp + "'");
}

// ---- reading -------------------------------------------------------------------

bool hasAttr(hid_t loc, const char* name) { return H5Aexists(loc, name) > 0; }

void readAttr(hid_t loc, const char* name, hid_t memType, void* out, const std::string& file) {
  H5Id a = check(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, file, std::string("missing attribute ") + name);
  check(H5Aread(a, memType, out), file, std::string("cannot read attribute ") + name);
}
int readInt(hid_t loc, const char* name, const std::string& file) {
  int v = 0;
  readAttr(loc, name, H5T_NATIVE_INT, &v, file);
  return v;
}
double readDouble(hid_t loc, const char* name, const std::string& file) {
  double v = 0;
  readAttr(loc, name, H5T_NATIVE_DOUBLE, &v, file);
  return v;
}
std::string readString(hid_t loc, const char* name, const std::string& file) {
  H5Id a = check(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, file, std::string("missing attribute ") + name);
  H5Id t = check(H5Aget_type(a), H5Tclose, file, "attribute type");
  if (H5Tget_class(t) != H5T_STRING) fail(file, std::string("attribute ") + name + " is not a string");
  if (H5Tis_variable_str(t) > 0) {
    char* s = nullptr;
    H5Id mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt, H5T_VARIABLE);
    check(H5Aread(a, mt, &s), file, std::string("cannot read attribute ") + name);
    std::string r = s ? s : "";
    H5free_memory(s);
    return r;
  }
  std::vector<char> buf(H5Tget_size(t) + 1, '\0');
  check(H5Aread(a, t, buf.data()), file, std::string("cannot read attribute ") + name);
  std::string r(buf.data());  // up to the first NUL
  while (!r.empty() && r.back() == ' ') r.pop_back();  // space-padded strings
  return r;
}

/// A box attribute or element in Chombo order, padded to {lo_0..2, hi_0..2}.
std::array<int, 6> padBox(const int* b, int dim) {
  std::array<int, 6> r{0, 0, 0, 0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    r[d] = b[d];
    r[3 + d] = b[dim + d];
  }
  return r;
}

hsize_t datasetLength(hid_t ds, const std::string& file) {
  H5Id sp = check(H5Dget_space(ds), H5Sclose, file, "dataspace");
  const hssize_t n = H5Sget_simple_extent_npoints(sp);
  if (n < 0) fail(file, "dataspace");
  return static_cast<hsize_t>(n);
}

}  // namespace

namespace detail {

void writeChomboFile(const std::string& path, const PlotfileDesc& desc) {
  CollectiveAtomicFile out(path);
  std::exception_ptr error;
  try {
    writeFileContents(out.tempPath(), desc, path);
  } catch (...) {
    error = std::current_exception();
  }
  if (error) {
    try {
      out.commit(false);
    } catch (const RunError&) {
    }
    std::rethrow_exception(error);
  }
  out.commit(true);
}

}  // namespace detail

PlotfileContents readPlotfile(const std::string& path) {
  const QuietHdf5 quiet;
  H5Id f = check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, path, "cannot open");
  PlotfileContents c;
  {
    H5Id g = check(H5Gopen2(f, "Chombo_global", H5P_DEFAULT), H5Gclose, path, "no Chombo_global group");
    c.spaceDim = readInt(g, "SpaceDim", path);
  }
  const int dim = c.spaceDim;
  if (dim < 1 || dim > 3) fail(path, "SpaceDim " + std::to_string(dim) + " is not 1, 2 or 3");
  c.numLevels = readInt(f, "num_levels", path);
  const int ncomp = readInt(f, "num_components", path);
  for (int n = 0; n < ncomp; ++n) c.components.push_back(readString(f, ("component_" + std::to_string(n)).c_str(), path));
  if (hasAttr(f, "time")) c.time = readDouble(f, "time", path);
  if (hasAttr(f, "iteration")) {
    long it = 0;
    readAttr(f, "iteration", H5T_NATIVE_LONG, &it, path);
    c.iteration = it;
  }
  H5Id rv = realVectType(dim);
  H5Id bt = boxType(dim);
  H5Id iv = intVectType(dim);
  if (hasAttr(f, "prob_lo")) readAttr(f, "prob_lo", rv, c.probLo.data(), path);

  for (int l = 0; l < c.numLevels; ++l) {
    const std::string gname = "level_" + std::to_string(l);
    H5Id g = check(H5Gopen2(f, gname.c_str(), H5P_DEFAULT), H5Gclose, path, "no group " + gname);
    PlotfileContents::Level lv;
    lv.dx = readDouble(g, "dx", path);
    lv.vecDx = {lv.dx, lv.dx, lv.dx};
    if (hasAttr(g, "vec_dx")) readAttr(g, "vec_dx", rv, lv.vecDx.data(), path);
    for (int d = dim; d < 3; ++d) lv.vecDx[d] = 0;
    if (hasAttr(g, "dt")) lv.dt = readDouble(g, "dt", path);
    if (hasAttr(g, "time")) lv.time = readDouble(g, "time", path);
    lv.refRatio = readInt(g, "ref_ratio", path);
    if (hasAttr(g, "cesf_index_shift")) readAttr(g, "cesf_index_shift", iv, lv.indexShift.data(), path);
    int pd[6];
    readAttr(g, "prob_domain", bt, pd, path);
    const std::array<int, 6> pdFile = padBox(pd, dim);
    for (int d = 0; d < dim; ++d) {
      const std::string name = "is_periodic_" + std::to_string(d);
      lv.periodic[d] = hasAttr(g, name.c_str()) ? readInt(g, name.c_str(), path) : 1;  // yt's default
      lv.physicalLo[d] = c.probLo[d] + pdFile[d] * lv.vecDx[d];
    }
    auto unshift = [&](std::array<int, 6> b) {
      for (int d = 0; d < dim; ++d) {
        b[d] -= lv.indexShift[d];
        b[3 + d] -= lv.indexShift[d];
      }
      return b;
    };
    lv.probDomain = unshift(pdFile);

    H5Id bds = check(H5Dopen2(g, "boxes", H5P_DEFAULT), H5Dclose, path, "no dataset " + gname + "/boxes");
    const hsize_t nb = datasetLength(bds, path);
    std::vector<int> boxes(2 * dim * std::max<hsize_t>(nb, 1));
    check(H5Dread(bds, bt, H5S_ALL, H5S_ALL, H5P_DEFAULT, boxes.data()), path, "cannot read boxes");
    for (hsize_t b = 0; b < nb; ++b) lv.boxes.push_back(unshift(padBox(boxes.data() + 2 * dim * b, dim)));

    if (H5Lexists(g, "Processors", H5P_DEFAULT) > 0) {
      H5Id pds = check(H5Dopen2(g, "Processors", H5P_DEFAULT), H5Dclose, path, "Processors");
      lv.processors.resize(datasetLength(pds, path));
      if (!lv.processors.empty())
        check(H5Dread(pds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, lv.processors.data()), path,
              "cannot read Processors");
    }

    // Ghost width of this level's data (yt reads it from level 0 only).
    std::array<int, 3> og{0, 0, 0};
    if (H5Lexists(g, "data_attributes", H5P_DEFAULT) > 0) {
      H5Id da = check(H5Gopen2(g, "data_attributes", H5P_DEFAULT), H5Gclose, path, "data_attributes");
      if (hasAttr(da, "outputGhost")) readAttr(da, "outputGhost", iv, og.data(), path);
    }
    if (l == 0) c.outputGhost = og;

    std::vector<long long> offsets;
    if (H5Lexists(g, "data:offsets=0", H5P_DEFAULT) > 0) {
      H5Id ods = check(H5Dopen2(g, "data:offsets=0", H5P_DEFAULT), H5Dclose, path, "offsets");
      offsets.resize(datasetLength(ods, path));
      check(H5Dread(ods, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, offsets.data()), path,
            "cannot read data:offsets=0");
      if (offsets.size() != nb + 1) fail(path, gname + ": data:offsets=0 does not have nboxes + 1 entries");
    } else {
      offsets.assign(1, 0);
      for (hsize_t b = 0; b < nb; ++b) {
        long long cells = 1;
        for (int d = 0; d < dim; ++d) cells *= lv.boxes[b][3 + d] - lv.boxes[b][d] + 1 + 2 * og[d];
        offsets.push_back(offsets.back() + cells * ncomp);
      }
    }
    H5Id dds = check(H5Dopen2(g, "data:datatype=0", H5P_DEFAULT), H5Dclose, path, "no dataset data:datatype=0");
    const hsize_t total = datasetLength(dds, path);
    if (static_cast<long long>(total) != offsets.back()) fail(path, gname + ": data length does not match the offsets");
    std::vector<double> all(std::max<hsize_t>(total, 1));
    if (total > 0)
      check(H5Dread(dds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()), path,
            "cannot read data:datatype=0");
    for (hsize_t b = 0; b < nb; ++b) lv.data.emplace_back(all.begin() + offsets[b], all.begin() + offsets[b + 1]);
    c.levels.push_back(std::move(lv));
  }
  return c;
}

}  // namespace cesf::io
