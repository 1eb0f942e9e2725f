#pragma once
// Measures and stages every compaction protocol shares (SGC, vibratory, kneading): the power the
// walls put into the particles (for the kinetic-to-work quasi-static check) and the servo preload
// that seats a platen on the settled packing before the compaction proper starts.

#include "hmadem/control/servo_plate.hpp"
#include "hmadem/engine/simulation.hpp"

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

// Steps `sim` (whose drivers already include `servo`) until the mean pressure over a window is
// within the tolerance of the target. Returns whether it got there; `time_s` is the time taken.
bool preloadServo(Simulation& sim, const control::ServoPlate& servo,
                  const PreloadSettings& settings, double& time_s);

}  // namespace hmadem::protocol
