#include "hmadem/motion/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hmadem {

double criticalTimeStep(const Particles& particles, StepLaws laws, double inertialMassScale,
                        double safety) {
  if (particles.size() == 0) return std::numeric_limits<double>::infinity();
  const double rMax = *std::max_element(particles.radius.begin(), particles.radius.end());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const double r = particles.radius[p];
    const double k = std::max(maxStiffness(laws.particles, r + rMax),
                              laws.walls == nullptr ? 0.0 : maxStiffness(*laws.walls, 2.0 * r));
    const double m = inertialMassScale * particles.mass[p];
    best = std::min(best, std::sqrt(m / k));
  }
  return safety * best;
}

double chooseTimeStep(const TimeStepRule& rule, const Particles& particles, StepLaws laws,
                      double inertialMassScale) {
  if (rule.fixed_s > 0.0) return rule.fixed_s;
  return criticalTimeStep(particles, laws, inertialMassScale, rule.safety);
}

}  // namespace hmadem
