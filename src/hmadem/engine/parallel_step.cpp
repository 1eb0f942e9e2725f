#include "hmadem/engine/parallel_step.hpp"

#include <algorithm>

#include "hmadem/contact/contact_kernels.hpp"
#include "hmadem/motion/leapfrog.hpp"

namespace hmadem {

double parallelForcesAndMotion(Scene& scene, PairContacts& pairs, WallContacts& walls,
                               const std::vector<Vec3>* reference) {
  Particles& particles = scene.particles;
  const LeapfrogSettings settings{scene.gravity, scene.localDamping, scene.inertialMassScale};
  const bool track = tracksDisplacement(particles, reference);
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
  double maxSquared = 0.0;
#pragma omp parallel
  {
    sharePairForces(particles, scene.particleLaw, scene.inertialMassScale, scene.dt, pairs);
    shareWallForces(particles, scene.walls, scene.wallLaw, scene.inertialMassScale, scene.dt,
                    walls);
#pragma omp barrier
    // The walls' loads read the wall results only: one thread adds them beside the others' gather.
#pragma omp single nowait
    accumulateWallLoads(walls, scene.walls);
    double local = 0.0;
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t p = 0; p < n; ++p) {
      const auto i = static_cast<std::size_t>(p);
      gatherParticleForces(pairs, walls, particles, i);
      local = std::max(local, advanceParticle(particles, settings, scene.dt, reference, track, i));
    }
#pragma omp critical(hmadem_parallel_step_max)
    maxSquared = std::max(maxSquared, local);  // a maximum: the same whatever the order
  }
  return maxSquared;
}

}  // namespace hmadem
