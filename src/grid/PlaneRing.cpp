#include "grid/PlaneRing.hpp"

#include <algorithm>
#include <utility>

#include "core/Error.hpp"

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace cesf::ring_detail {

std::size_t pageSize() {
#ifdef __linux__
  static const std::size_t page = [] {
    const long s = sysconf(_SC_PAGESIZE);
    return s > 0 ? static_cast<std::size_t>(s) : std::size_t{4096};
  }();
  return page;
#else
  return 4096;
#endif
}

RepeatingPlanes::RepeatingPlanes(std::size_t planeBytes, int planes, int ring) {
  CESF_REQUIRE(planeBytes > 0 && planeBytes % pageSize() == 0 && planes >= 1 && ring >= 1,
               "RepeatingPlanes: needs planes of whole pages, at least one plane and a ring of at least one");
#ifdef __linux__
  const std::size_t ringBytes = planeBytes * static_cast<std::size_t>(std::min(ring, planes));
  const std::size_t total = planeBytes * static_cast<std::size_t>(planes);
  // Step 1. The memory file of the ring's planes (a new file reads as zeros).
  const int fd = memfd_create("cesf-plane-ring", MFD_CLOEXEC);
  if (fd < 0) return;
  if (ftruncate(fd, static_cast<off_t>(ringBytes)) != 0) {
    close(fd);
    return;
  }
  // Step 2. An address range for all the planes, then the file mapped over it ring planes
  // at a time (each mapping replaces its part of the reserved range), its page tables
  // filled at once (MAP_POPULATE: one fault per page and mapping otherwise, at first
  // touch — a sixth of the first step of a 32³ solid run).
  void* base = mmap(nullptr, total, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (base == MAP_FAILED) {
    close(fd);
    return;
  }
  bool ok = true;
  for (int p0 = 0; p0 < planes && ok; p0 += ring) {
    void* at = static_cast<char*>(base) + planeBytes * static_cast<std::size_t>(p0);
    const std::size_t len = planeBytes * static_cast<std::size_t>(std::min(ring, planes - p0));
    ok = mmap(at, len, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_FIXED | MAP_POPULATE, fd, 0) == at;
  }
  close(fd);  // the mappings keep the file
  if (!ok) {
    munmap(base, total);
    return;
  }
  // Step 3. A child process (a forked helper) does not share the scratch memory.
  madvise(base, total, MADV_DONTFORK);
  base_ = base;
  bytes_ = total;
  resident_ = ringBytes;
#else
  (void)ring;
#endif
}

void RepeatingPlanes::swap(RepeatingPlanes& o) noexcept {
  std::swap(base_, o.base_);
  std::swap(bytes_, o.bytes_);
  std::swap(resident_, o.resident_);
}

void RepeatingPlanes::release() noexcept {
#ifdef __linux__
  if (base_) munmap(base_, bytes_);
#endif
  base_ = nullptr;
  bytes_ = resident_ = 0;
}

}  // namespace cesf::ring_detail
