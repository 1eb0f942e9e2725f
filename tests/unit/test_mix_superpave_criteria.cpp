// AASHTO M 323 nominal maximum aggregate size and the volumetric criteria that go with it
// (Table 6 and its notes), against the standard's own numbers.

#include <gtest/gtest.h>

#include "hmadem/mix/bailey.hpp"
#include "hmadem/mix/superpave_criteria.hpp"

namespace hmadem::mix {
namespace {

TEST(SuperpaveCriteria, NominalMaximumSizeIsOneSieveAboveTheFirstToRetainMoreThanTenPercent) {
  // The Superpave 19 mm example: 95 % through 19 mm, 80 % through 12.5 mm → NMAS 19 mm.
  const Gradation superpave({25, 19, 12.5, 9.5, 4.75, 2.36, 0.075}, {100, 95, 80, 68, 42, 26, 4.5});
  EXPECT_DOUBLE_EQ(nominalMaximumSize_mm(superpave), 19.0);
  // 92 % through 12.5 mm, 75 % through 9.5 mm → 12.5 mm.
  const Gradation fine({19, 12.5, 9.5, 4.75, 2.36, 0.075}, {100, 92, 75, 50, 30, 5});
  EXPECT_DOUBLE_EQ(nominalMaximumSize_mm(fine), 12.5);
  // Exactly 90 % does not retain more than 10 %: the next sieve decides.
  const Gradation edge({25, 19, 12.5, 9.5, 2.36, 0.075}, {100, 90, 85, 70, 30, 5});
  EXPECT_DOUBLE_EQ(nominalMaximumSize_mm(edge), 19.0);
}

TEST(SuperpaveCriteria, SkippedSieveSeparatesM323FromBaileyNmps) {
  // A gradation without the 19 mm sieve: 85 % through 12.5 mm retains more than 10 %. M 323
  // names the standard sieve above it, 19 mm; Bailey's NMPS takes the listed sieve above, 25 mm.
  const Gradation skipped({25, 12.5, 9.5, 4.75, 2.36, 0.075}, {100, 85, 70, 45, 28, 5});
  EXPECT_DOUBLE_EQ(nominalMaximumSize_mm(skipped), 19.0);
  EXPECT_DOUBLE_EQ(baileySieves(skipped).nmps_mm, 25.0);
}

TEST(SuperpaveCriteria, MinimumVmaByNominalSize) {
  const std::pair<double, double> table[] = {{37.5, 11.0}, {25.0, 12.0}, {19.0, 13.0},
                                             {12.5, 14.0}, {9.5, 15.0},  {4.75, 16.0}};
  for (const auto& [nmas, vma] : table) {
    ASSERT_TRUE(minimumVma_pct(nmas).has_value()) << nmas;
    EXPECT_DOUBLE_EQ(*minimumVma_pct(nmas), vma) << nmas;
  }
  EXPECT_FALSE(minimumVma_pct(63.0).has_value());
}

TEST(SuperpaveCriteria, VfaRangesWithTheTableNotes) {
  const auto at = [](double nmas, std::size_t level) { return vfaRanges(nmas).at(level); };
  // Plain table: 70–80, 65–78, 65–75 % for < 0.3, 0.3 to < 3 and >= 3 million ESALs.
  EXPECT_DOUBLE_EQ(at(19.0, 0).min_pct, 70.0);
  EXPECT_DOUBLE_EQ(at(19.0, 0).max_pct, 80.0);
  EXPECT_DOUBLE_EQ(at(19.0, 1).min_pct, 65.0);
  EXPECT_DOUBLE_EQ(at(19.0, 1).max_pct, 78.0);
  EXPECT_DOUBLE_EQ(at(19.0, 2).max_pct, 75.0);
  // Notes: 9.5 mm at >= 3 million 73–76; 4.75 mm 75–78; 25 mm below 0.3 million from 67;
  // 37.5 mm from 64 at every level.
  EXPECT_DOUBLE_EQ(at(9.5, 2).min_pct, 73.0);
  EXPECT_DOUBLE_EQ(at(9.5, 2).max_pct, 76.0);
  EXPECT_DOUBLE_EQ(at(4.75, 2).min_pct, 75.0);
  EXPECT_DOUBLE_EQ(at(25.0, 0).min_pct, 67.0);
  for (std::size_t level = 0; level < 3; ++level) EXPECT_DOUBLE_EQ(at(37.5, level).min_pct, 64.0);
}

TEST(SuperpaveCriteria, DustProportionRange) {
  EXPECT_DOUBLE_EQ(dustProportionRange(12.5).min, 0.6);
  EXPECT_DOUBLE_EQ(dustProportionRange(12.5).max, 1.2);
  EXPECT_DOUBLE_EQ(dustProportionRange(4.75).min, 0.9);
  EXPECT_DOUBLE_EQ(dustProportionRange(4.75).max, 2.0);
}

}  // namespace
}  // namespace hmadem::mix
