#include "parallel/Mpi.hpp"

#include <cstdlib>
#include <string>

#include "core/Error.hpp"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>

/// The AddressSanitizer build's default options, here because every cesf executable
/// links this file (ASAN_OPTIONS still overrides them). intercept_tls_get_addr=0 works
/// around a bug of GCC 12's sanitizer runtime: its __tls_get_addr interceptor can take
/// the dynamic TLS block of a module loaded with dlopen (Open MPI's components) for an
/// old glibc's, and then LeakSanitizer crashes at exit on a bogus range ("Tracer caught
/// signal 11"), or not, depending on addresses. Without it LeakSanitizer does not scan
/// those modules' thread-local storage; cesf's own, static TLS is still scanned.
extern "C" const char* __asan_default_options() { return "intercept_tls_get_addr=0"; }
#endif

namespace cesf::mpi {

namespace {
MPI_Comm g_comm = MPI_COMM_WORLD;

/// In the AddressSanitizer build (make test-debug), LeakSanitizer ignores the memory
/// allocated while one of these lives, and what that memory points to. Open MPI does
/// not free all it allocates in MPI_Init and MPI_Finalize (component and parameter
/// tables, hwloc topology, PMIx and progress-thread state), much of it from components
/// it has unloaded by exit, whose stacks no suppression could name. Every other
/// allocation, MPI handles cesf creates included, is still checked.
struct OpenMpiAllocations {
#if defined(__SANITIZE_ADDRESS__)
  OpenMpiAllocations() { __lsan_disable(); }
  ~OpenMpiAllocations() { __lsan_enable(); }
#endif
};
}  // namespace

MPI_Comm comm() { return g_comm; }
void setComm(MPI_Comm c) { g_comm = c; }

int rank() {
  int r = 0;
  MPI_Comm_rank(g_comm, &r);
  return r;
}
int size() {
  int s = 1;
  MPI_Comm_size(g_comm, &s);
  return s;
}

Environment::Environment(int* argc, char*** argv) {
  int init = 0;
  MPI_Initialized(&init);
  if (!init) {
    [[maybe_unused]] const OpenMpiAllocations ignored;
    MPI_Init(argc, argv);
    owns_ = true;
  }
}
Environment::~Environment() {
  int fin = 0;
  MPI_Finalized(&fin);
  if (owns_ && !fin) {
    [[maybe_unused]] const OpenMpiAllocations ignored;
    MPI_Finalize();
  }
}

Real allMin(Real x) {
  Real r = x;
  MPI_Allreduce(&x, &r, 1, MPI_DOUBLE, MPI_MIN, g_comm);
  return r;
}
Real allMax(Real x) {
  Real r = x;
  MPI_Allreduce(&x, &r, 1, MPI_DOUBLE, MPI_MAX, g_comm);
  return r;
}
long allSumInt(long x) {
  long r = x;
  MPI_Allreduce(&x, &r, 1, MPI_LONG, MPI_SUM, g_comm);
  return r;
}

void allSumInts(std::vector<long>& v) {
  if (v.empty()) return;
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_LONG, MPI_SUM, g_comm);
}

bool launchedByLauncher() {
  // OpenMPI, MPICH/Hydra and PMIx-based launchers set these in every process they start.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS", "SLURM_PROCID"})
    if (std::getenv(v)) return true;
  return false;
}

namespace {
/// The bytes of `s` broadcast from rank `root` (collective).
std::string broadcastString(std::string s, int root) {
  long n = static_cast<long>(s.size());
  MPI_Bcast(&n, 1, MPI_LONG, root, g_comm);
  s.resize(static_cast<std::size_t>(n));
  if (n > 0) MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, root, g_comm);
  return s;
}
}  // namespace

void shareFailure(const RunError* failed) {
  // Step 1. The lowest failing rank, if any.
  int mine = failed ? rank() : size(), first = mine;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, g_comm);
  if (first == size()) return;
  // Step 2. Its message and site, field by field (unit separators between them).
  std::string enc;
  if (failed) {
    const FailureSite& s = failed->site();
    enc = std::string(failed->what()) + '\x1f' + s.phase + '\x1f' + (s.hasCell ? "1" : "0") + '\x1f' +
          std::to_string(s.cell[0]) + '\x1f' + std::to_string(s.cell[1]) + '\x1f' + std::to_string(s.cell[2]) +
          '\x1f' + s.state;
  }
  enc = broadcastString(enc, first);
  std::vector<std::string> f;
  std::size_t at = 0;
  for (int i = 0; i < 6; ++i) {
    const std::size_t e = enc.find('\x1f', at);
    f.push_back(enc.substr(at, e - at));
    at = e + 1;
  }
  f.push_back(enc.substr(at));
  FailureSite site{f[1], f[2] == "1", {std::stoi(f[3]), std::stoi(f[4]), std::stoi(f[5])}, f[6]};
  const std::string where = size() > 1 ? " (on rank " + std::to_string(first) + ")" : std::string();
  throw RunError(f[0] + where, std::move(site), true);
}

std::vector<Real> orderedSum(const std::vector<int>& ids, const std::vector<std::vector<Real>>& values,
                             int nItems, int width) {
  CESF_REQUIRE(ids.size() == values.size(), "orderedSum: ids and values differ in length");
  // Step 1. Every rank writes its items into a zeroed table of all items.
  std::vector<Real> table(static_cast<std::size_t>(nItems) * width, 0.0);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    CESF_REQUIRE(static_cast<int>(values[i].size()) == width, "orderedSum: wrong width");
    CESF_REQUIRE(ids[i] >= 0 && ids[i] < nItems, "orderedSum: item id out of range");
    for (int w = 0; w < width; ++w) table[static_cast<std::size_t>(ids[i]) * width + w] = values[i][w];
  }
  // Step 2. Combine: each item is owned by exactly one rank, so a sum of one
  // non-zero term and zeros is exact whatever the reduction order.
  MPI_Allreduce(MPI_IN_PLACE, table.data(), static_cast<int>(table.size()), MPI_DOUBLE, MPI_SUM, g_comm);
  // Step 3. Sum in item order: the same sequence of additions on any rank count.
  std::vector<Real> total(width, 0.0);
  for (int it = 0; it < nItems; ++it)
    for (int w = 0; w < width; ++w) total[w] += table[static_cast<std::size_t>(it) * width + w];
  return total;
}

}  // namespace cesf::mpi
