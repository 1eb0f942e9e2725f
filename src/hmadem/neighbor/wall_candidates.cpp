#include "hmadem/neighbor/wall_candidates.hpp"

#include <omp.h>

#include "hmadem/core/parallel.hpp"

namespace hmadem {

std::vector<WallCandidate> findWallCandidates(const Particles& particles,
                                              const std::vector<Wall>& walls, double skin) {
  const int threads = omp_get_max_threads();
  std::vector<std::vector<WallCandidate>> perThread(static_cast<std::size_t>(threads));
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
#pragma omp parallel num_threads(threads) if (n > kParallelThreshold)
  {
    auto& local = perThread[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (std::ptrdiff_t p = 0; p < n; ++p) {
      for (std::size_t w = 0; w < walls.size(); ++w) {
        bool near = false;
        walls[w].forEachContact(particles.position[p], particles.radius[p] + skin,
                                [&](const WallContactPoint&) { near = true; });
        if (near) local.push_back({static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(w)});
      }
    }
  }
  std::vector<WallCandidate> all;
  for (const auto& local : perThread) all.insert(all.end(), local.begin(), local.end());
  return all;
}

}  // namespace hmadem
