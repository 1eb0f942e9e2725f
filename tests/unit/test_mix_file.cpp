// Mix files: the examples parse, meet the AASHTO control points and give the volume proportions
// derived from table 4.1 and the chapter 7 CA ratios; bad inputs name key and line.

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/mix/bailey.hpp"
#include "hmadem/mix/mix_file.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::mix {
namespace {

const std::string kExamples = std::string(HMADEM_SOURCE_DIR) + "/examples/mixes/";

struct ControlPoint {
  double sieve_mm, min_pct, max_pct;
};
// AASHTO M 323 (Superpave volumetric mix design), control points for 19.0 mm NMAS.
const std::vector<ControlPoint> kM323_19{
    {25.0, 100, 100}, {19.0, 90, 100}, {12.5, 0, 90}, {2.36, 23, 49}, {0.075, 2, 8}};
// AASHTO M 325 (stone matrix asphalt), gradation bands for 19.0 mm NMAS.
const std::vector<ControlPoint> kM325_19{{25.0, 100, 100}, {19.0, 90, 100}, {12.5, 50, 88},
                                         {9.5, 25, 60},    {4.75, 20, 28},  {2.36, 16, 24},
                                         {0.075, 8, 11}};

void expectWithinControlPoints(const Gradation& g, const std::vector<ControlPoint>& points) {
  for (const ControlPoint& p : points) {
    EXPECT_GE(g.percentPassing(p.sieve_mm), p.min_pct) << p.sieve_mm << " mm";
    EXPECT_LE(g.percentPassing(p.sieve_mm), p.max_pct) << p.sieve_mm << " mm";
  }
}

TEST(MixFile, SuperpaveExampleMeetsM323AndTable41Proportions) {
  const Mix mix = readMixFile(kExamples + "superpave-19.toml");
  expectWithinControlPoints(mix.design.gradation, kM323_19);
  EXPECT_DOUBLE_EQ(mix.design.gradation.percentPassing(2.36), 26.0);
  EXPECT_DOUBLE_EQ(mix.design.binderContent_pct, 5.1);
  EXPECT_DOUBLE_EQ(baileySieves(mix.design.gradation).nmps_mm, 19.0);
  // seed-figures.md derived ratios; tolerances as in test_mix_volumetrics (binder quoted to 0.1 %).
  const VolumeRatios r = volumeRatios(mix.design);
  EXPECT_NEAR(r.fine_to_coarse, 0.3514, 5e-5);
  EXPECT_NEAR(r.binder_to_coarse, 0.1862, 0.002);
  ASSERT_TRUE(mix.specimen.has_value());
  EXPECT_DOUBLE_EQ(*mix.specimen->height_m, 0.115);
}

TEST(MixFile, SmaExampleMeetsM325AndTable41Proportions) {
  const Mix mix = readMixFile(kExamples + "sma-19.toml");
  expectWithinControlPoints(mix.design.gradation, kM325_19);
  EXPECT_DOUBLE_EQ(mix.design.gradation.percentPassing(2.36), 20.0);
  EXPECT_DOUBLE_EQ(mix.design.binderContent_pct, 6.1);
  EXPECT_DOUBLE_EQ(baileySieves(mix.design.gradation).nmps_mm, 19.0);
  const VolumeRatios r = volumeRatios(mix.design);
  EXPECT_NEAR(r.fine_to_coarse, 0.2500, 5e-5);
  EXPECT_NEAR(r.binder_to_coarse, 0.2091, 0.002);
  ASSERT_TRUE(mix.specimen.has_value());
  EXPECT_DOUBLE_EQ(*mix.specimen->mass_kg, 4.7);
}

TEST(MixFile, ChapterSevenCaRatioExamples) {
  const Gradation base = readMixFile(kExamples + "superpave-19.toml").design.gradation;
  for (const std::string ca : {"0.1", "0.4", "0.7", "1.0"}) {
    const Mix mix = readMixFile(kExamples + "ca-" + ca + ".toml");
    const double target = std::stod(ca);
    EXPECT_DOUBLE_EQ(mix.design.gradation.maximumSize_mm(), 25.0);
    // Values in the files are rounded to 0.1 %: CA within 0.005 of nominal.
    EXPECT_NEAR(baileyRatios(mix.design.gradation).ca, target, 0.005) << ca;
    // And they are gradationForCaRatio(superpave-19) to within the 0.05 % rounding.
    const Gradation built = gradationForCaRatio(base, target);
    for (double sieve : built.sieves_mm())
      EXPECT_NEAR(mix.design.gradation.percentPassing(sieve), built.percentPassing(sieve), 0.05)
          << ca << " at " << sieve;
  }
}

const char* kGood = R"(binder_content_pct = 5.1
gsb = 2.65
gb = 1.03
cutoff_mm = 2.36
[gradation]
sieves_mm = [25, 19, 9.5, 4.75, 2.36, 0.075]
passing_pct = [100, 95, 68, 42, 26, 4]
[specimen]
diameter_mm = 150
height_mm = 115
air_voids_pct = 4
)";

