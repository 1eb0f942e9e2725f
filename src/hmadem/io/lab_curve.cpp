#include "hmadem/io/lab_curve.hpp"

#include <fmt/format.h>

#include <cmath>

#include "hmadem/core/error.hpp"
#include "hmadem/io/csv_reader.hpp"

namespace hmadem::io {

LabCurve readLabCurve(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  LabCurve curve;
  curve.path = path;
  curve.gyrations = table.column("gyrations");
  curve.gmm_pct = table.column("gmm_pct");
  if (table.rows() == 0) {
    throw InputError({path, "gyrations", std::nullopt, "at least one row"}, "no readings");
  }
  for (std::size_t i = 0; i < table.rows(); ++i) {
    const double n = curve.gyrations[i], g = curve.gmm_pct[i];
    if (!(n >= 0) || std::floor(n) != n) {
      throw InputError({path, "gyrations", table.lineOf(i), "a whole number >= 0"},
                       fmt::format("is {}", n));
    }
    // A laboratory specimen cannot be denser than its maximum specific gravity.
    if (!(g > 0 && g <= 100)) {
      throw InputError({path, "gmm_pct", table.lineOf(i), "0 < gmm_pct <= 100"},
                       fmt::format("is {}", g));
    }
  }
  return curve;
}

}  // namespace hmadem::io
