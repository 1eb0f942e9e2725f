#include "hmadem/analysis/compaction_misfit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hmadem::analysis {

CompactionMisfit compactionMisfit(const std::vector<double>& cycles,
                                  const std::vector<double>& gmm_pct,
                                  const std::vector<double>& labCycles,
                                  const std::vector<double>& lab_gmm_pct) {
  CompactionMisfit misfit;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double sumSquares = 0.0;
  const std::size_t n = std::min(cycles.size(), gmm_pct.size());
  for (std::size_t k = 0; k < labCycles.size() && k < lab_gmm_pct.size(); ++k) {
    const double x = labCycles[k];
    double value = nan;
    if (n > 0 && x >= cycles.front() && x <= cycles[n - 1]) {
      // First row past x; the row before it is the last one at or below x.
      const auto upper = std::upper_bound(cycles.begin(), cycles.begin() + n, x);
      const std::size_t hi = static_cast<std::size_t>(upper - cycles.begin());
      const std::size_t lo = hi - 1;
      if (cycles[lo] == x || hi == n) {
        value = gmm_pct[lo];
      } else {
        const double f = (x - cycles[lo]) / (cycles[hi] - cycles[lo]);
        value = gmm_pct[lo] + f * (gmm_pct[hi] - gmm_pct[lo]);
      }
    }
    misfit.virtual_gmm_pct.push_back(value);
    if (std::isfinite(value)) {
      sumSquares += (value - lab_gmm_pct[k]) * (value - lab_gmm_pct[k]);
      ++misfit.covered;
    }
  }
  misfit.rms_gmm_pct =
      misfit.covered > 0 ? std::sqrt(sumSquares / static_cast<double>(misfit.covered)) : nan;
  return misfit;
}

}  // namespace hmadem::analysis
