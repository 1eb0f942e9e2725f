#include "hmadem/study/rank_group.hpp"

#include <cstdlib>
#include <vector>

#ifdef HMADEM_HAVE_MPI
#include <mpi.h>
#endif

namespace hmadem::study {
namespace {

// Open MPI's mpirun (and PMIx/PMI launchers) set these in every process they start.
bool launchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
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
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  mpi_ = true;
#else
  (void)launchedByMpirun;
#endif
}

RankGroup::~RankGroup() {
#ifdef HMADEM_HAVE_MPI
  if (mpi_) MPI_Finalize();
#endif
}

void RankGroup::barrier() const {
#ifdef HMADEM_HAVE_MPI
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

std::string RankGroup::broadcast(const std::string& text) const {
#ifdef HMADEM_HAVE_MPI
  if (!mpi_) return text;
  int length = static_cast<int>(text.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<char> buffer(text.begin(), text.end());
  buffer.resize(static_cast<std::size_t>(length));
  MPI_Bcast(buffer.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  return std::string(buffer.begin(), buffer.end());
#else
  return text;
#endif
}

}  // namespace hmadem::study
