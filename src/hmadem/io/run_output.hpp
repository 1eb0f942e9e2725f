#pragma once
// The output folder of a run (DESIGN.md "Interfaces"): curve.csv, summary.json, snapshots/,
// specimen.csv and log.txt, plus progress on the terminal. Every protocol writes through this.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hmadem/engine/simulation.hpp"
#include "hmadem/io/curve_writer.hpp"
#include "hmadem/io/output_dir.hpp"
#include "hmadem/io/progress.hpp"
#include "hmadem/io/run_estimate.hpp"
#include "hmadem/io/run_log.hpp"
#include "hmadem/io/run_warnings.hpp"
#include "hmadem/io/snapshot_series.hpp"

namespace hmadem::io {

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
  // `warnings` is shared with another RunOutput of the same run (the settle/ folder of a
  // compaction run counts into the run's summary); a new set when null.
  // With `resume`, the folder of a stopped run is opened as it is (OutputDir::reopen) and the
  // log is muted until persist() restores the state of a checkpoint.
  RunOutput(const std::string& directory, bool force, std::vector<std::string> extraColumns,
            std::shared_ptr<io::RunWarnings> warnings = nullptr, bool resume = false);

  // Saves or restores where the folder's files stand (a checkpoint): the lengths of log.txt and
  // curve.csv with its row count, the snapshot series, the warnings. Restoring cuts each file
  // back to its length at the checkpoint and unmutes the log.
  void persist(StateArchive& archive);

  // Writes the row and warns when its density passes G_mm (checkDensity on air_voids_pct).
  void record(const CurveRow& row);
  // A warning: to log.txt always, to the console the first time of its kind, counted for
  // summary.json. `key` is the scenario key a user changes to avoid it.
  void warn(std::string_view kind, std::string_view key, const std::string& message);
  // Air voids below zero (%G_mm above 100) cannot be: the particles overlap more than the
  // contact law should let them, or the mix ratios of eq. 4-1 do not fit the packing. `basis`
  // says which air voids ("from the height", "from the particle volumes").
  void checkDensity(double airVoids_pct, double cycle, std::string_view basis);
  // The eq. 4-1 ratios of the run, so checkDensity can tell overlap from a mix misfit, and the
  // contact-law key that limits overlap. Air voids down to −allowance_pct are not impossible: the
  // mastic's own compression under its pore pressure (mix/mastic_pores.hpp).
  void setDensityCheck(double fineToCoarse, double binderToCoarse, std::string overlapKey,
                       double allowance_pct = 0.0);
  // Tells the plan now (log.txt and console); the first showProgress after kEstimateAfter_s of
  // wall time adds the projected time, and a later one that projects kEstimateRevisionFactor
  // times longer tells the revised time.
  void announcePlan(const RunPlan& plan);
  // The same without telling the plan: only the estimate, once measured (for the stages of a
  // plan another RunOutput announced).
  void expectSteps(const RunPlan& plan);
  // Ends the run's console output: the warnings' one-line summary (to log.txt too).
  void finishWarnings();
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
  const io::RunWarnings& warnings() const { return *warnings_; }
  std::shared_ptr<io::RunWarnings> sharedWarnings() const { return warnings_; }

 private:
  io::OutputDir dir_;
  io::RunLog log_;
  io::CurveWriter curve_;
  io::SnapshotSeries snapshots_;
  io::Progress progress_;
  std::shared_ptr<io::RunWarnings> warnings_;
  double fineToCoarse_ = 0.0, binderToCoarse_ = 0.0, densityAllowance_pct_ = 0.0;
  std::string overlapKey_ = "contact.law";
  RunPlan plan_;
  bool estimatePending_ = false;
  double estimatedTotal_s_ = 0.0;  // the plan's wall time as last told
  int revisions_ = 0;
};

}  // namespace hmadem::io
