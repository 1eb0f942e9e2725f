#pragma once
// ForcedPlate: the compaction head of the asphalt vibratory compactor (chapter 5 of the founding
// document) as a rigid body with one degree of freedom, the vertical. A force function pushes it
// down (figure 5.2 of the document: a static force plus the sinusoidal force of the rotating
// eccentric weights of the vibrators),
//   F(t) = F_static + F_vib · sin(2π f (t − t0)),
// the particles push it up with the contact force the engine sums on the wall, and, as an option,
// its own weight m·g acts too. The head is integrated with the engine's leapfrog:
//   v(t + Δt/2) = v(t − Δt/2) + Δt · (F_contact(t) − F(t) − m g) / (S m),   z += v Δt
// (the wall advances by its velocity in the engine's drive stage). S is the inertial mass scale of
// the run: the head is scaled with the particles so that the ratio of head to specimen inertia,
// which sets the dynamic response of the vibrating system, is kept (docs/validation/vibratory.md).
// Nothing holds the head on the specimen when F(t) < F_contact: with a vibration force above the
// static force it lifts off and lands again, as the real head does.

#include <cstddef>

#include "hmadem/engine/scene.hpp"

namespace hmadem::control {

// F(t) = F_static + F_vib · sin(2π f (t − t0)) (N), positive downward.
struct VibrationForce {
  double static_N = 0.0;
  double amplitude_N = 0.0;
  double frequency_Hz = 60.0;  // 3600 vibrations per minute (the document's vibrators)
  double startTime_s = 0.0;    // t0: the phase of the sine starts here
  double at(double time_s) const;
};

struct ForcedPlateParameters {
  double mass_kg = 50.0;           // true mass of the head (inertia and, with weight, load)
  double inertialMassScale = 1.0;  // S: the inertial mass is S × mass_kg
  bool weight = false;             // add m·g to F(t) (false: F_static is the whole static load)
  double gravity_m_s2 = 9.81;
};

// One leapfrog step of a rigid plate free to move vertically only: the particles push it up with
// `upward_N` (the contact force summed last step, at the plate's present pose), `downward_N`
// pushes it down. Sets wall.velocity (x, y zero) and zeroes its angular velocity; the engine then
// advances it.
void pushRigidPlate(Wall& wall, double upward_N, double downward_N, double inertialMass_kg,
                    double dt);

// The head pushes downward (−z): the particles load it upward, so its reaction is +force.z.
class ForcedPlate {
 public:
  ForcedPlate(std::size_t wall, ForcedPlateParameters parameters, VibrationForce force);

  // A wall driver: sets the head's vertical velocity for this step from the force balance (x, y
  // and angular velocity zero).
  void operator()(Scene& scene) const;

  // Downward force the head applies by F(t) and (optionally) its weight at `time_s` (N).
  double drivingForce_N(double time_s) const;
  // Upward contact force of the particles on the head from the last step (N).
  double reaction_N(const Scene& scene) const;
  const VibrationForce& force() const { return force_; }
  const ForcedPlateParameters& parameters() const { return parameters_; }

 private:
  std::size_t wall_;
  ForcedPlateParameters parameters_;
  VibrationForce force_;
};

}  // namespace hmadem::control
