// Pearson correlation, two-tailed p, sums of squares and cross-products, covariance
// (analysis/statistics.hpp), against a hand-computed example and the SPSS tables 7.2–7.6 of the
// founding document.

#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/analysis/statistics.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/core/types.hpp"

namespace hmadem::analysis {
namespace {

TEST(Statistics, HandComputedSmallSample) {
  // x = 1..5, y = 2, 4, 5, 4, 5: x̄ = 3, ȳ = 4, Sxx = 10, Syy = 6, Sxy = 6, r = 6/sqrt(60) =
  // sqrt(0.6) = 0.774597, covariance 6/4 = 1.5, t = r·sqrt(3/(1 − r²)) = sqrt(4.5) = 2.121320.
  // With 3 degrees of freedom Student's t has the closed-form CDF (Abramowitz & Stegun 26.7.3)
  // F(t) = 1/2 + (θ + sinθ·cosθ)/π, θ = atan(t/√3), so p = 1 − 2(θ + sinθ·cosθ)/π = 0.124027.
  const Correlation c = pearsonCorrelation({1, 2, 3, 4, 5}, {2, 4, 5, 4, 5});
  EXPECT_NEAR(c.pearson_r, std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(c.cross_products, 6.0, 1e-14);
  EXPECT_NEAR(c.covariance, 1.5, 1e-14);
  EXPECT_EQ(c.n, 5u);
  const double theta = std::atan(std::sqrt(4.5) / std::sqrt(3.0));
  const double p = 1.0 - 2.0 * (theta + std::sin(theta) * std::cos(theta)) / kPi;
  EXPECT_NEAR(c.p_two_tailed, p, 1e-12);  // Boost's t distribution to near machine precision
  EXPECT_NEAR(c.p_two_tailed, 0.124027, 1e-6);
}

TEST(Statistics, TwoDegreesOfFreedomClosedForm) {
  // ν = 2: F(t) = 1/2 + t/(2·sqrt(2 + t²)), so p = 1 − t/sqrt(2 + t²). N = 4, r = 0.9:
  // t = 0.9·sqrt(2/0.19).
  const double t = 0.9 * std::sqrt(2.0 / 0.19);
  EXPECT_NEAR(correlationPValue(0.9, 4), 1.0 - t / std::sqrt(2.0 + t * t), 1e-13);
  EXPECT_NEAR(correlationPValue(-0.9, 4), correlationPValue(0.9, 4), 1e-15);  // two-tailed
  EXPECT_EQ(correlationPValue(1.0, 4), 0.0);
  EXPECT_TRUE(std::isnan(correlationPValue(0.5, 2)));
}

TEST(Statistics, SignificanceMatchesTheSeedTables) {
  // Tables 7.2–7.6 print r to three decimals and p ("Sig. (2-tailed)") to three decimals; the
  // tolerance covers both roundings (|dp/dr| × 0.0005 + 0.0005, at most 0.0015 here).
  EXPECT_NEAR(correlationPValue(-0.402, 12), 0.196, 0.0015);  // table 7.2, lateral
  EXPECT_NEAR(correlationPValue(-0.384, 12), 0.218, 0.0015);  // table 7.3, lateral
  EXPECT_NEAR(correlationPValue(0.717, 6), 0.108, 0.0015);    // table 7.5, vertical
  EXPECT_NEAR(correlationPValue(0.977, 6), 0.001, 0.0015);    // table 7.5, lateral
  EXPECT_NEAR(correlationPValue(0.837, 6), 0.038, 0.0015);    // table 7.6, lateral
  EXPECT_LT(correlationPValue(-0.894, 12), 0.0005);           // table 7.2 prints .000
}

TEST(Statistics, FactorSumsOfSquaresMatchTheSeedTables) {
  // Three replicates of each level. Table 7.3: heights 160/140/120/100 mm: SS 6000, covariance
  // 545.455. Table 7.4: molds 150/175/125/100 mm: 9375, 852.273. Table 7.2: CA ratios
  // 0.7/0.1/0.4/1.0 (0.4, not the 0.3 of table 7.1, is what gives 1.350), covariance .123.
  const auto replicate = [](std::vector<double> levels) {
    std::vector<double> v;
    for (const double x : levels) v.insert(v.end(), 3, x);
    return v;
  };
  const auto h = replicate({160, 140, 120, 100});
  const Correlation heights = pearsonCorrelation(h, h);
  EXPECT_NEAR(heights.cross_products, 6000.0, 1e-9);
  EXPECT_NEAR(heights.covariance, 545.455, 0.0005);
  EXPECT_NEAR(heights.pearson_r, 1.0, 1e-15);
  const auto d = replicate({150, 175, 125, 100});
  EXPECT_NEAR(pearsonCorrelation(d, d).cross_products, 9375.0, 1e-9);
  EXPECT_NEAR(pearsonCorrelation(d, d).covariance, 852.273, 0.0005);
  const auto ca = replicate({0.7, 0.1, 0.4, 1.0});
  EXPECT_NEAR(pearsonCorrelation(ca, ca).cross_products, 1.350, 1e-12);
  EXPECT_NEAR(pearsonCorrelation(ca, ca).covariance, 0.123, 0.0005);
  // Table 7.5: mold shape coded 0/1, N = 6: SS 1.500, covariance .300.
  const std::vector<double> shape{0, 0, 0, 1, 1, 1};
  EXPECT_NEAR(pearsonCorrelation(shape, shape).cross_products, 1.5, 1e-15);
  EXPECT_NEAR(pearsonCorrelation(shape, shape).covariance, 0.3, 1e-15);
}

TEST(Statistics, TableIsSymmetricWithUnitDiagonal) {
  const std::vector<std::vector<double>> vars{{1, 2, 3, 4}, {2, 1, 4, 3}, {4, 3, 2, 1.5}};
  const auto table = correlationTable(vars);
  ASSERT_EQ(table.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(table[i][i].pearson_r, 1.0, 1e-15);
    EXPECT_EQ(table[i][i].p_two_tailed, 0.0);
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_EQ(table[i][j].pearson_r, table[j][i].pearson_r);
    }
  }
  // x = 1..4 against y = 2, 1, 4, 3: deviations ∓1.5, ∓0.5 against −0.5, −1.5, 1.5, 0.5: Sxy = 3,
  // Sxx = Syy = 5, r = 0.6.
  EXPECT_NEAR(table[0][1].pearson_r, 0.6, 1e-15);
}

TEST(Statistics, MismatchedOrTooFewValuesAreInputErrors) {
  EXPECT_THROW(pearsonCorrelation({1, 2, 3}, {1, 2}), InputError);
  EXPECT_THROW(pearsonCorrelation({1}, {1}), InputError);
  EXPECT_TRUE(std::isnan(pearsonCorrelation({1, 1, 1}, {1, 2, 3}).pearson_r));
}

}  // namespace
}  // namespace hmadem::analysis
