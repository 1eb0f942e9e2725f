#include "hmadem/design/run_calibration.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "hmadem/analysis/compaction_misfit.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/design/calibrated_scenario.hpp"
#include "hmadem/design/calibration_files.hpp"
#include "hmadem/design/specimen_batch.hpp"
#include "hmadem/design/surrogate_search.hpp"
#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/lab_curve.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/protocol/scenario_check.hpp"
#include "hmadem/report/curve_charts.hpp"
#include "hmadem/study/child_process.hpp"
#include "hmadem/study/specimen_runner.hpp"
#include "hmadem/study/study_folder.hpp"

namespace hmadem::design {
namespace {

namespace fs = std::filesystem;
constexpr const char* kPointJson = "calibration_point.json";  // in each specimen folder

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out)
    throw InputError({path.string(), "-o", std::nullopt, "a writable folder"}, "cannot write");
}

std::vector<double> physical(const std::vector<CalibrationParameter>& ps,
                             const Eigen::VectorXd& x) {
  std::vector<double> v;
  for (std::size_t i = 0; i < ps.size(); ++i)
    // To the 10 digits the runs' --set are written with, so that the files agree with the runs.
    v.push_back(std::stod(fmt::format(
        "{:.10g}", ps[i].lo + x(static_cast<Eigen::Index>(i)) * (ps[i].hi - ps[i].lo))));
  return v;
}

std::vector<std::string> withValues(const std::vector<std::string>& common,
                                    const std::vector<CalibrationParameter>& ps,
                                    const std::vector<double>& values) {
  std::vector<std::string> set = common;
  for (std::size_t i = 0; i < ps.size(); ++i)
    set.push_back(fmt::format("{}={:.10g}", ps[i].key, values[i]));
  return set;
}

nlohmann::json pointJson(const std::vector<CalibrationParameter>& ps,
                         const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < ps.size(); ++i) j[ps[i].key] = fmt::format("{:.10g}", values[i]);
  return j;
}

// A finished folder of another point (a resumed calibration whose earlier rounds changed) runs
// again.
void dropStaleRuns(const std::vector<study::SpecimenSpec>& specs,
                   const std::vector<nlohmann::json>& points, const std::string& dir) {
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string folder = study::specimenDir(dir, specs[i]);
    if (!batchSpecimenDone(folder)) continue;
    const std::string file = io::runFile(folder, kPointJson);
    if (!fs::exists(file) || io::readJsonFile(file) != points[i]) fs::remove_all(folder);
  }
}

// The rms misfit of a finished run against the laboratory curve; nullopt when it failed or does
// not cover every reading.
std::optional<double> misfitOf(const std::string& folder, const io::LabCurve& lab) {
  if (!batchSpecimenDone(folder)) return std::nullopt;
  const io::CsvTable curve = io::CsvTable::read(io::runFile(folder, io::kCurveCsv));
  const auto m = analysis::compactionMisfit(curve.column("cycle"), curve.column("gmm_pct"),
                                            lab.gyrations, lab.gmm_pct);
  if (m.covered != lab.gyrations.size()) return std::nullopt;
  return m.rms_gmm_pct;
}

std::string planText(const CalibrationOptions& o) {
  std::string text = fmt::format(
      "# hmadem calibrate: the settings this folder was made with (--resume compares them)\n"
      "[calibration]\nscenario = \"{}\"\nlab = \"{}\"\nrounds = {}\nparameters = [",
      o.scenarioFile, o.labFile, o.rounds);
  for (std::size_t i = 0; i < o.parameters.size(); ++i)
    text += fmt::format("{}\"{}\"", i ? ", " : "", o.parameters[i]);
  text += "]\nset = [";
  for (std::size_t i = 0; i < o.overrides.size(); ++i)
    text += fmt::format("{}\"{}\"", i ? ", " : "", o.overrides[i]);
  return text + "]\n";
}

}  // namespace

