#pragma once
// The asphalt vibratory compaction protocol (chapter 5 of the founding document), after the
// specimen has settled in the mold: place the compaction head just above the packing, bring it to
// the static pressure by servo (the head coming down), then let it go as a ForcedPlate under
// F(t) = F_static + F_vib sin(2πft), one curve.csv row per `record_cycles` vibration cycles, until
// a time or a height.
//
// Scene layout it expects (buildScene): a cylinder mold (walls[0] the bottom plane, walls[1] the
// mold) or a box (walls[0]). It adds the head, an infinite plane facing down, as the last wall.

#include <string>
#include <vector>

#include "hmadem/engine/simulation.hpp"
#include "hmadem/io/run_output.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/specimen_state.hpp"
#include "hmadem/protocol/vibratory_definition.hpp"

namespace hmadem::protocol {

// One record: what curve.csv holds and summary.json reports.
struct VibrationState {
  double cycle = 0.0;  // vibration cycles since the vibrators started
  double time_s = 0.0;
  double height_mm = 0.0;
  double air_voids_pct = 0.0;    // eq. 4-1 from the head's height
  double pressure_kPa = 0.0;     // mean contact pressure on the head over the interval
  double maxPressure_kPa = 0.0;  // peak contact pressure over the interval
  double amplitude_mm = 0.0;     // half the head's peak-to-peak travel over the interval
  double liftOff = 0.0;          // fraction of the interval's steps the head touched nothing
};

struct VibratoryResult {
  std::vector<VibrationState> curve;  // cycle 0 (after the preload) first
  bool preloaded = false;
  double preload_time_s = 0.0;
  std::string stopReason;
};

struct VibratoryFrame {
  VoidsRatios ratios;
  double area_m2 = 0.0;
};

std::vector<std::string> vibratoryCurveColumns();

VibratoryResult compactVibratory(Simulation& sim, const VibratoryDefinition& vibratory,
                                 const VibratoryFrame& frame, io::RunOutput& output);

// `hmadem run` for protocol "vibratory" (settle, then compactVibratory), writes summary.json.
int runVibratory(io::ScenarioReader& reader, const RunOptions& options);

}  // namespace hmadem::protocol
