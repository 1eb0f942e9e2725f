#pragma once
// The files of `hmadem calibrate` (docs/formats/outputs.md, "Calibration folder"):
// calibration.json (the calibrated parameters, their uncertainty, the verified misfit, every
// run), calibration.csv (every run: parameters, rms) and calibration.svg (the verification run's
// curve beside the laboratory's).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hmadem/design/run_calibration.hpp"

namespace hmadem::design {

struct CalibrationRun {
  std::string name;                   // specimens/<name>
  int round = 0;                      // 1-based; 0 for the verification run
  std::vector<double> values;         // one per parameter
  std::optional<double> rms_gmm_pct;  // absent when the run failed
};

struct CalibrationResult {
  std::string scenarioFile, labFile;
  std::vector<CalibrationParameter> parameters;
  std::vector<double> values;                      // calibrated, one per parameter
  std::vector<std::optional<double>> uncertainty;  // standard errors, same units
  std::string verificationRun;                     // the run at `values`
  std::optional<double> rms_gmm_pct;               // of the verification run
  // "surrogate_minimum": `values` are the last surrogate's minimum; "best_run": a run of the
  // search fitted better than the run there, and `values` are that run's.
  std::string chosen = "surrogate_minimum";
  std::optional<double> predicted_rms_gmm_pct;  // by the last surrogate
  std::size_t labReadings = 0;
  int rounds = 0;
  std::vector<CalibrationRun> runs;  // in the order they were run, verification last
};

// A quadratic through a curved valley of the misfit can put its minimum beside a better run the
// search already made (session 7: 20RAP's valley along β ∝ φ^−m): then the answer (`values`,
// `verificationRun`, `rms_gmm_pct`) becomes the run of least rms and `chosen` "best_run". Its
// values are a run's, so calibrated.toml still reproduces a run.
void preferBestRun(CalibrationResult& result);

nlohmann::json calibrationJson(const CalibrationResult& result);
std::string calibrationCsv(const CalibrationResult& result);

}  // namespace hmadem::design
