#include "hmadem/motion/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hmadem {

double criticalTimeStep(const Scene& scene, double safety) {
  const Particles& particles = scene.particles;
  if (particles.size() == 0) return std::numeric_limits<double>::infinity();
  const double rMax = *std::max_element(particles.radius.begin(), particles.radius.end());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const double r = particles.radius[p];
    const double k = std::max(maxStiffness(scene.particleLaw, r + rMax),
                              scene.walls.empty() ? 0.0 : maxStiffness(scene.wallLaw, 2.0 * r));
    const double m = scene.inertialMassScale * particles.mass[p];
    best = std::min(best, std::sqrt(m / k));
  }
  return safety * best;
}

}  // namespace hmadem
