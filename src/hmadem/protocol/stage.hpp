#pragma once
// A run is stages (settle, preload, gyrate, vibrate, knead) run by one loop, runStages, which
// owns what every stage shares: it puts the stage's mass scale and time step on the scene, steps,
// writes the curve rows (the one place a curve row is written), takes snapshots, shows progress
// and stops the run when it goes unstable, keeping what was written. A Stage says what it samples
// each step, what its cycle clock records and when it stops, and what its rows hold.

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "hmadem/engine/simulation.hpp"
#include "hmadem/io/run_output.hpp"
#include "hmadem/motion/density_scaling.hpp"

namespace hmadem::protocol {

// What the cycle clock says at a point between steps.
struct StepVerdict {
  bool record = false;    // write a curve row at `cycle` (a row also tests for a blow-up)
  bool check = false;     // test for a blow-up without a row
  bool snapshot = false;  // a snapshot at `cycle`, after the row if there is one
  double cycle = 0.0;     // gyrations, vibration cycles, passes since the stage began
  std::string stop;       // not empty: the stage ends here, for this reason
};

struct Stage {
  std::string name;                 // the progress line's word: "settle", "gyrate", ...
  io::RunOutput* output = nullptr;  // where its rows, snapshots and progress go
  // The inertia, weight and Δt it runs at, from those of the stage before (none: the same).
  std::function<StepScaling(const StepScaling& before)> scaling;
  bool restoresScaling = false;  // the scaling before it comes back when it ends
  // Once its scaling is on: place walls, add wall drivers, start its measures.
  std::function<void(Simulation&)> begin;
  // What it samples around each step (the wheel's plate, a pressure sum, the walls' work).
  std::function<void(const Scene&)> beforeStep;
  std::function<void(const Scene&)> afterStep;
  // The cycle clock and stop rule: `open` before the first step (none: nothing), `clock` after
  // every step.
  std::function<StepVerdict(const Scene&)> open;
  std::function<StepVerdict(const Scene&)> clock;
  // The row at `cycle`: the contract columns and the stage's extra columns, in the order of its
  // output's curve columns.
  std::function<io::CurveRow(Simulation&, double cycle)> row;
  // After its row is written: warnings, the log line, measures restarted. Returns a stop reason
  // when the row itself ends the stage (the settle at rest), else "".
  std::function<std::string(Simulation&, const io::CurveRow&)> recorded;
  // The height (m) a snapshot between rows is labelled with; the share done for progress.
  std::function<double(const Scene&)> height_m;
  std::function<double(const Scene&, double cycle)> progress;
  // After it stopped, with the reason: warnings, log lines.
  std::function<void(Simulation&, const std::string& reason)> end;
  // The run's end reports whole cycles (gyrations) when a stop height falls between two.
  bool wholeCycles = false;
  // For checkpoints (run_checkpoint.hpp): saves or restores what its functions carry from step
  // to step (its measures, clocks, results, tallies), one list both ways. A run takes
  // checkpoints only when every one of its stages has this.
  std::function<void(StateArchive&)> persist;
  // On a resume, once the state is restored, in place of `begin`: adds again the wall drivers its
  // begin added, from its restored state (none: it added none). Called for every stage up to the
  // running one, in order, so the drivers run in the order they did.
  std::function<void(Simulation&)> resume;
};

struct StagesOutcome {
  int code = 0;                                      // 1: the run went unstable (files kept)
  nlohmann::json status = nlohmann::json::object();  // {"status": "unstable", "error": ...}
  std::string stopReason;                            // the last stage's ("" when it did not end)
  std::vector<io::CurveRow> rows;                    // the last stage's rows
  io::CurveRow end;  // its last row (zeros when none), the cycle whole where the stage says so
};

struct CheckpointSettings;

// A row of curve.csv as a stage's `row` returns it: the columns every protocol records for a
// specimen `height_m` high with `airVoids_pct` (eq. 4-1) under a mean vertical `pressure_Pa`
// (%G_mm = 100 − air voids; lab units as the file has them), then the stage's own columns.
io::CurveRow curveRow(const Scene& scene, double cycle, double height_m, double airVoids_pct,
                      double pressure_Pa, double kineticEnergy_J, std::vector<double> extra = {});

// Runs the stages in order, taking checkpoints as `checkpoints` says, or first resuming from
// its checkpoint. At the end, unstable or not, a snapshot labelled with the last stage's last
// row, specimen.csv and the end of the progress line go to `runOutput`.
StagesOutcome runStages(Simulation& sim, std::vector<Stage>& stages, io::RunOutput& runOutput,
                        const CheckpointSettings& checkpoints);
StagesOutcome runStages(Simulation& sim, std::vector<Stage>& stages, io::RunOutput& runOutput);

}  // namespace hmadem::protocol
