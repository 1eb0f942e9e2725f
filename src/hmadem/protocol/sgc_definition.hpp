#pragma once
// The [sgc] table of a scenario (protocol "sgc", chapter 4 of the founding document): the
// gyratory compactor's settings with AASHTO T 312 defaults, the servo, the stop rule, the report
// points N_ini / N_des / N_max and the density scaling (DESIGN.md "Density scaling").

#include <vector>

#include "hmadem/control/gyratory_motion.hpp"
#include "hmadem/control/servo_plate.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {

struct SgcDefinition {
  control::GyratoryMotionParameters gyration;  // angle_deg, speed_rpm, kinematics
  control::ServoPlateParameters servo;         // pressure_kPa, gain, max speed
  // sgc.platen: in the gyrations the platen is a mass under the target force (control::RamPlate,
  // "ram", the default) or the servo ("servo"); the preload seats it with the servo either way.
  bool ram = true;
  double ramMass_kg = 1.0;     // the ram's moving mass before the mass scale (sgc.md: 1, 5, 25 kg)
  int gyrations = 160;         // stop after this many (default N_max)
  double stopHeight_mm = 0.0;  // 0: no height stop
  int nIni = 8, nDes = 100, nMax = 160;  // report points (Superpave design levels)
  double platenGap_mm = 1.0;             // top platen placed this far above the packing
  double preloadMaxTime_s = 30.0;        // servo-only stage before gyration, at most
  double preloadTolerance = 0.02;        // ends when the pressure is within ±2 %
  std::vector<int> snapshotGyrations;    // default: N_ini, N_des, N_max (≤ gyrations)
  // Density scaling: explicit [engine] inertial_mass_scale, or automatic so that the design
  // inertial number (targetInertialNumber) is met; the run warns above warnInertialNumber.
  double targetInertialNumber = 5e-3;  // docs/validation/sgc.md: convergence study
  double warnInertialNumber = 1e-2;
  double warnKineticToWork = 1e-2;
  bool explicitMassScale = false;
  // The film's slip compaction flows into the air voids: the platen hands it their share
  // (control::FilmOutflow, from the preload on).
  bool filmOutflow = false;
  // servo.maxStrainRate_1_s came from sgc.servo_max_strain_rate_1_s; otherwise sgc_run sets it
  // from the mass scale (quasiStaticStrainRate).
  bool explicitStrainRate = false;
  // Settling runs with its own scale, [settle] mass_scale (inertia and weight together, see
  // settle_stage.hpp); the compaction scale is switched in after settling.
};

// Reads [sgc] (and records whether [engine] inertial_mass_scale was given). Checks the mold
// against the largest particle of `scene`.
SgcDefinition readSgc(io::ScenarioReader& reader, const specimen::SceneDefinition& scene);

// The design shear rate of a gyration (1/s): the mold's tilt θ swept at 2πf, plus a vertical
// strain rate of 1 % per gyration (early compaction). An angle of 0 uses the rate of 1.25°.
double designShearRate(const control::GyratoryMotionParameters& gyration);
// Mean particle diameter (m).
double meanDiameter(const specimen::ParticleDefinition& particles);
// The fastest compression whose inertial number is the target at mass scale S (1/s):
// ε̇ = I_target / (d̄·√(S·ρ/p)). With the automatic S this is the design shear rate itself.
double quasiStaticStrainRate(const SgcDefinition& sgc, const specimen::SceneDefinition& scene,
                             double massScale);

// The mass scale S ≥ 1 that gives the target inertial number at the design shear rate
// (motion/density_scaling.hpp).
double automaticMassScale(const SgcDefinition& sgc, const specimen::SceneDefinition& scene);

}  // namespace hmadem::protocol
