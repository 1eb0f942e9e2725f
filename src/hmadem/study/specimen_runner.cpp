#include "hmadem/study/specimen_runner.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "hmadem/core/error.hpp"
#include "hmadem/io/checkpoint.hpp"
#include "hmadem/io/folder_lock.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/study/child_process.hpp"

namespace hmadem::study {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = 0;
  Clock::time_point start;
  SpecimenRunResult result;
};

}  // namespace

std::string specimenDir(const std::string& studyDir, const SpecimenSpec& spec) {
  return (fs::path(studyDir) / "specimens" / spec.name).string();
}

std::string specimenTmpDir(const std::string& studyDir, const SpecimenSpec& spec) {
  return specimenDir(studyDir, spec) + ".tmp";
}

std::vector<std::string> runArguments(const SpecimenSpec& spec, const std::string& outputDir,
                                      bool resume) {
  // One thread per specimen: a study is parallel over specimens, not inside one.
  std::vector<std::string> args{
      "run", spec.baseScenario, "-o", outputDir, "--threads", "1", resume ? "--resume" : "--force"};
  for (const auto& o : spec.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  return args;
}

std::optional<nlohmann::json> finishedSummary(SpecimenRunResult& r, const std::string& runDir) {
  nlohmann::json summary = io::readJsonFile(io::runFile(runDir, io::kSummaryJson));
  if (summary.value("status", "") == "done") return summary;
  r.exitCode = 1;
  r.message = "summary.json status is " + summary.value("status", std::string("missing"));
  return std::nullopt;
}

bool canResume(const std::string& runDir) {
  try {
    io::readCheckpoint(io::runFile(runDir, io::kCheckpointFile));
    return true;
  } catch (const InputError&) {
    return false;
  }
}

std::vector<SpecimenRunResult> runSpecimens(const std::vector<const SpecimenSpec*>& specimens,
                                            const SpecimenRunSettings& settings,
                                            const std::function<void(SpecimenRunResult&)>& finish,
                                            int* stopSignal) {
  const StopSignals signals;
  std::vector<SpecimenRunResult> done;
  std::vector<Child> running;
  std::size_t next = 0;
  int forwarded = 0;
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, settings.jobs));
  const auto end = [&](SpecimenRunResult& r) {
    finish(r);
    done.push_back(r);
  };
  while ((next < specimens.size() && forwarded == 0) || !running.empty()) {
    // Asked to stop: no new specimen, the signal passed on to the running ones, which are then
    // waited for, so that none outlives the study.
    if (signals.received() != 0 && forwarded == 0) {
      forwarded = signals.received();
      for (const Child& c : running) ::kill(c.pid, forwarded);
    }
    while (forwarded == 0 && next < specimens.size() && running.size() < jobs) {
      const SpecimenSpec& spec = *specimens[next++];
      const std::string tmp = specimenTmpDir(settings.studyDir, spec);
      Child child;
      child.result.spec = &spec;
      if (io::FolderLock::isHeld(tmp)) {  // never a second writer beside a live one
        child.result.exitCode = -1;
        child.result.message = tmp + " is being written by another process (pid " +
                               std::to_string(io::FolderLock::holder(tmp)) + ")";
        end(child.result);
        continue;
      }
      // A run of an interrupted study goes on from its checkpoint; one without starts over.
      const bool resume = settings.resume && canResume(tmp);
      std::error_code ec;
      if (!resume) fs::remove_all(tmp, ec);
      fs::remove_all(specimenDir(settings.studyDir, spec), ec);
      const std::string log =
          (fs::path(settings.studyDir) / "logs" / (spec.name + ".txt")).string();
      if (resume) {
        fmt::print("study: specimen {} resumes from its checkpoint\n", spec.name);
        std::fflush(stdout);
      }
      child.start = Clock::now();
      child.pid = startChild(settings.executable, runArguments(spec, tmp, resume), log, resume);
      if (child.pid < 0) {
        child.result.exitCode = -1;
        child.result.message = "cannot start " + settings.executable;
        end(child.result);
        continue;
      }
      running.push_back(child);
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      if (::waitpid(it->pid, &status, WNOHANG) != it->pid) {
        ++it;
        continue;
      }
      SpecimenRunResult& r = it->result;
      r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      r.wall_seconds = std::chrono::duration<double>(Clock::now() - it->start).count();
      if (forwarded != 0 && r.exitCode != 0) {
        r.exitCode = -1;
        r.message = "stopped by " + signalName(forwarded) + " (the study was asked to stop)";
      } else if (r.exitCode == kCannotExec) {
        r.message = "cannot start " + settings.executable;
      } else if (r.exitCode != 0) {
        r.message = r.exitCode == 2 ? "bad input (see the log)" : "the run failed (see the log)";
      }
      end(r);
      it = running.erase(it);
      reaped = true;
    }
    if (!reaped && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (stopSignal) *stopSignal = forwarded != 0 ? forwarded : signals.received();
  return done;
}

}  // namespace hmadem::study
