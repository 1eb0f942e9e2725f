#include "hmadem/study/run_study.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <optional>
#include <thread>

#include "hmadem/core/error.hpp"
#include "hmadem/io/folder_lock.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/study/child_process.hpp"
#include "hmadem/study/correlation_report.hpp"
#include "hmadem/study/rank_group.hpp"
#include "hmadem/study/specimen_runner.hpp"
#include "hmadem/study/specimen_take.hpp"
#include "hmadem/study/study_folder.hpp"
#include "hmadem/study/study_table.hpp"

namespace hmadem::study {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A number of voids.json, NaN (printed "nan") where it is null: an HI eq. 7.1 leaves undefined.
double orNaN(const nlohmann::json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

void writeText(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError({path, "-o", std::nullopt, "a writable folder"}, "cannot write");
  std::fputs(text.c_str(), f);
  std::fclose(f);
}

// Analyses a finished run in its temporary folder and renames it; a run that did not finish
// keeps its .tmp folder for inspection.
void finishSpecimen(SpecimenRunResult& r, const StudyPlan& plan, const std::string& dir) {
  const SpecimenSpec& spec = *r.spec;
  const std::string tmp = specimenTmpDir(dir, spec);
  if (r.exitCode != 0) return;
  try {
    if (!finishedSummary(r, tmp)) return;
    const TakenSpecimen taken = takeSpecimen(tmp, plan);
    io::writeJsonFile(io::runFile(tmp, io::kVoidsJson), takenJson(taken, plan));
    fs::rename(tmp, specimenDir(dir, spec));
  } catch (const std::exception& e) {
    r.exitCode = 1;
    r.message = e.what();
  }
}

void aggregate(const StudyPlan& plan, const std::vector<SpecimenSpec>& specimens,
               const std::string& dir) {
  std::vector<StudyRow> rows;
  std::vector<SpecimenOutcome> outcomes;
  for (const auto& spec : specimens) {
    StudyRow row{&spec, "missing", std::nullopt, std::nullopt};
    const fs::path folder = specimenDir(dir, spec);
    if (specimenFinished(folder.string())) {
      row.status = "done";
      row.voids = io::readJsonFile((folder / io::kVoidsJson).string());
      row.summary = io::readJsonFile((folder / io::kSummaryJson).string());
      // An HI that voids.json leaves null (eq. 7.1 is undefined where the mean air voids are not
      // positive) keeps the specimen out of the correlations; study.csv leaves its cells empty.
      const auto& v = *row.voids;
      if (v["hi_vertical"].is_number() && v["hi_lateral"].is_number()) {
        outcomes.push_back({spec.row->id, spec.codes, v["hi_vertical"].get<double>(),
                            v["hi_lateral"].get<double>()});
      }
    } else if (fs::exists(specimenTmpDir(dir, spec))) {
      row.status = "failed";
    }
    rows.push_back(std::move(row));
  }
  writeText((fs::path(dir) / "study.csv").string(), studyCsv(plan, rows));
  const auto reports = correlationReports(plan, outcomes);
  io::writeJsonFile((fs::path(dir) / "correlations.json").string(), correlationsJson(reports));
  writeText((fs::path(dir) / "correlations.csv").string(), correlationsCsv(reports));
  writeText((fs::path(dir) / "correlations.md").string(), correlationsMarkdown(reports));
  const auto done =
      std::count_if(rows.begin(), rows.end(), [](const StudyRow& r) { return r.status == "done"; });
  fmt::print(
      "study: {} of {} specimens done{}; wrote {}/study.csv and correlations.{{csv,json,md}}\n",
      done, specimens.size(),
      static_cast<std::size_t>(done) == outcomes.size()
          ? std::string()
          : fmt::format(" ({} without an HI, left out of the correlations)",
                        static_cast<std::size_t>(done) - outcomes.size()),
      dir);
  std::fflush(stdout);
}

// A specimen folder still locked by a run (a run of an earlier study that has not yet died, or
// one started by hand) is not touched: the study refuses before starting anything. A run that
// was sent SIGTERM by the death of its study may need a moment, so the lock is waited for a few
// seconds first.
void refuseSecondWriters(const std::vector<SpecimenSpec>& specimens, const std::string& dir) {
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  for (const auto& s : specimens) {
    for (const std::string& folder : {specimenTmpDir(dir, s), specimenDir(dir, s)}) {
      while (io::FolderLock::isHeld(folder) && Clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      if (io::FolderLock::isHeld(folder)) {
        const pid_t pid = io::FolderLock::holder(folder);
        throw InputError({folder, "--resume", std::nullopt, "a specimen folder no run is writing"},
                         "is still being written by another hmadem process" +
                             (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                             "; stop it or wait for it to end, then resume");
      }
    }
  }
}

}  // namespace

int runStudy(const StudyOptions& options) {
  const StudyPlan plan = readStudyPlan(options.planFile);
  const std::vector<SpecimenSpec> specimens = expandSpecimens(plan);
  const std::string planText = readWholeFile(options.planFile);
  // Resume needs the same plan and the same base scenarios (all of them, in order).
  std::string baseText;
  for (const auto& base : baseScenarios(plan)) {
    baseText += (baseText.empty() ? "" : "\n# ---- " + base + "\n") + readWholeFile(base);
  }

  RankGroup ranks;
  std::string error;
  std::optional<io::FolderLock> studyLock;  // held by rank 0 until the study ends
  if (ranks.rank() == 0) {
    try {
      studyLock = prepareStudyFolder(options.outputDir, planText, baseText,
                                     {options.resume, options.force});
      refuseSecondWriters(specimens, options.outputDir);
    } catch (const InputError& e) {
      error = e.what();
    }
  }
  if (ranks.stopOnSetupError(error)) return 2;

  // This rank's share: specimen k belongs to rank k % size; finished ones are skipped.
  std::vector<const SpecimenSpec*> pending;
  std::size_t mine = 0;
  for (const auto& s : specimens) {
    if (static_cast<int>(s.number % static_cast<std::size_t>(ranks.size())) != ranks.rank())
      continue;
    ++mine;
    if (!specimenFinished(specimenDir(options.outputDir, s))) pending.push_back(&s);
  }
  SpecimenRunSettings settings;
  settings.executable = options.executable;
  settings.studyDir = options.outputDir;
  settings.resume = options.resume;
  settings.jobs = ranks.jobs(options.jobs);
  const std::string who = ranks.who();
  fmt::print("study: {}{} specimens ({} already finished), {} to run, {} at a time; base {}\n", who,
             mine, mine - pending.size(), pending.size(), settings.jobs, plan.baseScenario);
  std::fflush(stdout);
  const auto start = Clock::now();
  std::size_t finished = 0, failed = 0;
  int stopSignal = 0;
  runSpecimens(
      pending, settings,
      [&](SpecimenRunResult& r) {
        finishSpecimen(r, plan, options.outputDir);
        ++finished;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        const double eta = elapsed / static_cast<double>(finished) *
                           static_cast<double>(pending.size() - finished);
        if (r.exitCode == 0) {
          const auto v = io::readJsonFile(
              io::runFile(specimenDir(options.outputDir, *r.spec), io::kVoidsJson));
          fmt::print(
              "study: {}[{}/{}] {} done in {:.0f} s: air voids {:.2f} % at cycle {}, HI vertical "
              "{:.4f}, lateral {:.4f}; ETA {:.0f} s\n",
              who, finished, pending.size(), r.spec->name, r.wall_seconds,
              v["air_voids_pct"].get<double>(), v["cycle"].get<double>(), orNaN(v["hi_vertical"]),
              orNaN(v["hi_lateral"]), eta);
        } else {
          ++failed;
          fmt::print("study: {}[{}/{}] {} FAILED (exit {}): {}; log {}/logs/{}.txt\n", who,
                     finished, pending.size(), r.spec->name, r.exitCode, r.message,
                     options.outputDir, r.spec->name);
        }
        std::fflush(stdout);
      },
      &stopSignal);
  if (stopSignal != 0) {
    // Every run this process started has ended; the finished specimens are kept.
    fmt::print(stderr,
               "hmadem: study {}stopped by {}: {} of {} specimens of this run finished; continue "
               "with: hmadem study {} -o {} --resume\n",
               who, signalName(stopSignal), finished - failed, pending.size(), options.planFile,
               options.outputDir);
    return 128 + stopSignal;
  }
  ranks.barrier();
  if (ranks.rank() == 0) aggregate(plan, specimens, options.outputDir);
  // Every rank answers for its own specimens; rank 0 for the whole study.
  bool allDone = true;
  if (ranks.rank() == 0) {
    for (const auto& s : specimens)
      allDone = allDone && specimenFinished(specimenDir(options.outputDir, s));
  }
  return failed > 0 || !allDone ? 1 : 0;
}

}  // namespace hmadem::study
