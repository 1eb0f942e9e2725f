#include "hmadem/protocol/compaction_measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace hmadem::protocol {

double wallPower(const Scene& scene) {
  double power = 0.0;
  for (const Wall& wall : scene.walls) {
    power -= wall.force.dot(wall.velocity) + wall.torque.dot(wall.angularVelocity);
  }
  return power;
}

ContactOverlaps contactOverlaps(const Simulation& sim) {
  const Particles& p = sim.scene().particles;
  const PairContacts& pairs = sim.pairContacts();
  const double film = 2.0 * filmThickness(sim.scene().particleLaw);
  ContactOverlaps out;
  out.maxOverlap_pct = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  std::size_t bearing = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const ParticlePair& pair = pairs.pairs()[k];
    const double radii = p.radius[pair.i] + p.radius[pair.j];
    const double overlap = radii - (p.position[pair.i] - p.position[pair.j]).norm();
    if (!(overlap + film > 0.0)) continue;
    ++out.contacts;
    sum += std::max(overlap, 0.0) / radii;
    out.maxOverlap_pct = std::max(out.maxOverlap_pct, 100.0 * overlap / radii);
    if ((pairs.history()[k].flags & CoatedStoneLaw::kStonesBear) != 0) ++bearing;
  }
  if (out.contacts == 0) return ContactOverlaps{};
  const double n = static_cast<double>(out.contacts);
  out.meanOverlap_pct = 100.0 * sum / n;
  out.bearing_pct = 100.0 * static_cast<double>(bearing) / n;
  return out;
}

bool preloadServo(Simulation& sim, const control::ServoPlate& servo,
                  const PreloadSettings& settings, double& time_s) {
  Scene& scene = sim.scene();
  const double start = scene.time;
  const double target = settings.target_Pa;
  const auto window =
      std::max<std::uint64_t>(20, static_cast<std::uint64_t>(settings.window_s / scene.dt));
  double sum = 0.0;
  std::uint64_t n = 0;
  while (scene.time - start < settings.maxTime_s) {
    sim.step();
    sum += servo.pressure_Pa(scene);
    if (++n < window) continue;
    sim.checkFinite();
    const double mean = sum / static_cast<double>(n);
    sum = 0.0;
    n = 0;
    if (std::abs(mean - target) <= settings.tolerance * target) {
      time_s = scene.time - start;
      return true;
    }
  }
  time_s = scene.time - start;
  return false;
}

}  // namespace hmadem::protocol
