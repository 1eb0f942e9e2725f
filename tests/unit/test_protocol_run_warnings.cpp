// What a run says when something is wrong (issue 15): warnings go to log.txt and once per kind
// to the console, an impossible density (air voids below 0) is one, naming the key to change,
// --strict turns any warning into exit code 1, the plan and estimate are told up front, and
// N_ini > N_des names the pair.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/protocol/run_report.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/sgc_definition.hpp"

namespace hmadem::protocol {
namespace {

std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hmadem_run_warnings_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

io::CurveRow rowAt(double cycle, double airVoids_pct) {
  io::CurveRow row;
  row.cycle = cycle;
  row.air_voids_pct = airVoids_pct;
  row.gmm_pct = 100.0 - airVoids_pct;
  return row;
}

TEST(RunWarnings, ImpossibleDensityIsLoggedCountedAndNamesTheKey) {
  const std::string dir = freshDir("density");
  io::RunOutput output(dir, false, {});
  output.setDensityCheck(0.35, 0.19, "contact.burgers.E1_MPa");
  output.record(rowAt(0, 12.0));   // fine
  output.record(rowAt(1, -83.0));  // 183 % of G_mm: spheres fill 1.83/1.54 = 1.19 > 0.74
  output.record(rowAt(2, -90.0));
  const io::RunWarnings& w = output.warnings();
  EXPECT_EQ(w.count("impossible_density"), 2);
  ASSERT_EQ(w.kinds().size(), 1u);
  EXPECT_EQ(w.kinds()[0].key, "contact.burgers.E1_MPa");  // overlap: the contact law
  const std::string log = readText(dir + "/log.txt");
  EXPECT_EQ(occurrences(log, "impossible density"), 2u) << log;
  EXPECT_NE(log.find("183.00 % of G_mm"), std::string::npos) << log;
  EXPECT_NE(log.find("[change contact.burgers.E1_MPa]"), std::string::npos) << log;

  // Spheres filling less than a sphere packing can: the eq. 4-1 ratios do not fit → the cut-off.
  io::RunOutput misfit(freshDir("misfit"), false, {});
  misfit.setDensityCheck(2.1, 0.5, "contact.normal_stiffness_N_per_m");
  misfit.record(rowAt(0, -20.0));  // spheres fill 1.2 / 3.6 = 0.33
  ASSERT_EQ(misfit.warnings().kinds().size(), 1u);
  EXPECT_EQ(misfit.warnings().kinds()[0].key, "mix.cutoff_mm");
}

// With the mastic's pore pressure, air voids a little below 0 are its own compression (0.05
// points at K = 2 GPa), not an impossible density; below the allowance they still are.
TEST(RunWarnings, TheMasticsCompressionIsNoImpossibleDensity) {
  io::RunOutput output(freshDir("allowance"), false, {});
  output.setDensityCheck(0.35, 0.19, "contact.burgers.E1_MPa", 0.05);
  output.record(rowAt(0, -0.003));
  output.record(rowAt(1, -0.05));
  EXPECT_EQ(output.warnings().count("impossible_density"), 0);
  output.record(rowAt(2, -0.06));
  EXPECT_EQ(output.warnings().count("impossible_density"), 1);
}

TEST(RunWarnings, StrictExitsOneAndSummaryCountsThem) {
  RunOptions options;
  options.strict = true;
  const std::string dir = freshDir("strict");
  io::RunOutput output(dir, false, {});
  nlohmann::json summary = {{"status", "done"}};
  EXPECT_EQ(finishRun(output, summary, options, 0), 0);  // no warning: 0 even when strict
  output.warn("quasi_static", "sgc.target_inertial_number", "gyration 3 left ...");
  output.warn("quasi_static", "sgc.target_inertial_number", "gyration 4 left ...");
  nlohmann::json again = {{"status", "done"}};
  EXPECT_EQ(finishRun(output, again, options, 0), 1);
  const nlohmann::json written = nlohmann::json::parse(readText(dir + "/summary.json"));
  EXPECT_EQ(written["warnings"]["count"], 2);
  EXPECT_EQ(written["warnings"]["kinds"][0]["key"], "sgc.target_inertial_number");
  options.strict = false;
  EXPECT_EQ(finishRun(output, again, options, 0), 0);
  EXPECT_EQ(finishRun(output, again, options, 1), 1);  // an unstable run stays 1
  const std::string log = readText(dir + "/log.txt");
  EXPECT_NE(log.find("warnings: 2 warnings: quasi_static x2 (change sgc.target_inertial_number)"),
            std::string::npos)
      << log;
}

TEST(RunEstimate, PlanAndEstimateText) {
  io::RunPlan plan;
  plan.particles = 900;
  plan.stages = {{"settle", 30000, true, "settle.max_time_s 1 s / dt 3.3e-05 s"},
                 {"sgc", 150000, false, ""}};
  EXPECT_EQ(io::describePlan(plan),
            "plan: 900 particles; settle at most 3e+04 steps (settle.max_time_s 1 s / dt 3.3e-05 "
            "s); sgc 1.5e+05 steps");
  // 3000 steps/s: settle at most 10 s, sgc 50 s, 60 s in all.
  EXPECT_EQ(io::describeEstimate(plan, 3000.0, 2.04, "settle"),
            "estimate: 3e+03 steps/s measured over the first 2.0 s of settle: settle at most "
            "0:10, sgc 0:50; 1:00 in all at this rate or less (measured while the particles "
            "fall: the rest runs slower; the compaction is estimated again once measured)");
  io::RunPlan compaction;
  compaction.stages = {{"sgc", 150000, false, ""}};
  EXPECT_EQ(io::describeEstimate(compaction, 3000.0, 2.04, "gyrate"),
            "estimate: 3e+03 steps/s measured over the first 2.0 s of gyrate: sgc 0:50; 0:50 in "
            "all at this rate");
  // 10,000 of the 180,000 steps done in 20 s at 500 steps/s: 20 s + 170,000 / 500 = 360 s.
  EXPECT_DOUBLE_EQ(io::projectedTotal_s(plan, 10000, 500.0, 20.0), 360.0);
  EXPECT_DOUBLE_EQ(io::projectedTotal_s(plan, 200000, 500.0, 20.0), 20.0);  // stages ended early
  EXPECT_EQ(io::describeRevision(500.0, 360.0, 20.0, 60.0),
            "estimate revised: 500 steps/s now: 6:00 in all (5:40 left), not 1:00 as estimated");
  EXPECT_EQ(io::clockTime(3723.0), "1:02:03");
  EXPECT_EQ(threadCount(1), "1 thread");
  EXPECT_EQ(threadCount(2), "2 threads");
}

TEST(SgcDefinition, GyrationOrderNamesThePairAndTheKeyGivenWithSet) {
  specimen::SceneDefinition scene;
  scene.mold.diameter_mm = 100.0;
  scene.particles.diameterMax_mm = 10.0;
  const char* file = "[sgc]\nn_des = 2\nn_max = 5\n";
  io::ScenarioReader reader = io::ScenarioReader::fromString(file, "s.toml", {"sgc.n_ini=30"});
  try {
    readSgc(reader, scene);
    ADD_FAILURE() << "n_ini 30 > n_des 2 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().key, "sgc.n_ini") << e.what();
    EXPECT_EQ(e.context().file, "--set");
    EXPECT_NE(std::string(e.what()).find("n_ini 30 must not exceed n_des 2"), std::string::npos)
        << e.what();
  }
  // Lowering n_des with --set below the file's n_ini blames n_des, the key given.
  io::ScenarioReader other =
      io::ScenarioReader::fromString("[sgc]\nn_ini = 8\n", "s.toml", {"sgc.n_des=4"});
  try {
    readSgc(other, scene);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().key, "sgc.n_des") << e.what();
    EXPECT_NE(std::string(e.what()).find("n_ini 8 must not exceed n_des 4"), std::string::npos);
  }
}

TEST(SgcDefinition, OtherPairsNameBothKeysToo) {
  // --set settle.max_time_s=0.05 below the file's min_time_s: the key given is blamed.
  io::ScenarioReader reader = io::ScenarioReader::fromString("[settle]\nmin_time_s = 0.1\n",
                                                             "s.toml", {"settle.max_time_s=0.05"});
  try {
    readSettle(reader);
    ADD_FAILURE() << "min_time_s 0.1 > max_time_s 0.05 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().key, "settle.max_time_s") << e.what();
    EXPECT_NE(std::string(e.what()).find("min_time_s 0.1 must not exceed max_time_s 0.05"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hmadem::protocol
