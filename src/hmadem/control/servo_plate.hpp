#pragma once
// ServoPlate: holds a target vertical pressure on a platen by moving it (the constant-pressure
// engine of appendix C of the founding document). Each step the platen moves by the force error
// divided by the stiffness of the contacts it touches, times a gain, capped at a speed:
//   Δz = gain · (F_target − F) / Σ k_contact,   |Δz| ≤ v_max · Δt
// (closing also ≤ the strain-rate cap below). Unclamped, the rule keeps the mean of the force
// error over 1/Σk at zero while the platen stays in place, so the mean pressure holds the target.
// Appendix C uses gain 1 and the contact k_n; here k is the law's instantaneous stiffness
// (maxStiffness, the Maxwell spring for Burgers), which never overestimates the response, and the
// gain below 1 keeps the plate from chasing the particles' dynamic rebound. Without contacts the
// plate advances at v_max (the approach of appendix C when stiffnessCompressionPlate = 0).
//
// With a mix, the platen also carries the mastic's pore pressure u once the mastic fills the
// pores (mix/mastic_pores.hpp): its load is the stones' contacts plus u·A (Terzaghi), and Σ k
// includes A²·(−du/dV), so that the servo holds the total pressure and unloads the stones when the
// specimen is full.

#include <cstddef>

#include "hmadem/control/mastic_pore_load.hpp"
#include "hmadem/engine/scene.hpp"

namespace hmadem::control {

struct ServoPlateParameters {
  double pressure_kPa = 600.0;  // target vertical pressure (AASHTO T 312: 600 kPa)
  double area_m2 = 0.0;         // loaded area the pressure acts on (m²), > 0
  // Fraction of the force error closed per step, in (0, 1]. On the column pack of
  // tests/physics/test_control_servo_plate.cpp 0.5 rings at the contact frequency (±10 %) and
  // 0.2 and below hold the pressure within ±2 % every step.
  double gain = 0.1;
  double maxSpeed_mm_s = 50.0;  // speed cap of the platen (appendix C: max_vel)
  // A second cap on the closing speed only, as a strain rate of the specimen (1/s; 0: none):
  // v_down ≤ rate × (z − base), the platen's height above the base. With scaled inertia a platen
  // closing at max_vel compresses the loose packing dynamically; capping the strain rate keeps
  // the inertial number of the compression below the target as the gyration's is (see
  // sgc_run.cpp). The platen opens at up to max_vel: held back when the specimen pushes it up (a
  // gyrated skeleton of stiff stone contacts dilates in bursts), it would press on with more than
  // the target. With a 3 GPa stone core the capped opening raised the SGC's mean pressure from
  // 600 to 990 kPa (docs/validation/sgc.md, "Stone core stiffness").
  double maxStrainRate_1_s = 0.0;
  double base_m = 0.0;  // height of the specimen's base (the bottom platen)
  // The mastic's pore pressure on the platen (the servo gives it its area and base; off while
  // its coarseVolume_m3 is 0).
  MasticPoreLoad pores;
  double targetForce_N() const;  // pressure × area
};

// The platen pushes downward (−z): the particles load it upward, so its load is +force.z.
class ServoPlate {
 public:
  ServoPlate(std::size_t wall, ServoPlateParameters parameters);

  // A wall driver: sets the platen's vertical velocity for this step (x and y velocity zero,
  // angular velocity untouched, so a gyration driver added after it can tilt and turn it).
  void operator()(Scene& scene) const;
  // The same rule with Σ k given (N/m), for a driver that has found the contacts itself.
  void drive(Scene& scene, double contactStiffness_N_per_m) const;

  // Vertical load on the platen from the last step (N): the stones' contacts plus the mastic's
  // pore pressure over the area; and the (total) pressure it means (Pa).
  double load_N(const Scene& scene) const;
  double pressure_Pa(const Scene& scene) const;
  // The mastic's pore pressure u at the platen's height now (Pa; 0 without pores).
  double porePressure_Pa(const Scene& scene) const;
  // Σ k of the particles touching the platen now (N/m).
  double contactStiffness(const Scene& scene) const;
  const ServoPlateParameters& parameters() const { return parameters_; }
  std::size_t wall() const { return wall_; }

 private:
  std::size_t wall_;
  ServoPlateParameters parameters_;
};

}  // namespace hmadem::control
