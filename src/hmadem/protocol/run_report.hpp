#pragma once
// Pieces of summary.json and of failure reporting that every protocol shares.

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/engine/simulation.hpp"
#include "hmadem/io/run_estimate.hpp"
#include "hmadem/io/run_output.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/specimen_state.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {

// The `specimen` object that `hmadem voids RUN_DIR` reads: mold shape and size, bottom, height,
// and the eq. 4-1 ratios.
nlohmann::json specimenJson(const specimen::MoldDefinition& mold, double height_mm,
                            const mix::VolumeRatios& ratios);

// summary.json's `mastic_pores`: whether the mastic's volume limit acted on the platen
// (mix/mastic_pores.hpp), its K and floor, and the largest pore pressure it reached.
nlohmann::json masticPoresJson(const std::optional<mix::MasticPores>& pores, double maxPressure_Pa);
// The same for log.txt: one phrase.
std::string masticPoresLogPhrase(const std::optional<mix::MasticPores>& pores);

// How the settle ended: settled, time_s, kinetic_energy_ratio and, when the height rule ended it,
// at_rest_by = "height". A settle-only run adds its criterion to it, a compaction (settleJson)
// the settled height.
nlohmann::json settleOutcomeJson(const SettleResult& settled);
// The settle stage's part of a compaction's summary.json.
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
nlohmann::json compactionSummary(const Simulation& sim, const specimen::SceneDefinition& definition,
                                 const CompactionEnd& end, const SettleResult& settled,
                                 std::chrono::steady_clock::time_point start,
                                 const nlohmann::json& extra);

// Air voids below 0 that the mastic's compression allows (points; 0 without the pore pressure).
double densityAllowance_pct(const specimen::SceneDefinition& definition);

// The mix reader's notes (what it assumed, mix::Mix::notes) to log.txt and the console, and the
// density check against the run's eq. 4-1 ratios.
void useMix(io::RunOutput& output, const specimen::SceneDefinition& definition);

// "1 thread", "2 threads".
std::string threadCount(int threads);

// The contact-law keys that limit how far particles sink into each other (named by the
// impossible-density warning).
std::string overlapKey(const specimen::SceneDefinition& definition);

// The plan of a run told before it starts: the settle stage (at most settle.max_time_s at the
// settle time step of `sim`), then `compaction` (none when its steps are 0).
io::RunPlan runPlan(const Simulation& sim, const SettleDefinition& settle,
                    io::StagePlan compaction);
// The end of every run: summary.json gets `warnings` (count and kinds) and is written; the
// warnings' one-line summary goes to the console and log.txt. Returns `code`, or 1 when
// --strict and any warning was given (a failed quasi-static check, an impossible density, ...).
int finishRun(io::RunOutput& output, nlohmann::json& summary, const RunOptions& options, int code);

// A run that went unstable: says so in log.txt and on stderr, marks `summaryExtra` with
// status "unstable" and the message, and returns exit code 1 (files written so far are kept).
int reportInstability(const InstabilityError& error, io::RunOutput& output,
                      nlohmann::json& summaryExtra);

}  // namespace hmadem::protocol
