// The answer of `hmadem calibrate` (design/calibration_files.hpp): the verification run at the
// surrogate's minimum, unless a run of the search fitted better; and how calibration.json says
// which.

#include <gtest/gtest.h>

#include "hmadem/design/calibration_files.hpp"

namespace hmadem::design {
namespace {

CalibrationResult searched(std::optional<double> finalRms) {
  CalibrationResult r;
  r.parameters = {{"contact.film.slip_compaction", 1.0, 4.0}};
  r.runs = {{"r1-01", 1, {2.5}, 1.02},
            {"r1-02", 1, {1.0}, 4.27},
            {"r1-03", 1, {4.0}, std::nullopt},  // failed
            {"final", 0, {3.9}, finalRms}};
  r.values = {3.9};
  r.uncertainty = {std::nullopt};
  r.verificationRun = "final";
  r.rms_gmm_pct = finalRms;
  return r;
}

TEST(CalibrationAnswer, TheSurrogateMinimumWhenItsRunFitsBest) {
  CalibrationResult r = searched(0.9);
  preferBestRun(r);
  EXPECT_EQ(r.chosen, "surrogate_minimum");
  EXPECT_EQ(r.verificationRun, "final");
  EXPECT_EQ(r.values, std::vector<double>{3.9});
  EXPECT_EQ(calibrationJson(r)["chosen"], "surrogate_minimum");
}

TEST(CalibrationAnswer, TheSearchsBestRunWhenTheSurrogateMissedIt) {
  for (const std::optional<double> finalRms :
       {std::optional<double>(3.28), std::optional<double>()}) {
    CalibrationResult r = searched(finalRms);
    preferBestRun(r);
    EXPECT_EQ(r.chosen, "best_run");
    EXPECT_EQ(r.verificationRun, "r1-01");
    EXPECT_EQ(r.values, std::vector<double>{2.5});
    ASSERT_TRUE(r.rms_gmm_pct);
    EXPECT_EQ(*r.rms_gmm_pct, 1.02);
    const nlohmann::json json = calibrationJson(r);
    EXPECT_EQ(json["chosen"], "best_run");
    EXPECT_EQ(json["verification_run"], "r1-01");
    EXPECT_EQ(json["parameters"]["contact.film.slip_compaction"], 2.5);
  }
}

}  // namespace
}  // namespace hmadem::design
