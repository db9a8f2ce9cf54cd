#pragma once
/// \file AtomicFile.hpp
/// \brief Writes that no reader ever sees half-done: write a temporary, flush it to
/// disk, rename it over the target (rename is atomic within one file system).

#include <mpi.h>

#include <string>
#include <string_view>

namespace cesf::io {

/// Writes `content` to `path` atomically: the bytes go to `path.tmp.<pid>`, which is
/// fsync'ed and then renamed to `path` (and the directory fsync'ed). A reader sees
/// either the old file or the complete new one. On any failure the temporary is
/// removed and a RunError names the path and the system error. Serial: call it on
/// one rank only.
void writeFileAtomic(const std::string& path, std::string_view content);

/// The temporary name of a file that all ranks of a communicator write together
/// (parallel HDF5), and its atomic commit.
///
/// Usage (every call is made on every rank):
/// \code
///   CollectiveAtomicFile f(path);          // collective: agrees on one temp name
///   ... create/write/close f.tempPath() with MPI-IO ...
///   f.commit(ok);                          // collective: rename on rank 0
/// \endcode
/// `commit` waits until every rank has closed the file, then rank 0 fsyncs the
/// temporary and renames it to `path`; on return `path` is complete for every rank.
/// If any rank passes `ok = false` (or the rename fails), rank 0 removes the
/// temporary and every rank throws RunError. If the object is destroyed without a
/// commit (an exception unwound through it), rank 0 removes the temporary.
class CollectiveAtomicFile {
 public:
  /// Collective over `comm`: the temporary is `path.tmp.<pid of rank 0>`.
  explicit CollectiveAtomicFile(std::string path, MPI_Comm comm);
  /// As above over the run's communicator (`mpi::comm()`).
  explicit CollectiveAtomicFile(std::string path);
  ~CollectiveAtomicFile();
  CollectiveAtomicFile(const CollectiveAtomicFile&) = delete;
  CollectiveAtomicFile& operator=(const CollectiveAtomicFile&) = delete;

  /// The final name.
  const std::string& path() const { return path_; }
  /// The name to create and write; the same on every rank.
  const std::string& tempPath() const { return temp_; }
  /// Collective: publishes the file if every rank reports `localOk` (see the class
  /// comment); throws RunError on every rank otherwise.
  void commit(bool localOk = true);

 private:
  std::string path_, temp_;
  MPI_Comm comm_;
  bool done_ = false;
};

}  // namespace cesf::io
