#include "hmadem/control/apa_wheel.hpp"

#include <algorithm>
#include <cmath>

namespace hmadem::control {

std::optional<double> apaCyclePeriod_s(int speedSetting) {
  switch (speedSetting) {
    case 10:
      return 3.0;
    case 20:
      return 1.5;
    case 30:
      return 1.0;
    case 40:
      return 0.75;
    case 50:
      return 0.6;
    default:
      return std::nullopt;
  }
}

double WheelSchedule::passPeriod_s() const {
  return 0.5 * cyclePeriod_s;
}

int WheelSchedule::pass(double time_s) const {
  const double elapsed = std::max(0.0, time_s - startTime_s);
  return static_cast<int>(std::floor(elapsed / passPeriod_s()));
}

int WheelSchedule::plateUnderWheel(double time_s) const {
  const double elapsed = std::max(0.0, time_s - startTime_s);
  const double inPass = elapsed / passPeriod_s() - std::floor(elapsed / passPeriod_s());
  const int along = std::clamp(static_cast<int>(std::floor(inPass * plates)), 0, plates - 1);
  return pass(time_s) % 2 == 0 ? along : plates - 1 - along;
}

}  // namespace hmadem::control
