#pragma once
// A small compaction run through the library (protocol::runScenario) for the protocol tests:
// the scenario written to a scratch folder, run on one thread, its curve.csv and summary.json
// read back.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "hmadem/io/csv_reader.hpp"
#include "hmadem/protocol/run_scenario.hpp"

namespace hmadem::protocol::testing_support {

struct ProtocolRun {
  int code = -1;
  std::string dir;
  io::CsvTable curve;
  nlohmann::json summary;
};

inline ProtocolRun runSmall(const std::string& name, const std::string& scenario) {
  const auto root = std::filesystem::path(testing::TempDir()) / ("hmadem-protocol-" + name);
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  const std::string file = (root / "scenario.toml").string();
  std::ofstream(file) << scenario;
  ProtocolRun run;
  run.dir = (root / "out").string();
  RunOptions options;
  options.scenarioFile = file;
  options.outputDir = run.dir;
  options.threads = 1;
  run.code = runScenario(options);
  run.curve = io::CsvTable::read(run.dir + "/curve.csv");
  std::ifstream summary(run.dir + "/summary.json");
  run.summary = nlohmann::json::parse(summary);
  return run;
}

// 80 spheres of 7–9 mm, linear contacts, a short settle: the packing every protocol test starts
// from. `mold` is the [mold] table's body.
inline std::string smallPacking(const std::string& protocol, const std::string& mold) {
  return "[scenario]\nprotocol = \"" + protocol + "\"\nseed = 1\n[mold]\n" + mold +
         "\nheight_mm = 80.0\n"
         "[particles]\ncount = 80\ndiameter_min_mm = 7.0\ndiameter_max_mm = 9.0\n"
         "[contact]\nlaw = \"linear\"\nnormal_stiffness_N_per_m = 1.0e6\n"
         "[settle]\nmax_time_s = 0.3\nmin_time_s = 0.05\nkinetic_energy_ratio = 1e-3\n"
         "mass_scale = 25.0\n";
}

}  // namespace hmadem::protocol::testing_support
