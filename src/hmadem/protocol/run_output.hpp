#pragma once
// The output folder of a run (DESIGN.md "Interfaces"): curve.csv, summary.json, snapshots/,
// specimen.csv and log.txt, plus progress on the terminal. Every protocol writes through this.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hmadem/core/simulation.hpp"
#include "hmadem/io/curve_writer.hpp"
#include "hmadem/io/output_dir.hpp"
#include "hmadem/io/progress.hpp"
#include "hmadem/io/run_log.hpp"
#include "hmadem/io/snapshot_series.hpp"

namespace hmadem::protocol {

// One row of curve.csv: the contract columns, then the protocol's own extra columns.
struct CurveRow {
  double time_s = 0.0;
  double step = 0.0;
  double cycle = 0.0;
  double height_mm = 0.0;
  double air_voids_pct = 0.0;
  double gmm_pct = 0.0;
  double pressure_kPa = 0.0;
  double kinetic_energy_J = 0.0;
  std::vector<double> extra;
};

class RunOutput {
 public:
  RunOutput(const std::string& directory, bool force, std::vector<std::string> extraColumns);

  void record(const CurveRow& row);
  // Writes snapshots/snapshot_NNNN.vtp and specimen_NNNN.csv with an index row.
  int snapshot(const Scene& scene, double cycle, double height_mm);
  void writeSpecimen(const Scene& scene);
  // Where a stage stands, as one progress line; steps per second are counted from the stage's
  // first step and wall-clock start.
  void showProgress(const Scene& scene, const char* stage, double fraction, double cycle,
                    double height_mm, double airVoids_pct, std::uint64_t startStep,
                    std::chrono::steady_clock::time_point wallStart);
  const io::OutputDir& dir() const { return dir_; }
  io::RunLog& log() { return log_; }
  io::Progress& progress() { return progress_; }

 private:
  io::OutputDir dir_;
  io::RunLog log_;
  io::CurveWriter curve_;
  io::SnapshotSeries snapshots_;
  io::Progress progress_;
};

}  // namespace hmadem::protocol
