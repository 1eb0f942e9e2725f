#pragma once
// The wheel of the Asphalt Pavement Analyzer rolling back and forth over the row of kneading
// plates (chapter 6 of the founding document, figures 6.5 and 6.6): in each pass the wheel
// crosses the row once, standing over each plate for an equal share of the pass, and loads only
// that plate; forward passes run from plate 0 to plate n−1, backward passes from n−1 to 0. A
// cycle of the APA is a forward and a backward pass (its period is table 6.1's s/cycle), so a
// pass lasts half the period and the wheel is over a plate for period / (2n).

#include <optional>

namespace hmadem::control {

// Table 6.1: APA wheel speed setting 10, 20, 30, 40, 50 → 3, 1.5, 1, 0.75, 0.6 s per cycle.
// Empty for any other setting.
std::optional<double> apaCyclePeriod_s(int speedSetting);

struct WheelSchedule {
  int plates = 16;              // 305 mm box / 19.05 mm plates
  double cyclePeriod_s = 1.0;   // speed setting 30 (the document's default)
  double startTime_s = 0.0;     // the first forward pass starts here
  double passPeriod_s() const;  // half a cycle
  // Passes completed (0 before the first ends); time before the start counts as pass 0.
  int pass(double time_s) const;
  // The plate the wheel is over at `time_s` (0 … plates − 1).
  int plateUnderWheel(double time_s) const;
};

}  // namespace hmadem::control
