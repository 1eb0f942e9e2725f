// summary.json helpers: the file is complete or absent (no temporary left behind), reads back
// equal, and NaN (no JSON equivalent) becomes null instead of a broken file.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "hmadem/core/error.hpp"
#include "hmadem/io/summary_json.hpp"

namespace hmadem::io {
namespace {

namespace fs = std::filesystem;

TEST(SummaryJson, WritesAtomicallyAndReadsBack) {
  const fs::path dir =
      fs::temp_directory_path() / ("hmadem_test_io_json_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "summary.json").string();
  nlohmann::json summary = {{"protocol", "settle"},
                            {"particles", 2000},
                            {"wall_seconds", 12.5},
                            {"final", {{"height_mm", 112.3}, {"air_voids_pct", 0.1 + 0.2}}}};
  writeJsonFile(path, summary);
  writeJsonFile(path, summary);  // replacing an existing file works too
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const nlohmann::json back = readJsonFile(path);
  EXPECT_EQ(back, summary);  // doubles round-trip exactly through nlohmann's dump
  summary["final"]["gmm_pct"] = std::numeric_limits<double>::quiet_NaN();
  writeJsonFile(path, summary);
  EXPECT_TRUE(readJsonFile(path)["final"]["gmm_pct"].is_null());
  std::ofstream(dir / "broken.json") << "{\"a\": ";
  EXPECT_THROW(readJsonFile((dir / "broken.json").string()), InputError);
  EXPECT_THROW(readJsonFile((dir / "absent.json").string()), InputError);
  fs::remove_all(dir);
}

TEST(SummaryJson, RunSummaryHasTheContractKeys) {
  RunSummary run{"settle", 2000, 150000, 40.0, {112.3, 31.2, 68.8, 0.0}};
  const nlohmann::json j = toJson(run);
  for (const char* key :
       {"protocol", "particles", "steps", "wall_seconds", "particle_steps_per_second", "final"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"height_mm", "air_voids_pct", "gmm_pct", "cycle"}) {
    EXPECT_TRUE(j["final"].contains(key)) << key;
  }
  // 2000 particles x 150000 steps / 40 s = 7.5e6, exact in doubles.
  EXPECT_EQ(j["particle_steps_per_second"].get<double>(), 7.5e6);
  run.wall_seconds = 0.0;
  EXPECT_TRUE(toJson(run)["particle_steps_per_second"].is_null());
}

TEST(SummaryJson, WholeCycleIsAnInteger) {
  // "cycle": 20, not 20.0 (issue 15); a run stopped between gyrations keeps its fraction.
  RunSummary run{"sgc", 10, 100, 1.0, {100.0, 4.0, 96.0, 20.0}};
  const std::string text = toJson(run).dump();
  EXPECT_NE(text.find("\"cycle\":20,"), std::string::npos) << text;
  EXPECT_TRUE(toJson(run)["final"]["cycle"].is_number_integer());
  run.final.cycle = 20.5;
  EXPECT_TRUE(toJson(run)["final"]["cycle"].is_number_float());
  EXPECT_DOUBLE_EQ(toJson(run)["final"]["cycle"].get<double>(), 20.5);
}

}  // namespace
}  // namespace hmadem::io
