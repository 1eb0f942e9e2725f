#pragma once
// `hmadem study PLAN.toml -o DIR`: checks the plan, prepares the study folder, runs the
// specimens this rank owns as independent `hmadem run` processes, takes each at the target air
// voids and analyses it, then (rank 0) writes study.csv and the correlation tables.

#include <string>

namespace hmadem::study {

struct StudyOptions {
  std::string planFile;
  std::string outputDir;
  std::string executable;  // this program, to run the specimens
  int jobs = 0;            // 0: the core count (one rank), 1 per rank under mpirun
  bool resume = false;
  bool force = false;
};

// Exit code: 0 every specimen done, 1 some failed (the tables hold the others). Throws
// InputError (exit 2) for a bad plan or folder before any specimen runs.
int runStudy(const StudyOptions& options);

}  // namespace hmadem::study
