#include "hmadem/motion/leapfrog.hpp"

#include <algorithm>
#include <cmath>

#include "hmadem/core/parallel.hpp"

namespace hmadem {

double integrateLeapfrog(Particles& particles, const LeapfrogSettings& settings, double dt,
                         const std::vector<Vec3>* reference) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
  const bool track = tracksDisplacement(particles, reference);
  double maxSquared = 0.0;
#pragma omp parallel for reduction(max : maxSquared) schedule(static) if (n > kParallelThreshold)
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    maxSquared = std::max(maxSquared, advanceParticle(particles, settings, dt, reference, track,
                                                      static_cast<std::size_t>(p)));
  }
  return maxSquared;
}

double kineticEnergy(const Particles& particles, double inertialMassScale) {
  double sum = 0.0;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
#pragma omp parallel for reduction(+ : sum) schedule(static) if (n > kParallelThreshold)
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    if (particles.body[p] >= 0) continue;  // counted with its body
    sum += particles.inertiaFactor[p] *
           (particles.mass[p] * particles.velocity[p].squaredNorm() +
            particles.inertia[p] * particles.angularVelocity[p].squaredNorm());
  }
  return 0.5 * inertialMassScale * sum;
}

}  // namespace hmadem
