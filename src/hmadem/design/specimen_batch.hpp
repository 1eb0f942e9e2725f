#pragma once
// The virtual specimens of a design or a calibration round, run with the study machinery
// (study/specimen_runner.hpp): each an independent `hmadem run` of this program into
// specimens/<name>.tmp, renamed to specimens/<name> once its summary.json says "done" and holds
// what the batch reads (a design: %G_mm at N_ini, N_des and N_max), so that a folder can be
// resumed; across machines under
// `mpirun` (study/rank_group.hpp: rank r runs specimens k with k % N == r, then every rank waits
// for the others, so that all of them read the same finished batch).

#include <string>
#include <vector>

#include "hmadem/study/rank_group.hpp"
#include "hmadem/study/study_plan.hpp"

namespace hmadem::design {

struct BatchSettings {
  std::string executable;  // this program
  std::string dir;         // the design or calibration folder (specimens/, logs/)
  int jobs = 0;            // 0: the core count (one rank), 1 per rank under mpirun
  // summary.json objects a finished run must hold ("n_ini", ...); a run without one failed. A
  // calibration reads the curve, not these: a lab curve to N = 50 needs no run to N_max.
  std::vector<std::string> requiredSummaryKeys;
};

struct BatchOutcome {
  std::size_t ran = 0;     // by this rank
  std::size_t failed = 0;  // by this rank
  int stopSignal = 0;      // SIGTERM etc. when the batch was asked to stop (no barrier then)
};

// A specimen folder holds a finished run: summary.json with status "done".
bool batchSpecimenDone(const std::string& specimenDir);

// Runs this rank's share of `specimens` that are not done yet (numbers are their index in the
// vector), prints one line per finished run with `label`, then waits for the other ranks.
BatchOutcome runBatch(const std::vector<study::SpecimenSpec>& specimens,
                      const BatchSettings& settings, const study::RankGroup& ranks,
                      const std::string& label);

// A specimen that runs `scenario` with `overrides` (and nothing else) into specimens/`name`.
study::SpecimenSpec batchSpecimen(std::size_t number, const std::string& name,
                                  const std::string& scenario, std::vector<std::string> overrides);

}  // namespace hmadem::design
