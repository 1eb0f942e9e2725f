#pragma once
// The [vibratory] table of a scenario (protocol "vibratory", chapter 5 of the founding document):
// the asphalt vibratory compactor's head, its force function (static pressure plus the vibration
// force of the eccentric setting, table 5.1), the stop rule and the recording interval.

#include "hmadem/control/forced_plate.hpp"
#include "hmadem/control/servo_plate.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {

// Table 5.1 (VIBCO vibrator manual): the vibration force of ONE vibrator at eccentric setting
// 1…6 (N). The compactor has two vibrators on the head; see vibrationForce_N.
double eccentricSettingForce_N(int setting);

struct VibratoryDefinition {
  // 60 psi = 413.64 kPa: 90 psi down less the 30 psi counter-balance (section 5.2).
  double staticPressure_kPa = 413.64;
  int eccentricSetting = 3;         // 1…6 (table 5.1); ignored when vibrationForce_N is given
  int vibrators = 2;                // vibrators bolted to the head (section 5.2)
  double vibrationForce_N = 0.0;    // total amplitude F_vib on the head; 0: from the setting
  double speed_vpm = 3600.0;        // vibrations per minute (the document's vibrators)
  double headMass_kg = 50.0;        // not given by the document (our assumption)
  bool headWeight = false;          // add m·g to F(t): false, F_static is the net static load
  double time_s = 1.0;              // stop after this much vibration
  double stopHeight_mm = 0.0;       // 0: no height stop
  int recordCycles = 1;             // one curve.csv row per this many vibration cycles
  double snapshotInterval_s = 0.0;  // 0: snapshots after the preload and at the end only
  // Seating: the head is placed just above the packing and brought to the static pressure by the
  // servo of the SGC (appendix C), the compactor's "head comes down", before the vibrators start.
  double platenGap_mm = 1.0;
  double preloadMaxTime_s = 2.0;
  double preloadTolerance = 0.05;
  control::ServoPlateParameters servo;  // pressure and area set from the static pressure
  // Density scaling: none unless [engine] inertial_mass_scale is given, and then the head's
  // inertia is scaled with the particles' (docs/validation/vibratory.md).
  double massScale = 1.0;

  double frequency_Hz() const { return speed_vpm / 60.0; }
  double amplitude_N() const;  // F_vib: vibrationForce_N, or vibrators × table 5.1
};

// Reads [vibratory]. The mold may be a cylinder (150 mm) or a box (the 125 × 300 mm beam).
VibratoryDefinition readVibratory(io::ScenarioReader& reader,
                                  const specimen::SceneDefinition& scene);

// The force function of the head for a mold of cross-section `area_m2`, starting at `t0`.
control::VibrationForce vibrationForce(const VibratoryDefinition& v, double area_m2, double t0);

}  // namespace hmadem::protocol
