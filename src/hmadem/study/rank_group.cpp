#include "hmadem/study/rank_group.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <vector>

#include "hmadem/core/error.hpp"

#ifdef HMADEM_HAVE_MPI
#include <mpi.h>
#endif

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HMADEM_LEAK_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) && !defined(HMADEM_LEAK_SANITIZER)
#define HMADEM_LEAK_SANITIZER 1
#endif
#ifdef HMADEM_LEAK_SANITIZER
#include <dlfcn.h>
#include <link.h>
#include <sanitizer/lsan_interface.h>

#include <cstring>
#endif

namespace hmadem::study {
namespace {

// Open MPI's mpirun (and PMIx/PMI launchers) set these in every process they start.
bool launchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

// Open MPI 4.1 keeps blocks it allocates in MPI_Init, MPI_Finalize and a collective's first call
// until the process ends, some from plugins it has unloaded by then, and LeakSanitizer reports them
// as leaks of this program (docs/validation/reliability.md, "Sanitizers"). Under the sanitizer,
// runtimeCall does not count the allocations made inside the MPI call on this thread; everything
// else still is. Its progress thread allocates too, out of reach of a per-thread disabler:
// keepMpiPluginsLoaded keeps the plugins mapped, so that such a report names its library and the
// suppression of scripts/test (tests/support/lsan-suppressions.txt: libpmix) applies.
template <class Call>
void runtimeCall(Call call) {
#ifdef HMADEM_LEAK_SANITIZER
  const __lsan::ScopedDisabler notCounted;
#endif
  call();
}

void keepMpiPluginsLoaded() {
#ifdef HMADEM_LEAK_SANITIZER
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        if (info->dlpi_name != nullptr && std::strstr(info->dlpi_name, "/openmpi/") != nullptr)
          dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
#endif
}

}  // namespace

bool mpiAvailable() {
#ifdef HMADEM_HAVE_MPI
  return true;
#else
  return false;
#endif
}

RankGroup::RankGroup() {
#ifdef HMADEM_HAVE_MPI
  if (!launchedByMpirun()) return;
  runtimeCall([] { MPI_Init(nullptr, nullptr); });
  keepMpiPluginsLoaded();
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  mpi_ = true;
#else
  (void)launchedByMpirun;
#endif
}

RankGroup::~RankGroup() {
#ifdef HMADEM_HAVE_MPI
  if (!mpi_) return;
  runtimeCall([] { MPI_Finalize(); });
#endif
}

void RankGroup::barrier() const {
#ifdef HMADEM_HAVE_MPI
  if (!mpi_) return;
  runtimeCall([] { MPI_Barrier(MPI_COMM_WORLD); });
#endif
}

std::string RankGroup::broadcast(const std::string& text) const {
#ifdef HMADEM_HAVE_MPI
  if (!mpi_) return text;
  int length = static_cast<int>(text.size());
  std::vector<char> buffer(text.begin(), text.end());
  runtimeCall([&] { MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD); });
  buffer.resize(static_cast<std::size_t>(length));
  runtimeCall([&] { MPI_Bcast(buffer.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD); });
  return std::string(buffer.begin(), buffer.end());
#else
  return text;
#endif
}

bool RankGroup::stopOnSetupError(const std::string& error) const {
  const std::string shared = broadcast(error);
  if (shared.empty()) return false;
  if (rank_ == 0) throw InputError(shared);
  return true;
}

int RankGroup::jobs(int requested) const {
  if (requested > 0) return requested;
  return mpi_ ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string RankGroup::who() const {
  return mpi_ ? fmt::format("rank {}/{}: ", rank_, size_) : "";
}

}  // namespace hmadem::study
