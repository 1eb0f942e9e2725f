#pragma once
// Quality of a least-squares fit, reported with every fitted parameter set.

#include <cstddef>
#include <vector>

namespace hmadem::rheology {

struct FitStatistics {
  std::size_t points = 0;
  std::size_t parameters = 0;
  double rSquared = 0.0;             // 1 − SS_res/SS_tot of the fitted quantity
  double residualStdDev = 0.0;       // sqrt(SS_res / (n − p)), the s² that scales the covariance
  bool covarianceAvailable = false;  // false when the Jacobian is rank deficient
  int solverIterations = 0;
};

// R² of `fitted` against `measured`.
inline double rSquared(const std::vector<double>& measured, const std::vector<double>& fitted) {
  double mean = 0.0;
  for (double m : measured) mean += m;
  mean /= static_cast<double>(measured.size());
  double ssRes = 0.0, ssTot = 0.0;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    ssRes += (measured[i] - fitted[i]) * (measured[i] - fitted[i]);
    ssTot += (measured[i] - mean) * (measured[i] - mean);
  }
  return ssTot > 0.0 ? 1.0 - ssRes / ssTot : 1.0;
}

}  // namespace hmadem::rheology
