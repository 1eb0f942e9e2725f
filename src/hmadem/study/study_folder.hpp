#pragma once
// The output folder of a study (docs/formats/outputs.md): plan.toml and base.toml (copies of
// what it was started with), specimens/<row>-<replicate>/ (one run folder each, plus voids.json),
// logs/, study.csv and the correlation tables. Nothing the user wrote is overwritten silently: a
// folder that is not empty is refused unless `--resume` (and the plan and base scenario are
// byte for byte those stored) or `--force` (the study's own files are removed first).

#include <string>

#include "hmadem/io/folder_lock.hpp"

namespace hmadem::study {

struct StudyFolderOptions {
  bool resume = false;
  bool force = false;
};

// Creates or checks `dir` for a study of `planText` on `baseText` and locks it for the study
// (io::FolderLock: a second study on the same folder, --resume or --force, is refused while the
// first lives). Throws InputError.
io::FolderLock prepareStudyFolder(const std::string& dir, const std::string& planText,
                                  const std::string& baseText, const StudyFolderOptions& options);

// A specimen run is finished when its folder holds summary.json with status "done" and the
// study's voids.json; anything else (no folder, a half-written one) is run again.
bool specimenFinished(const std::string& specimenDir);

std::string readWholeFile(const std::string& path);

}  // namespace hmadem::study
