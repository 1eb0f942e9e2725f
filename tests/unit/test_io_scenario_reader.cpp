// ScenarioReader: typed getters, defaults and every kind of input error (DESIGN.md "Bad input
// and failures"). Numbers must come back exactly as written (tolerance 0: TOML floats are read
// as IEEE doubles, nothing is converted); errors must name file, key, line and expected range.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hmadem/io/scenario_reader.hpp"

namespace hmadem::io {
namespace {

const char* kScenario = R"(# settling scenario
title = "settle"

[mold]
shape = "cylinder"
diameter_mm = 150.0
height_mm = 170
open_top = true

[particles]
count = 2000
sizes_mm = [4.75, 9.5, 12.5]
)";

// Runs `action`, which must throw InputError, and returns the error.
template <typename F>
InputError inputError(F&& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("none");
}

TEST(ScenarioReader, GettersReturnValuesAsWritten) {
  ScenarioReader r = ScenarioReader::fromString(kScenario, "s.toml");
  EXPECT_EQ(r.text("title"), "settle");
  EXPECT_EQ(r.choice("mold.shape", {"box", "cylinder"}), "cylinder");
  EXPECT_EQ(r.number("mold.diameter_mm", Range::positive()), 150.0);
  // An integer written where a float is expected is accepted.
  EXPECT_EQ(r.number("mold.height_mm", Range::positive()), 170.0);
  EXPECT_TRUE(r.boolean("mold.open_top"));
  EXPECT_EQ(r.integer("particles.count", IntRange::positive()), 2000);
  EXPECT_EQ(r.numbers("particles.sizes_mm", Range::positive(), 2),
            (std::vector<double>{4.75, 9.5, 12.5}));
  EXPECT_NO_THROW(r.finish());
  EXPECT_EQ(r.file(), "s.toml");
}

TEST(ScenarioReader, DefaultsApplyOnlyToMissingKeys) {
  ScenarioReader r = ScenarioReader::fromString(kScenario, "s.toml");
  EXPECT_EQ(r.number("mold.friction", Range::nonNegative(), 0.5), 0.5);
  EXPECT_EQ(r.number("mold.diameter_mm", Range::positive(), 100.0), 150.0);
  EXPECT_EQ(r.integer("particles.seed", IntRange::nonNegative(), 7), 7);
  EXPECT_FALSE(r.boolean("output.quiet", false));
  EXPECT_EQ(r.text("output.name", "run"), "run");
  EXPECT_EQ(r.choice("mold.shape", {"box", "cylinder"}, "box"), "cylinder");
  EXPECT_TRUE(r.has("mold.height_mm"));
  EXPECT_FALSE(r.has("mold.nothing"));
}

TEST(ScenarioReader, UnknownKeyNamesLineAndSuggestsTheClosestKey) {
  const std::string text = "[mold]\ndiameter_mm = 150\ndiamter_mm = 100\n";
  ScenarioReader r = ScenarioReader::fromString(text, "s.toml");
  r.number("mold.diameter_mm", Range::positive());
  const InputError e = inputError([&] { r.finish(); });
  EXPECT_EQ(e.context().key, "mold.diamter_mm");
  EXPECT_EQ(e.context().line, 3);
  EXPECT_EQ(e.context().file, "s.toml");
  EXPECT_NE(std::string(e.what()).find("unknown key 'mold.diamter_mm'"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("did you mean 'mold.diameter_mm'?"), std::string::npos)
      << e.what();
}

TEST(ScenarioReader, UnknownKeysAreReportedInFileOrderEvenWhenDefaultsCoverThem) {
  // `zeta` sorts after `alpha` but comes first in the file; the read key got its default.
  const std::string text = "zeta = 1\n[mold]\nfriction_coef = 0.3\nalpha = 2\n";
  ScenarioReader r = ScenarioReader::fromString(text, "s.toml");
  r.number("mold.friction", Range::nonNegative(), 0.5);
  const InputError e = inputError([&] { r.finish(); });
  EXPECT_EQ(e.context().key, "zeta");
  EXPECT_EQ(e.context().line, 1);
  EXPECT_NE(std::string(e.what()).find("2 more unknown"), std::string::npos) << e.what();
}

TEST(ScenarioReader, KeyInTheWrongSectionIsSuggested) {
  ScenarioReader r = ScenarioReader::fromString("diameter_mm = 150\n", "s.toml");
  r.number("mold.diameter_mm", Range::positive(), 100.0);
  const InputError e = inputError([&] { r.finish(); });
  EXPECT_NE(std::string(e.what()).find("did you mean 'mold.diameter_mm'?"), std::string::npos)
      << e.what();
}

TEST(ScenarioReader, EmptyUnreadTableIsUnknown) {
  ScenarioReader r = ScenarioReader::fromString("[vibration]\n", "s.toml");
  const InputError e = inputError([&] { r.finish(); });
  EXPECT_EQ(e.context().key, "vibration");
  EXPECT_EQ(e.context().line, 1);
}

TEST(ScenarioReader, WrongTypeNamesTheExpectedType) {
  ScenarioReader r = ScenarioReader::fromString(kScenario, "s.toml");
  InputError e = inputError([&] { r.number("title", Range::positive()); });
  EXPECT_EQ(e.context().key, "title");
  EXPECT_EQ(e.context().line, 2);
  EXPECT_EQ(e.context().expected, "a number > 0");
  e = inputError([&] { r.integer("mold.diameter_mm", IntRange::positive()); });
  EXPECT_EQ(e.context().expected, "an integer >= 1");
  EXPECT_EQ(e.context().line, 6);
  e = inputError([&] { r.boolean("mold.shape"); });
  EXPECT_EQ(e.context().expected, "true or false");
  e = inputError([&] { r.text("mold.height_mm"); });
  EXPECT_EQ(e.context().line, 7);
  e = inputError([&] { r.numbers("mold.height_mm", Range::positive()); });
  EXPECT_NE(std::string(e.what()).find("not an array"), std::string::npos);
  e = inputError([&] { r.number("mold.height_mm.inner", Range::positive()); });
  EXPECT_NE(std::string(e.what()).find("not a table"), std::string::npos) << e.what();
}

TEST(ScenarioReader, OutOfRangeSaysWhatIsAccepted) {
  const std::string text = "[mix]\nbinder_pct = 16.5\n[mold]\ndiameter_mm = -3\n";
  ScenarioReader r = ScenarioReader::fromString(text, "s.toml");
  InputError e = inputError([&] { r.number("mix.binder_pct", Range::closed(0, 15)); });
  EXPECT_EQ(e.context().line, 2);
  EXPECT_NE(std::string(e.what()).find("expected in [0, 15]"), std::string::npos) << e.what();
  e = inputError([&] { r.number("mold.diameter_mm", Range::positive()); });
  EXPECT_NE(std::string(e.what()).find("expected > 0"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("s.toml:4"), std::string::npos) << e.what();
  // A default does not excuse a bad value that is present.
  e = inputError([&] { r.number("mold.diameter_mm", Range::positive(), 100.0); });
  EXPECT_EQ(e.context().key, "mold.diameter_mm");
}

TEST(ScenarioReader, RangeEndsAreRespected) {
  ScenarioReader r = ScenarioReader::fromString("a = 0\nb = 1\nc = nan\nd = inf\n", "s.toml");
  EXPECT_EQ(r.number("a", Range::nonNegative()), 0.0);
  EXPECT_THROW(r.number("a", Range::positive()), InputError);
  EXPECT_EQ(r.number("b", Range::openClosed(0, 1)), 1.0);
  EXPECT_THROW(r.number("b", Range::closedOpen(0, 1)), InputError);
  EXPECT_THROW(r.number("c", Range::any()), InputError);  // NaN is never accepted
  EXPECT_THROW(r.number("d", Range::positive()), InputError);
  EXPECT_EQ(r.integer("b", IntRange::closed(1, 3)), 1);
  EXPECT_THROW(r.integer("a", IntRange::closed(1, 3)), InputError);
}

TEST(ScenarioReader, RangesDescribeThemselves) {
  EXPECT_EQ(Range::positive().describe(), "> 0");
  EXPECT_EQ(Range::nonNegative().describe(), ">= 0");
  EXPECT_EQ(Range::closed(0, 15).describe(), "in [0, 15]");
  EXPECT_EQ(Range::openClosed(0, 0.5).describe(), "in (0, 0.5]");
  EXPECT_EQ(Range::atMost(90).describe(), "<= 90");
  EXPECT_EQ(IntRange::closed(1, 64).describe(), "in [1, 64]");
}

TEST(ScenarioReader, MissingKeyPointsAtItsTable) {
  ScenarioReader r = ScenarioReader::fromString(kScenario, "s.toml");
  InputError e = inputError([&] { r.number("mold.wall_friction", Range::nonNegative()); });
  EXPECT_EQ(e.context().key, "mold.wall_friction");
  EXPECT_EQ(e.context().line, 4);  // the [mold] header
  EXPECT_NE(std::string(e.what()).find("missing key"), std::string::npos);
  e = inputError([&] { r.text("output.folder"); });
  EXPECT_FALSE(e.context().line.has_value());  // no [output] table at all
}

TEST(ScenarioReader, ChoiceSuggestsTheNearestOption) {
  ScenarioReader r = ScenarioReader::fromString("shape = \"cilinder\"\n", "s.toml");
  const InputError e = inputError([&] { r.choice("shape", {"box", "cylinder"}); });
  EXPECT_EQ(e.context().expected, "one of: box, cylinder");
  EXPECT_NE(std::string(e.what()).find("did you mean 'cylinder'?"), std::string::npos) << e.what();
}

TEST(ScenarioReader, NumbersCheckCountAndEachElement) {
  ScenarioReader r = ScenarioReader::fromString(
      "a = [1.0]\nb = [\n  1.0,\n  -2.0,\n]\nc = [1, \"x\"]\n", "s.toml");
  InputError e = inputError([&] { r.numbers("a", Range::positive(), 2); });
  EXPECT_NE(std::string(e.what()).find("has 1 values"), std::string::npos) << e.what();
  e = inputError([&] { r.numbers("b", Range::positive()); });
  EXPECT_EQ(e.context().key, "b[1]");
  EXPECT_EQ(e.context().line, 4);
  e = inputError([&] { r.numbers("c", Range::positive()); });
  EXPECT_EQ(e.context().key, "c[1]");
}

TEST(ScenarioReader, TableHandsOutItsWholeSubtree) {
  const std::string text = "[mix]\nbinder_pct = 5.0\n[mix.gradation]\nsieve_mm = [12.5, 4.75]\n";
  ScenarioReader r = ScenarioReader::fromString(text, "s.toml");
  const toml::table* mix = r.table("mix");
  ASSERT_NE(mix, nullptr);
  EXPECT_EQ((*mix)["binder_pct"].value<double>(), 5.0);
  EXPECT_EQ((*mix)["binder_pct"].node()->source().begin.line, 2u);  // lines kept for sub-readers
  EXPECT_EQ(r.table("absent"), nullptr);
  EXPECT_NO_THROW(r.finish());
  EXPECT_THROW(r.table("mix.binder_pct"), InputError);
}

TEST(ScenarioReader, FileErrorsNameTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "hmadem_test_io_scenario";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "broken.toml").string();
  std::ofstream(path) << "[mold]\ndiameter_mm = 150\ndiameter_mm = 100\n";  // duplicate key
  InputError e = inputError([&] { ScenarioReader::fromFile(path, {}); });
  EXPECT_EQ(e.context().file, path);
  EXPECT_EQ(e.context().line, 3);
  e = inputError([&] { ScenarioReader::fromFile((dir / "absent.toml").string(), {}); });
  EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hmadem::io
