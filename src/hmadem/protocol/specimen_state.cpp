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

double solidVolume_m3(const Scene& scene) {
  const Particles& particles = scene.particles;
  double sum = 0.0;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    if (particles.body[p] < 0) sum += particles.volume(p);
  }
  for (double v : scene.bodies.volume) sum += v;
  return sum;
}

double solidShare(const Scene& scene, std::size_t p) {
  const Particles& particles = scene.particles;
  const std::int32_t b = particles.body[p];
  if (b < 0) return 1.0;
  const RigidBodies& bodies = scene.bodies;
  double members = 0.0;
  for (std::uint32_t m = bodies.memberBegin(b); m < bodies.memberEnd(b); ++m) {
    members += particles.volume(bodies.member[m]);
  }
  return bodies.volume[b] / members;
}

double airVoidsPct(double solidVolume_m3, double area_m2, double height_m,
                   const mix::VolumeRatios& ratios) {
  return mix::airVoidsPct(solidVolume_m3, area_m2 * height_m, ratios);
}

}  // namespace hmadem::protocol