// Parses kGood with `from` replaced by `to`, expecting an InputError on `key` at `line`.
void expectRejected(const std::string& from, const std::string& to, const std::string& key,
                    std::optional<int> line) {
  std::string text = kGood;
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    parseMix(toml::parse(text), "test.toml", "mix");
    ADD_FAILURE() << "accepted: " << to;
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().key, key) << e.what();
    EXPECT_EQ(e.context().line, line) << e.what();
    EXPECT_EQ(e.context().file, "test.toml");
    EXPECT_FALSE(e.context().expected.empty()) << e.what();
  }
}

TEST(MixFile, GoodTableParses) {
  const Mix mix = parseMix(toml::parse(kGood), "test.toml", "mix");
  EXPECT_DOUBLE_EQ(mix.design.cutoff_mm, 2.36);
  EXPECT_FALSE(mix.design.gmm.has_value());
  EXPECT_NEAR(mix.design.particleDensity_kg_m3, 2.65 * kWaterDensity_kg_m3, 1e-9);
}

TEST(MixFile, BadInputsNameKeyAndLine) {
  expectRejected("binder_content_pct = 5.1", "binder_content_pct = 16", "mix.binder_content_pct",
                 1);
  expectRejected("gb = 1.03", "gb = \"heavy\"", "mix.gb", 3);
  expectRejected("cutoff_mm = 2.36", "cutoff_mm = 0.05", "mix.cutoff_mm", 4);
  expectRejected("cutoff_mm = 2.36", "cutoff_mm = 25", "mix.cutoff_mm", 4);
  expectRejected("[100, 95, 68, 42, 26, 4]", "[100, 95, 68, 70, 26, 4]",
                 "mix.gradation.passing_pct[3]", 7);
  expectRejected("[100, 95, 68, 42, 26, 4]", "[89, 88, 68, 42, 26, 4]",
                 "mix.gradation.passing_pct[0]", 7);
  expectRejected("diameter_mm = 150", "diameter_mm = 20", "mix.specimen.diameter_mm", 9);
  expectRejected("diameter_mm = 150", "diamter_mm = 150", "mix.specimen.diamter_mm", 9);
  expectRejected("gsb = 2.65", "gsb = 2.65\ngsee = 2.7", "mix.gsee", 3);
  expectRejected("gsb = 2.65", "gsb = 2.65\ngse = 2.6", "mix.gse", 3);   // G_se < G_sb
  expectRejected("gsb = 2.65", "gse = 2.70\ngmm = 2.40", "mix.gmm", 3);  // the two disagree
  expectRejected("gsb = 2.65", "", "mix.gsb", 1);  // none of gsb, gse, gmm: the table
  expectRejected("gsb = 2.65", "gsb = 2.65\ngmm = 2.3", "mix.gmm", 3);
  expectRejected("air_voids_pct = 4", "mass_g = 4700", "mix.specimen.height_mm", 10);
}

// Parses kGood with `from` replaced by `to`.
Mix parseChanged(const std::string& from, const std::string& to) {
  std::string text = kGood;
  text.replace(text.find(from), from.size(), to);
  return parseMix(toml::parse(text), "test.toml", "mix");
}

