#include "hmadem/protocol/compaction_measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace hmadem::protocol {

double wallPower(const Scene& scene) {
  double power = 0.0;
  for (const Wall& wall : scene.walls) {
    power -= wall.force.dot(wall.velocity) + wall.torque.dot(wall.angularVelocity);
  }
  return power;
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
