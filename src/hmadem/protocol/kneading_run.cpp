// `hmadem run` for protocol "kneading": the compaction runner with the kneading stages
// (kneadingStages) in a box mold, and summary.json's kneading keys: the wheel settings and the
// plates' spread at the end.

#include <fmt/core.h>

#include <cmath>

#include "hmadem/core/units.hpp"
#include "hmadem/protocol/compaction_run.hpp"
#include "hmadem/protocol/kneading_protocol.hpp"

namespace hmadem::protocol {

int runKneading(io::ScenarioReader& reader, const RunOptions& options) {
  const SceneDefinition definition = readSceneDefinition(reader);
  const SettleDefinition settle = readSettle(reader);
  const KneadingDefinition kneading = readKneading(reader, definition);
  reader.finish();  // every key checked before any work starts
  KneadingFrame frame;
  frame.ratios = {definition.mix.fineToCoarse, definition.mix.binderToCoarse};
  frame.area_m2 = definition.mold.crossSection_m2();
  frame.length_m = definition.mold.length_mm * units::mm;
  frame.width_m = definition.mold.width_mm * units::mm;
  const double passTime = 0.5 * kneading.cyclePeriod_s;

  CompactionProtocol protocol;
  protocol.name = "kneading";
  protocol.curveColumns = kneadingCurveColumns();
  protocol.massScale = kneading.massScale;
  protocol.cycleWord = "passes";
  protocol.description = fmt::format(
      "kneading: box {:.0f} x {:.0f} mm, {} plates, wheel {:.1f} N = {:.1f} kPa, speed setting "
      "{} ({:.3g} s per cycle), {} passes, mass scale {:.4g}",
      definition.mold.length_mm, definition.mold.width_mm, kneading.plates, kneading.wheelLoad_N,
      kneading.platePressure_kPa, kneading.speedSetting, kneading.cyclePeriod_s, kneading.passes,
      kneading.massScale);
  protocol.plan = [&](double dt) {
    return StagePlan{
        "kneading", std::ceil(kneading.passes * passTime / dt), kneading.stopHeight_mm > 0.0,
        fmt::format("kneading.passes {} x {:g} s / dt {:.3g} s", kneading.passes, passTime, dt)};
  };
  protocol.stepNote = [&](double dt) {
    return fmt::format(" ({:.0f} steps per pass)", passTime / dt);
  };
  protocol.stages = [&](Simulation&, RunOutput& output) {
    return kneadingStages(kneading, frame, output);
  };
  protocol.summarize = [&](nlohmann::json& json, const StagesOutcome& outcome) {
    const bool rows = !outcome.end.extra.empty();
    json["final"]["height_min_mm"] = rows ? outcome.end.extra[0] : 0.0;
    json["final"]["height_max_mm"] = rows ? outcome.end.extra[1] : 0.0;
    json["start"] = startJson(outcome);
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
  };
  return runCompaction(definition, settle, options, protocol);
}

}  // namespace hmadem::protocol
