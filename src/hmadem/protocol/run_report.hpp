#pragma once
// Pieces of summary.json and of failure reporting that every protocol shares.

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/core/simulation.hpp"
#include "hmadem/protocol/run_output.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/scenario_setup.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/specimen_state.hpp"

namespace hmadem::protocol {

// The `specimen` object that `hmadem voids RUN_DIR` reads: mold shape and size, bottom, height,
// and the eq. 4-1 ratios.
nlohmann::json specimenJson(const MoldDefinition& mold, double height_mm, VoidsRatios ratios);

// The settle stage's part of summary.json.
nlohmann::json settleJson(const SettleResult& settled);

// How a compaction run (sgc, vibratory, kneading) ended: its last curve row.
struct CompactionEnd {
  std::string protocol;
  double cycle = 0.0;  // gyrations, vibration cycles or passes
  double height_mm = 0.0;
  double airVoids_pct = 0.0;
  double pressure_kPa = 0.0;
  std::string stopReason;
};

// The summary.json keys every compaction run writes: the contract (io::RunSummary), status ("done"
// unless `extra` says otherwise, e.g. "unstable"), stop_reason, final pressure, settle, time step,
// simulated time, threads, seed, inertial mass scale, specimen, mix file, neighbour builds.
nlohmann::json compactionSummary(const Simulation& sim, const SceneDefinition& definition,
                                 const CompactionEnd& end, const SettleResult& settled,
                                 std::chrono::steady_clock::time_point start,
                                 const nlohmann::json& extra);

// The two output folders of a compaction run (OUT and OUT/settle); writes its first log lines
// (the run, the contact's film).
struct CompactionOutputs {
  CompactionOutputs(const RunOptions& options, std::vector<std::string> curveColumns,
                    const std::string& protocol, const SceneDefinition& definition);
  RunOutput output;
  RunOutput settle;
};

// A run that went unstable: says so in log.txt and on stderr, marks `summaryExtra` with
// status "unstable" and the message, and returns exit code 1 (files written so far are kept).
int reportInstability(const InstabilityError& error, RunOutput& output,
                      nlohmann::json& summaryExtra);

}  // namespace hmadem::protocol
