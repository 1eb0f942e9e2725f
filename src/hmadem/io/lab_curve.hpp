#pragma once
// A laboratory compaction curve, the yardstick of `hmadem report --lab` and `hmadem calibrate
// --lab` (issues 18, 19): a CSV file with the columns `gyrations` and `gmm_pct` (%G_mm from the
// specimen height, as SGC software prints it), one row per reading; replicate specimens as
// repeated rows. Rows are kept in file order.

#include <string>
#include <vector>

namespace hmadem::io {

struct LabCurve {
  std::string path;
  std::vector<double> gyrations;
  std::vector<double> gmm_pct;
};

// Throws InputError naming the file, the line and the column for a missing column, a negative
// or fractional gyration count, or a %G_mm outside (0, 100].
LabCurve readLabCurve(const std::string& path);

}  // namespace hmadem::io
