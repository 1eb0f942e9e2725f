#include "hmadem/protocol/run_report.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <variant>

#include "hmadem/core/units.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/motion/time_step.hpp"
#include "hmadem/protocol/compaction_measures.hpp"

namespace hmadem::protocol {

nlohmann::json specimenJson(const MoldDefinition& mold, double height_mm, VoidsRatios ratios) {
  nlohmann::json j;
  j["shape"] = mold.shape == MoldShape::Cylinder ? "cylinder" : "box";
  if (mold.shape == MoldShape::Cylinder) {
    j["diameter_mm"] = mold.diameter_mm;
  } else {
    j["length_mm"] = mold.length_mm;
    j["width_mm"] = mold.width_mm;
  }
  j["bottom_mm"] = 0.0;
  j["height_mm"] = height_mm;
  j["fine_to_coarse"] = ratios.fineToCoarse;
  j["binder_to_coarse"] = ratios.binderToCoarse;
  return j;
}

nlohmann::json settleJson(const SettleResult& s) {
  return {{"settled", s.settled},
          {"time_s", s.time_s},
          {"kinetic_energy_ratio", s.kineticEnergyRatio},
          {"height_mm", units::toMm(s.height_m)}};
}

nlohmann::json compactionSummary(const Simulation& sim, const SceneDefinition& definition,
                                 const CompactionEnd& end, const SettleResult& settled,
                                 std::chrono::steady_clock::time_point start,
                                 const nlohmann::json& extra) {
  const Scene& scene = sim.scene();
  io::RunSummary summary;
  summary.protocol = end.protocol;
  summary.particles = static_cast<std::int64_t>(scene.particles.size());
  summary.steps = static_cast<std::int64_t>(scene.step);
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.final = {end.height_mm, end.airVoids_pct, 100.0 - end.airVoids_pct, end.cycle};
  nlohmann::json json = io::toJson(summary);
  json.update(extra);
  if (!json.contains("status")) json["status"] = "done";
  json["stop_reason"] = end.stopReason;
  json["final"]["pressure_kPa"] = end.pressure_kPa;
  json["settle"] = settleJson(settled);
  json["time_step_s"] = scene.dt;
  json["simulated_time_s"] = scene.time;
  json["threads"] = omp_get_max_threads();
  json["seed"] = definition.seed;
  json["inertial_mass_scale"] = scene.inertialMassScale;
  const VoidsRatios ratios{definition.mix.fineToCoarse, definition.mix.binderToCoarse};
  json["specimen"] = specimenJson(definition.mold, end.height_mm, ratios);
  if (!definition.mix.mixFile.empty()) json["mix_file"] = definition.mix.mixFile;
  json["neighbour_builds"] = sim.neighborGrid().builds();
  json["film"] = filmJson(definition.film);
  const ContactOverlaps overlaps = contactOverlaps(sim);
  json["overlap"] = {{"pair_contacts", overlaps.contacts},
                     {"mean_pct_of_radii_sum", overlaps.meanOverlap_pct},
                     {"max_pct_of_radii_sum", overlaps.maxOverlap_pct},
                     {"stones_bearing_pct", overlaps.bearing_pct}};
  return json;
}

std::string threadCount(int threads) {
  return fmt::format("{} thread{}", threads, threads == 1 ? "" : "s");
}

std::string overlapKey(const SceneDefinition& definition) {
  if (std::holds_alternative<LinearLaw>(definition.particleLaw))
    return "contact.normal_stiffness_N_per_m";
  if (std::holds_alternative<CoatedStoneLaw>(definition.particleLaw))
    return "contact.core.youngs_modulus_GPa (the stones' stiffness) or contact.film.thickness_um";
  return "[contact.film] (the mastic film that stops the creep), or contact.burgers.eta1_MPa_s";
}

io::RunPlan runPlan(const Simulation& sim, const SettleDefinition& settle,
                    io::StagePlan compaction) {
  const Scene& scene = sim.scene();
  io::RunPlan plan;
  plan.particles = static_cast<std::int64_t>(scene.particles.size());
  // The settle stage steps √S longer (settle_stage.cpp, HeavierParticles).
  const double dt = scene.dt * std::sqrt(settle.massScale);
  plan.stages.push_back(
      {"settle", std::ceil(settle.maxTime_s / dt), true,
       fmt::format("settle.max_time_s {:g} s / dt {:.3g} s", settle.maxTime_s, dt)});
  if (compaction.steps > 0.0) plan.stages.push_back(std::move(compaction));
  return plan;
}

double compactionTimeStep(Simulation& sim, const SceneDefinition& definition, double massScale) {
  if (definition.engine.timeStep_s > 0.0) return definition.engine.timeStep_s;
  Scene& scene = sim.scene();
  const double before = scene.inertialMassScale;
  scene.inertialMassScale = massScale;
  const double dt = criticalTimeStep(scene, definition.engine.timeStepSafety);
  scene.inertialMassScale = before;
  return dt;
}

int finishRun(io::RunOutput& output, nlohmann::json& summary, const RunOptions& options, int code) {
  const io::RunWarnings& warnings = output.warnings();
  summary["warnings"] = warnings.toJson();
  summary["strict"] = options.strict;
  io::writeJsonFile(output.dir().file("summary.json"), summary);
  output.finishWarnings();
  if (options.strict && warnings.count() > 0 && code == 0) {
    output.log().print("--strict: {} warning(s), exit code 1", warnings.count());
    fmt::print(stderr, "hmadem: --strict: the run gave {} warning(s) (above); exit code 1\n",
               warnings.count());
    return 1;
  }
  return code;
}

namespace {
std::string settleFolder(const std::string& outputDir) {
  return (std::filesystem::path(outputDir) / "settle").string();
}
}  // namespace

CompactionOutputs::CompactionOutputs(const RunOptions& options,
                                     std::vector<std::string> curveColumns,
                                     const std::string& protocol, const SceneDefinition& definition)
    : output(options.outputDir, options.force, std::move(curveColumns)),
      settle(settleFolder(options.outputDir), options.force, {}, output.sharedWarnings()) {
  output.log().print("hmadem run {} (protocol {}, seed {}, {})", options.scenarioFile, protocol,
                     definition.seed, threadCount(omp_get_max_threads()));
  output.log().print("{}", filmLogLine(definition.film));
}

void useMix(io::RunOutput& output, const SceneDefinition& definition) {
  output.setDensityCheck(definition.mix.fineToCoarse, definition.mix.binderToCoarse,
                         overlapKey(definition));
  for (const std::string& note : definition.mix.notes) {
    output.log().print("mix: note: {}", note);
    output.log().echo(fmt::format("hmadem: mix {}: note: {}", definition.mix.mixFile, note));
  }
}

void CompactionOutputs::useMix(const SceneDefinition& definition) {
  protocol::useMix(output, definition);
  settle.setDensityCheck(definition.mix.fineToCoarse, definition.mix.binderToCoarse,
                         overlapKey(definition));
}

void CompactionOutputs::announcePlan(const io::RunPlan& plan) {
  output.log().line(io::describePlan(plan));
  settle.announcePlan(plan);
  // The compaction's own rate, once measured, re-estimates what is left.
  io::RunPlan rest = plan;
  rest.stages.erase(rest.stages.begin());
  output.expectSteps(rest);
}

int reportInstability(const InstabilityError& error, io::RunOutput& output,
                      nlohmann::json& summaryExtra) {
  output.log().print("error: run unstable: {}", error.what());
  fmt::print(stderr, "hmadem: run unstable: {}\n", error.what());
  summaryExtra["status"] = "unstable";
  summaryExtra["error"] = error.what();
  return 1;
}

}  // namespace hmadem::protocol
