// The pieces of `hmadem report` (issue 19) against what they must show: a sphere cut by a plane
// at distance d shows a circle of radius √(R² − d²) (exact, 1e-12 m); the laboratory misfit is
// the linear interpolation of the virtual curve (exact to 1e-12 points); the M 323 gyration
// levels; escaping; a laboratory file's errors name file, line and column; a page replaces
// only an earlier report.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hmadem/analysis/compaction_misfit.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/lab_curve.hpp"
#include "hmadem/mix/superpave_criteria.hpp"
#include "hmadem/report/folder_report.hpp"
#include "hmadem/report/html_page.hpp"
#include "hmadem/report/specimen_sections.hpp"

namespace hmadem::report {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("hmadem_report_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

TEST(SpecimenSections, ASphereCutAtDistanceDShowsTheCircleOfRadiusSqrtR2MinusD2) {
  analysis::SpecimenBounds bounds;
  bounds.diameter_m = 0.1;
  bounds.height_m = 0.06;
  // Mid-height is z = 0.03: the first sphere is cut 0.002 m off its centre, the second missed.
  const std::vector<analysis::SphereParticle> spheres = {{Vec3(0.01, 0.003, 0.032), 0.004},
                                                         {Vec3(-0.02, 0.02, 0.050), 0.005},
                                                         {Vec3(0.0, -0.0049, 0.01), 0.005}};
  const auto horizontal = sectionCircles(spheres, bounds, SectionPlane::horizontal);
  ASSERT_EQ(horizontal.size(), 1u);
  EXPECT_NEAR(horizontal[0].radius_m, std::sqrt(0.004 * 0.004 - 0.002 * 0.002), 1e-12);
  EXPECT_DOUBLE_EQ(horizontal[0].u_m, 0.01);
  EXPECT_DOUBLE_EQ(horizontal[0].v_m, 0.003);
  const auto vertical = sectionCircles(spheres, bounds, SectionPlane::vertical);
  ASSERT_EQ(vertical.size(), 2u);  // y = 0.003 and y = −0.0049 are within their radii
  EXPECT_NEAR(vertical[0].radius_m, std::sqrt(0.004 * 0.004 - 0.003 * 0.003), 1e-12);
  EXPECT_NEAR(vertical[1].radius_m, std::sqrt(0.005 * 0.005 - 0.0049 * 0.0049), 1e-12);
  EXPECT_DOUBLE_EQ(vertical[1].v_m, 0.01);  // z across the vertical plane
  const std::string svg = sectionSvg(spheres, bounds, SectionPlane::vertical);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("sphere radius"), std::string::npos);
}

TEST(CompactionMisfit, InterpolatesTheVirtualCurveAndLeavesOutReadingsBeyondIt) {
  // Two rows at gyration 1 (the last is the end of that gyration), then 2 and 4.
  const std::vector<double> cycles = {0, 1, 1, 2, 4}, gmm = {80, 84, 85, 87, 91};
  const auto m = analysis::compactionMisfit(cycles, gmm, {1, 3, 4, 9}, {84, 88, 92, 95});
  ASSERT_EQ(m.virtual_gmm_pct.size(), 4u);
  EXPECT_DOUBLE_EQ(m.virtual_gmm_pct[0], 85.0);
  EXPECT_NEAR(m.virtual_gmm_pct[1], 89.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.virtual_gmm_pct[2], 91.0);
  EXPECT_TRUE(std::isnan(m.virtual_gmm_pct[3]));
  EXPECT_EQ(m.covered, 3u);
  EXPECT_NEAR(m.rms_gmm_pct, std::sqrt((1.0 + 1.0 + 1.0) / 3.0), 1e-12);
  EXPECT_TRUE(std::isnan(analysis::compactionMisfit(cycles, gmm, {7}, {90}).rms_gmm_pct));
}

TEST(SuperpaveCriteria, GyrationLevelsOfR35WithTheGmmLimitsOfM323) {
  const auto level = mix::gyratoryLevelOf(8, 100, 160);
  ASSERT_TRUE(level.has_value());
  EXPECT_EQ(level->traffic, "3 to < 30 million ESALs");
  EXPECT_DOUBLE_EQ(level->gmmAtNIni_max_pct, 89.0);
  EXPECT_DOUBLE_EQ(level->gmmAtNDes_pct, 96.0);
  EXPECT_DOUBLE_EQ(level->gmmAtNMax_max_pct, 98.0);
  EXPECT_DOUBLE_EQ(mix::gyratoryLevelOf(6, 50, 75)->gmmAtNIni_max_pct, 91.5);
  EXPECT_DOUBLE_EQ(mix::gyratoryLevelOf(7, 75, 115)->gmmAtNIni_max_pct, 90.5);
  EXPECT_FALSE(mix::gyratoryLevelOf(8, 100, 208).has_value());
}

TEST(HtmlPage, EscapesTextAndCarriesItsGeneratorMark) {
  EXPECT_EQ(escapeHtml("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  HtmlPage page("run <1>");
  page.heading("Results").table({"point", "gmm_pct"}, {{"n_ini", "87.1", "extra"}});
  page.figure("<?xml version=\"1.0\"?>\n<svg></svg>", "a & b");
  const std::string html = page.html();
  EXPECT_NE(html.find("<title>run &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find(kGeneratorMeta), std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_EQ(html.find("extra"), std::string::npos);  // cut to the header's width
  EXPECT_NE(html.find("<figcaption>a &amp; b</figcaption>"), std::string::npos);
  EXPECT_EQ(page.nextFigureId(), "fig1");
  EXPECT_EQ(page.nextFigureId(), "fig2");
}

TEST(LabCurve, ErrorsNameTheFileTheLineAndTheColumn) {
  const auto dir = scratch("lab");
  const auto good = writeFile(dir / "lab.csv", "gyrations,gmm_pct\n8,87.5\n8,87.9\n100,96.1\n");
  const io::LabCurve lab = io::readLabCurve(good);
  EXPECT_EQ(lab.gyrations, (std::vector<double>{8, 8, 100}));
  EXPECT_EQ(lab.gmm_pct, (std::vector<double>{87.5, 87.9, 96.1}));
  const auto expectError = [&](const std::string& text, const std::string& key, int line) {
    const auto path = writeFile(dir / "bad.csv", text);
    try {
      io::readLabCurve(path);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.context().file, path);
      EXPECT_EQ(e.context().key, key) << e.what();
      EXPECT_EQ(e.context().line, line) << e.what();
    }
  };
  expectError("gyrations,gmm_pct\n8,87\n20,100.5\n", "gmm_pct", 3);
  expectError("gyrations,gmm_pct\n8.5,87\n", "gyrations", 2);
  expectError("gyrations,gmm_pct\n-1,87\n", "gyrations", 2);
}

TEST(CsvText, ReadsWordsAndNumbersAndUnquotesFields) {
  const auto dir = scratch("text");
  const auto path = writeFile(dir / "t.csv", "specimen,size,status\n1-1,\"100\",done\n");
  const io::CsvTextTable t = io::readCsvText(path);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][1], "100");
  EXPECT_EQ(*t.find("status"), 2u);
  EXPECT_FALSE(t.find("missing").has_value());
  writeFile(dir / "short.csv", "a,b\n1\n");
  EXPECT_THROW(io::readCsvText((dir / "short.csv").string()), InputError);
}

TEST(FolderReport, StudyPageShowsFactorsProfilesAndTheDocumentsCorrelations) {
  const auto dir = scratch("study");
  writeFile(dir / "study.csv",
            "specimen,row,replicate,seed,ca_ratio,ca_ratio_code,status,take_cycle,air_voids_pct,"
            "hi_vertical,hi_lateral,vertical_pct_0,vertical_pct_1,lateral_pct_0,lateral_pct_1\n"
            "1-1,1,1,100,\"0.1\",0.1,done,20,5.1,0.2,0.1,6,4,3,7\n"
            "2-1,2,1,101,\"0.7\",0.7,done,20,4.9,0.1,0.05,5,5,4,6\n");
  writeFile(dir / "correlations.json",
            R"([{"factor": "ca_ratio", "name": "ca_ratio", "n": 2,
                 "variables": ["ca_ratio", "hi_vertical", "hi_lateral"],
                 "table": [[{"pearson_r": 1, "p_two_tailed": 0},
                            {"pearson_r": -0.91, "p_two_tailed": 0.01},
                            {"pearson_r": -0.5, "p_two_tailed": 0.3}]]}])");
  const std::string html = folderReportHtml(dir, std::nullopt);
  EXPECT_EQ(folderKind(dir), FolderKind::study);
  EXPECT_NE(html.find("ca_ratio = 0.1 (n = 1)"), std::string::npos);
  EXPECT_NE(html.find("-0.91 (p 0.01)"), std::string::npos);
  EXPECT_NE(html.find("-0.894"), std::string::npos);  // the document's table 7.2
  EXPECT_NE(html.find("7.2"), std::string::npos);
}

TEST(FolderReport, ReplacesOnlyAnEarlierReport) {
  const auto dir = scratch("write");
  const auto path = dir / "report.html";
  HtmlPage page("first");
  writeReport(path, page.html(), false);
  HtmlPage second("second");
  writeReport(path, second.html(), false);  // its own earlier page: replaced
  std::ifstream in(path);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(text.find("second"), std::string::npos);
  writeFile(dir / "notes.html", "<html>mine</html>");
  EXPECT_THROW(writeReport(dir / "notes.html", second.html(), false), InputError);
  writeReport(dir / "notes.html", second.html(), true);
  EXPECT_THROW(folderKind(dir / "nowhere"), InputError);
}

}  // namespace
}  // namespace hmadem::report
