#include "hmadem/protocol/kneading_definition.hpp"

#include <cmath>
#include <string>

#include <fmt/core.h>

#include "hmadem/core/units.hpp"

namespace hmadem::protocol {

using io::IntRange;
using io::Range;

double KneadingDefinition::plateArea_m2() const {
  return plateWidth_mm * units::mm * widthOfBox_mm * units::mm;
}

KneadingDefinition readKneading(io::ScenarioReader& reader,
                                const specimen::SceneDefinition& scene) {
  KneadingDefinition d;
  specimen::requireFilmOutflow(
      reader, scene.film,
      "the kneading plate does not hand the film the pores' air share (only the "
      "SGC platen does)");
  if (scene.mold.shape != specimen::MoldShape::Box) {
    throw InputError(
        reader.context("mold.shape", "box"),
        "the APA kneading compactor needs a box mold (305 mm long, 50/100/200 mm wide)");
  }
  d.widthOfBox_mm = scene.mold.width_mm;
  d.speedSetting = static_cast<int>(
      reader.integer("kneading.speed_setting", IntRange::closed(10, 50), d.speedSetting));
  const auto period = control::apaCyclePeriod_s(d.speedSetting);
  if (!period) {
    throw InputError(reader.context("kneading.speed_setting", "one of 10, 20, 30, 40, 50"),
                     "no such APA wheel speed setting (table 6.1)");
  }
  d.cyclePeriod_s = reader.number("kneading.cycle_period_s", Range::open(0.0, 1000.0), *period);
  d.plateWidth_mm = reader.number("kneading.plate_width_mm",
                                  Range::openClosed(0.0, scene.mold.length_mm), d.plateWidth_mm);
  d.plates = static_cast<int>(std::floor(scene.mold.length_mm / d.plateWidth_mm + 1e-9));

  const bool byLoad = reader.has("kneading.wheel_load_N");
  const bool byPressure = reader.has("kneading.plate_pressure_kPa");
  if (byLoad && byPressure) {
    throw InputError(
        reader.context("kneading.plate_pressure_kPa", "wheel_load_N or this, not both"),
        "the wheel load is given twice");
  }
  if (byLoad) {
    d.wheelLoad_N =
        reader.number("kneading.wheel_load_N", Range::openClosed(0.0, kApaMaxWheelLoad_N));
    d.platePressure_kPa = d.wheelLoad_N / d.plateArea_m2() / units::kPa;
  } else {
    d.platePressure_kPa =
        reader.number("kneading.plate_pressure_kPa", Range::open(0.0, 1e5), 600.0);
    d.wheelLoad_N = d.platePressure_kPa * units::kPa * d.plateArea_m2();
    if (d.wheelLoad_N > kApaMaxWheelLoad_N) {
      throw InputError(
          reader.context("kneading.plate_pressure_kPa",
                         fmt::format("<= {:.1f} kPa on a {:.2f} × {:.0f} mm plate (the APA's {} N)",
                                     kApaMaxWheelLoad_N / d.plateArea_m2() / units::kPa,
                                     d.plateWidth_mm, d.widthOfBox_mm, kApaMaxWheelLoad_N)),
          fmt::format("the wheel load would be {:.0f} N, above the APA maximum", d.wheelLoad_N));
    }
  }
  d.passes =
      static_cast<int>(reader.integer("kneading.passes", IntRange::closed(1, 1000000), d.passes));
  d.stopHeight_mm = reader.number("kneading.stop_height_mm", Range::nonNegative(), 0.0);
  d.plateSides = reader.boolean("kneading.plate_sides", d.plateSides);
  d.plateHeight_mm =
      reader.number("kneading.plate_height_mm", Range::open(0.0, 1000.0), d.plateHeight_mm);
  d.platenGap_mm =
      reader.number("kneading.platen_gap_mm", Range::closed(0.0, 100.0), d.platenGap_mm);
  d.seatTime_s = reader.number("kneading.seat_time_s", Range::nonNegative(), d.seatTime_s);
  const double steel_kg = 7850.0 * d.plateWidth_mm * units::mm * d.widthOfBox_mm * units::mm *
                          d.plateHeight_mm * units::mm;
  d.plateMass_kg = reader.number("kneading.plate_mass_kg", Range::open(0.0, 1e3), steel_kg);
  d.plateWeight = reader.boolean("kneading.plate_weight", d.plateWeight);
  d.seatPressure_kPa = reader.number("kneading.seat_pressure_kPa",
                                     Range::closed(0.0, d.platePressure_kPa), d.seatPressure_kPa);
  d.servoGain = reader.number("kneading.servo_gain", Range::openClosed(0.0, 1.0), d.servoGain);
  d.servoMaxSpeed_mm_s =
      reader.number("kneading.servo_max_speed_mm_s", Range::open(0.0, 1e5), d.servoMaxSpeed_mm_s);
  d.massScale = scene.engine.inertialMassScale;

  const double largest_mm = scene.particles.diameterMax_mm;
  if (largest_mm >= scene.mold.width_mm) {
    throw InputError(reader.context("mold.width_mm", "> the largest particle (" +
                                                         std::to_string(largest_mm) + " mm)"),
                     "the box is narrower than the largest particle");
  }
  return d;
}

}  // namespace hmadem::protocol
