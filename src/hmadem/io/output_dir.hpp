#pragma once
// The output folder of a run (DESIGN.md "Interfaces": curve.csv, summary.json, snapshots/,
// specimen.csv, log.txt). Nothing the user wrote is overwritten without --force.

#include <memory>
#include <string>

#include "hmadem/core/output_error.hpp"
#include "hmadem/io/folder_lock.hpp"

namespace hmadem::io {

class OutputDir {
 public:
  // Creates `path` and `path`/snapshots. An existing folder that is not empty is refused with
  // an InputError (exit code 2) unless `force`; with `force` the files of an earlier run
  // (the contract files and snapshots/snapshot_*, specimen_*, walls_*, index.csv,
  // snapshots.pvd) are removed first so that no stale snapshot survives, and any other file
  // in the folder is left alone. The folder is locked (FolderLock, DIR/.hmadem.lock) for as long
  // as this OutputDir or a copy of it lives: a folder another process writes is refused
  // (InputError), with or without `force`.
  static OutputDir create(const std::string& path, bool force);
  // The folder of a run to resume (`hmadem run --resume`): it must exist; it is locked as by
  // create and nothing in it is removed.
  static OutputDir reopen(const std::string& path);

  const std::string& path() const { return path_; }
  // `path`/`name`, e.g. file("curve.csv").
  std::string file(const std::string& name) const;
  // Whether the folder is still at `path` (FolderLock::inPlace): false once it was deleted or
  // moved away while the run writes it.
  bool inPlace() const { return lock_ && lock_->inPlace(); }
  // The error of a folder no longer in place, found `when` ("at t = …", or the write that failed).
  OutputError lostError(const std::string& when) const;
  // `path`/snapshots.
  std::string snapshots() const { return file("snapshots"); }  // kSnapshotsDir

 private:
  OutputDir(std::string path, std::shared_ptr<FolderLock> lock)
      : path_(std::move(path)), lock_(std::move(lock)) {}
  std::string path_;
  std::shared_ptr<FolderLock> lock_;
};

}  // namespace hmadem::io
