// `hmadem run` for protocol "kneading": scene from the scenario (a box mold), settle under gravity
// (its own curve in settle/), then compactKneading, then summary.json with the contract keys, the
// wheel settings and the `specimen` object `hmadem voids` reads.

#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "hmadem/core/error.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/motion/time_step.hpp"
#include "hmadem/protocol/kneading_protocol.hpp"
#include "hmadem/protocol/run_report.hpp"
#include "hmadem/protocol/settle_stage.hpp"

namespace hmadem::protocol {

int runKneading(io::ScenarioReader& reader, const RunOptions& options) {
  SceneDefinition definition = readSceneDefinition(reader);
  const SettleDefinition settleDefinition = readSettle(reader);
  const KneadingDefinition kneading = readKneading(reader, definition);
  reader.finish();                            // every key checked before any work starts
  definition.engine.inertialMassScale = 1.0;  // the settle stage scales on its own

  CompactionOutputs outputs(options, kneadingCurveColumns(), "kneading", definition);
  io::RunOutput& output = outputs.output;
  io::RunOutput& settleOutput = outputs.settle;
  const double area = definition.mold.crossSection_m2();
  output.log().print(
      "kneading: box {:.0f} x {:.0f} mm, {} plates, wheel {:.1f} N = {:.1f} kPa, speed setting "
      "{} ({:.3g} s per cycle), {} passes, mass scale {:.4g}",
      definition.mold.length_mm, definition.mold.width_mm, kneading.plates, kneading.wheelLoad_N,
      kneading.platePressure_kPa, kneading.speedSetting, kneading.cyclePeriod_s, kneading.passes,
      kneading.massScale);
  Simulation sim(buildScene(definition), neighbourSettings(definition.engine));
  outputs.useMix(definition);
  {
    const double dt = compactionTimeStep(sim, definition, kneading.massScale);
    const double passTime = 0.5 * kneading.cyclePeriod_s;
    outputs.announcePlan(runPlan(
        sim, settleDefinition,
        {"kneading", std::ceil(kneading.passes * passTime / dt), kneading.stopHeight_mm > 0.0,
         fmt::format("kneading.passes {} x {:g} s / dt {:.3g} s", kneading.passes, passTime, dt)}));
  }
  SpecimenFrame frame;
  frame.area_m2 = area;
  frame.bottomWall = 0;
  frame.ratios = {definition.mix.fineToCoarse, definition.mix.binderToCoarse};
  KneadingFrame kneadingFrame;
  kneadingFrame.ratios = frame.ratios;
  kneadingFrame.area_m2 = area;
  kneadingFrame.length_m = definition.mold.length_mm * units::mm;
  kneadingFrame.width_m = definition.mold.width_mm * units::mm;

  const auto start = std::chrono::steady_clock::now();
  nlohmann::json extra = nlohmann::json::object();
  int code = 0;
  SettleResult settled{false, 0.0, 0.0, 0.0};
  KneadingResult result;
  try {
    settled = settle(sim, settleDefinition, frame, settleOutput);
    Scene& scene = sim.scene();
    scene.inertialMassScale = kneading.massScale;
    scene.dt = definition.engine.timeStep_s > 0.0
                   ? definition.engine.timeStep_s
                   : criticalTimeStep(scene, definition.engine.timeStepSafety);
    output.log().print(
        "kneading: settled in {:.3g} s; compaction with mass scale {:.4g}, dt = {:.4g} s ({:.0f} "
        "steps per pass)",
        settled.time_s, kneading.massScale, scene.dt, 0.5 * kneading.cyclePeriod_s / scene.dt);
    result = compactKneading(sim, kneading, kneadingFrame, output);
  } catch (const InstabilityError& e) {
    code = reportInstability(e, output, extra);
  }
  const Scene& scene = sim.scene();
  const PassState last = result.curve.empty() ? PassState{} : result.curve.back();
  output.snapshot(scene, last.pass, last.height_mm);
  output.writeSpecimen(scene);
  output.progress().finish();

  const CompactionEnd end{"kneading",        static_cast<double>(last.pass),
                          last.height_mm,    last.air_voids_pct,
                          last.pressure_kPa, result.stopReason};
  nlohmann::json json = compactionSummary(sim, definition, end, settled, start, extra);
  json["final"]["height_min_mm"] = last.heightMin_mm;
  json["final"]["height_max_mm"] = last.heightMax_mm;
  json["start"] = result.curve.empty()
                      ? nlohmann::json(nullptr)
                      : nlohmann::json{{"height_mm", result.curve.front().height_mm},
                                       {"air_voids_pct", result.curve.front().air_voids_pct}};
  json["kneading"] = {{"speed_setting", kneading.speedSetting},
                      {"cycle_period_s", kneading.cyclePeriod_s},
                      {"plates", kneading.plates},
                      {"plate_width_mm", kneading.plateWidth_mm},
                      {"wheel_load_N", kneading.wheelLoad_N},
                      {"plate_pressure_kPa", kneading.platePressure_kPa},
                      {"plate_mass_kg", kneading.plateMass_kg},
                      {"plate_weight", kneading.plateWeight},
                      {"seat_pressure_kPa", kneading.seatPressure_kPa},
                      {"passes", kneading.passes},
                      {"plate_sides", kneading.plateSides}};
  output.log().print("done: {} steps in {:.3g} s, {} passes, height {:.2f} mm, air voids {:.2f} %",
                     json["steps"].get<std::int64_t>(), json["wall_seconds"].get<double>(),
                     last.pass, last.height_mm, last.air_voids_pct);
  return finishRun(output, json, options, code);
}

}  // namespace hmadem::protocol
