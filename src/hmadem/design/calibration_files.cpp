#include "hmadem/design/calibration_files.hpp"

#include <fmt/core.h>

namespace hmadem::design {
namespace {

using nlohmann::json;

json orNull(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

json valuesJson(const CalibrationResult& r, const std::vector<double>& values) {
  json out = json::object();
  for (std::size_t i = 0; i < r.parameters.size(); ++i) out[r.parameters[i].key] = values[i];
  return out;
}

}  // namespace

json calibrationJson(const CalibrationResult& r) {
  json ranges = json::object(), uncertainty = json::object();
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    ranges[r.parameters[i].key] = {r.parameters[i].lo, r.parameters[i].hi};
    uncertainty[r.parameters[i].key] = orNull(r.uncertainty[i]);
  }
  json runs = json::array();
  const CalibrationRun* best = nullptr;
  for (const CalibrationRun& run : r.runs) {
    runs.push_back({{"name", run.name},
                    {"specimen", "specimens/" + run.name},
                    {"round", run.round},
                    {"parameters", valuesJson(r, run.values)},
                    {"rms_gmm_pct", orNull(run.rms_gmm_pct)},
                    {"status", run.rms_gmm_pct ? "done" : "failed"}});
    if (run.rms_gmm_pct && (!best || *run.rms_gmm_pct < *best->rms_gmm_pct)) best = &run;
  }
  return {
      {"method",
       "successive response surface: rounds of a face-centred central composite design of runs, "
       "a least-squares quadratic surrogate of the mean squared %G_mm misfit, the next round's "
       "box centred on its minimum and half as wide; a verification run at the last minimum (or "
       "the search's run there); without a convex surrogate the best run so far; the answer is "
       "the verification run, or the search's best run when that fitted better"},
      {"scenario", r.scenarioFile},
      {"lab", r.labFile},
      {"lab_readings", r.labReadings},
      {"rounds", r.rounds},
      {"ranges", ranges},
      {"parameters", valuesJson(r, r.values)},
      {"uncertainty", uncertainty},
      {"uncertainty_basis",
       "standard error from the last surrogate's curvature, 2·s²/(n − p)·H⁻¹ with s² the "
       "verification run's mean squared misfit, n the laboratory readings, p the parameters; "
       "it does not include run-to-run (seed) scatter"},
      {"rms_gmm_pct", orNull(r.rms_gmm_pct)},
      {"verification_run", r.verificationRun},
      {"chosen", r.chosen},
      {"predicted_rms_gmm_pct", orNull(r.predicted_rms_gmm_pct)},
      {"best_run", best ? json(best->name) : json(nullptr)},
      {"runs", runs}};
}

void preferBestRun(CalibrationResult& r) {
  for (const CalibrationRun& run : r.runs) {
    if (run.rms_gmm_pct && (!r.rms_gmm_pct || *run.rms_gmm_pct < *r.rms_gmm_pct)) {
      r.values = run.values;
      r.verificationRun = run.name;
      r.rms_gmm_pct = run.rms_gmm_pct;
      r.chosen = "best_run";
    }
  }
}

std::string calibrationCsv(const CalibrationResult& r) {
  std::string out = "name,round";
  for (const auto& p : r.parameters) out += "," + p.key;
  out += ",rms_gmm_pct\n";
  for (const CalibrationRun& run : r.runs) {
    out += run.name + "," + std::to_string(run.round);
    for (double v : run.values) out += fmt::format(",{:.10g}", v);
    out += run.rms_gmm_pct ? fmt::format(",{:.10g}\n", *run.rms_gmm_pct) : ",\n";
  }
  return out;
}

}  // namespace hmadem::design
