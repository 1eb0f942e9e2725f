#pragma once
// How far a virtual compaction curve lies from a laboratory one (issues 18, 19): the virtual
// %G_mm at each laboratory reading, by linear interpolation between the virtual curve's rows,
// and the root mean square of the differences over the readings the virtual curve covers.

#include <cstddef>
#include <vector>

namespace hmadem::analysis {

struct CompactionMisfit {
  std::vector<double> virtual_gmm_pct;  // at each laboratory reading; NaN outside the curve
  double rms_gmm_pct = 0.0;             // NaN when no reading is covered
  std::size_t covered = 0;              // readings inside the virtual curve's range
};

// `cycles` must be non-decreasing (a curve.csv's cycle column); repeated cycles (several rows
// of one gyration) take the last row's value, the state at the end of that cycle.
CompactionMisfit compactionMisfit(const std::vector<double>& cycles,
                                  const std::vector<double>& gmm_pct,
                                  const std::vector<double>& labCycles,
                                  const std::vector<double>& lab_gmm_pct);

}  // namespace hmadem::analysis
