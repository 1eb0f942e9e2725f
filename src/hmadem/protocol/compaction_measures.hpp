#pragma once
// Measures and stages every compaction protocol shares (SGC, vibratory, kneading): the power the
// walls put into the particles (for the kinetic-to-work quasi-static check) and the servo preload
// that seats a platen on the settled packing before the compaction proper starts.

#include <string>

#include "hmadem/control/servo_plate.hpp"
#include "hmadem/engine/simulation.hpp"
#include "hmadem/protocol/stage.hpp"

namespace hmadem::protocol {

// Power the walls put into the particles (W): a wall feels `force`, so it pushes with −force.
double wallPower(const Scene& scene);

// How far the stones of the particle pairs in contact (their films touch; for bare laws their
// surfaces) overlap, as a share of R_a + R_b: what the film and the stone core allow (issue 13).
struct ContactOverlaps {
  std::size_t contacts = 0;      // pairs in contact
  double meanOverlap_pct = 0.0;  // mean of max(δ, 0)/(R_a + R_b), %
  double maxOverlap_pct = 0.0;   // largest δ/(R_a + R_b), % (negative: every pair has a gap)
  double bearing_pct = 0.0;      // share of contacts whose stones bear (CoatedStoneLaw), %
};
ContactOverlaps contactOverlaps(const Simulation& sim);

struct PreloadSettings {
  double target_Pa = 0.0;   // pressure the servo must reach
  double window_s = 0.0;    // the mean pressure is judged over windows this long (≥ 20 steps)
  double tolerance = 0.02;  // ends when a window's mean is within ±tolerance of the target
  double maxTime_s = 5.0;   // gives up after this long
};

struct PreloadResult {
  bool reached = false;
  double time_s = 0.0;  // time taken
};

// The preload stage: steps (the drivers already include `servo`) until the mean pressure over a
// window is within the tolerance of the target ("reached") or the time is up ("time").
Stage preloadStage(const control::ServoPlate& servo, const PreloadSettings& settings,
                   io::RunOutput& output, PreloadResult& result);

// A platen (the SGC's top platen, the vibratory head) laid facing down more than a skin above the
// packing, so the neighbour list sees it before it touches anything (Simulation::
// updateNeighbours), driven by `driver` and seated by `servo` (preloadStage). Its end warns when
// the preload failed and logs where the platen went.
struct PlatenSeat {
  double gap_mm = 0.0;      // platen_gap_mm of the protocol
  std::string wallName;     // "top platen", "compaction head"
  std::string placed;       // the log line's subject: "sgc: platen", "vibratory: head"
  std::string preloadName;  // "preload", "static pressure"
  std::string timeKey;      // the key the failure warning names
  std::string failure;      // its message
};
Stage seatPlaten(const control::ServoPlate& servo, const PreloadSettings& settings,
                 const PlatenSeat& seat, Simulation::WallDriver driver, io::RunOutput& output,
                 PreloadResult& result);

}  // namespace hmadem::protocol
