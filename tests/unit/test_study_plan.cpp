// Study plans (study/study_plan.hpp): [grid] and [[run]] expansion, replicates with distinct
// seeds, factor levels to scenario overrides and correlation codes, plan errors; the correlation
// tables of a study against a hand-computed data set; the study folder's resume rules.

#include <gtest/gtest.h>

#include <fmt/core.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "hmadem/core/error.hpp"
#include "hmadem/core/types.hpp"
#include "hmadem/study/correlation_report.hpp"
#include "hmadem/study/study_folder.hpp"
#include "hmadem/study/study_plan.hpp"

namespace hmadem::study {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path =
        fs::temp_directory_path() /
        ("hmadem_study_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
    std::ofstream(path / "base.toml") << "[scenario]\nprotocol = \"sgc\"\n";
  }
  ~TempDir() { fs::remove_all(path); }
};

StudyPlan parse(const TempDir& dir, const std::string& text) {
  return parseStudyPlan(text, "plan.toml", dir.path.string());
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(StudyPlan, GridIsFullFactorialWithDistinctSeeds) {
  TempDir dir;
  const StudyPlan plan = parse(dir, R"(
[study]
base = "base.toml"
replicates = 3
seed = 10
set = ["sgc.gyrations=5"]
[factors.height_mm]
key = "mix.specimen_height_mm"
[factors.diameter_mm]
key = "mold.diameter_mm"
[grid]
height_mm = [100, 120]
diameter_mm = [100, 150, 175]
)");
  ASSERT_EQ(plan.rows.size(), 6u);  // 2 × 3
  const auto specimens = expandSpecimens(plan);
  ASSERT_EQ(specimens.size(), 18u);  // × 3 replicates
  std::set<std::int64_t> seeds;
  std::set<std::pair<double, double>> cells;
  for (const auto& s : specimens) {
    seeds.insert(s.seed);
    cells.insert({s.codes.at("height_mm"), s.codes.at("diameter_mm")});
    EXPECT_EQ(s.overrides.front(), "sgc.gyrations=5");  // the plan's set comes first
    EXPECT_EQ(s.overrides.back(), "scenario.seed=" + std::to_string(s.seed));
    EXPECT_TRUE(
        contains(s.overrides, fmt::format("mix.specimen_height_mm={}", s.codes.at("height_mm"))));
  }
  EXPECT_EQ(seeds.size(), 18u);
  EXPECT_EQ(*seeds.begin(), 10);
  EXPECT_EQ(*seeds.rbegin(), 27);
  EXPECT_EQ(cells.size(), 6u);  // every combination once
  EXPECT_EQ(specimens[0].name, "1-1");
  EXPECT_EQ(specimens[2].name, "1-3");
  EXPECT_EQ(specimens[3].name, "2-1");
}

// seeds = "replicate": replicate r of every row gets seed + r - 1 (the rows share their packings);
// a factor keyed scenario.seed sets the first seed of its rows instead, and only the study's own
// scenario.seed override is written (last, so that it is the one a run reads).
TEST(StudyPlan, CommonSeedsPerReplicateAndAPackingFactor) {
  TempDir dir;
  const std::string factors = R"(
[factors.angle]
key = "sgc.angle_deg"
[factors.packing]
key = "scenario.seed"
[[run]]
angle = 1.25
packing = 1
[[run]]
angle = 2.0
packing = 1
[[run]]
angle = 1.25
packing = 5
)";
  const std::vector<std::int64_t> common = {7, 8, 7, 8, 7, 8};
  const auto plain = expandSpecimens(parse(dir, R"(
[study]
base = "base.toml"
replicates = 2
seed = 7
seeds = "replicate"
[factors.angle]
key = "sgc.angle_deg"
[grid]
angle = [1.0, 1.25, 2.0]
)"));
  ASSERT_EQ(plain.size(), common.size());
  for (std::size_t k = 0; k < plain.size(); ++k) {
    EXPECT_EQ(plain[k].seed, common[k]) << plain[k].name;
    EXPECT_EQ(plain[k].overrides.back(), "scenario.seed=" + std::to_string(common[k]));
  }
  // A one-factor sweep's control: a level that sets nothing, beside one that does.
  const auto sweep = expandSpecimens(parse(dir, R"(
[study]
base = "base.toml"
replicates = 1
seeds = "replicate"
[factors.case]
levels.base = { code = 0 }
levels.static = { code = 1, set = ["sgc.angle_deg=0"] }
[grid]
case = ["base", "static"]
)"));
  ASSERT_EQ(sweep.size(), 2u);
  EXPECT_EQ(sweep[0].overrides, (std::vector<std::string>{"scenario.seed=1"}));
  EXPECT_EQ(sweep[1].overrides, (std::vector<std::string>{"sgc.angle_deg=0", "scenario.seed=1"}));
  for (const std::string rule : {"specimen", "replicate"}) {
    const auto specimens =
        expandSpecimens(parse(dir, "[study]\nbase = \"base.toml\"\nreplicates = 2\nseeds = \"" +
                                       rule + "\"\n" + factors));
    const std::vector<std::int64_t> expected = {1, 2, 1, 2, 5, 6};
    ASSERT_EQ(specimens.size(), expected.size());
    for (std::size_t k = 0; k < specimens.size(); ++k) {
      EXPECT_EQ(specimens[k].seed, expected[k]) << rule << " " << specimens[k].name;
      const auto& o = specimens[k].overrides;
      EXPECT_EQ(
          std::count_if(o.begin(), o.end(),
                        [](const std::string& x) { return x.rfind("scenario.seed=", 0) == 0; }),
          1);
      EXPECT_EQ(o.back(), "scenario.seed=" + std::to_string(expected[k]));
      EXPECT_EQ(specimens[k].codes.at("packing"), k < 4 ? 1.0 : 5.0);
    }
  }
}

TEST(StudyPlan, RowsWithLabelledLevels) {
  TempDir dir;
  std::ofstream(dir.path / "vib.toml") << "[scenario]\nprotocol = \"vibratory\"\n";
  const StudyPlan plan = parse(dir, R"(
[study]
base = "base.toml"
replicates = 2
[factors.method]
key = "scenario.protocol"
levels.sgc = { code = 1 }
levels.vibratory = { code = 2, set = ["vibratory.speed_vpm=3600"], base = "vib.toml" }
[factors.ca_ratio]
key = "mix.file"
levels."0.4" = { value = "../mixes/ca-0.4.toml" }
levels."0.7" = { value = "../mixes/ca-0.7.toml" }
[factors.shape]
levels.cylinder = { code = 0, set = ["mold.shape=cylinder"] }
levels.rectangular = { code = 1, set = ["mold.shape=box", "mold.length_mm=132.9"] }
[[run]]
id = 3
method = "sgc"
ca_ratio = 0.7
shape = "cylinder"
[[run]]
id = 12
method = "vibratory"
ca_ratio = 0.4
shape = "rectangular"
[[correlation]]
name = "mold shape"
factor = "shape"
rows = [3, 12]
)");
  const auto specimens = expandSpecimens(plan);
  ASSERT_EQ(specimens.size(), 4u);
  EXPECT_EQ(specimens[0].name, "3-1");
  EXPECT_EQ(specimens[3].name, "12-2");
  EXPECT_EQ(specimens[0].codes.at("method"), 1.0);
  EXPECT_EQ(specimens[2].codes.at("method"), 2.0);
  EXPECT_EQ(specimens[0].codes.at("ca_ratio"), 0.7);  // a numeric level is its own code
  EXPECT_EQ(specimens[2].codes.at("shape"), 1.0);
  const auto& o = specimens[2].overrides;
  EXPECT_TRUE(contains(o, "scenario.protocol=\"vibratory\""));
  EXPECT_TRUE(contains(o, "vibratory.speed_vpm=3600"));
  EXPECT_EQ(fs::path(specimens[2].baseScenario).filename(), "vib.toml");  // the level's base
  EXPECT_EQ(fs::path(specimens[0].baseScenario).filename(), "base.toml");
  EXPECT_EQ(baseScenarios(plan).size(), 2u);
  EXPECT_TRUE(contains(o, "mix.file=\"../mixes/ca-0.4.toml\""));  // quoted: starts with '.'
  EXPECT_TRUE(contains(o, "mold.shape=box"));
  ASSERT_EQ(plan.correlations.size(), 1u);
  EXPECT_EQ(plan.correlations[0].rows, (std::vector<std::string>{"3", "12"}));
}

TEST(StudyPlan, BadPlansNameTheKey) {
  TempDir dir;
  const std::string head = "[study]\nbase = \"base.toml\"\n[factors.h]\nkey = \"mold.height_mm\"\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "[grid]\nh = [1]\n[[run]]\nh = 1\n", "either [[run]] rows or a [grid]"},
      {head + "[[run]]\nh = 1\nwidth = 2\n", "run[1].width"},
      {head + "[[run]]\nh = \"tall\"\n", "has no number"},
      {head + "[[run]]\nid = 1\n", "missing level"},
      {head + "[[run]]\nh = 1\n[[run]]\nh = 2\nid = 1\n", "duplicate row id"},
      {"[study]\nbase = \"base.toml\"\nreplicate = 3\n[grid]\n", "study.replicate"},
      {"[study]\nbase = \"nothere.toml\"\n", "study.base"},
      {head + "[grid]\nh = [1, 2]\n[[correlation]]\nfactor = \"h\"\nrows = [1, 9]\n", "no row 9"},
      {head + "[grid]\nh = [1, 2]\n[[correlation]]\nfactor = \"g\"\n", "correlation[1].factor"},
      {"[study]\nbase = \"base.toml\"\nset = [\"mold.height_mm\"]\n[grid]\n", "study.set"},
      {"[study]\nbase = \"base.toml\"\ntake = \"middle\"\n", "study.take"},
      {head + "[grid]\nh = [1, 2\n", "plan.toml"},
      {"[study]\nbase = \"base.toml\"\nseeds = \"row\"\n[grid]\n", "study.seeds"},
      {"[study]\nbase = \"base.toml\"\n[factors.g]\nlevels.a = { code = 1 }\n[grid]\ng = [\"a\"]\n",
       "changes nothing"},
      // The seed is the study's: a set that names it would be overwritten without a word.
      {"[study]\nbase = \"base.toml\"\nset = [\"scenario.seed=3\"]\n[grid]\n", "study.set[0]"},
      {head + "levels.1 = { set = [\"scenario.seed=4\"] }\n[grid]\nh = [1]\n", "seed"},
      {"[study]\nbase = \"base.toml\"\n[factors.packing]\nkey = \"scenario.seed\"\n[grid]\n"
       "packing = [1.5]\n",
       "is not a seed"},
  };
  for (const auto& [text, word] : cases) {
    try {
      parse(dir, text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos)
          << e.what() << " lacks " << word;
      EXPECT_NE(std::string(e.what()).find("plan.toml"), std::string::npos) << e.what();
    }
  }
}

TEST(StudyCorrelations, HandComputedGroupOfRows) {
  // Factor codes 1..5 (one specimen per row), vertical HI 2, 4, 5, 4, 5: x̄ = 3, ȳ = 4, Sxx = 10,
  // Syy = 6, Sxy = 6, r = sqrt(0.6) = 0.774597, covariance 1.5, N = 5, and with three degrees of
  // freedom p = 1 − 2(θ + sinθ cosθ)/π, θ = atan(t/√3), t = r sqrt(3/(1 − r²)) (A&S 26.7.3):
  // 0.124027. A sixth row outside the group must not count.
  TempDir dir;
  const StudyPlan plan = parse(dir, R"(
[study]
base = "base.toml"
replicates = 1
[factors.f]
key = "mold.height_mm"
[grid]
f = [1, 2, 3, 4, 5, 6]
[[correlation]]
name = "first five"
factor = "f"
rows = [1, 2, 3, 4, 5]
)");
  std::vector<SpecimenOutcome> outcomes;
  const double v[] = {2, 4, 5, 4, 5, 100};
  const double l[] = {5, 4, 3, 2, 1, -100};  // exactly linear, falling: r = −1
  for (std::size_t i = 0; i < 6; ++i) {
    outcomes.push_back({std::to_string(i + 1), {{"f", double(i + 1)}}, v[i], l[i]});
  }
  const auto reports = correlationReports(plan, outcomes);
  ASSERT_EQ(reports.size(), 1u);
  const auto& r = reports[0];
  EXPECT_EQ(r.n, 5u);
  const auto& c = r.table[0][1];
  EXPECT_NEAR(c.pearson_r, std::sqrt(0.6), 1e-14);
  EXPECT_NEAR(c.cross_products, 6.0, 1e-12);
  EXPECT_NEAR(c.covariance, 1.5, 1e-12);
  const double theta = std::atan(std::sqrt(4.5) / std::sqrt(3.0));
  EXPECT_NEAR(c.p_two_tailed, 1.0 - 2.0 * (theta + std::sin(theta) * std::cos(theta)) / kPi, 1e-12);
  EXPECT_NEAR(r.table[0][0].cross_products, 10.0, 1e-12);  // sum of squares of the factor
  EXPECT_NEAR(r.table[0][2].pearson_r, -1.0, 1e-14);
  const std::string md = correlationsMarkdown(reports);
  EXPECT_NE(md.find("| first five | f | 5 | 0.775 | 0.124 | -1.000** |"), std::string::npos) << md;
  const std::string csv = correlationsCsv(reports);
  EXPECT_NE(csv.find("\"first five\",f,f,hi_vertical,0.7745966692"), std::string::npos) << csv;
}

TEST(StudyFolder, ResumeOnlyWithTheSamePlan) {
  TempDir dir;
  const std::string study = (dir.path / "study").string();
  prepareStudyFolder(study, "plan A", "base", {});
  EXPECT_EQ(readWholeFile(study + "/plan.toml"), "plan A");
  EXPECT_THROW(prepareStudyFolder(study, "plan A", "base", {}), InputError);  // not silently
  EXPECT_THROW(prepareStudyFolder(study, "plan B", "base", {true, false}), InputError);
  EXPECT_THROW(prepareStudyFolder(study, "plan A", "base 2", {true, false}), InputError);
  fs::create_directories(study + "/specimens/1-1");
  EXPECT_NO_THROW(prepareStudyFolder(study, "plan A", "base", {true, false}));
  EXPECT_TRUE(fs::exists(study + "/specimens/1-1"));  // resume keeps the specimens
  EXPECT_NO_THROW(prepareStudyFolder(study, "plan B", "base", {false, true}));
  EXPECT_FALSE(fs::exists(study + "/specimens/1-1"));  // force starts over
  EXPECT_EQ(readWholeFile(study + "/plan.toml"), "plan B");
}

TEST(StudyFolder, FinishedSpecimenIsDoneSummaryAndVoids) {
  TempDir dir;
  const fs::path s = dir.path / "1-1";
  fs::create_directories(s);
  EXPECT_FALSE(specimenFinished(s.string()));
  std::ofstream(s / "summary.json") << R"({"status": "done"})";
  EXPECT_FALSE(specimenFinished(s.string()));                   // no voids.json yet
  std::ofstream(s / "voids.json") << R"({"hi_vertical": 0.1)";  // half written
  EXPECT_FALSE(specimenFinished(s.string()));
  std::ofstream(s / "voids.json") << R"({"hi_vertical": 0.1})";
  EXPECT_TRUE(specimenFinished(s.string()));
  std::ofstream(s / "summary.json") << R"({"status": "unstable"})";
  EXPECT_FALSE(specimenFinished(s.string()));
}

}  // namespace
}  // namespace hmadem::study
