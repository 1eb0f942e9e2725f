#pragma once
// Runs the specimens of a study as independent processes: `hmadem run BASE -o DIR --threads 1
// --force --set ...` of this same program, up to `jobs` at a time, each dying with the study. Each
// run writes into specimens/<name>.tmp; only a finished run (summary.json status "done") with its
// voids.json is renamed to specimens/<name>, so an interrupted study never leaves a half-written
// specimen that looks finished.

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hmadem/study/study_plan.hpp"

namespace hmadem::study {

struct SpecimenRunSettings {
  std::string executable;  // this program (/proc/self/exe)
  std::string studyDir;
  int jobs = 1;
  // `hmadem study --resume`: a specimen whose temporary folder holds a whole checkpoint goes on
  // from it (`hmadem run --resume`) instead of starting over.
  bool resume = false;
};

struct SpecimenRunResult {
  const SpecimenSpec* spec = nullptr;
  int exitCode = 0;  // of `hmadem run`; -1 when it could not start or was killed
  double wall_seconds = 0.0;
  std::string message;  // why it failed
};

// The final and temporary folders of a specimen.
std::string specimenDir(const std::string& studyDir, const SpecimenSpec& spec);
std::string specimenTmpDir(const std::string& studyDir, const SpecimenSpec& spec);

// The command line of one specimen's run (without the program name); with `resume`, the one that
// goes on from the checkpoint in `outputDir`.
std::vector<std::string> runArguments(const SpecimenSpec& spec, const std::string& outputDir,
                                      bool resume = false);

// The summary.json of a run that ended with exit 0 in `runDir` when its status is "done";
// otherwise nullopt, with r.exitCode = 1 and r.message saying the status. Throws as
// io::readJsonFile does.
std::optional<nlohmann::json> finishedSummary(SpecimenRunResult& r, const std::string& runDir);

// Whether `runDir` holds a checkpoint a resume can go on from (whole, of this format).
bool canResume(const std::string& runDir);

// Runs `specimens` (jobs at a time; with settings.resume, those that were stopped go on from their
// checkpoints), calls `finish` in this process when one ends (to analyse it
// and rename its folder). Returns the results in the order they ended. The runs die with this
// process (child_process.hpp); SIGTERM, SIGINT or SIGHUP stops the study: no new specimen
// starts, the signal is forwarded to the running ones, they are waited for, and the signal is
// stored in `*stopSignal` (0 when none came). A specimen whose folder another process holds
// locked (io::FolderLock) is not started.
std::vector<SpecimenRunResult> runSpecimens(const std::vector<const SpecimenSpec*>& specimens,
                                            const SpecimenRunSettings& settings,
                                            const std::function<void(SpecimenRunResult&)>& finish,
                                            int* stopSignal = nullptr);

}  // namespace hmadem::study
