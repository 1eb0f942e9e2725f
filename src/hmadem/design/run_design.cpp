#include "hmadem/design/run_design.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

#include "hmadem/core/error.hpp"
#include "hmadem/design/design_files.hpp"
#include "hmadem/design/specimen_batch.hpp"
#include "hmadem/design/trial_mixes.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/mix/binder_content.hpp"
#include "hmadem/protocol/scenario_check.hpp"
#include "hmadem/study/child_process.hpp"
#include "hmadem/study/rank_group.hpp"
#include "hmadem/study/specimen_runner.hpp"
#include "hmadem/study/study_folder.hpp"

namespace hmadem::design {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out)
    throw InputError({path.string(), "-o", std::nullopt, "a writable folder"}, "cannot write");
}

void checkOptions(const DesignOptions& o) {
  if (o.binder_pct.empty()) {
    throw InputError({"--binder-pct", "", std::nullopt, "a list such as 4.5,5,5.5"},
                     "no binder content given");
  }
  std::vector<double> sorted = o.binder_pct;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (!(sorted[i] > 0.0 && sorted[i] <= 15.0)) {
      throw InputError({"--binder-pct", "", std::nullopt, "each in (0, 15] % of mix mass"},
                       fmt::format("binder content {:g} out of range", sorted[i]));
    }
    if (i > 0 && trialName(sorted[i]) == trialName(sorted[i - 1])) {
      throw InputError({"--binder-pct", "", std::nullopt, "distinct binder contents"},
                       fmt::format("binder content {:g} given twice", sorted[i]));
    }
  }
  if (!(o.targetAirVoids_pct > 0.0 && o.targetAirVoids_pct < 30.0)) {
    throw InputError({"--target-air-voids-pct", "", std::nullopt, "in (0, 30)"},
                     fmt::format("target {:g} out of range", o.targetAirVoids_pct));
  }
}

// What resume compares byte for byte: the command's own settings (plan.toml) and the scenario
// and mix (base.toml).
std::string planText(const DesignOptions& o, const std::vector<double>& binder) {
  std::string text =
      "# hmadem design: the settings this folder was made with (--resume compares them)\n"
      "[design]\n";
  text += fmt::format("mix = \"{}\"\nscenario = \"{}\"\nbinder_pct = [", o.mixFile, o.scenarioFile);
  for (std::size_t i = 0; i < binder.size(); ++i)
    text += fmt::format("{}{:g}", i ? ", " : "", binder[i]);
  text += fmt::format("]\ntarget_air_voids_pct = {:g}\n", o.targetAirVoids_pct);
  if (o.nDesign) text += fmt::format("n_design = {}\n", *o.nDesign);
  text += "set = [";
  for (std::size_t i = 0; i < o.overrides.size(); ++i)
    text += fmt::format("{}\"{}\"", i ? ", " : "", o.overrides[i]);
  return text + "]\n";
}

DesignRow readRow(const TrialMix& trial, const std::string& runDir) {
  const auto summary = io::readJsonFile(io::runFile(runDir, io::kSummaryJson));
  const auto gmmAt = [&](const char* key) { return summary.at(key).at("gmm_pct").get<double>(); };
  DesignRow row;
  row.binder_pct = trial.binder_pct;
  row.gmm = mix::specificGravities(trial.design).gmm;
  row.gmm_pct_n_ini = gmmAt("n_ini");
  row.gmm_pct_n_des = gmmAt("n_des");
  row.gmm_pct_n_max = gmmAt("n_max");
  const mix::LabVolumetrics v = mix::labVolumetrics(trial.design, row.gmm_pct_n_des);
  row.air_voids_pct = v.airVoids_pct;
  row.vma_pct = v.vma_pct;
  row.vfa_pct = v.vfa_pct;
  row.dust_to_binder = v.dustProportion;
  return row;
}

}  // namespace

std::vector<std::string> levelOverrides(int nDesign) {
  for (const mix::GyratoryLevel& level : mix::gyratoryLevels()) {
    if (level.n_des != nDesign) continue;
    return {fmt::format("sgc.n_ini={}", level.n_ini), fmt::format("sgc.n_des={}", level.n_des),
            fmt::format("sgc.n_max={}", level.n_max), fmt::format("sgc.gyrations={}", level.n_max)};
  }
  throw InputError({"--n-design", "", std::nullopt, "an AASHTO R 35 N_des: 50, 75, 100 or 125"},
                   fmt::format("{} is no design gyration level", nDesign));
}

