#pragma once
// RamPlate: the gyratory compactor's ram as the laboratory has it, a platen pressed by a constant
// force (the hydraulic or pneumatic pressure of the ram over its area), moving as a mass:
//   M·dv/dt = F_target − F,   v the platen's downward speed, F its load (ServoPlate::load_N: the
//   stones' contacts plus the mastic's pore pressure),
// advanced with the symplectic Euler step (v first, then the wall moves by v·Δt). M is the ram's
// moving mass times the run's inertial mass scale S, as the particles' inertia is scaled.
// Why (docs/validation/sgc.md, "The stone core rerun with the servo's opening uncapped"): a
// velocity-driven servo answers the load of the last step; on a stiff stone core the top stones
// bounce between platen and skeleton and the servo, one step late each time, held 20 % over the
// target. A mass under a constant force needs no stiffness estimate: over any time its load's mean
// differs from the target only by M·Δv / time, so while the platen does not speed up the mean
// load is the target whatever the contacts do.
// The speed stays below the servo's servo_max_speed_mm_s (a guard against a platen falling
// through an emptied mold); within it nothing is clamped.

#include <cstddef>

#include "hmadem/control/servo_plate.hpp"
#include "hmadem/engine/scene.hpp"

namespace hmadem::control {

class RamPlate {
 public:
  // `servo` gives the wall, the target force, the load and the speed guard; mass_kg > 0.
  RamPlate(ServoPlate servo, double mass_kg);

  // A wall driver: sets the platen's vertical velocity for this step (x and y zero, angular
  // velocity untouched, as ServoPlate does).
  void operator()(Scene& scene) const;
  // M: the moving mass times the scene's inertial mass scale (kg).
  double mass_kg(const Scene& scene) const;

 private:
  ServoPlate servo_;
  double mass_kg_;
};

}  // namespace hmadem::control
