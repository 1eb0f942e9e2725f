#include "hmadem/control/ram_plate.hpp"

#include <algorithm>

#include "hmadem/core/units.hpp"

namespace hmadem::control {

RamPlate::RamPlate(ServoPlate servo, double mass_kg) : servo_(servo), mass_kg_(mass_kg) {}

double RamPlate::mass_kg(const Scene& scene) const {
  return mass_kg_ * scene.inertialMassScale;
}

void RamPlate::operator()(Scene& scene) const {
  Wall& wall = scene.walls[servo_.wall()];
  const double excess = servo_.parameters().targetForce_N() - servo_.load_N(scene);  // > 0: down
  const double guard = servo_.parameters().maxSpeed_mm_s * units::mm;
  const double down = -wall.velocity.z() + scene.dt * excess / mass_kg(scene);
  wall.velocity = Vec3(0.0, 0.0, -std::clamp(down, -guard, guard));
}

}  // namespace hmadem::control
