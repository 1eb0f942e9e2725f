#pragma once
// One runner for the compaction protocols (sgc, vibratory, kneading): the output folders (OUT and
// OUT/settle), the scene, the plan told before the work, the settle stage, then the protocol's
// own stages at its mass scale and time step, then summary.json's shared keys and its own.

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "hmadem/io/run_estimate.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/stage.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {

struct CompactionProtocol {
  std::string name;                       // "sgc", "vibratory", "kneading"
  std::vector<std::string> curveColumns;  // curve.csv's columns after the contract columns
  double massScale = 1.0;                 // inertia × S during the compaction (not the settle)
  std::string description;                // its first line in log.txt
  std::string cycleWord;                  // "gyrations", "cycles", "passes" (the last log line)
  // The compaction's steps at time step dt, for the plan told before the run.
  std::function<io::StagePlan(double dt)> plan;
  // What the log line "settled in ...; compaction with ..., dt = ..." adds at time step dt.
  std::function<std::string(double dt)> stepNote;
  // Its stages after the settle (preload or seating, then the compaction), into `output`.
  std::function<std::vector<Stage>(Simulation&, io::RunOutput& output)> stages;
  // Its own keys of summary.json, from the outcome of the run.
  std::function<void(nlohmann::json& summary, const StagesOutcome& outcome)> summarize;
};

// summary.json's `start` of a compaction: height and air voids of its first row (null without).
nlohmann::json startJson(const StagesOutcome& outcome);

// Runs the compaction protocol on the scenario (the settle stage at its own [settle] mass scale,
// the stages after it at protocol.massScale); returns the exit code.
int runCompaction(specimen::SceneDefinition definition, const SettleDefinition& settle,
                  const RunOptions& options, const CompactionProtocol& protocol);

}  // namespace hmadem::protocol
