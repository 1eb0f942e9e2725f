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
};

// Returns the exit code: 0 done, 1 the run went unstable (files written so far are kept).
// Throws InputError for bad input (exit code 2).
int runScenario(const RunOptions& options);

}  // namespace hmadem::protocol
