#include "hmadem/control/forced_plate.hpp"

#include <cmath>

#include "hmadem/core/types.hpp"

namespace hmadem::control {

double VibrationForce::at(double time_s) const {
  return static_N + amplitude_N * std::sin(2.0 * kPi * frequency_Hz * (time_s - startTime_s));
}

ForcedPlate::ForcedPlate(std::size_t wall, ForcedPlateParameters parameters, VibrationForce force)
    : wall_(wall), parameters_(parameters), force_(force) {}

double ForcedPlate::drivingForce_N(double time_s) const {
  const double weight = parameters_.weight ? parameters_.mass_kg * parameters_.gravity_m_s2 : 0.0;
  return force_.at(time_s) + weight;
}

double ForcedPlate::reaction_N(const Scene& scene) const {
  return scene.walls[wall_].force.z();
}

void pushRigidPlate(Wall& wall, double upward_N, double downward_N, double inertialMass_kg,
                    double dt) {
  const double vz = wall.velocity.z() + dt * (upward_N - downward_N) / inertialMass_kg;
  wall.velocity = Vec3(0.0, 0.0, vz);
  wall.angularVelocity.setZero();
}

void ForcedPlate::operator()(Scene& scene) const {
  // F is taken at scene.time, the instant of the contact force summed last step (the head had
  // already advanced to its present pose when it was computed).
  Wall& head = scene.walls[wall_];
  pushRigidPlate(head, head.force.z(), drivingForce_N(scene.time),
                 parameters_.inertialMassScale * parameters_.mass_kg, scene.dt);
}

}  // namespace hmadem::control
