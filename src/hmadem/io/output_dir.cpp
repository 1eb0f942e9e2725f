#include "hmadem/io/output_dir.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <system_error>

#include "hmadem/core/error.hpp"
#include "hmadem/io/folder_lock.hpp"
#include "hmadem/io/run_folder.hpp"

namespace hmadem::io {
namespace {

namespace fs = std::filesystem;

// Files a run writes at the top of its folder (docs/formats/outputs.md).
constexpr std::array kRunFiles = {kCurveCsv, kSummaryJson, kSpecimenCsv, kLogTxt};

bool isSnapshotFile(const std::string& name) {
  const auto startsWith = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  return startsWith("snapshot_") || startsWith("specimen_") || startsWith("walls_") ||
         name == kSnapshotIndexCsv || name == "snapshots.pvd";
}

void removeEarlierRun(const fs::path& dir) {
  for (const char* name : kRunFiles) fs::remove(dir / name);
  const fs::path snapshots = dir / kSnapshotsDir;
  if (!fs::is_directory(snapshots)) return;
  for (const auto& entry : fs::directory_iterator(snapshots)) {
    if (entry.is_regular_file() && isSnapshotFile(entry.path().filename().string())) {
      fs::remove(entry.path());
    }
  }
}

// Empty, or holding nothing but an empty snapshots/ (a run that stopped before writing) and the
// lock file.
bool holdsNothing(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename() == FolderLock::fileName()) continue;
    const bool emptySnapshots = entry.path().filename() == kSnapshotsDir && entry.is_directory() &&
                                fs::is_empty(entry.path());
    if (!emptySnapshots) return false;
  }
  return true;
}

InputError lockedBy(const std::string& path) {
  const pid_t pid = FolderLock::holder(path);
  return InputError({path, "-o", std::nullopt, "a folder no other run is writing"},
                    "output folder is being written by another hmadem process" +
                        (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                        "; wait for it to end or stop it");
}

}  // namespace

OutputDir OutputDir::create(const std::string& path, bool force) {
  const fs::path dir(path);
  std::error_code ec;
  const bool existed = fs::exists(dir, ec);
  if (existed) {
    if (!fs::is_directory(dir)) {
      throw InputError({path, "", std::nullopt, "a folder for the results"},
                       "exists and is not a folder");
    }
    if (FolderLock::isHeld(path)) throw lockedBy(path);
    if (!holdsNothing(dir) && !force) {
      throw InputError({path, "", std::nullopt, ""},
                       "output folder exists and is not empty; use --force to overwrite the "
                       "results of an earlier run");
    }
  }
  fs::create_directories(dir, ec);
  if (ec) {
    throw InputError({path, "", std::nullopt, "a folder that can be created"},
                     "cannot create output folder: " + ec.message());
  }
  // Locked before anything is removed, so that two runs never write the same folder.
  std::optional<FolderLock> lock = FolderLock::tryAcquire(path);
  if (!lock) throw lockedBy(path);
  if (existed && !holdsNothing(dir)) removeEarlierRun(dir);
  fs::create_directories(dir / kSnapshotsDir, ec);
  if (ec) {
    throw InputError({path, "", std::nullopt, "a folder that can be created"},
                     "cannot create output folder: " + ec.message());
  }
  return OutputDir(path, std::make_shared<FolderLock>(std::move(*lock)));
}

OutputDir OutputDir::reopen(const std::string& path) {
  if (!fs::is_directory(path)) {
    throw InputError({path, "--resume", std::nullopt, "the folder of a run that was stopped"},
                     "no such folder: there is no run to resume here");
  }
  std::optional<FolderLock> lock = FolderLock::tryAcquire(path);
  if (!lock) throw lockedBy(path);
  return OutputDir(path, std::make_shared<FolderLock>(std::move(*lock)));
}

OutputError OutputDir::lostError(const std::string& when) const {
  return OutputError("the output folder " + path_ +
                         " was deleted or moved while the run wrote it (" + when +
                         "); nothing more can be written there: what was written went with "
                         "the folder (if it was moved, --resume -o with its new place goes on "
                         "from its last checkpoint)",
                     false);
}

std::string OutputDir::file(const std::string& name) const {
  return (fs::path(path_) / name).string();
}

}  // namespace hmadem::io
