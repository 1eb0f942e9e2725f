#include "hmadem/protocol/run_output.hpp"

#include <algorithm>

#include "hmadem/io/specimen_writer.hpp"
#include "hmadem/io/vtk_writer.hpp"

namespace hmadem::protocol {
namespace {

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
                     std::vector<std::string> extraColumns)
    : dir_(io::OutputDir::create(directory, force)),
      log_(dir_.file("log.txt"), false),
      curve_(dir_.file("curve.csv"), allColumns(std::move(extraColumns))),
      snapshots_(dir_.snapshots()) {}

void RunOutput::record(const CurveRow& row) {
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
      wallSeconds > 0.0 ? static_cast<double>(scene.step - startStep) / wallSeconds : 0.0;
  progress_.update(state);
}

int RunOutput::snapshot(const Scene& scene, double cycle, double height_mm) {
  return snapshots_.write(viewOf(scene), io::SnapshotInfo{scene.time, cycle, height_mm});
}

void RunOutput::writeSpecimen(const Scene& scene) {
  io::writeSpecimenCsv(dir_.file("specimen.csv"), viewOf(scene));
}

}  // namespace hmadem::protocol
