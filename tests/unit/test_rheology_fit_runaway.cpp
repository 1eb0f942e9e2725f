// Fits that converge to a degenerate limit (issue 17, item 5): WLF constants that ran off to
// C1, C2 → ∞ (a linear shift), a WLF pole against the lowest temperature, sigmoid parameters and
// Burgers parameters at the edge of their search. Each is named in words, and a well-posed fit
// is not flagged.

#include <gtest/gtest.h>

#include "hmadem/rheology/fit_runaway.hpp"

namespace hmadem::rheology {
namespace {

MasterCurve wlfCurve(double c1, double c2) {
  MasterCurve c;
  c.sigmoid = {1.0, 3.0, -0.7, -0.4};
  c.shift = {ShiftForm::Wlf, 21.0, {c1, c2}};
  return c;
}

const std::vector<double> kThree = {4.0, 21.0, 37.0};
constexpr double kLowestC2 = 21.0 - 4.0 + 1.0;

TEST(FitRunaway, WlfLinearLimitIsNamedWithTheRemedy) {
  // The constants of the report: C1 ≈ 2e7, C2 ≈ 1.5e8.
  const auto found = masterCurveRunaways(wlfCurve(2e7, 1.5e8), kThree, kLowestC2);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NE(found[0].find("linear limit"), std::string::npos) << found[0];
  EXPECT_NE(found[0].find("--shift polynomial"), std::string::npos) << found[0];
  EXPECT_NE(found[0].find("4, 21 and 37 °C"), std::string::npos) << found[0];
  // The slope it is equivalent to: C1/C2.
  EXPECT_NE(found[0].find("-0.1333 (T - T_ref)"), std::string::npos) << found[0];
}

TEST(FitRunaway, WlfWithCurvatureIsNotFlagged) {
  // Typical asphalt WLF constants (C1 ≈ 20, C2 ≈ 150 K): |T − T_ref|/C2 ≈ 0.11 over the data.
  EXPECT_TRUE(masterCurveRunaways(wlfCurve(20.0, 150.0), kThree, kLowestC2).empty());
  // The threshold itself: 17 / C2 just above and just below 1 %.
  EXPECT_TRUE(masterCurveRunaways(wlfCurve(20.0, 1690.0), kThree, kLowestC2).empty());
  EXPECT_EQ(masterCurveRunaways(wlfCurve(20.0, 1710.0), kThree, kLowestC2).size(), 1u);
}

TEST(FitRunaway, WlfPoleAgainstTheDataIsFlagged) {
  const auto found = masterCurveRunaways(wlfCurve(5.0, kLowestC2), kThree, kLowestC2);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NE(found[0].find("pole"), std::string::npos) << found[0];
}

TEST(FitRunaway, SigmoidAtItsSearchLimitIsFlagged) {
  MasterCurve c = wlfCurve(20.0, 150.0);
  c.sigmoid.alpha = kSigmoidUpperBound[1];
  const auto found = masterCurveRunaways(c, kThree, kLowestC2);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NE(found[0].find("alpha"), std::string::npos) << found[0];
}

TEST(FitRunaway, BurgersParameterAtItsSearchLimitIsFlagged) {
  const double start[4] = {1.0, 2.0, 3.0, 4.0};
  const double inside[4] = {1.5, 2.0 + 29.0, 3.0 - 29.0, 4.0};
  EXPECT_TRUE(burgersRunaways(inside, start, 30.0, 0.1, 25.0).empty());
  const double off[4] = {1.5, 2.0 + 30.0, 3.0, 4.0};
  const auto found = burgersRunaways(off, start, 30.0, 0.1, 25.0);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NE(found[0].find("eta1"), std::string::npos) << found[0];
  EXPECT_NE(found[0].find("infinity"), std::string::npos) << found[0];
}

}  // namespace
}  // namespace hmadem::rheology
