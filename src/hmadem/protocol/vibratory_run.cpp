// `hmadem run` for protocol "vibratory": the compaction runner with the vibratory stages
// (vibratoryStages), and summary.json's vibratory keys: the force function used and the air voids
// at the start.

#include <fmt/core.h>

#include <cmath>

#include "hmadem/core/units.hpp"
#include "hmadem/protocol/compaction_run.hpp"
#include "hmadem/protocol/vibratory_protocol.hpp"

namespace hmadem::protocol {

int runVibratory(io::ScenarioReader& reader, const RunOptions& options) {
  const SceneDefinition definition = readSceneDefinition(reader);
  const SettleDefinition settle = readSettle(reader);
  const VibratoryDefinition vibratory = readVibratory(reader, definition);
  reader.finish();  // every key checked before any work starts
  const double area = definition.mold.crossSection_m2();
  VibratoryFrame frame;
  frame.ratios = {definition.mix.fineToCoarse, definition.mix.binderToCoarse};
  frame.area_m2 = area;
  VibratoryTally tally;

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
    return StagePlan{"vibratory", std::ceil(vibratory.time_s / dt), vibratory.stopHeight_mm > 0.0,
                     fmt::format("vibratory.time_s {:g} s / dt {:.3g} s", vibratory.time_s, dt)};
  };
  protocol.stepNote = [&](double dt) {
    return fmt::format(" ({:.0f} steps per vibration cycle)",
                       1.0 / (vibratory.frequency_Hz() * dt));
  };
  protocol.stages = [&](Simulation& sim, RunOutput& output) {
    return vibratoryStages(vibratory, frame, output, tally, sim.scene().walls.size());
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
                         {"preloaded", tally.preload.reached},
                         {"preload_time_s", tally.preload.time_s}};
  };
  return runCompaction(definition, settle, options, protocol);
}

}  // namespace hmadem::protocol
