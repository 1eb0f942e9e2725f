#include "hmadem/protocol/specimen_state.hpp"

#include <algorithm>

namespace hmadem::protocol {

double packingTop(const Particles& particles, double bottom_m) {
  double top = bottom_m;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    top = std::max(top, particles.position[p].z() + particles.radius[p]);
  }
  return top - bottom_m;
}

double totalParticleVolume(const Particles& particles) {
  double sum = 0.0;
  for (std::size_t p = 0; p < particles.size(); ++p) sum += particles.volume(p);
  return sum;
}

double airVoidsPct(double particleVolume_m3, double area_m2, double height_m, VoidsRatios ratios) {
  const double total = area_m2 * height_m;
  if (total <= 0.0) return 100.0;
  const double coarse = particleVolume_m3 / total;
  return 100.0 * (1.0 - coarse * (1.0 + ratios.fineToCoarse + ratios.binderToCoarse));
}

}  // namespace hmadem::protocol
