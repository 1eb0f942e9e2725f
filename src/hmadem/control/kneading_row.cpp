#include "hmadem/control/kneading_row.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hmadem/control/servo_plate.hpp"

namespace hmadem::control {

KneadingRow::KneadingRow(std::vector<KneadingPlate> plates, KneadingRowParameters parameters)
    : plates_(std::move(plates)), parameters_(parameters) {
  parameters_.wheel.plates = static_cast<int>(plates_.size());
}

double KneadingRow::targetLoad_N(int plate, double time_s) const {
  if (time_s < parameters_.wheel.startTime_s) return parameters_.seatLoad_N;
  return parameters_.wheel.plateUnderWheel(time_s) == plate ? parameters_.wheelLoad_N
                                                            : parameters_.restLoad_N;
}

double KneadingRow::load_N(const Scene& scene, int plate) const {
  return scene.walls[plates_[static_cast<std::size_t>(plate)].face].force.z();
}

double KneadingRow::height_m(const Scene& scene, int plate) const {
  return scene.walls[plates_[static_cast<std::size_t>(plate)].face].pose.position.z();
}

std::vector<double> KneadingRow::contactStiffness(const Scene& scene) const {
  const Particles& particles = scene.particles;
  const int n = plateCount();
  std::vector<double> stiffness(plates_.size(), 0.0);
  const double w = parameters_.plateWidth_m;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const Vec3& x = particles.position[p];
    const double r = particles.radius[p];
    // Only the plates whose strip the sphere reaches can touch it.
    int first = 0, last = n - 1;
    if (w > 0.0) {
      first = std::max(0, static_cast<int>(std::floor((x.x() - r - parameters_.rowStart_m) / w)));
      last =
          std::min(n - 1, static_cast<int>(std::floor((x.x() + r - parameters_.rowStart_m) / w)));
    }
    for (int i = first; i <= last; ++i) {
      const auto plate = static_cast<std::size_t>(i);
      scene.walls[plates_[plate].face].forEachContact(x, r, [&](const WallContactPoint&) {
        // A wall acts as a mirror particle: radii sum 2R (as ServoPlate::contactStiffness).
        stiffness[plate] += maxStiffness(scene.wallLaw, 2.0 * r);
      });
    }
  }
  return stiffness;
}

void KneadingRow::operator()(Scene& scene) const {
  const std::vector<double> stiffness = contactStiffness(scene);
  for (std::size_t i = 0; i < plates_.size(); ++i) {
    ServoPlateParameters servo;
    servo.area_m2 = parameters_.plateArea_m2;
    const double target = targetLoad_N(static_cast<int>(i), scene.time);
    servo.pressure_kPa = target / servo.area_m2 / 1e3;
    servo.gain = parameters_.gain;
    servo.maxSpeed_mm_s = parameters_.maxSpeed_mm_s;
    const bool touching = scene.walls[plates_[i].face].force.z() > 0.0;
    if (!touching && parameters_.contactStiffness_N_per_m > 0.0 && target > 0.0) {
      const double approach =
          parameters_.gain * target / (parameters_.contactStiffness_N_per_m * scene.dt);  // m/s
      servo.maxSpeed_mm_s = std::min(servo.maxSpeed_mm_s, 1e3 * approach);
    }
    ServoPlate(plates_[i].face, servo).drive(scene, stiffness[i]);
    const Vec3 velocity = scene.walls[plates_[i].face].velocity;
    for (std::size_t side : plates_[i].sides) {
      scene.walls[side].velocity = velocity;
      scene.walls[side].angularVelocity.setZero();
    }
  }
}

}  // namespace hmadem::control
