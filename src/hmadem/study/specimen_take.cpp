#include "hmadem/study/specimen_take.hpp"

#include <cmath>
#include <filesystem>

#include "hmadem/core/error.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/voids_report.hpp"

namespace hmadem::study {
namespace {

namespace fs = std::filesystem;

}  // namespace

TakenSpecimen takeSpecimen(const std::string& runDir, const StudyPlan& plan) {
  const io::RunFolderSpecimen run = io::readRunFolder(runDir);
  const std::string indexPath =
      (fs::path(runDir) / io::kSnapshotsDir / io::kSnapshotIndexCsv).string();
  const auto entries = io::readSnapshotIndex(indexPath);
  if (entries.empty()) {
    throw InputError({indexPath, "", std::nullopt, "at least one snapshot"}, "no snapshots");
  }
  analysis::AirVoidParameters parameters;
  parameters.layers = plan.layers;
  parameters.regions = plan.regions;
  if (plan.voids == VoidsBasis::mix) {
    parameters.ratios = run.ratios;
  }
  TakenSpecimen best;
  best.target_air_voids_pct = plan.targetAirVoids_pct;
  double bestGap = INFINITY;
  bool above = false, below = false;
  best.min_air_voids_pct = INFINITY;
  best.max_air_voids_pct = -INFINITY;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    if (plan.takeAt == TakeAt::end && i + 1 != entries.size()) continue;
    analysis::SpecimenBounds bounds = run.bounds;
    bounds.height_m = e.height_mm * 1e-3;
    const auto particles = io::readSpecimenCsv(io::snapshotSpecimenCsv(runDir, e));
    auto d = analysis::airVoidDistribution(particles, bounds, parameters);
    const double voids = 100.0 * d.air_voids;
    above = above || voids >= plan.targetAirVoids_pct;
    below = below || voids <= plan.targetAirVoids_pct;
    best.min_air_voids_pct = std::min(best.min_air_voids_pct, voids);
    best.max_air_voids_pct = std::max(best.max_air_voids_pct, voids);
    const double gap = std::abs(voids - plan.targetAirVoids_pct);
    if (plan.takeAt == TakeAt::end || gap < bestGap) {
      bestGap = gap;
      best.snapshot = e.index;
      best.cycle = e.cycle;
      best.height_mm = e.height_mm;
      best.voids = std::move(d);
    }
  }
  best.target_bracketed = above && below;
  return best;
}

nlohmann::json takenJson(const TakenSpecimen& t, const StudyPlan& plan) {
  nlohmann::json out = io::voidsProfileJson(t.voids);
  out.update(nlohmann::json{
      {"take", plan.takeAt == TakeAt::end ? "end" : "air_voids"},
      {"air_voids_basis", plan.voids == VoidsBasis::mix ? "mix" : "skeleton"},
      {"target_air_voids_pct", t.target_air_voids_pct},
      {"target_bracketed", t.target_bracketed},
      {"snapshot", t.snapshot},
      {"cycle", t.cycle},
      {"height_mm", t.height_mm},
      {"snapshots_air_voids_pct_range", {t.min_air_voids_pct, t.max_air_voids_pct}}});
  return out;
}

}  // namespace hmadem::study
