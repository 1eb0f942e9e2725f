#include "hmadem/protocol/compaction_run.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <filesystem>

#include "hmadem/protocol/run_report.hpp"

namespace hmadem::protocol {
namespace {

// The two output folders of a compaction run (OUT and OUT/settle); writes its first log lines
// (the run, the contact's film).
struct CompactionOutputs {
  CompactionOutputs(const RunOptions& options, const CompactionProtocol& protocol,
                    const specimen::SceneDefinition& definition)
      : output(options.outputDir, options.force, protocol.curveColumns, nullptr, options.resume),
        settle((std::filesystem::path(options.outputDir) / "settle").string(), options.force, {},
               output.sharedWarnings(), options.resume) {
    output.log().print("hmadem run {} (protocol {}, seed {}, {})", options.scenarioFile,
                       protocol.name, definition.seed, threadCount(omp_get_max_threads()));
    output.log().print("{}", specimen::filmLogLine(definition.film));
  }
  // Both folders check densities against the run's eq. 4-1 ratios; the mix reader's notes go to
  // the console and log.txt.
  void useMix(const specimen::SceneDefinition& definition) {
    protocol::useMix(output, definition);
    settle.setDensityCheck(definition.mix.ratios.fine_to_coarse,
                           definition.mix.ratios.binder_to_coarse, overlapKey(definition),
                           densityAllowance_pct(definition));
  }
  // The plan in both logs and on the console; the settle stage, which runs first, measures the
  // rate for the first estimate, the compaction (whose contacts are more) for a second one.
  void announcePlan(const io::RunPlan& plan) {
    output.log().line(io::describePlan(plan));
    settle.announcePlan(plan);
    io::RunPlan rest = plan;
    rest.stages.erase(rest.stages.begin());
    output.expectSteps(rest);
  }
  io::RunOutput output;
  io::RunOutput settle;
};

// The particles with the compaction's s_p (the scene's own get them when the stage begins).
Particles sizeScaled(const Scene& scene, const SizeDensityScaling& size) {
  Particles particles = scene.particles;
  applySizeDensityScaling(particles, specimen::stepLaws(scene), size);
  return particles;
}

// The compaction's inertia and step: S, and the s_p of [engine] size_density_scaling if on.
StepScaling compactionScaling(const Scene& scene, const specimen::EngineSettings& engine,
                              double massScale) {
  if (!engine.sizeScaling.enabled)
    return {massScale, 1.0, specimen::timeStepAt(scene, engine, massScale), SizeDensityScaling{}};
  const Particles scaled = sizeScaled(scene, engine.sizeScaling);
  return {massScale, 1.0,
          chooseTimeStep(engine.timeStep, scaled, specimen::stepLaws(scene), massScale),
          engine.sizeScaling};
}

// log.txt's line and summary.json's `size_density_scaling` (only when it is on).
nlohmann::json sizeScalingJson(const Scene& scene, const specimen::EngineSettings& engine,
                               const StepScaling& compaction) {
  const Particles scaled = sizeScaled(scene, compaction.size);
  const SizeScalingReport r = sizeScalingReport(scaled, compaction.size.cap);
  return {
      {"enabled", true},
      {"cap", compaction.size.cap},
      {"min_factor", r.minFactor},
      {"max_factor", r.maxFactor},
      {"mean_factor", r.meanFactor},
      {"capped_share", r.capped},
      {"diameter_ratio", sizeScaledDiameterRatio(scaled)},
      {"time_step_s", compaction.dt},
      {"time_step_without_s", specimen::timeStepAt(scene, engine, compaction.inertialMassScale)}};
}

std::string sizeScalingLine(const nlohmann::json& j) {
  return fmt::format(
      "size-dependent density scaling (engine.size_density_scaling, cap {:.4g}): inertia x s_p "
      "in [{:.4g}, {:.4g}], mean {:.4g}, {:.3g} % of the particles at the cap; dt = {:.4g} s "
      "instead of {:.4g} s",
      j["cap"].get<double>(), j["min_factor"].get<double>(), j["max_factor"].get<double>(),
      j["mean_factor"].get<double>(), 100.0 * j["capped_share"].get<double>(),
      j["time_step_s"].get<double>(), j["time_step_without_s"].get<double>());
}

}  // namespace

nlohmann::json startJson(const StagesOutcome& outcome) {
  if (outcome.rows.empty()) return nullptr;
  return {{"height_mm", outcome.rows.front().height_mm},
          {"air_voids_pct", outcome.rows.front().air_voids_pct}};
}

int runCompaction(specimen::SceneDefinition definition, const SettleDefinition& settleDefinition,
                  const RunOptions& options, const CompactionProtocol& protocol) {
  definition.engine.inertialMassScale = 1.0;  // the settle stage scales on its own
  CompactionOutputs outputs(options, protocol, definition);
  io::RunOutput& output = outputs.output;
  output.log().print("{}", protocol.description);
  Simulation sim(specimen::buildScene(definition), specimen::neighbourSettings(definition.engine));
  outputs.useMix(definition);
  // The compaction's step: the particles and laws do not change while they settle.
  const StepScaling compaction =
      compactionScaling(sim.scene(), definition.engine, protocol.massScale);
  const nlohmann::json sizeReport =
      compaction.size.enabled ? sizeScalingJson(sim.scene(), definition.engine, compaction)
                              : nlohmann::json();
  outputs.announcePlan(runPlan(sim, settleDefinition, protocol.plan(compaction.dt)));

  const auto start = std::chrono::steady_clock::now();
  SettleResult settled;
  std::vector<Stage> stages{
      settleStage(settleDefinition, specimenFrame(definition), outputs.settle, settled)};
  for (Stage& stage : protocol.stages(sim, output)) stages.push_back(std::move(stage));
  Stage& first = stages[1];
  first.scaling = [compaction](const StepScaling&) { return compaction; };
  first.begin = [&, begin = std::move(first.begin)](Simulation& s) {
    output.log().print(
        "{}: settled in {:.3g} s; compaction with mass scale {:.4g}, dt = {:.4g} s{}",
        protocol.name, settled.time_s, compaction.inertialMassScale, compaction.dt,
        protocol.stepNote ? protocol.stepNote(compaction.dt) : "");
    if (compaction.size.enabled)
      output.log().print("{}: {}", protocol.name, sizeScalingLine(sizeReport));
    if (begin) begin(s);
  };
  const StagesOutcome outcome = runStages(sim, stages, output, options.checkpoint);

  const io::CurveRow& last = outcome.end;
  const CompactionEnd end{protocol.name,      last.cycle,        last.height_mm,
                          last.air_voids_pct, last.pressure_kPa, outcome.stopReason};
  nlohmann::json json = compactionSummary(sim, definition, end, settled, start, outcome.status);
  if (compaction.size.enabled) json["size_density_scaling"] = sizeReport;
  protocol.summarize(json, outcome);
  output.log().print("done: {} steps in {:.3g} s, {:.6g} {}, height {:.2f} mm, air voids {:.2f} %",
                     json["steps"].get<std::int64_t>(), json["wall_seconds"].get<double>(),
                     last.cycle, protocol.cycleWord, last.height_mm, last.air_voids_pct);
  return finishRun(output, json, options, outcome.code);
}

}  // namespace hmadem::protocol
