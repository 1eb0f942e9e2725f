#include "hmadem/io/clump_template_file.hpp"

#include <filesystem>

#include "hmadem/core/error.hpp"
#include "hmadem/io/csv_reader.hpp"

namespace hmadem::io {

ClumpShape readClumpShape(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  const auto& x = table.column("x");
  const auto& y = table.column("y");
  const auto& z = table.column("z");
  const auto& r = table.column("r");
  if (table.rows() == 0) {  // a header (and comments) without a sphere: found by fuzzing
    throw InputError({path, "", std::nullopt, "at least one row x, y, z, r"},
                     "the clump template has no spheres");
  }
  std::vector<Vec3> centres;
  std::vector<double> radii;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    if (!(r[row] > 0.0)) {
      throw InputError({path, "r", table.lineOf(row), "> 0"}, "sphere radius is not positive");
    }
    centres.emplace_back(x[row], y[row], z[row]);
    radii.push_back(r[row]);
  }
  return makeClumpShape(std::filesystem::path(path).stem().string(), centres, radii);
}

}  // namespace hmadem::io
