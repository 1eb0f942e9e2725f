#include "hmadem/protocol/run_report.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <variant>

#include "hmadem/core/units.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/motion/density_scaling.hpp"
#include "hmadem/protocol/compaction_measures.hpp"

namespace hmadem::protocol {

nlohmann::json specimenJson(const specimen::MoldDefinition& mold, double height_mm,
                            const mix::VolumeRatios& ratios) {
  io::SpecimenRecord s;
  s.shape = mold.shape == specimen::MoldShape::Cylinder ? analysis::SpecimenShape::cylinder
                                                        : analysis::SpecimenShape::box;
  s.diameter_mm = mold.diameter_mm;
  s.length_mm = mold.length_mm;
  s.width_mm = mold.width_mm;
  s.height_mm = height_mm;
  s.ratios = ratios;
  return io::specimenJson(s);
}

nlohmann::json masticPoresJson(const std::optional<mix::MasticPores>& pores,
                               double maxPressure_Pa) {
  if (!pores) return {{"enabled", false}};
  return {{"enabled", true},
          {"bulk_modulus_GPa", pores->bulkModulus_GPa},
          {"air_voids_floor_pct", pores->floorAirVoids_pct},
          {"max_pressure_kPa", units::toKPa(maxPressure_Pa)}};
}

std::string masticPoresLogPhrase(const std::optional<mix::MasticPores>& pores) {
  if (!pores) return "no mastic pore pressure";
  return fmt::format(
      "the mastic's pore pressure on the plate below {:g} % air voids (K = {:g} GPa)",
      pores->floorAirVoids_pct, pores->bulkModulus_GPa);
}

nlohmann::json settleOutcomeJson(const SettleResult& s) {
  nlohmann::json json = {
      {"settled", s.settled}, {"time_s", s.time_s}, {"kinetic_energy_ratio", s.kineticEnergyRatio}};
  if (s.byHeight) json["at_rest_by"] = "height";  // settle.rest_height_change_mm
  return json;
}

nlohmann::json settleJson(const SettleResult& s) {
  nlohmann::json json = settleOutcomeJson(s);
  json["height_mm"] = units::toMm(s.height_m);
  return json;
}

nlohmann::json compactionSummary(const Simulation& sim, const specimen::SceneDefinition& definition,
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
  json["specimen"] = specimenJson(definition.mold, end.height_mm, definition.mix.ratios);
  if (!definition.mix.mixFile.empty()) json["mix_file"] = definition.mix.mixFile;
  json["neighbour_builds"] = sim.neighborGrid().builds();
  json["film"] = specimen::filmJson(definition.film);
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

std::string overlapKey(const specimen::SceneDefinition& definition) {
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
  // The settle stage's heavier particles step √S longer.
  const double dt = heavierParticles({scene.inertialMassScale, 1.0, scene.dt, SizeDensityScaling{}},
                                     settle.massScale)
                        .dt;
  plan.stages.push_back(
      {"settle", std::ceil(settle.maxTime_s / dt), true,
       fmt::format("settle.max_time_s {:g} s / dt {:.3g} s", settle.maxTime_s, dt)});
  if (compaction.steps > 0.0) plan.stages.push_back(std::move(compaction));
  return plan;
}

int finishRun(io::RunOutput& output, nlohmann::json& summary, const RunOptions& options, int code) {
  const io::RunWarnings& warnings = output.warnings();
  summary["warnings"] = warnings.toJson();
  summary["strict"] = options.strict;
  io::writeJsonFile(output.dir().file(io::kSummaryJson), summary);
  // The run is whole: its checkpoint has nothing left to resume.
  std::error_code ignored;
  std::filesystem::remove(output.dir().file(io::kCheckpointFile), ignored);
  std::filesystem::remove(output.dir().file(io::kCheckpointFile) + ".tmp", ignored);
  output.finishWarnings();
  if (options.strict && warnings.count() > 0 && code == 0) {
    output.log().print("--strict: {} warning(s), exit code 1", warnings.count());
    fmt::print(stderr, "hmadem: --strict: the run gave {} warning(s) (above); exit code 1\n",
               warnings.count());
    return 1;
  }
  return code;
}

double densityAllowance_pct(const specimen::SceneDefinition& definition) {
  return definition.mix.pores ? mix::masticCompressionAllowance_pct(*definition.mix.pores) : 0.0;
}

void useMix(io::RunOutput& output, const specimen::SceneDefinition& definition) {
  output.setDensityCheck(definition.mix.ratios.fine_to_coarse,
                         definition.mix.ratios.binder_to_coarse, overlapKey(definition),
                         densityAllowance_pct(definition));
  for (const std::string& note : definition.mix.notes) {
    output.log().print("mix: note: {}", note);
    output.log().echo(fmt::format("hmadem: mix {}: note: {}", definition.mix.mixFile, note));
  }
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
