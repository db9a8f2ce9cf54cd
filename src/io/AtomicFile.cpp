#include "io/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/Error.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::io {

namespace {

std::string sysError(const std::string& what, const std::string& path) {
  return what + " '" + path + "': " + std::strerror(errno);
}

/// fsync of an existing file by name (e.g. after another library closed it).
bool fsyncPath(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

/// Makes a rename durable: fsync the directory that holds `path` (best effort; some
/// file systems refuse to fsync directories, which loses nothing but durability).
void fsyncParentDir(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomic(const std::string& path, std::string_view content) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunError(sysError("cannot create", temp));
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string msg = sysError("cannot write", temp);
      ::close(fd);
      ::unlink(temp.c_str());
      throw RunError(msg);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string msg = sysError("cannot flush", temp);
    ::unlink(temp.c_str());
    throw RunError(msg);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string msg = sysError("cannot rename " + temp + " to", path);
    ::unlink(temp.c_str());
    throw RunError(msg);
  }
  fsyncParentDir(path);
}

CollectiveAtomicFile::CollectiveAtomicFile(std::string path, MPI_Comm comm) : path_(std::move(path)), comm_(comm) {
  long pid = static_cast<long>(::getpid());
  MPI_Bcast(&pid, 1, MPI_LONG, 0, comm_);
  temp_ = path_ + ".tmp." + std::to_string(pid);
}

CollectiveAtomicFile::CollectiveAtomicFile(std::string path) : CollectiveAtomicFile(std::move(path), mpi::comm()) {}

CollectiveAtomicFile::~CollectiveAtomicFile() {
  if (done_) return;
  int r = 0;
  MPI_Comm_rank(comm_, &r);
  if (r == 0) ::unlink(temp_.c_str());
}

void CollectiveAtomicFile::commit(bool localOk) {
  CESF_REQUIRE(!done_, "CollectiveAtomicFile::commit called twice");
  done_ = true;
  int r = 0;
  MPI_Comm_rank(comm_, &r);
  // The reduction is also the barrier: no rank passes it before all have closed.
  int ok = localOk ? 1 : 0, allOk = 0;
  MPI_Allreduce(&ok, &allOk, 1, MPI_INT, MPI_MIN, comm_);
  std::string msg;
  int renamed = 0;
  if (r == 0) {
    if (!allOk) {
      ::unlink(temp_.c_str());
    } else if (!fsyncPath(temp_)) {
      msg = sysError("cannot flush", temp_);
      ::unlink(temp_.c_str());
    } else if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
      msg = sysError("cannot rename " + temp_ + " to", path_);
      ::unlink(temp_.c_str());
    } else {
      fsyncParentDir(path_);
      renamed = 1;
    }
  }
  MPI_Bcast(&renamed, 1, MPI_INT, 0, comm_);
  if (!renamed) {
    if (msg.empty()) msg = "writing '" + path_ + "' failed on at least one rank; nothing was published";
    throw RunError(msg);
  }
}

}  // namespace cesf::io
