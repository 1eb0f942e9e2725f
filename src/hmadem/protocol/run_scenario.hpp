#pragma once
// `hmadem run`: reads a scenario, checks every key before any work, then runs its protocol and
// writes the output folder.

#include <string>
#include <vector>

namespace hmadem::protocol {

struct RunOptions {
  std::string scenarioFile;
  std::string outputDir;
  std::vector<std::string> overrides;  // --set section.key=value
  int threads = 0;                     // 0: OpenMP's default
  bool force = false;                  // replace an existing output folder
  bool strict = false;                 // exit 1 when the run gave any warning
};

// Returns the exit code: 0 done, 1 the run went unstable (files written so far are kept) or,
// with `strict`, gave a warning (quasi-static check failed, impossible density, ...).
// Throws InputError for bad input (exit code 2).
int runScenario(const RunOptions& options);

}  // namespace hmadem::protocol