CalibrationParameter parseParameter(const std::string& text) {
  const InputErrorContext where{
      "--parameter", "", std::nullopt,
      "KEY=LO:HI with LO < HI, e.g. contact.burgers.friction_angle_deg=20:35"};
  const auto eq = text.find('=');
  const auto colon = text.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || eq == 0 || colon == std::string::npos)
    throw InputError(where, "malformed '" + text + "'");
  CalibrationParameter p;
  p.key = text.substr(0, eq);
  try {
    std::size_t used = 0;
    const std::string lo = text.substr(eq + 1, colon - eq - 1), hi = text.substr(colon + 1);
    p.lo = std::stod(lo, &used);
    if (used != lo.size()) throw std::invalid_argument(lo);
    p.hi = std::stod(hi, &used);
    if (used != hi.size()) throw std::invalid_argument(hi);
  } catch (const std::exception&) {
    throw InputError(where, "'" + text + "': LO and HI must be numbers");
  }
  if (!(std::isfinite(p.lo) && std::isfinite(p.hi) && p.lo < p.hi))
    throw InputError(where, "'" + text + "': LO must be below HI");
  return p;
}

int runCalibration(const CalibrationOptions& given) {
  CalibrationOptions o = given;
  o.scenarioFile = fs::absolute(o.scenarioFile).string();
  o.labFile = fs::absolute(o.labFile).string();
  std::vector<CalibrationParameter> ps;
  for (const auto& text : o.parameters) ps.push_back(parseParameter(text));
  if (ps.empty() || ps.size() > 3) {
    throw InputError({"--parameter", "", std::nullopt, "1 to 3 keys"},
                     fmt::format("{} parameters given", ps.size()));
  }
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (ps[i].key == ps[j].key)
        throw InputError({"--parameter", ps[i].key, std::nullopt, "each key once"}, "given twice");
  const io::LabCurve lab = io::readLabCurve(o.labFile);

  study::RankGroup ranks;
  std::string error;
  std::optional<io::FolderLock> lock;
  if (ranks.rank() == 0) {
    try {
      // Both corners of the range read as `hmadem run` would: a key that is no scenario key, or
      // a range the key does not accept, stops here.
      std::vector<double> lo, hi;
      for (const auto& p : ps) {
        lo.push_back(p.lo);
        hi.push_back(p.hi);
      }
      protocol::checkSgcScenario(o.scenarioFile, withValues(o.overrides, ps, lo));
      const auto counts =
          protocol::checkSgcScenario(o.scenarioFile, withValues(o.overrides, ps, hi));
      const double lastReading = *std::max_element(lab.gyrations.begin(), lab.gyrations.end());
      if (counts.gyrations < lastReading) {
        throw InputError({o.scenarioFile, "sgc.gyrations", std::nullopt,
                          fmt::format(">= {:g}, the last reading of {}", lastReading, o.labFile)},
                         "the runs must reach every laboratory reading");
      }
      lock = study::prepareStudyFolder(
          o.outputDir, planText(o),
          study::readWholeFile(o.scenarioFile) + "\n# ---- lab\n" + study::readWholeFile(o.labFile),
          {o.resume, o.force});
    } catch (const InputError& e) {
      error = e.what();
    }
  }
  if (ranks.stopOnSetupError(error)) return 2;

  CalibrationResult result;
  result.scenarioFile = o.scenarioFile;
  result.labFile = o.labFile;
  result.parameters = ps;
  result.labReadings = lab.gyrations.size();
  result.rounds = o.rounds;
  // One batch: the points' runs, then their misfits read back by every rank.
  const auto runPoints = [&](const std::vector<Eigen::VectorXd>& xs, int round,
                             const std::string& prefix) {
    std::vector<study::SpecimenSpec> specs;
    std::vector<nlohmann::json> points;
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const auto values = physical(ps, xs[k]);
      const std::string name =
          round > 0 ? fmt::format("{}{}-{:02d}", prefix, round, k + 1) : prefix;
      specs.push_back(batchSpecimen(k, name, o.scenarioFile, withValues(o.overrides, ps, values)));
      points.push_back(pointJson(ps, values));
    }
    if (ranks.rank() == 0) dropStaleRuns(specs, points, o.outputDir);
    ranks.barrier();
    const BatchOutcome batch =
        runBatch(specs, {o.executable, o.outputDir, o.jobs, {}}, ranks, "calibrate");
    if (batch.stopSignal != 0) return batch.stopSignal;
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const std::string folder = study::specimenDir(o.outputDir, specs[k]);
      if (ranks.rank() == 0 && batchSpecimenDone(folder))
        io::writeJsonFile(io::runFile(folder, kPointJson), points[k]);
      result.runs.push_back({specs[k].name, round, physical(ps, xs[k]), misfitOf(folder, lab)});
    }
    return 0;
  };

  SurrogateSearch search(ps.size(), o.rounds);
  while (!search.done()) {
    const auto xs = search.points();
    const std::size_t first = result.runs.size();
    if (const int stop = runPoints(xs, search.round(), "r"); stop != 0) {
      fmt::print(stderr, "hmadem: calibration stopped by {}; continue with --resume\n",
                 study::signalName(stop));
      return 128 + stop;
    }
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const auto& rms = result.runs[first + k].rms_gmm_pct;
      search.add(xs[k], rms ? *rms * *rms : std::nan(""));
    }
    search.finishRound();
    fmt::print("calibrate: round {} of {}: best estimate {}\n", search.round() - 1, o.rounds,
               pointJson(ps, physical(ps, search.best())).dump());
    std::fflush(stdout);
  }
  // The verification run: the surrogate's minimum, unless a run of the search is that point
  // already (a minimum on the box's edge, or the best run when no convex surrogate fits).
  const Eigen::VectorXd best = search.best();
  const auto& evaluations = search.evaluations();
  std::size_t verification = result.runs.size();
  for (std::size_t k = 0; k < evaluations.size(); ++k) {
    if ((evaluations[k].x - best).cwiseAbs().maxCoeff() < 1e-9) verification = k;
  }
  if (verification == result.runs.size()) {
    if (const int stop = runPoints({best}, 0, "final"); stop != 0) return 128 + stop;
  }
  result.values = physical(ps, best);
  result.verificationRun = result.runs[verification].name;
  result.rms_gmm_pct = result.runs[verification].rms_gmm_pct;
  preferBestRun(result);
  const auto& fit = search.lastFit();
  std::optional<Eigen::VectorXd> errors;
  if (fit && fit->surrogate) {
    const double q = fit->surrogate->value(best);
    if (q >= 0.0) result.predicted_rms_gmm_pct = std::sqrt(q);
    if (result.rms_gmm_pct) {
      errors = standardErrors(*fit->surrogate, *result.rms_gmm_pct * *result.rms_gmm_pct,
                              lab.gyrations.size());
    }
  }
  for (std::size_t i = 0; i < ps.size(); ++i) {
    result.uncertainty.push_back(
        errors
            ? std::optional<double>((*errors)(static_cast<Eigen::Index>(i)) * (ps[i].hi - ps[i].lo))
            : std::nullopt);
  }
  if (ranks.rank() != 0) return result.rms_gmm_pct ? 0 : 1;

  const fs::path dir(o.outputDir);
  io::writeJsonFile((dir / "calibration.json").string(), calibrationJson(result));
  writeText(dir / "calibration.csv", calibrationCsv(result));
  std::vector<std::string> calibrated;
  for (std::size_t i = 0; i < ps.size(); ++i)
    calibrated.push_back(fmt::format("{}={:.10g}", ps[i].key, result.values[i]));
  std::vector<std::string> written = o.overrides;
  written.insert(written.end(), calibrated.begin(), calibrated.end());
  writeText(dir / "calibrated.toml",
            calibratedScenarioText(
                o.scenarioFile, written,
                fmt::format("# hmadem calibrate: {} fitted to {} (rms {} %G_mm over {} "
                            "readings); see calibration.json\n",
                            o.scenarioFile, o.labFile,
                            result.rms_gmm_pct ? fmt::format("{:.3f}", *result.rms_gmm_pct) : "n/a",
                            lab.gyrations.size())));
  const std::string finalDir = (dir / "specimens" / result.verificationRun).string();
  if (result.rms_gmm_pct) {
    const auto curve = io::CsvTable::read(io::runFile(finalDir, io::kCurveCsv));
    const auto summary = io::readJsonFile(io::runFile(finalDir, io::kSummaryJson));
    writeText(dir / "calibration.svg",
              report::compactionCurveSvg(curve, summary, &lab, "calibration"));
  }
  fmt::print(
      "calibrate: {}; rms {} %G_mm over {} readings; wrote {}/calibration.json, "
      "calibrated.toml, calibration.csv, calibration.svg\n",
      pointJson(ps, result.values).dump(),
      result.rms_gmm_pct ? fmt::format("{:.3f}", *result.rms_gmm_pct) : "n/a (the run failed)",
      lab.gyrations.size(), o.outputDir);
  return result.rms_gmm_pct ? 0 : 1;
}

}  // namespace hmadem::design