int runDesign(const DesignOptions& given) {
  DesignOptions o = given;
  checkOptions(o);
  o.mixFile = fs::absolute(o.mixFile).string();
  o.scenarioFile = fs::absolute(o.scenarioFile).string();
  std::vector<double> binder = o.binder_pct;
  std::sort(binder.begin(), binder.end());
  std::vector<std::string> common = o.overrides;
  if (o.nDesign) {
    const auto level = levelOverrides(*o.nDesign);
    common.insert(common.begin(), level.begin(), level.end());
  }

  study::RankGroup ranks;
  std::string error;
  std::optional<io::FolderLock> lock;
  std::vector<TrialMix> trials;
  protocol::SgcCounts counts;
  // Rank 0 checks everything before any specimen runs and prepares the folder; the others wait.
  if (ranks.rank() == 0) {
    try {
      // The mix, the scenario with it (every key as `hmadem run` reads it), then the folder.
      trials = trialMixes(o.mixFile, binder, o.outputDir);
      std::vector<std::string> withMix = common;
      withMix.push_back("mix.file=\"" + o.mixFile + "\"");
      counts = protocol::checkSgcScenario(o.scenarioFile, withMix);
      if (counts.gyrations < counts.nMax) {
        throw InputError({o.scenarioFile, "sgc.gyrations", std::nullopt,
                          fmt::format(">= sgc.n_max ({})", counts.nMax)},
                         "the design reads %G_mm at N_max: the run must reach it");
      }
      const std::string base = study::readWholeFile(o.scenarioFile) + "\n# ---- mix " + o.mixFile +
                               "\n" + study::readWholeFile(o.mixFile);
      lock = study::prepareStudyFolder(o.outputDir, planText(o, binder), base, {o.resume, o.force});
      writeTrialMixes(o.mixFile, trials);
      for (const char* name : {"design.json", "design.csv", "design.svg"})
        fs::remove(fs::path(o.outputDir) / name);
    } catch (const InputError& e) {
      error = e.what();
    }
  }
  if (ranks.stopOnSetupError(error)) return 2;
  if (ranks.rank() != 0) trials = trialMixes(o.mixFile, binder, o.outputDir);
  std::vector<study::SpecimenSpec> specimens;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    std::vector<std::string> set = common;
    set.push_back("mix.file=\"" + trials[i].file + "\"");
    specimens.push_back(batchSpecimen(i, trials[i].name, o.scenarioFile, set));
  }
  fmt::print("design: {} trial binder contents, {}; N_ini {}, N_des {}, N_max {}\n", trials.size(),
             o.mixFile, counts.nIni, counts.nDes, counts.nMax);
  std::fflush(stdout);
  const BatchOutcome batch = runBatch(
      specimens, {o.executable, o.outputDir, o.jobs, {"n_ini", "n_des", "n_max"}}, ranks, "design");
  if (batch.stopSignal != 0) {
    fmt::print(stderr,
               "hmadem: design stopped by {}; continue with the same command and --resume\n",
               study::signalName(batch.stopSignal));
    return 128 + batch.stopSignal;
  }
  if (ranks.rank() != 0) return batch.failed > 0 ? 1 : 0;

  DesignResult result;
  result.mixFile = o.mixFile;
  result.scenarioFile = o.scenarioFile;
  result.target_air_voids_pct = o.targetAirVoids_pct;
  result.nIni = counts.nIni;
  result.nDes = counts.nDes;
  result.nMax = counts.nMax;
  result.level = mix::gyratoryLevelOf(counts.nIni, counts.nDes, counts.nMax);
  result.nmas_mm = mix::nominalMaximumSize_mm(trials.front().design.gradation);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const std::string dir = study::specimenDir(o.outputDir, specimens[i]);
    if (!batchSpecimenDone(dir)) {
      result.failed_binder_pct.push_back(trials[i].binder_pct);
      continue;
    }
    result.rows.push_back(readRow(trials[i], dir));
    result.specimens.push_back("specimens/" + specimens[i].name);
  }
  result.design_binder_pct = designBinderContent(result.rows, o.targetAirVoids_pct);
  if (result.design_binder_pct) result.design_point = rowAt(result.rows, *result.design_binder_pct);
  result.criteria = designCriteria(result.design_point, result.nmas_mm, result.level);
  const fs::path dir(o.outputDir);
  io::writeJsonFile((dir / "design.json").string(), designJson(result));
  writeText(dir / "design.csv", designCsv(result));
  if (!result.rows.empty()) writeText(dir / "design.svg", designSvg(result));
  fmt::print(
      "design: {} of {} specimens done; design binder content {}; wrote {}/design.json, "
      "design.csv, design.svg\n",
      result.rows.size(), trials.size(),
      result.design_binder_pct ? fmt::format("{:.2f} %", *result.design_binder_pct)
                               : std::string("not bracketed by the trial contents"),
      o.outputDir);
  return result.failed_binder_pct.empty() ? 0 : 1;
}

}  // namespace hmadem::design
