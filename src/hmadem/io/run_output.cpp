#include "hmadem/io/run_output.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/specimen_writer.hpp"
#include "hmadem/io/vtk_writer.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::io {

namespace {

// Steps since `start`; 0 when the counter is behind it (a stage that began on another scene's
// clock), where the unsigned difference would wrap to 1.8e19 (a progress line of "8.7e18
// steps/s" was seen).
std::uint64_t stepsSince(std::uint64_t now, std::uint64_t start) {
  return now >= start ? now - start : 0;
}

std::vector<std::string> allColumns(std::vector<std::string> extra) {
  std::vector<std::string> columns = io::curveColumns();
  columns.insert(columns.end(), extra.begin(), extra.end());
  return columns;
}

io::ParticleView viewOf(const Scene& scene) {
  const Particles& p = scene.particles;
  return {p.position, p.velocity, p.radius, p.body};
}

}  // namespace

RunOutput::RunOutput(const std::string& directory, bool force,
                     std::vector<std::string> extraColumns,
                     std::shared_ptr<io::RunWarnings> warnings, bool resume)
    : dir_(resume ? io::OutputDir::reopen(directory) : io::OutputDir::create(directory, force)),
      log_(dir_.file(kLogTxt), false, resume),
      curve_(dir_.file(kCurveCsv), allColumns(std::move(extraColumns)), resume),
      snapshots_(dir_.snapshots(), resume),
      warnings_(warnings ? std::move(warnings) : std::make_shared<io::RunWarnings>()) {
  // Console lines scroll above the progress line instead of tearing it.
  log_.setEchoSink([this](std::string_view text) { progress_.message(text); });
  log_.setMuted(resume);
}

void RunOutput::persist(StateArchive& archive) {
  archive.tag("output");
  std::uint64_t logBytes = archive.saving() ? log_.bytes() : 0;
  std::uint64_t curveBytes = archive.saving() ? curve_.bytes() : 0;
  std::uint64_t curveRows = curve_.rows();
  archive.value(logBytes);
  archive.value(curveBytes);
  archive.value(curveRows);
  snapshots_.persist(archive);
  warnings_->persist(archive);
  if (archive.loading()) {
    log_.cutBack(logBytes);
    curve_.cutBack(curveBytes, static_cast<std::size_t>(curveRows));
    log_.setMuted(false);
  }
}

void RunOutput::warn(std::string_view kind, std::string_view key, const std::string& message) {
  const std::string text = fmt::format("warning: {} [change {}]", message, key);
  log_.line(text);
  if (warnings_->add(kind, key, message)) {
    log_.echo(fmt::format("hmadem: {} (more '{}' warnings go to {} only; counted at the end)", text,
                          kind, log_.path()));
  }
}

void RunOutput::setDensityCheck(double fineToCoarse, double binderToCoarse, std::string overlapKey,
                                double allowance_pct) {
  densityAllowance_pct_ = allowance_pct;
  fineToCoarse_ = fineToCoarse;
  binderToCoarse_ = binderToCoarse;
  overlapKey_ = std::move(overlapKey);
}

void RunOutput::checkDensity(double airVoids_pct, double cycle, std::string_view basis) {
  if (!(airVoids_pct < -densityAllowance_pct_)) return;
  // Eq. 4-1: V_v = 1 − V_CA·(1 + V_FA/V_CA + V_be/V_CA), so the spheres' own solid fraction is
  // V_CA = (1 − V_v) / (1 + ratios). Equal spheres fill at most 0.74 without overlapping.
  const double coarse =
      mix::coarseFractionAt(airVoids_pct / 100.0, {fineToCoarse_, binderToCoarse_});
  constexpr double kDensestSpherePacking = 0.7405;
  const bool overlap = coarse > kDensestSpherePacking;
  const std::string why =
      overlap ? fmt::format(
                    "the spheres alone fill {:.3f} of the specimen, more than spheres "
                    "can without overlapping (0.74): the contacts let them sink into "
                    "each other",
                    coarse)
              : fmt::format(
                    "the spheres fill {:.3f} of the specimen, and eq. 4-1 adds {:.3f} "
                    "of fine aggregate and {:.3f} of binder per unit of them: the mix "
                    "ratios do not fit this packing (a finer cut-off lowers them), or the "
                    "contacts let the spheres sink into each other ({})",
                    coarse, fineToCoarse_, binderToCoarse_, overlapKey_);
  warn("impossible_density", overlap ? overlapKey_ : "mix.cutoff_mm",
       fmt::format("impossible density at cycle {:g}: {:.2f} % of G_mm (air voids {:.2f} %, {}), "
                   "denser than the mix's maximum theoretical density; {}",
                   cycle, 100.0 - airVoids_pct, airVoids_pct, basis, why));
}

