#include "hmadem/analysis/heterogeneity_index.hpp"

#include <cmath>
#include <limits>
#include <numeric>

namespace hmadem::analysis {

double heterogeneityIndex(const std::vector<double>& airVoids) {
  if (airVoids.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double count = static_cast<double>(airVoids.size());
  const double average = std::accumulate(airVoids.begin(), airVoids.end(), 0.0) / count;
  if (!(average > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  double deviation = 0.0;
  for (const double v : airVoids) deviation += std::abs(v - average);
  return deviation / count / average;
}

}  // namespace hmadem::analysis
