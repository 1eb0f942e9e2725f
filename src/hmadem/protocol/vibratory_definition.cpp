#include "hmadem/protocol/vibratory_definition.hpp"

#include <array>
#include <cmath>
#include <string>

#include "hmadem/core/units.hpp"

namespace hmadem::protocol {

using io::IntRange;
using io::Range;

double eccentricSettingForce_N(int setting) {
  static constexpr std::array<double, 6> kTable51 = {222.5, 2225.0, 4227.5, 5785.0, 6675.0, 7565.0};
  return kTable51.at(static_cast<std::size_t>(setting - 1));
}

double VibratoryDefinition::amplitude_N() const {
  return vibrationForce_N > 0.0 ? vibrationForce_N
                                : vibrators * eccentricSettingForce_N(eccentricSetting);
}

VibratoryDefinition readVibratory(io::ScenarioReader& reader,
                                  const specimen::SceneDefinition& scene) {
  VibratoryDefinition d;
  specimen::requireFilmOutflow(
      reader, scene.film,
      "the vibratory head does not hand the film the pores' air share (only the "
      "SGC platen does)");
  d.staticPressure_kPa =
      reader.number("vibratory.static_pressure_kPa", Range::open(0.0, 1e5), d.staticPressure_kPa);
  d.eccentricSetting = static_cast<int>(
      reader.integer("vibratory.eccentric_setting", IntRange::closed(1, 6), d.eccentricSetting));
  d.vibrators =
      static_cast<int>(reader.integer("vibratory.vibrators", IntRange::closed(1, 8), d.vibrators));
  d.vibrationForce_N =
      reader.number("vibratory.vibration_force_N", Range::closed(0.0, 1e6), d.vibrationForce_N);
  d.speed_vpm = reader.number("vibratory.speed_vpm", Range::open(0.0, 60000.0), d.speed_vpm);
  d.headMass_kg = reader.number("vibratory.head_mass_kg", Range::open(0.0, 1e4), d.headMass_kg);
  d.headWeight = reader.boolean("vibratory.head_weight", d.headWeight);
  d.time_s = reader.number("vibratory.time_s", Range::open(0.0, 1e4), d.time_s);
  d.stopHeight_mm = reader.number("vibratory.stop_height_mm", Range::nonNegative(), 0.0);
  d.recordCycles = static_cast<int>(
      reader.integer("vibratory.record_cycles", IntRange::closed(1, 1000000), d.recordCycles));
  d.snapshotInterval_s =
      reader.number("vibratory.snapshot_interval_s", Range::nonNegative(), d.snapshotInterval_s);
  d.platenGap_mm =
      reader.number("vibratory.platen_gap_mm", Range::closed(0.0, 100.0), d.platenGap_mm);
  d.preloadMaxTime_s =
      reader.number("vibratory.preload_max_time_s", Range::positive(), d.preloadMaxTime_s);
  d.preloadTolerance =
      reader.number("vibratory.preload_tolerance", Range::open(0.0, 1.0), d.preloadTolerance);
  d.servo.gain = reader.number("vibratory.servo_gain", Range::openClosed(0.0, 1.0), d.servo.gain);
  d.servo.maxSpeed_mm_s =
      reader.number("vibratory.servo_max_speed_mm_s", Range::open(0.0, 1e4), d.servo.maxSpeed_mm_s);
  d.servo.pressure_kPa = d.staticPressure_kPa;
  d.servo.area_m2 = scene.mold.crossSection_m2();
  d.massScale = scene.engine.inertialMassScale;

  const double largest_mm = scene.particles.diameterMax_mm;
  const double inner_mm = scene.mold.shape == specimen::MoldShape::Cylinder
                              ? scene.mold.diameter_mm
                              : std::min(scene.mold.length_mm, scene.mold.width_mm);
  if (largest_mm >= inner_mm) {
    throw InputError(
        reader.context(scene.mold.shape == specimen::MoldShape::Cylinder ? "mold.diameter_mm"
                                                                         : "mold.width_mm",
                       "> the largest particle (" + std::to_string(largest_mm) + " mm)"),
        "the mold is smaller than the largest particle");
  }
  return d;
}

control::VibrationForce vibrationForce(const VibratoryDefinition& v, double area_m2, double t0) {
  control::VibrationForce f;
  f.static_N = v.staticPressure_kPa * units::kPa * area_m2;
  f.amplitude_N = v.amplitude_N();
  f.frequency_Hz = v.frequency_Hz();
  f.startTime_s = t0;
  return f;
}

}  // namespace hmadem::protocol
