#include "hmadem/study/specimen_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "hmadem/core/error.hpp"

extern char** environ;

namespace hmadem::study {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = 0;
  Clock::time_point start;
  SpecimenRunResult result;
};

// posix_spawn with the child's stdout and stderr into `logPath`.
pid_t spawn(const std::string& executable, const std::vector<std::string>& arguments,
            const std::string& logPath) {
  std::vector<std::string> argv{executable};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, logPath.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, STDIN_FILENO);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, executable.c_str(), &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

}  // namespace

std::string specimenDir(const std::string& studyDir, const SpecimenSpec& spec) {
  return (fs::path(studyDir) / "specimens" / spec.name).string();
}

std::string specimenTmpDir(const std::string& studyDir, const SpecimenSpec& spec) {
  return specimenDir(studyDir, spec) + ".tmp";
}

std::vector<std::string> runArguments(const SpecimenSpec& spec, const std::string& outputDir) {
  // One thread per specimen: a study is parallel over specimens, not inside one.
  std::vector<std::string> args{"run", spec.baseScenario, "-o", outputDir, "--threads",
                                "1",   "--force"};
  for (const auto& o : spec.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  return args;
}

std::vector<SpecimenRunResult> runSpecimens(const std::vector<const SpecimenSpec*>& specimens,
                                            const SpecimenRunSettings& settings,
                                            const std::function<void(SpecimenRunResult&)>& finish) {
  std::vector<SpecimenRunResult> done;
  std::vector<Child> running;
  std::size_t next = 0;
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, settings.jobs));
  while (next < specimens.size() || !running.empty()) {
    while (next < specimens.size() && running.size() < jobs) {
      const SpecimenSpec& spec = *specimens[next++];
      const std::string tmp = specimenTmpDir(settings.studyDir, spec);
      std::error_code ec;
      fs::remove_all(tmp, ec);  // a half-written run of an interrupted study starts over
      fs::remove_all(specimenDir(settings.studyDir, spec), ec);
      const std::string log =
          (fs::path(settings.studyDir) / "logs" / (spec.name + ".txt")).string();
      Child child;
      child.result.spec = &spec;
      child.start = Clock::now();
      child.pid = spawn(settings.executable, runArguments(spec, tmp), log);
      if (child.pid < 0) {
        child.result.exitCode = -1;
        child.result.message = "cannot start " + settings.executable;
        finish(child.result);
        done.push_back(child.result);
        continue;
      }
      running.push_back(child);
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      if (waitpid(it->pid, &status, WNOHANG) != it->pid) {
        ++it;
        continue;
      }
      SpecimenRunResult& r = it->result;
      r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      r.wall_seconds = std::chrono::duration<double>(Clock::now() - it->start).count();
      if (r.exitCode != 0) {
        r.message = r.exitCode == 2 ? "bad input (see the log)" : "the run failed (see the log)";
      }
      finish(r);
      done.push_back(r);
      it = running.erase(it);
      reaped = true;
    }
    if (!reaped && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return done;
}

}  // namespace hmadem::study