void RunOutput::announcePlan(const RunPlan& plan) {
  plan_ = plan;
  estimatePending_ = !plan.stages.empty();
  const std::string text = describePlan(plan);
  log_.line(text);
  log_.echo("hmadem: " + text);
}

void RunOutput::expectSteps(const RunPlan& plan) {
  plan_ = plan;
  estimatePending_ = !plan.stages.empty();
}

void RunOutput::finishWarnings() {
  const std::string line = "warnings: " + warnings_->summaryLine();
  log_.line(line);
  progress_.finish();
  log_.echo("hmadem: " + line);
}

void RunOutput::record(const CurveRow& row) {
  // A folder deleted or moved while the run goes would take the writes of files already open
  // without a word (issue 17, faults on disk): checked at every row, a stat and an fstat.
  if (!dir_.inPlace()) {
    throw dir_.lostError(fmt::format("found at t = {:g} s, step {:.0f}", row.time_s, row.step));
  }
  checkDensity(row.air_voids_pct, row.cycle, "from the height");
  std::vector<double> values = {
      row.time_s,        row.step,    row.cycle,        row.height_mm,
      row.air_voids_pct, row.gmm_pct, row.pressure_kPa, row.kinetic_energy_J};
  values.insert(values.end(), row.extra.begin(), row.extra.end());
  curve_.row(values);
}

void RunOutput::showProgress(const Scene& scene, const char* stage, double fraction, double cycle,
                             double height_mm, double airVoids_pct, std::uint64_t startStep,
                             std::chrono::steady_clock::time_point wallStart) {
  const double wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  io::ProgressState state;
  state.stage = stage;
  state.fraction = std::min(1.0, fraction);
  state.cycle = cycle;
  state.height_mm = height_mm;
  state.air_voids_pct = airVoids_pct;
  state.steps = static_cast<std::int64_t>(scene.step);
  state.steps_per_second =
      wallSeconds > 0.0 ? static_cast<double>(stepsSince(scene.step, startStep)) / wallSeconds
                        : 0.0;
  progress_.update(state);
  if (plan_.stages.empty() || wallSeconds < kEstimateAfter_s || !(state.steps_per_second > 0.0))
    return;
  const double done = static_cast<double>(stepsSince(scene.step, startStep));
  const double total = projectedTotal_s(plan_, done, state.steps_per_second, wallSeconds);
  std::string text;
  if (estimatePending_) {
    estimatePending_ = false;
    text = describeEstimate(plan_, state.steps_per_second, wallSeconds, state.stage);
  } else if (total > kEstimateRevisionFactor * estimatedTotal_s_ &&
             revisions_ < kEstimateRevisions) {
    ++revisions_;
    text = describeRevision(state.steps_per_second, total, wallSeconds, estimatedTotal_s_);
  } else {
    return;
  }
  estimatedTotal_s_ = total;
  log_.line(text);
  log_.echo("hmadem: " + text);
}

int RunOutput::snapshot(const Scene& scene, double cycle, double height_mm) {
  return snapshots_.write(viewOf(scene), io::SnapshotInfo{scene.time, cycle, height_mm});
}

void RunOutput::writeSpecimen(const Scene& scene) {
  io::writeSpecimenCsv(dir_.file(kSpecimenCsv), viewOf(scene));
}

}  // namespace hmadem::io