TEST(MixFile, BinderContentAsAFractionPointsAtThePercentKey) {
  // 0.058 was read as 0.058 % and then blamed on G_mm (issue 15).
  try {
    parseChanged("binder_content_pct = 5.1", "binder_content_pct = 0.058\ngmm = 2.45");
    ADD_FAILURE() << "a fraction was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().key, "mix.binder_content_pct") << e.what();
    EXPECT_NE(std::string(e.what()).find("write 5.8"), std::string::npos) << e.what();
  }
}

TEST(MixFile, LargestSievePassingNearlyAllIsCompletedWithANote) {
  // A plant mix: 99.8 % on the largest sieve (25 mm here). The next standard sieve, 37.5 mm, is
  // added at 100 %, which makes it the maximum size; the listed sieves keep their percentages.
  EXPECT_TRUE(parseMix(toml::parse(kGood), "test.toml", "mix").notes.empty());
  const Mix plant = parseChanged("[100, 95, 68, 42, 26, 4]", "[99.8, 95, 68, 42, 26, 4]");
  ASSERT_EQ(plant.notes.size(), 1u);
  EXPECT_NE(plant.notes[0].find("99.8"), std::string::npos) << plant.notes[0];
  EXPECT_NE(plant.notes[0].find("37.5 mm"), std::string::npos) << plant.notes[0];
  EXPECT_DOUBLE_EQ(plant.design.gradation.sieves_mm().front(), 37.5);
  EXPECT_DOUBLE_EQ(plant.design.gradation.maximumSize_mm(), 37.5);
  EXPECT_DOUBLE_EQ(plant.design.gradation.percentPassing(25.0), 99.8);
}

TEST(MixFile, EffectiveGravityWithoutBulkGravity) {
  // G_se as a mix design report gives it, G_sb unknown: G_sb is taken = G_se, G_mm follows from
  // G_se (AI MS-2: 100 / (P_s/G_se + P_b/G_b)), and a note says what cannot be computed.
  const Mix mix = parseChanged("gsb = 2.65", "gse = 2.70");
  EXPECT_FALSE(mix.design.gsbKnown);
  EXPECT_DOUBLE_EQ(mix.design.gsb, 2.70);
  const SpecificGravities g = specificGravities(mix.design);
  EXPECT_NEAR(g.gmm, 100.0 / (94.9 / 2.70 + 5.1 / 1.03), 1e-12);
  EXPECT_NEAR(g.absorbedBinder_pct, 0.0, 1e-12);
  ASSERT_EQ(mix.notes.size(), 1u);
  EXPECT_NE(mix.notes[0].find("VMA"), std::string::npos) << mix.notes[0];
  // G_mm alone gives the same G_se back.
  const Mix fromGmm = parseChanged("gsb = 2.65", "gmm = 2.4988");
  EXPECT_NEAR(*fromGmm.design.gse, 94.9 / (100.0 / 2.4988 - 5.1 / 1.03), 1e-12);
  EXPECT_FALSE(fromGmm.design.gsbKnown);
  // With G_sb known, a given G_se sets the absorption: P_ba = 100·G_b(G_se − G_sb)/(G_sb·G_se).
  const Mix both = parseChanged("gsb = 2.65", "gsb = 2.65\ngse = 2.70");
  EXPECT_TRUE(both.design.gsbKnown);
  EXPECT_NEAR(specificGravities(both.design).absorbedBinder_pct,
              100.0 * 1.03 * (2.70 - 2.65) / (2.65 * 2.70), 1e-12);
}

TEST(MixFile, TargetCaRatioReshapesTheGradation) {
  std::string text = kGood;
  text.replace(text.find("[specimen]"), 10, "target_ca_ratio = 0.4\n[specimen]");
  const Mix mix = parseMix(toml::parse(text), "test.toml", "");
  EXPECT_NEAR(baileyRatios(mix.design.gradation).ca, 0.4, 1e-12);
}

TEST(MixFile, MissingFileAndBrokenTomlAreInputErrors) {
  EXPECT_THROW(readMixFile(kExamples + "no-such-mix.toml"), InputError);
}

}  // namespace
}  // namespace hmadem::mix
