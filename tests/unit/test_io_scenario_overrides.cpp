// `--set section.key=value` overrides: parsed as TOML values, applied before anything is read,
// reported as coming from "--set" in errors, and checked by finish() like any other key.

#include <gtest/gtest.h>

#include "hmadem/io/scenario_reader.hpp"

namespace hmadem::io {
namespace {

const char* kScenario = "[mold]\nshape = \"cylinder\"\ndiameter_mm = 150.0\n";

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

TEST(ScenarioOverrides, ReplaceAndCreateKeysOfEveryType) {
  ScenarioReader r = ScenarioReader::fromString(
      kScenario, "s.toml",
      {"mold.diameter_mm=100", "mold.shape=box", "mold.open_top=true", "run.label=\"a b\"",
       "particles.sizes_mm=[4.75, 9.5]", "particles.count = 5000", "mold.diameter_mm=101.6"});
  EXPECT_EQ(r.number("mold.diameter_mm", Range::positive()), 101.6);  // the last --set wins
  EXPECT_EQ(r.choice("mold.shape", {"box", "cylinder"}), "box");      // bare word is a string
  EXPECT_TRUE(r.boolean("mold.open_top"));
  EXPECT_EQ(r.text("run.label"), "a b");
  EXPECT_EQ(r.numbers("particles.sizes_mm", Range::positive()), (std::vector<double>{4.75, 9.5}));
  EXPECT_EQ(r.integer("particles.count", IntRange::positive()), 5000);
  EXPECT_NO_THROW(r.finish());
}

TEST(ScenarioOverrides, ARelativePathIsAStringWithoutQuotes) {
  ScenarioReader r = ScenarioReader::fromString(
      kScenario, "s.toml", {"mix.file=../mixes/a.toml", "run.folder=./out", "run.other=.hidden"});
  EXPECT_EQ(r.text("mix.file"), "../mixes/a.toml");
  EXPECT_EQ(r.text("run.folder"), "./out");
  EXPECT_EQ(r.text("run.other"), ".hidden");
  // A dot before a digit is a number TOML refuses: an error, not the string ".5".
  const InputError e =
      inputError([] { ScenarioReader::fromString(kScenario, "s.toml", {"mold.diameter_mm=.5"}); });
  EXPECT_NE(std::string(e.what()).find("cannot read value '.5'"), std::string::npos) << e.what();
}

TEST(ScenarioOverrides, NestedKeyCreatesItsTables) {
  ScenarioReader r =
      ScenarioReader::fromString(kScenario, "s.toml", {"stage.settle.kinetic_energy_J=1e-6"});
  EXPECT_EQ(r.number("stage.settle.kinetic_energy_J", Range::positive()), 1e-6);
  r.number("mold.diameter_mm", Range::positive());
  r.text("mold.shape");
  EXPECT_NO_THROW(r.finish());
}

TEST(ScenarioOverrides, ErrorsOnOverriddenKeysSayDashDashSet) {
  ScenarioReader r = ScenarioReader::fromString(kScenario, "s.toml", {"mold.diameter_mm=-5"});
  const InputError e = inputError([&] { r.number("mold.diameter_mm", Range::positive()); });
  EXPECT_EQ(e.context().file, "--set");
  EXPECT_FALSE(e.context().line.has_value());
  EXPECT_NE(std::string(e.what()).find("expected > 0"), std::string::npos) << e.what();
}

TEST(ScenarioOverrides, UnreadOverrideIsAnUnknownKey) {
  ScenarioReader r = ScenarioReader::fromString(kScenario, "s.toml", {"mold.diamter_mm=100"});
  r.number("mold.diameter_mm", Range::positive());
  r.text("mold.shape");
  const InputError e = inputError([&] { r.finish(); });
  EXPECT_EQ(e.context().file, "--set");
  EXPECT_EQ(e.context().key, "mold.diamter_mm");
  EXPECT_NE(std::string(e.what()).find("did you mean 'mold.diameter_mm'?"), std::string::npos)
      << e.what();
}

TEST(ScenarioOverrides, BadSyntaxIsRejectedBeforeReading) {
  const auto badSet = [](const std::string& text) {
    return inputError([&] { ScenarioReader::fromString(kScenario, "s.toml", {text}); });
  };
  EXPECT_NE(std::string(badSet("mold.diameter_mm").what()).find("missing '='"), std::string::npos);
  EXPECT_NE(std::string(badSet("=5").what()).find("malformed key"), std::string::npos);
  EXPECT_NE(std::string(badSet("mold..diameter_mm=5").what()).find("malformed key"),
            std::string::npos);
  EXPECT_NE(std::string(badSet("mold.diameter_mm=").what()).find("missing value"),
            std::string::npos);
  // Units in the value instead of the key, and a broken array, are not quietly strings.
  const InputError units = badSet("mold.diameter_mm=150mm");
  EXPECT_EQ(units.context().file, "--set");
  EXPECT_EQ(units.context().key, "mold.diameter_mm");
  EXPECT_NE(std::string(units.what()).find("cannot read value '150mm'"), std::string::npos);
  // ... and say where the unit goes (issue 15): the key already has it.
  EXPECT_NE(std::string(units.what())
                .find("the unit belongs in the key name, not in the value: 'mold.diameter_mm' is "
                      "already in mm; write 150"),
            std::string::npos)
      << units.what();
  EXPECT_NE(std::string(badSet("sgc.pressure_kPa=600 kPa").what()).find("write 600"),
            std::string::npos);
  EXPECT_EQ(badSet("particles.sizes_mm=[1, 2").context().key, "particles.sizes_mm");
}

TEST(ScenarioOverrides, UnitInAFileStringPointsAtTheKey) {
  ScenarioReader reader =
      ScenarioReader::fromString("[mold]\ndiameter_mm = \"150 mm\"\n", "s.toml", {});
  const InputError e = inputError([&] { reader.number("mold.diameter_mm", Range::positive()); });
  EXPECT_EQ(e.context().line, 2);
  EXPECT_NE(std::string(e.what()).find("is already in mm; write 150"), std::string::npos)
      << e.what();
  // Unquoted, it is broken TOML; the message still says where the unit goes.
  const InputError broken = inputError([] {
    ScenarioReader::fromString("[mold]\nshape = \"cylinder\"\ndiameter_mm = 150mm  # wide\n",
                               "s.toml", {});
  });
  EXPECT_EQ(broken.context().line, 3);
  EXPECT_NE(std::string(broken.what()).find("'diameter_mm' is already in mm; write 150"),
            std::string::npos)
      << broken.what();
  // A string that is no number with a unit stays a plain type error.
  ScenarioReader word =
      ScenarioReader::fromString("[mold]\ndiameter_mm = \"wide\"\n", "s.toml", {});
  const InputError plain = inputError([&] { word.number("mold.diameter_mm", Range::positive()); });
  EXPECT_EQ(std::string(plain.what()).find("unit belongs"), std::string::npos) << plain.what();
}

TEST(ScenarioOverrides, CannotDescendIntoAValue) {
  const InputError e = inputError(
      [&] { ScenarioReader::fromString(kScenario, "s.toml", {"mold.diameter_mm.inner=5"}); });
  EXPECT_EQ(e.context().file, "--set");
  EXPECT_NE(
      std::string(e.what()).find("'mold.diameter_mm' is a floating-point number, not a table"),
      std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace hmadem::io
