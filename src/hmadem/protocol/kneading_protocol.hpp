#pragma once
// The APA linear kneading compaction protocol (chapter 6 of the founding document), after the
// specimen has settled in the box: place the row of plates on the packing (each just above the
// particles under it), seat them under a small load, then roll the wheel back and forth over them
// (KneadingRow), one curve.csv row per pass, until a number of passes or a height.
//
// Scene layout it expects (buildScene with a box mold): walls[0] the box. It adds each plate's
// bottom face and, with plate_sides, the side faces between neighbouring plates.

#include <string>
#include <vector>

#include "hmadem/engine/simulation.hpp"
#include "hmadem/io/run_output.hpp"
#include "hmadem/protocol/kneading_definition.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/specimen_state.hpp"

namespace hmadem::protocol {

struct PassState {
  int pass = 0;
  double time_s = 0.0;
  double height_mm = 0.0;      // mean height of the plates' bottom faces
  double heightMin_mm = 0.0;   // lowest plate
  double heightMax_mm = 0.0;   // highest plate
  double air_voids_pct = 0.0;  // eq. 4-1 from the mean height over the box's cross-section
  double pressure_kPa = 0.0;   // mean pressure under the loaded plate during the pass
  double wheelLoad_N = 0.0;    // mean load the wheel put through its plate during the pass
};

struct KneadingResult {
  std::vector<PassState> curve;  // pass 0 (after seating) first
  std::string stopReason;
};

struct KneadingFrame {
  VoidsRatios ratios;
  double area_m2 = 0.0;  // the box's inner length × width
  double length_m = 0.0;
  double width_m = 0.0;
};

std::vector<std::string> kneadingCurveColumns();

KneadingResult compactKneading(Simulation& sim, const KneadingDefinition& kneading,
                               const KneadingFrame& frame, io::RunOutput& output);

// `hmadem run` for protocol "kneading" (settle, then compactKneading), writes summary.json.
int runKneading(io::ScenarioReader& reader, const RunOptions& options);

}  // namespace hmadem::protocol
