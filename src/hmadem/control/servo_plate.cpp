#include "hmadem/control/servo_plate.hpp"

#include <algorithm>

#include "hmadem/core/units.hpp"

namespace hmadem::control {

double ServoPlateParameters::targetForce_N() const {
  return pressure_kPa * units::kPa * area_m2;
}

ServoPlate::ServoPlate(std::size_t wall, ServoPlateParameters parameters)
    : wall_(wall), parameters_(parameters) {
  parameters_.pores.area_m2 = parameters_.area_m2;  // the specimen under the platen
  parameters_.pores.base_m = parameters_.base_m;
}

double ServoPlate::porePressure_Pa(const Scene& scene) const {
  return parameters_.pores.pressure_Pa(scene.walls[wall_]);
}

double ServoPlate::load_N(const Scene& scene) const {
  const Wall& plate = scene.walls[wall_];
  return plate.force.z() + parameters_.pores.force_N(plate);
}

double ServoPlate::pressure_Pa(const Scene& scene) const {
  return load_N(scene) / parameters_.area_m2;
}

double ServoPlate::contactStiffness(const Scene& scene) const {
  const Particles& particles = scene.particles;
  const Wall& wall = scene.walls[wall_];
  double stiffness = 0.0;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    wall.forEachContact(particles.position[p], particles.radius[p], [&](const WallContactPoint&) {
      // A wall acts as a mirror particle: radii sum 2R, as in criticalTimeStep.
      stiffness += maxStiffness(scene.wallLaw, 2.0 * particles.radius[p]);
    });
  }
  return stiffness;
}

void ServoPlate::operator()(Scene& scene) const {
  drive(scene, contactStiffness(scene));
}

void ServoPlate::drive(Scene& scene, double contactStiffness_N_per_m) const {
  Wall& wall = scene.walls[wall_];
  const double k = contactStiffness_N_per_m + parameters_.pores.stiffness_N_per_m(wall);
  const double opening = parameters_.maxSpeed_mm_s * units::mm;
  double closing = opening;
  if (parameters_.maxStrainRate_1_s > 0.0) {
    const double height = std::max(wall.pose.position.z() - parameters_.base_m, 0.0);
    closing = std::min(closing, parameters_.maxStrainRate_1_s * height);
  }
  const double error = parameters_.targetForce_N() - load_N(scene);  // > 0: push harder
  double speed = closing;                                            // downward speed
  if (k > 0.0) speed = std::clamp(parameters_.gain * error / (k * scene.dt), -opening, closing);
  wall.velocity = Vec3(0.0, 0.0, -speed);
}

}  // namespace hmadem::control
