#pragma once
// The [kneading] table of a scenario (protocol "kneading", chapter 6 of the founding document):
// the APA linear kneading compactor — a row of 19.05 mm steel plates on the mix in an open-top box
// (305 mm long, 75 mm high, 50/100/200 mm wide), loaded one at a time by the APA wheel rolling
// back and forth at the period of its speed setting (table 6.1).

#include "hmadem/control/apa_wheel.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {

inline constexpr double kApaMaxWheelLoad_N = 1178.0;  // 265 lb (section 6.5.4)

struct KneadingDefinition {
  int speedSetting = 30;           // table 6.1; 30 = 1 s per cycle (the document's default)
  double cyclePeriod_s = 1.0;      // from the setting, or given as cycle_period_s
  double plateWidth_mm = 19.05;    // 3/4 in
  int plates = 16;                 // as many as fit the box length (305 / 19.05 → 16)
  double wheelLoad_N = 0.0;        // wheel_load_N, or plate_pressure_kPa × plate area
  double platePressure_kPa = 0.0;  // the pressure that load means under a plate
  // A plate is a steel block 19.05 mm × box width × plate_height_mm (7850 kg/m³) unless
  // plate_mass_kg is given; its weight loads the mix while the wheel is elsewhere (plate_weight
  // = false: no load then, as the document's figure 6.6).
  double plateMass_kg = 0.0;  // 0 until read: the steel block
  bool plateWeight = true;
  double seatPressure_kPa = 20.0;  // all plates pushed by this before the wheel starts
  double servoGain = 0.5;          // the plates' servo (appendix C), see KneadingRow
  // The plates' speed cap: 2 m/s lets a plate carry the wheel load within its time under the wheel;
  // a slower cap (100 mm/s) makes the result independent of the mass scale but the plates then
  // carry a fraction of the load (docs/validation/kneading.md, "The plates' speed").
  double servoMaxSpeed_mm_s = 2000.0;
  int passes = 20;               // stop after this many passes (a cycle is two passes)
  double stopHeight_mm = 0.0;    // 0: no height stop (mean height of the plates)
  bool plateSides = true;        // plates are solid blocks with vertical side faces
  double plateHeight_mm = 75.0;  // height of the side faces
  double platenGap_mm = 1.0;     // each plate starts this far above the packing under it
  double seatTime_s = 0.1;       // seating before the wheel starts
  double massScale = 1.0;        // [engine] inertial_mass_scale, for the compaction
  double widthOfBox_mm = 100.0;  // the box width the plates span (from [mold])
  double plateArea_m2() const;
};

// Reads [kneading]; the mold must be a box. The wheel load must not exceed the APA's 1178 N.
KneadingDefinition readKneading(io::ScenarioReader& reader, const specimen::SceneDefinition& scene);

}  // namespace hmadem::protocol
