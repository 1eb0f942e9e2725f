#include "hmadem/analysis/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>

#include "hmadem/core/error.hpp"

namespace hmadem::analysis {

double correlationPValue(double r, std::size_t n) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (n < 3 || std::isnan(r)) return nan;
  const double magnitude = std::min(std::abs(r), 1.0);
  if (magnitude == 1.0) return 0.0;
  const double degrees = static_cast<double>(n - 2);
  const double t = magnitude * std::sqrt(degrees / (1.0 - magnitude * magnitude));
  const boost::math::students_t distribution(degrees);
  return 2.0 * boost::math::cdf(boost::math::complement(distribution, t));
}

Correlation pearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) {
    throw InputError(
        {"", "", std::nullopt, "as many values of y as of x"},
        std::to_string(x.size()) + " values of x, " + std::to_string(y.size()) + " of y");
  }
  if (x.size() < 2) {
    throw InputError({"", "", std::nullopt, ">= 2 pairs"},
                     "correlation of " + std::to_string(x.size()) + " pairs");
  }
  const double count = static_cast<double>(x.size());
  const double meanX = std::accumulate(x.begin(), x.end(), 0.0) / count;
  const double meanY = std::accumulate(y.begin(), y.end(), 0.0) / count;
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - meanX;
    const double dy = y[i] - meanY;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  Correlation c;
  c.n = x.size();
  c.cross_products = sxy;
  c.covariance = sxy / (count - 1.0);
  c.pearson_r = sxx > 0.0 && syy > 0.0 ? std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0)
                                       : std::numeric_limits<double>::quiet_NaN();
  c.p_two_tailed = correlationPValue(c.pearson_r, c.n);
  return c;
}

std::vector<std::vector<Correlation>> correlationTable(
    const std::vector<std::vector<double>>& variables) {
  std::vector<std::vector<Correlation>> table(variables.size(),
                                              std::vector<Correlation>(variables.size()));
  for (std::size_t i = 0; i < variables.size(); ++i) {
    for (std::size_t j = i; j < variables.size(); ++j) {
      table[i][j] = pearsonCorrelation(variables[i], variables[j]);
      table[j][i] = table[i][j];
    }
  }
  return table;
}

}  // namespace hmadem::analysis
