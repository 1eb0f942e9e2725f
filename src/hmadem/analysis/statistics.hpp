#pragma once
// Bivariate statistics for studies, as the SPSS correlation tables 7.2–7.6 of the founding
// document print them for a factor against the vertical and lateral heterogeneity index:
// Pearson r, two-tailed significance, sums of squares and cross-products, covariance and N.

#include <cstddef>
#include <string>
#include <vector>

namespace hmadem::analysis {

struct Correlation {
  double pearson_r = 0.0;  // NaN when either variable is constant
  double p_two_tailed = 0.0;  // H0: ρ = 0, t = r·sqrt((N−2)/(1−r²)) with N−2 degrees of freedom
  double cross_products = 0.0;  // Σ (x − x̄)(y − ȳ); Σ (x − x̄)² when x is y
  double covariance = 0.0;      // cross_products / (N − 1)
  std::size_t n = 0;
};

// Two-tailed p-value of a sample correlation r over n pairs, from Student's t distribution with
// n − 2 degrees of freedom (Boost.Math). 0 when |r| = 1; NaN when n < 3 or r is NaN.
double correlationPValue(double r, std::size_t n);

// Throws InputError when the sizes differ or fewer than 2 pairs are given.
Correlation pearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y);

// All pairs of the variables, like one SPSS "Correlations" table: entry [i][j] correlates
// variables i and j (the diagonal holds r = 1 and each variable's sum of squares and variance).
std::vector<std::vector<Correlation>> correlationTable(
    const std::vector<std::vector<double>>& variables);

}  // namespace hmadem::analysis
