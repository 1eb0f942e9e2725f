#include "hmadem/protocol/run_scenario.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hmadem/core/error.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/io/checkpoint.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/protocol/kneading_protocol.hpp"
#include "hmadem/protocol/run_report.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/sgc_protocol.hpp"
#include "hmadem/protocol/vibratory_protocol.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int runSettle(io::ScenarioReader& reader, const RunOptions& options) {
  const specimen::SceneDefinition definition = specimen::readSceneDefinition(reader);
  const SettleDefinition settleDefinition = readSettle(reader);
  if (definition.engine.sizeScaling.enabled) {  // the settle's own scale is [settle] mass_scale
    throw InputError(reader.context("engine.size_density_scaling",
                                    "false for protocol \"settle\" (it scales the compaction "
                                    "stages of sgc, vibratory and kneading)"),
                     "size-dependent density scaling does not apply to a settle-only run");
  }
  specimen::requireFilmOutflow(
      reader, definition.film,
      "a settle has no platen to hand the film the pores' air share (only the SGC's "
      "gyrations do)");
  reader.finish();  // every key checked before any work starts

  io::RunOutput output(options.outputDir, options.force, {}, nullptr, options.resume);
  output.log().print("hmadem run {} (protocol settle, seed {}, {})", options.scenarioFile,
                     definition.seed, threadCount(omp_get_max_threads()));
  output.log().print("{}", specimen::filmLogLine(definition.film));
  Simulation sim(specimen::buildScene(definition), specimen::neighbourSettings(definition.engine));
  useMix(output, definition);
  output.announcePlan(runPlan(sim, settleDefinition, {}));
  const SpecimenFrame frame = specimenFrame(definition);

  const auto start = std::chrono::steady_clock::now();
  io::RunSummary summary;
  summary.protocol = "settle";
  summary.particles = static_cast<std::int64_t>(sim.scene().particles.size());
  SettleResult result;
  std::vector<Stage> stages{settleStage(settleDefinition, frame, output, result)};
  const StagesOutcome outcome = runStages(sim, stages, output, options.checkpoint);
  const Scene& scene = sim.scene();

  summary.steps = static_cast<std::int64_t>(scene.step);
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double volume = solidVolume_m3(scene);
  const double voids = airVoidsPct(volume, frame.area_m2, result.height_m, frame.ratios);
  summary.final = {units::toMm(result.height_m), voids, 100.0 - voids, 0.0};
  nlohmann::json json = io::toJson(summary);
  json.update(outcome.status);
  if (!json.contains("status")) json["status"] = result.settled ? "settled" : "not_settled";
  json["time_step_s"] = scene.dt;
  json["simulated_time_s"] = scene.time;
  json["threads"] = omp_get_max_threads();
  json["seed"] = definition.seed;
  json["settle"] = settleOutcomeJson(result);
  json["settle"]["criterion"] = settleDefinition.kineticEnergyRatio;
  json["solid_fraction"] = 1.0 - voids / 100.0;
  json["specimen"] = specimenJson(definition.mold, units::toMm(result.height_m), frame.ratios);
  if (!definition.mix.mixFile.empty()) json["mix_file"] = definition.mix.mixFile;
  json["neighbour_builds"] = sim.neighborGrid().builds();
  json["film"] = specimen::filmJson(definition.film);
  output.log().print("done: {} steps in {:.3g} s, height {:.2f} mm, solid fraction {:.4f}",
                     summary.steps, summary.wall_seconds, units::toMm(result.height_m),
                     1.0 - voids / 100.0);
  return finishRun(output, json, options, outcome.code);
}

// [output] checkpoint_interval_s, the run's identity and, with --resume, the checkpoint read and
// checked against the scenario and --set given now.
CheckpointSettings checkpointSettings(io::ScenarioReader& reader, const RunOptions& options) {
  CheckpointSettings settings;
  settings.interval_s =
      reader.number("output.checkpoint_interval_s", io::Range::nonNegative(), 300.0);
  settings.path = io::runFile(options.outputDir, io::kCheckpointFile);
  settings.identity.scenarioFile = options.scenarioFile;
  settings.identity.scenarioText = readText(options.scenarioFile);
  settings.identity.overrides = options.overrides;
  // Every file the scenario reads, each relative to the scenario's folder unless absolute.
  for (const char* key : {"mix.file", "particles.shape_file"}) {
    if (!reader.has(key)) continue;
    const std::filesystem::path file = reader.text(key);
    const std::filesystem::path resolved =
        file.is_absolute() ? file : std::filesystem::path(reader.file()).parent_path() / file;
    settings.identity.inputs.push_back({key, file.string(), readText(resolved.string())});
  }
  if (!options.resume) return settings;
  if (options.force) {
    throw InputError({"", "--resume", std::nullopt, "one of --resume and --force"},
                     "--force would remove the run that --resume goes on with");
  }
  auto checkpoint = std::make_shared<io::Checkpoint>(io::readCheckpoint(settings.path));
  const std::string change = io::identityChange(checkpoint->identity, settings.identity);
  if (!change.empty()) {
    throw InputError({settings.path, "--resume", std::nullopt,
                      "the scenario and --set the run was started with"},
                     "cannot resume a run of another scenario: " + change);
  }
  settings.resumeFrom = std::move(checkpoint);
  return settings;
}

}  // namespace

int runScenario(const RunOptions& given) {
  io::ScenarioReader reader = io::ScenarioReader::fromFile(given.scenarioFile, given.overrides);
  RunOptions options = given;
  options.checkpoint = checkpointSettings(reader, given);
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const std::string protocol =
      reader.choice("scenario.protocol", {"settle", "sgc", "vibratory", "kneading"});
  reader.text("scenario.title", "");
  if (protocol == "settle") return runSettle(reader, options);
  if (protocol == "sgc") return runSgc(reader, options);
  if (protocol == "vibratory") return runVibratory(reader, options);
  if (protocol == "kneading") return runKneading(reader, options);
  return 2;
}

}  // namespace hmadem::protocol
