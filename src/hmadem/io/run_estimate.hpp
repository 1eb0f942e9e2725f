#pragma once
// What a run is about to cost, told before the long work (issue 15: nobody should launch a
// 40-minute settle by accident): the particles and the steps of each stage at once, then, after a
// short measured stretch, the wall time those steps project to at the measured rate.

#include <cstdint>
#include <string>
#include <vector>

namespace hmadem::io {

struct StagePlan {
  std::string stage;    // "settle", "sgc", "vibratory", "kneading"
  double steps = 0.0;   // time steps the stage takes (at most, for a stage that may end early)
  bool atMost = false;  // the stage may end early (settle at rest, a stop height)
  std::string why;      // how the steps follow from the scenario, e.g. "max_time_s 3 s / dt 2e-5 s"
};

struct RunPlan {
  std::int64_t particles = 0;
  std::vector<StagePlan> stages;
  double steps() const;
};

// Wall-clock seconds as "0:42", "12:05" or "1:02:03".
std::string clockTime(double seconds);

// "plan: 2000 particles; settle at most 1.5e+05 steps (max_time_s 3 s / dt 2e-05 s); ..."
std::string describePlan(const RunPlan& plan);

// "estimate: 3.4e+03 steps/s measured over the first 2.0 s of settle: settle at most 0:44, sgc
// 5:53; 6:37 in all at this rate or less". The rate of the stage measured stands for all the
// plan's stages; while particles still fall, few contacts make it fast, so a compaction run
// estimates its compaction again once that has been measured (CompactionOutputs::announcePlan).
std::string describeEstimate(const RunPlan& plan, double stepsPerSecond, double measured_s,
                             const std::string& stage);

// Seconds of wall time measured before the estimate is printed.
inline constexpr double kEstimateAfter_s = 2.0;
// A later projection this many times the last one told is told again ("estimate revised"), at
// most kEstimateRevisions times a run.
inline constexpr double kEstimateRevisionFactor = 2.0;
inline constexpr int kEstimateRevisions = 3;

// Wall seconds the whole plan takes when `doneSteps` of it took `elapsed_s` and the rest runs at
// `stepsPerSecond`.
double projectedTotal_s(const RunPlan& plan, double doneSteps, double stepsPerSecond,
                        double elapsed_s);

// "estimate revised: 1.1e+03 steps/s now: 1:23 in all (1:01 left), not 0:19 as estimated".
std::string describeRevision(double stepsPerSecond, double total_s, double elapsed_s,
                             double previousTotal_s);

}  // namespace hmadem::io
