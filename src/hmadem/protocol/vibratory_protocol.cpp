#include "hmadem/protocol/vibratory_protocol.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "hmadem/control/forced_plate.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/protocol/compaction_measures.hpp"
#include "hmadem/protocol/compaction_run.hpp"

namespace hmadem::protocol {

std::vector<std::string> vibratoryCurveColumns() {
  return {"max_pressure_kPa", "head_amplitude_mm", "lift_off_fraction", "kinetic_to_work"};
}

namespace {

// The head a servo seats, then a force function drives: one wall driver, two phases.
using HeadDriver = std::shared_ptr<std::optional<control::ForcedPlate>>;

// The head placed and brought to the static pressure by the servo, which lets go of it when the
// force function takes over.
Stage seatHead(const VibratoryDefinition& vibratory, io::RunOutput& output, PreloadResult& preload,
               std::size_t head, const HeadDriver& forced) {
  const control::ServoPlate servo(head, vibratory.servo);
  PreloadSettings settings;
  settings.target_Pa = vibratory.staticPressure_kPa * units::kPa;
  settings.window_s = 0.5 / vibratory.frequency_Hz();
  settings.tolerance = vibratory.preloadTolerance;
  settings.maxTime_s = vibratory.preloadMaxTime_s;
  const PlatenSeat seat{
      vibratory.platenGap_mm,
      "compaction head",
      "vibratory: head",
      "static pressure",
      "vibratory.preload_max_time_s",
      fmt::format("the seating servo did not reach {:g} kPa within ±{:g} % in {:g} s",
                  vibratory.staticPressure_kPa, 100.0 * vibratory.preloadTolerance,
                  vibratory.preloadMaxTime_s)};
  auto driver = [servo, forced](Scene& s) {
    if (forced->has_value()) {
      (**forced)(s);
    } else {
      servo(s);
    }
  };
  return seatPlaten(servo, settings, seat, driver, output, preload);
}

// What a row is measured from since the last row.
struct VibrationMeasures {
  double t0 = 0.0, volume = 0.0, nextSnapshot = 0.0;
  double reactionSum = 0.0, reactionMax = 0.0, work = 0.0, zMin = 0.0, zMax = 0.0;
  std::uint64_t samples = 0, free = 0;
  int done = 0, totalCycles = 1;
};

Stage vibrate(const VibratoryDefinition& vibratory, const SpecimenFrame& frame,
              io::RunOutput& output, std::size_t head, const HeadDriver& forced) {
  const double period = 1.0 / vibratory.frequency_Hz();
  const control::ServoPlate servo(head, vibratory.servo);
  auto m = std::make_shared<VibrationMeasures>();
  Stage stage;
  stage.name = "vibrate";
  stage.output = &output;
  stage.begin = [=, &vibratory, &output](Simulation& sim) {
    Scene& scene = sim.scene();
    m->t0 = scene.time;
    control::ForcedPlateParameters parameters;
    parameters.mass_kg = vibratory.headMass_kg;
    parameters.inertialMassScale = scene.inertialMassScale;
    parameters.weight = vibratory.headWeight;
    parameters.gravity_m_s2 = -scene.gravity.z();
    scene.walls[head].velocity.setZero();  // the servo let go: the head starts at rest
    forced->emplace(head, parameters, vibrationForce(vibratory, frame.area_m2, m->t0));
    const control::VibrationForce& f = (**forced).force();
    output.log().print(
        "vibratory: F(t) = {:.1f} N + {:.1f} N sin(2π {:.4g} Hz t), head {:.3g} kg (inertia × "
        "{:.4g}){}",
        f.static_N, f.amplitude_N, f.frequency_Hz, vibratory.headMass_kg, scene.inertialMassScale,
        vibratory.headWeight ? " + weight" : "");
    m->volume = solidVolume_m3(scene);
    m->totalCycles = std::max(1, static_cast<int>(std::ceil(vibratory.time_s / period - 1e-9)));
    m->zMin = m->zMax = scene.walls[head].pose.position.z();
    m->nextSnapshot = vibratory.snapshotInterval_s;
  };
  stage.open = [](const Scene&) { return StepVerdict{true, false, true, 0.0, ""}; };
  // The head's driver is the seating stage's (seatPlaten adds it again on a resume); it reads
  // the force function restored here.
  stage.persist = [=](StateArchive& archive) {
    archive.value(*m);
    archive.value(*forced);
  };
  stage.afterStep = [=](const Scene& scene) {
    const double reaction = (**forced).reaction_N(scene);
    m->reactionSum += reaction;
    m->reactionMax = std::max(m->reactionMax, reaction);
    if (reaction <= 0.0) ++m->free;
    ++m->samples;
    m->work += wallPower(scene) * scene.dt;
    const double z = scene.walls[head].pose.position.z();
    m->zMin = std::min(m->zMin, z);
    m->zMax = std::max(m->zMax, z);
  };
  stage.clock = [=, &vibratory](const Scene& scene) {
    const double elapsed = scene.time - m->t0;
    const int now = static_cast<int>(std::floor(elapsed / period + 1e-9));
    const bool low = vibratory.stopHeight_mm > 0.0 &&
                     units::toMm(scene.walls[head].pose.position.z()) <= vibratory.stopHeight_mm;
    const bool timeUp = now >= m->totalCycles;
    StepVerdict v;
    if ((now > m->done && now % vibratory.recordCycles == 0) || low || timeUp) {
      v.record = true;
      v.cycle = low ? elapsed / period : static_cast<double>(now);
      if (vibratory.snapshotInterval_s > 0.0 && elapsed >= m->nextSnapshot) {
        v.snapshot = true;
        m->nextSnapshot += vibratory.snapshotInterval_s;
      }
      v.stop = low ? "height" : timeUp ? "time" : "";
    }
    m->done = std::max(m->done, now);
    return v;
  };
  stage.height_m = [head](const Scene& scene) { return scene.walls[head].pose.position.z(); };
  stage.row = [=](Simulation& sim, double cycle) {
    const Scene& scene = sim.scene();
    const double h = scene.walls[head].pose.position.z();
    const double voids = airVoidsPct(m->volume, frame.area_m2, h, frame.ratios);
    const double n = static_cast<double>(std::max<std::uint64_t>(1, m->samples));
    const double ke = sim.kineticEnergy();
    const double pressure =
        m->samples > 0 ? m->reactionSum / n / frame.area_m2 : servo.pressure_Pa(scene);
    return curveRow(
        scene, cycle, h, voids, pressure, ke,
        {units::toKPa(m->reactionMax / frame.area_m2), 0.5 * units::toMm(m->zMax - m->zMin),
         static_cast<double>(m->free) / n, m->work > 0.0 ? ke / m->work : 0.0});
  };
  stage.recorded = [=, &output](Simulation& sim, const io::CurveRow& row) {
    output.log().print(
        "cycle {:.4g} (t = {:.4g} s): height {:.3f} mm, air voids {:.3f} %, mean {:.1f} kPa, "
        "peak {:.1f} kPa, amplitude {:.3f} mm, lift-off {:.2f}",
        row.cycle, sim.scene().time - m->t0, row.height_mm, row.air_voids_pct, row.pressure_kPa,
        row.extra[0], row.extra[1], row.extra[2]);
    m->reactionSum = m->reactionMax = m->work = 0.0;
    m->zMin = m->zMax = sim.scene().walls[head].pose.position.z();
    m->samples = m->free = 0;
    return std::string();
  };
  stage.progress = [=](const Scene&, double cycle) { return cycle / m->totalCycles; };
  return stage;
}

}  // namespace

std::vector<Stage> vibratoryStages(const VibratoryDefinition& vibratory, const SpecimenFrame& frame,
                                   io::RunOutput& output, PreloadResult& preload,
                                   std::size_t head) {
  auto forced = std::make_shared<std::optional<control::ForcedPlate>>();
  std::vector<Stage> stages;
  stages.push_back(seatHead(vibratory, output, preload, head, forced));
  stages.push_back(vibrate(vibratory, frame, output, head, forced));
  return stages;
}

// `hmadem run` for protocol "vibratory": the compaction runner with these stages, and
// summary.json's vibratory keys: the force function used and the air voids at the start.
int runVibratory(io::ScenarioReader& reader, const RunOptions& options) {
  const specimen::SceneDefinition definition = specimen::readSceneDefinition(reader);
  const SettleDefinition settle = readSettle(reader);
  const VibratoryDefinition vibratory = readVibratory(reader, definition);
  reader.finish();  // every key checked before any work starts
  const double area = definition.mold.crossSection_m2();
  const SpecimenFrame frame = specimenFrame(definition);
  PreloadResult preload;

  CompactionProtocol protocol;
  protocol.name = "vibratory";
  protocol.curveColumns = vibratoryCurveColumns();
  protocol.massScale = vibratory.massScale;
  protocol.cycleWord = "cycles";
  protocol.description = fmt::format(
      "vibratory: static {:.2f} kPa ({:.1f} N), vibration {:.1f} N ({}), {:.4g} vpm, head {:.3g} "
      "kg, mass scale {:.4g}",
      vibratory.staticPressure_kPa, vibratory.staticPressure_kPa * units::kPa * area,
      vibratory.amplitude_N(),
      vibratory.vibrationForce_N > 0.0
          ? std::string("given")
          : fmt::format("setting {} x {} vibrators", vibratory.eccentricSetting,
                        vibratory.vibrators),
      vibratory.speed_vpm, vibratory.headMass_kg, vibratory.massScale);
  protocol.plan = [&](double dt) {
    return io::StagePlan{
        "vibratory", std::ceil(vibratory.time_s / dt), vibratory.stopHeight_mm > 0.0,
        fmt::format("vibratory.time_s {:g} s / dt {:.3g} s", vibratory.time_s, dt)};
  };
  protocol.stepNote = [&](double dt) {
    return fmt::format(" ({:.0f} steps per vibration cycle)",
                       1.0 / (vibratory.frequency_Hz() * dt));
  };
  protocol.stages = [&](Simulation& sim, io::RunOutput& output) {
    return vibratoryStages(vibratory, frame, output, preload, sim.scene().walls.size());
  };
  protocol.summarize = [&](nlohmann::json& json, const StagesOutcome& outcome) {
    json["final"]["time_s"] = outcome.end.cycle / vibratory.frequency_Hz();
    json["start"] = startJson(outcome);
    json["vibratory"] = {{"static_pressure_kPa", vibratory.staticPressure_kPa},
                         {"static_force_N", vibratory.staticPressure_kPa * units::kPa * area},
                         {"eccentric_setting", vibratory.eccentricSetting},
                         {"vibrators", vibratory.vibrators},
                         {"vibration_force_N", vibratory.amplitude_N()},
                         {"speed_vpm", vibratory.speed_vpm},
                         {"frequency_Hz", vibratory.frequency_Hz()},
                         {"head_mass_kg", vibratory.headMass_kg},
                         {"head_weight", vibratory.headWeight},
                         {"time_s", vibratory.time_s},
                         {"preloaded", preload.reached},
                         {"preload_time_s", preload.time_s}};
  };
  return runCompaction(definition, settle, options, protocol);
}

}  // namespace hmadem::protocol
