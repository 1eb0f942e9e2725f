// `hmadem run` for protocol "vibratory": scene from the scenario, settle under gravity (its own
// curve in settle/), then compactVibratory, then summary.json with the contract keys, the force
// function used, the air voids at the end and the `specimen` object `hmadem voids` reads.

#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "hmadem/core/error.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/motion/time_step.hpp"
#include "hmadem/protocol/run_report.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/vibratory_protocol.hpp"

namespace hmadem::protocol {

int runVibratory(io::ScenarioReader& reader, const RunOptions& options) {
  SceneDefinition definition = readSceneDefinition(reader);
  const SettleDefinition settleDefinition = readSettle(reader);
  const VibratoryDefinition vibratory = readVibratory(reader, definition);
  reader.finish();                            // every key checked before any work starts
  definition.engine.inertialMassScale = 1.0;  // the settle stage scales on its own

  CompactionOutputs outputs(options, vibratoryCurveColumns(), "vibratory", definition);
  io::RunOutput& output = outputs.output;
  io::RunOutput& settleOutput = outputs.settle;
  const double area = definition.mold.crossSection_m2();
  output.log().print(
      "vibratory: static {:.2f} kPa ({:.1f} N), vibration {:.1f} N ({}), {:.4g} vpm, head {:.3g} "
      "kg, mass scale {:.4g}",
      vibratory.staticPressure_kPa, vibratory.staticPressure_kPa * units::kPa * area,
      vibratory.amplitude_N(),
      vibratory.vibrationForce_N > 0.0
          ? std::string("given")
          : fmt::format("setting {} x {} vibrators", vibratory.eccentricSetting,
                        vibratory.vibrators),
      vibratory.speed_vpm, vibratory.headMass_kg, vibratory.massScale);
  Simulation sim(buildScene(definition), neighbourSettings(definition.engine));
  outputs.useMix(definition);
  {
    const double dt = compactionTimeStep(sim, definition, vibratory.massScale);
    outputs.announcePlan(
        runPlan(sim, settleDefinition,
                {"vibratory", std::ceil(vibratory.time_s / dt), vibratory.stopHeight_mm > 0.0,
                 fmt::format("vibratory.time_s {:g} s / dt {:.3g} s", vibratory.time_s, dt)}));
  }
  SpecimenFrame frame;
  frame.area_m2 = area;
  frame.bottomWall = 0;
  frame.ratios = {definition.mix.fineToCoarse, definition.mix.binderToCoarse};
  VibratoryFrame vibratoryFrame;
  vibratoryFrame.ratios = frame.ratios;
  vibratoryFrame.area_m2 = area;

  const auto start = std::chrono::steady_clock::now();
  nlohmann::json extra = nlohmann::json::object();
  int code = 0;
  SettleResult settled{false, 0.0, 0.0, 0.0};
  VibratoryResult result;
  try {
    settled = settle(sim, settleDefinition, frame, settleOutput);
    Scene& scene = sim.scene();
    scene.inertialMassScale = vibratory.massScale;
    scene.dt = definition.engine.timeStep_s > 0.0
                   ? definition.engine.timeStep_s
                   : criticalTimeStep(scene, definition.engine.timeStepSafety);
    output.log().print(
        "vibratory: settled in {:.3g} s; compaction with mass scale {:.4g}, dt = {:.4g} s ({:.0f} "
        "steps per vibration cycle)",
        settled.time_s, vibratory.massScale, scene.dt, 1.0 / (vibratory.frequency_Hz() * scene.dt));
    result = compactVibratory(sim, vibratory, vibratoryFrame, output);
  } catch (const InstabilityError& e) {
    code = reportInstability(e, output, extra);
  }
  const Scene& scene = sim.scene();
  const VibrationState last = result.curve.empty() ? VibrationState{} : result.curve.back();
  output.snapshot(scene, last.cycle, last.height_mm);
  output.writeSpecimen(scene);
  output.progress().finish();

  const CompactionEnd end{"vibratory",        last.cycle,        last.height_mm,
                          last.air_voids_pct, last.pressure_kPa, result.stopReason};
  nlohmann::json json = compactionSummary(sim, definition, end, settled, start, extra);
  json["final"]["time_s"] = last.cycle / vibratory.frequency_Hz();
  json["start"] = result.curve.empty()
                      ? nlohmann::json(nullptr)
                      : nlohmann::json{{"height_mm", result.curve.front().height_mm},
                                       {"air_voids_pct", result.curve.front().air_voids_pct}};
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
                       {"preloaded", result.preloaded},
                       {"preload_time_s", result.preload_time_s}};
  output.log().print(
      "done: {} steps in {:.3g} s, {:.4g} cycles, height {:.2f} mm, air voids {:.2f} %",
      json["steps"].get<std::int64_t>(), json["wall_seconds"].get<double>(), last.cycle,
      last.height_mm, last.air_voids_pct);
  return finishRun(output, json, options, code);
}

}  // namespace hmadem::protocol
