#include "hmadem/study/study_folder.hpp"

#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "hmadem/core/error.hpp"
#include "hmadem/io/run_folder.hpp"

namespace hmadem::study {
namespace {

namespace fs = std::filesystem;

// What a study writes at the top of its folder.
constexpr std::array kStudyFiles = {"plan.toml",        "base.toml",         "study.csv",
                                    "correlations.csv", "correlations.json", "correlations.md"};

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out)
    throw InputError({path.string(), "-o", std::nullopt, "a writable folder"}, "cannot write");
}

// Empty, or holding nothing but the lock file.
bool holdsNothing(const fs::path& root) {
  if (!fs::exists(root)) return true;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (entry.path().filename() != io::FolderLock::fileName()) return false;
  }
  return true;
}

InputError studyRunning(const std::string& dir) {
  const pid_t pid = io::FolderLock::holder(dir);
  return InputError({dir, "-o", std::nullopt, "a study folder no other hmadem study is running"},
                    "the study in this folder is still running" +
                        (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                        "; wait for it to end or stop it (kill -TERM) before --resume or --force");
}

io::FolderLock lockStudy(const std::string& dir) {
  fs::create_directories(dir);
  std::optional<io::FolderLock> lock = io::FolderLock::tryAcquire(dir);
  if (!lock) throw studyRunning(dir);
  return std::move(*lock);
}

}  // namespace

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, "", std::nullopt, "a readable file"}, "cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

io::FolderLock prepareStudyFolder(const std::string& dir, const std::string& planText,
                                  const std::string& baseText, const StudyFolderOptions& options) {
  const fs::path root(dir);
  if (fs::exists(root) && !fs::is_directory(root)) {
    throw InputError({dir, "-o", std::nullopt, "a folder for the study"},
                     "exists and is not a folder");
  }
  if (fs::exists(root) && io::FolderLock::isHeld(dir)) throw studyRunning(dir);
  const bool empty = holdsNothing(root);
  if (!empty && options.resume && !options.force) {
    if (!fs::exists(root / "plan.toml")) {
      throw InputError({dir, "--resume", std::nullopt, "a study folder (with plan.toml)"},
                       "not a study folder");
    }
    if (readWholeFile((root / "plan.toml").string()) != planText) {
      throw InputError({(root / "plan.toml").string(), "--resume", std::nullopt,
                        "the plan this study was started with"},
                       "the plan differs; run it into a new folder, or --force to start over");
    }
    if (!fs::exists(root / "base.toml") ||
        readWholeFile((root / "base.toml").string()) != baseText) {
      throw InputError({(root / "base.toml").string(), "--resume", std::nullopt,
                        "the base scenario this study was started with"},
                       "the base scenario differs; --force to start over");
    }
    io::FolderLock lock = lockStudy(dir);
    fs::create_directories(root / "specimens");
    fs::create_directories(root / "logs");
    return lock;
  }
  if (!empty && !options.force) {
    throw InputError(
        {dir, "-o", std::nullopt, "--resume to continue the study, --force to start over"},
        "output folder exists and is not empty");
  }
  io::FolderLock lock = lockStudy(dir);  // before anything is removed
  if (!empty) {
    for (const char* name : kStudyFiles) fs::remove(root / name);
    fs::remove_all(root / "specimens");
    fs::remove_all(root / "logs");
  }
  fs::create_directories(root / "specimens");
  fs::create_directories(root / "logs");
  writeText(root / "plan.toml", planText);
  writeText(root / "base.toml", baseText);
  return lock;
}

bool specimenFinished(const std::string& specimenDir) {
  const fs::path dir(specimenDir);
  if (!fs::is_regular_file(dir / io::kSummaryJson) || !fs::is_regular_file(dir / io::kVoidsJson)) {
    return false;
  }
  try {
    const auto summary = nlohmann::json::parse(readWholeFile((dir / io::kSummaryJson).string()));
    const auto voids = nlohmann::json::parse(readWholeFile((dir / io::kVoidsJson).string()));
    return summary.value("status", "") == "done" && voids.is_object();
  } catch (const std::exception&) {
    return false;  // half-written JSON
  }
}

}  // namespace hmadem::study
