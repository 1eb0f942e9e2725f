// Gradations (log interpolation, validation) and the Bailey method against hand-worked examples.

#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/core/error.hpp"
#include "hmadem/mix/bailey.hpp"
#include "hmadem/mix/gradation.hpp"

namespace hmadem::mix {
namespace {

// The Superpave 19 mm gradation of examples/mixes/superpave-19.toml.
Gradation superpave19() {
  return Gradation({25, 19, 12.5, 9.5, 4.75, 2.36, 1.18, 0.6, 0.3, 0.15, 0.075},
                   {100, 95, 80, 68, 42, 26, 18, 13, 9, 6, 4.5});
}

TEST(MixGradation, LogInterpolationBetweenSieves) {
  const Gradation g = superpave19();
  // Geometric mean of 4.75 and 9.5 mm is halfway on the log axis: (42 + 68)/2 = 55.
  EXPECT_NEAR(g.percentPassing(std::sqrt(4.75 * 9.5)), 55.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.percentPassing(2.36), 26.0);   // listed sieve: its own value
  EXPECT_DOUBLE_EQ(g.percentPassing(40.0), 100.0);  // above the largest sieve
  EXPECT_DOUBLE_EQ(g.maximumSize_mm(), 25.0);
  EXPECT_FALSE(g.covers(0.05));
  EXPECT_THROW(g.percentPassing(0.05), std::domain_error);
}

TEST(MixGradation, RejectsBadGradations) {
  EXPECT_THROW(Gradation({19, 9.5, 4.75}, {100, 60, 70}), InputError);  // passing increases
  EXPECT_THROW(Gradation({19, 9.5, 4.75}, {95, 60, 40}), InputError);   // not 100 on the top
  EXPECT_THROW(Gradation({9.5, 19, 4.75}, {100, 60, 40}), InputError);  // sieves out of order
  EXPECT_THROW(Gradation({19, 9.5}, {100, 60, 40}), InputError);        // count mismatch
  EXPECT_THROW(Gradation({19, 0.0}, {100, 0}), InputError);             // zero opening
  EXPECT_THROW(Gradation({19, 9.5}, {100, -1}), InputError);            // below 0 %
  const auto bad = checkGradation({19, 9.5, 4.75, 2.36}, {100, 60, 40, 45});
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->index, 3u);
  EXPECT_EQ(bad->key, "passing_pct");
}

TEST(MixGradation, NearlyAllPassingLargestSieveGetsTheNextStandardSieve) {
  // 99.8 % through 19 mm: 25 mm (the next standard sieve) is put in front at 100 %.
  std::vector<double> sieves{19, 12.5, 4.75}, passing{99.8, 80, 40};
  const auto note = completeLargestSieve(sieves, passing);
  ASSERT_TRUE(note.has_value());
  EXPECT_EQ(sieves, (std::vector<double>{25, 19, 12.5, 4.75}));
  EXPECT_EQ(passing, (std::vector<double>{100, 99.8, 80, 40}));
  EXPECT_FALSE(checkGradation(sieves, passing).has_value());
  // A sieve that is not standard (20 mm) gets the smallest standard one above it, 25 mm.
  std::vector<double> odd{20, 4.75}, oddPassing{95, 40};
  ASSERT_TRUE(completeLargestSieve(odd, oddPassing).has_value());
  EXPECT_DOUBLE_EQ(odd.front(), 25.0);
  // Nothing to do at 100 %; below 90 % a size is missing from the analysis, not a grain or two;
  // above 75 mm there is no larger standard sieve. These stay as they are for checkGradation.
  for (auto [s, p] : {std::pair<double, double>{19, 100}, {19, 89.9}, {75, 99}}) {
    std::vector<double> ss{s, 4.75}, ps{p, 30};
    EXPECT_FALSE(completeLargestSieve(ss, ps).has_value()) << s << " mm at " << p << " %";
    EXPECT_EQ(ss.size(), 2u);
  }
}

TEST(MixBailey, HandWorkedNineteenMillimetre) {
  // By hand: cumulative retained 0 % on 25, 5 % on 19, 20 % on 12.5 mm → the first sieve
  // retaining more than 10 % is 12.5, so NMPS = 19 mm. Half sieve 9.5 (P = 68); PCS nearest
  // 0.22·19 = 4.18 → 4.75 (P = 42); SCS nearest 0.22·4.75 = 1.045 → 1.18 (P = 18); TCS nearest
  // 0.22·1.18 = 0.26 → 0.30 (P = 9).
  // CA = (68 − 42)/(100 − 68) = 0.8125; FAc = 18/42 = 0.428571; FAf = 9/18 = 0.5.
  const BaileyRatios r = baileyRatios(superpave19());
  EXPECT_DOUBLE_EQ(r.sieves.nmps_mm, 19.0);
  EXPECT_DOUBLE_EQ(r.sieves.half_mm, 9.5);
  EXPECT_DOUBLE_EQ(r.sieves.pcs_mm, 4.75);
  EXPECT_DOUBLE_EQ(r.sieves.scs_mm, 1.18);
  EXPECT_DOUBLE_EQ(r.sieves.tcs_mm, 0.3);
  EXPECT_NEAR(r.ca, 0.8125, 1e-12);  // tolerance: rounding only
  ASSERT_TRUE(r.faCoarse && r.faFine);
  EXPECT_NEAR(*r.faCoarse, 18.0 / 42.0, 1e-12);
  EXPECT_NEAR(*r.faFine, 0.5, 1e-12);
}

TEST(MixBailey, HandWorkedTwelveAndAHalfWithInterpolatedHalfSieve) {
  // 19:100, 12.5:95, 9.5:85, 4.75:55, 2.36:38, 1.18:27, 0.6:19, 0.3:13, 0.15:9, 0.075:6.
  // First sieve passing < 90 % is 9.5 → NMPS 12.5. Half sieve 6.25 mm (not standard): log
  // interpolation between 4.75 (55) and 9.5 (85), t = ln(6.25/4.75)/ln 2 = 0.395929,
  // P_half = 55 + 30·0.395929 = 66.8779. PCS nearest 0.22·12.5 = 2.75 → 2.36 (P 38);
  // SCS 0.22·2.36 = 0.519 → 0.6 (P 19); TCS 0.22·0.6 = 0.132 → 0.15 (P 9).
  // CA = (66.8779 − 38)/(100 − 66.8779) = 0.871860; FAc = 19/38 = 0.5; FAf = 9/19 = 0.473684.
  const Gradation g({19, 12.5, 9.5, 4.75, 2.36, 1.18, 0.6, 0.3, 0.15, 0.075},
                    {100, 95, 85, 55, 38, 27, 19, 13, 9, 6});
  const BaileyRatios r = baileyRatios(g);
  EXPECT_DOUBLE_EQ(r.sieves.nmps_mm, 12.5);
  EXPECT_DOUBLE_EQ(r.sieves.half_mm, 6.25);
  EXPECT_DOUBLE_EQ(r.sieves.pcs_mm, 2.36);
  EXPECT_DOUBLE_EQ(r.sieves.scs_mm, 0.6);
  EXPECT_DOUBLE_EQ(r.sieves.tcs_mm, 0.15);
  EXPECT_NEAR(r.ca, 0.871860, 5e-6);  // tolerance: the 6-digit hand value
  EXPECT_NEAR(*r.faCoarse, 0.5, 1e-12);
  EXPECT_NEAR(*r.faFine, 9.0 / 19.0, 1e-12);
}

TEST(MixBailey, FineRatiosAbsentWhenGradationStopsAtCutoff) {
  const Gradation g({25, 19, 12.5, 9.5, 4.75, 2.36}, {100, 95, 80, 68, 42, 26});
  const BaileyRatios r = baileyRatios(g);
  EXPECT_NEAR(r.ca, 0.8125, 1e-12);
  EXPECT_FALSE(r.faCoarse.has_value());
  EXPECT_FALSE(r.faFine.has_value());
}

TEST(MixBailey, GradationBuiltToTargetCaRatio) {
  const Gradation base = superpave19();
  const BaileyRatios before = baileyRatios(base);
  for (double target : {0.1, 0.4, 0.7, 1.0}) {
    const Gradation g = gradationForCaRatio(base, target);
    const BaileyRatios r = baileyRatios(g);
    EXPECT_NEAR(r.ca, target, 1e-12) << target;
    EXPECT_NEAR(*r.faCoarse, *before.faCoarse, 1e-12);  // fine part scaled, ratios kept
    EXPECT_NEAR(*r.faFine, *before.faFine, 1e-12);
    EXPECT_DOUBLE_EQ(g.percentPassing(12.5), 80.0);  // coarser than the half sieve: untouched
    EXPECT_FALSE(checkGradation(g.sieves_mm(), g.passing_pct()).has_value());  // still monotone
  }
  // CA 0.1 by hand: P_PCS = 68 − 0.1·32 = 64.8; P_2.36 = 26·64.8/42 = 40.114.
  EXPECT_NEAR(gradationForCaRatio(base, 0.1).percentPassing(2.36), 26.0 * 64.8 / 42.0, 1e-12);
  EXPECT_THROW(gradationForCaRatio(base, 2.5), InputError);  // P_PCS would be negative
}

}  // namespace
}  // namespace hmadem::mix
