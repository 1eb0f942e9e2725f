#include "hmadem/protocol/vibratory_protocol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "hmadem/control/forced_plate.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/protocol/compaction_measures.hpp"

namespace hmadem::protocol {

std::vector<std::string> vibratoryCurveColumns() {
  return {"max_pressure_kPa", "head_amplitude_mm", "lift_off_fraction", "kinetic_to_work"};
}

VibratoryResult compactVibratory(Simulation& sim, const VibratoryDefinition& vibratory,
                                 const VibratoryFrame& frame, io::RunOutput& output) {
  Scene& scene = sim.scene();
  // The head starts more than a skin above the packing, so the neighbour list sees it before it
  // touches anything (see Simulation::updateNeighbours).
  const double gap = std::max(vibratory.platenGap_mm * units::mm, 2.5 * sim.neighborGrid().skin());
  const double top = packingTop(scene.particles, 0.0) + gap;
  const std::size_t head = scene.walls.size();
  scene.walls.push_back(makePlane(Vec3(0.0, 0.0, top), -Vec3::UnitZ(), "compaction head"));

  // One driver, two phases: the servo seats the head, then the force function drives it.
  const control::ServoPlate servo(head, vibratory.servo);
  control::ForcedPlateParameters headParameters;
  headParameters.mass_kg = vibratory.headMass_kg;
  headParameters.inertialMassScale = scene.inertialMassScale;
  headParameters.weight = vibratory.headWeight;
  headParameters.gravity_m_s2 = -scene.gravity.z();
  auto forced = std::make_shared<std::optional<control::ForcedPlate>>();
  sim.addWallDriver([servo, forced](Scene& s) {
    if (forced->has_value()) {
      (**forced)(s);
    } else {
      servo(s);
    }
  });

  VibratoryResult result;
  PreloadSettings preload;
  preload.target_Pa = vibratory.staticPressure_kPa * units::kPa;
  preload.window_s = 0.5 / vibratory.frequency_Hz();
  preload.tolerance = vibratory.preloadTolerance;
  preload.maxTime_s = vibratory.preloadMaxTime_s;
  result.preloaded = preloadServo(sim, servo, preload, result.preload_time_s);
  if (!result.preloaded) {
    output.warn("preload_not_reached", "vibratory.preload_max_time_s",
                fmt::format("the seating servo did not reach {:g} kPa within ±{:g} % in {:g} s",
                            vibratory.staticPressure_kPa, 100.0 * vibratory.preloadTolerance,
                            vibratory.preloadMaxTime_s));
  }
  output.log().print(
      "vibratory: head placed at {:.2f} mm, static pressure {} after {:.3g} s ({:.1f} kPa)",
      units::toMm(top), result.preloaded ? "reached" : "NOT reached", result.preload_time_s,
      units::toKPa(servo.pressure_Pa(scene)));

  const double t0 = scene.time;
  const double period = 1.0 / vibratory.frequency_Hz();
  scene.walls[head].velocity.setZero();  // the servo let go: the head starts at rest
  forced->emplace(head, headParameters, vibrationForce(vibratory, frame.area_m2, t0));
  const control::ForcedPlate& driver = **forced;
  output.log().print(
      "vibratory: F(t) = {:.1f} N + {:.1f} N sin(2π {:.4g} Hz t), head {:.3g} kg (inertia × {:.4g})"
      "{}",
      driver.force().static_N, driver.force().amplitude_N, driver.force().frequency_Hz,
      vibratory.headMass_kg, scene.inertialMassScale, vibratory.headWeight ? " + weight" : "");

  const double volume = totalParticleVolume(scene.particles);
  const auto wallStart = std::chrono::steady_clock::now();
  const std::uint64_t startStep = scene.step;
  const int totalCycles =
      std::max(1, static_cast<int>(std::ceil(vibratory.time_s / period - 1e-9)));
  double reactionSum = 0.0, reactionMax = 0.0, work = 0.0;
  double zMin = scene.walls[head].pose.position.z(), zMax = zMin;
  std::uint64_t samples = 0, free = 0;
  double nextSnapshot = vibratory.snapshotInterval_s;
  auto record = [&](double cycle) {
    sim.checkFinite();
    VibrationState s;
    s.cycle = cycle;
    s.time_s = scene.time;
    const double h = scene.walls[head].pose.position.z();
    s.height_mm = units::toMm(h);
    s.air_voids_pct = airVoidsPct(volume, frame.area_m2, h, frame.ratios);
    const double n = static_cast<double>(std::max<std::uint64_t>(1, samples));
    s.pressure_kPa = samples > 0 ? units::toKPa(reactionSum / n / frame.area_m2)
                                 : units::toKPa(servo.pressure_Pa(scene));
    s.maxPressure_kPa = units::toKPa(reactionMax / frame.area_m2);
    s.amplitude_mm = 0.5 * units::toMm(zMax - zMin);
    s.liftOff = static_cast<double>(free) / n;
    const double ke = sim.kineticEnergy();
    output.record({scene.time,
                   static_cast<double>(scene.step),
                   cycle,
                   s.height_mm,
                   s.air_voids_pct,
                   100.0 - s.air_voids_pct,
                   s.pressure_kPa,
                   ke,
                   {s.maxPressure_kPa, s.amplitude_mm, s.liftOff, work > 0.0 ? ke / work : 0.0}});
    output.log().print(
        "cycle {:.4g} (t = {:.4g} s): height {:.3f} mm, air voids {:.3f} %, mean {:.1f} kPa, "
        "peak {:.1f} kPa, amplitude {:.3f} mm, lift-off {:.2f}",
        cycle, scene.time - t0, s.height_mm, s.air_voids_pct, s.pressure_kPa, s.maxPressure_kPa,
        s.amplitude_mm, s.liftOff);
    output.showProgress(scene, "vibrate", cycle / totalCycles, cycle, s.height_mm, s.air_voids_pct,
                        startStep, wallStart);
    result.curve.push_back(s);
    reactionSum = reactionMax = work = 0.0;
    zMin = zMax = h;
    samples = free = 0;
  };

  record(0.0);
  output.snapshot(scene, 0.0, result.curve.back().height_mm);
  int done = 0;
  while (true) {
    sim.step();
    const double reaction = driver.reaction_N(scene);
    reactionSum += reaction;
    reactionMax = std::max(reactionMax, reaction);
    if (reaction <= 0.0) ++free;
    ++samples;
    work += wallPower(scene) * scene.dt;
    const double z = scene.walls[head].pose.position.z();
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
    const double elapsed = scene.time - t0;
    const int now = static_cast<int>(std::floor(elapsed / period + 1e-9));
    const bool low = vibratory.stopHeight_mm > 0.0 && units::toMm(z) <= vibratory.stopHeight_mm;
    const bool timeUp = now >= totalCycles;
    if ((now > done && now % vibratory.recordCycles == 0) || low || timeUp) {
      done = now;
      record(low ? elapsed / period : static_cast<double>(now));
      if (vibratory.snapshotInterval_s > 0.0 && elapsed >= nextSnapshot) {
        output.snapshot(scene, result.curve.back().cycle, result.curve.back().height_mm);
        nextSnapshot += vibratory.snapshotInterval_s;
      }
      if (low) {
        result.stopReason = "height";
        break;
      }
      if (timeUp) {
        result.stopReason = "time";
        break;
      }
    }
    done = std::max(done, now);
  }
  return result;
}

}  // namespace hmadem::protocol
