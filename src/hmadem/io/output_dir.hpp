#pragma once
// The output folder of a run (DESIGN.md "Interfaces": curve.csv, summary.json, snapshots/,
// specimen.csv, log.txt). Nothing the user wrote is overwritten without --force.

#include <string>

namespace hmadem::io {

class OutputDir {
 public:
  // Creates `path` and `path`/snapshots. An existing folder that is not empty is refused with
  // an InputError (exit code 2) unless `force`; with `force` the files of an earlier run
  // (the contract files and snapshots/snapshot_*, specimen_*, walls_*, index.csv,
  // snapshots.pvd) are removed first so that no stale snapshot survives, and any other file
  // in the folder is left alone.
  static OutputDir create(const std::string& path, bool force);

  const std::string& path() const { return path_; }
  // `path`/`name`, e.g. file("curve.csv").
  std::string file(const std::string& name) const;
  // `path`/snapshots.
  std::string snapshots() const { return file("snapshots"); }

 private:
  explicit OutputDir(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

}  // namespace hmadem::io
