#include "hmadem/design/specimen_batch.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>

#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/study/specimen_runner.hpp"

namespace hmadem::design {
namespace {

namespace fs = std::filesystem;

// Checks the finished run in its temporary folder and renames it; one that did not finish keeps
// its .tmp folder and log for inspection.
void finishSpecimen(study::SpecimenRunResult& r, const BatchSettings& settings) {
  if (r.exitCode != 0) return;
  const std::string tmp = study::specimenTmpDir(settings.dir, *r.spec);
  try {
    const std::optional<nlohmann::json> summary = study::finishedSummary(r, tmp);
    if (!summary) return;
    for (const std::string& key : settings.requiredSummaryKeys) {
      if (!summary->contains(key) || !(*summary)[key].is_object()) {
        r.exitCode = 1;
        r.message = "summary.json has no " + key + " (the run stopped before it)";
        return;
      }
    }
    fs::rename(tmp, study::specimenDir(settings.dir, *r.spec));
  } catch (const std::exception& e) {
    r.exitCode = 1;
    r.message = e.what();
  }
}

}  // namespace

bool batchSpecimenDone(const std::string& specimenDir) {
  const std::string path = io::runFile(specimenDir, io::kSummaryJson);
  if (!fs::is_regular_file(path)) return false;
  try {
    return io::readJsonFile(path).value("status", "") == "done";
  } catch (const std::exception&) {
    return false;  // half-written
  }
}

study::SpecimenSpec batchSpecimen(std::size_t number, const std::string& name,
                                  const std::string& scenario, std::vector<std::string> overrides) {
  study::SpecimenSpec spec;
  spec.number = number;
  spec.name = name;
  spec.baseScenario = scenario;
  spec.overrides = std::move(overrides);
  return spec;
}

BatchOutcome runBatch(const std::vector<study::SpecimenSpec>& specimens,
                      const BatchSettings& settings, const study::RankGroup& ranks,
                      const std::string& label) {
  std::vector<const study::SpecimenSpec*> pending;
  for (const auto& s : specimens) {
    if (static_cast<int>(s.number % static_cast<std::size_t>(ranks.size())) != ranks.rank())
      continue;
    if (!batchSpecimenDone(study::specimenDir(settings.dir, s))) pending.push_back(&s);
  }
  study::SpecimenRunSettings run;
  run.executable = settings.executable;
  run.studyDir = settings.dir;
  run.jobs = ranks.jobs(settings.jobs);
  const std::string who = ranks.who();
  BatchOutcome outcome;
  if (!pending.empty()) {
    fmt::print("{}: {}{} specimens to run, {} at a time\n", label, who, pending.size(), run.jobs);
    std::fflush(stdout);
  }
  study::runSpecimens(
      pending, run,
      [&](study::SpecimenRunResult& r) {
        finishSpecimen(r, settings);
        ++outcome.ran;
        if (r.exitCode == 0) {
          fmt::print("{}: {}[{}/{}] {} done in {:.0f} s\n", label, who, outcome.ran, pending.size(),
                     r.spec->name, r.wall_seconds);
        } else {
          ++outcome.failed;
          fmt::print("{}: {}[{}/{}] {} FAILED (exit {}): {}; log {}/logs/{}.txt\n", label, who,
                     outcome.ran, pending.size(), r.spec->name, r.exitCode, r.message, settings.dir,
                     r.spec->name);
        }
        std::fflush(stdout);
      },
      &outcome.stopSignal);
  if (outcome.stopSignal == 0) ranks.barrier();
  return outcome;
}

}  // namespace hmadem::design
