#include "hmadem/analysis/specimen_bounds.hpp"

#include "hmadem/core/error.hpp"
#include "hmadem/core/types.hpp"

namespace hmadem::analysis {
namespace {

void requirePositive(double value_m, const std::string& key, const std::string& source) {
  if (!(value_m > 0.0)) {
    throw InputError({source, key, std::nullopt, "> 0"},
                     "specimen size is " + std::to_string(value_m * 1e3) + " mm");
  }
}

}  // namespace

double SpecimenBounds::sectionArea_m2() const {
  if (shape == SpecimenShape::cylinder) return kPi * diameter_m * diameter_m / 4.0;
  return length_m * width_m;
}

void checkSpecimenBounds(const SpecimenBounds& bounds, const std::string& source) {
  if (bounds.shape == SpecimenShape::cylinder) {
    requirePositive(bounds.diameter_m, "diameter_mm", source);
  } else {
    requirePositive(bounds.length_m, "length_mm", source);
    requirePositive(bounds.width_m, "width_mm", source);
  }
  requirePositive(bounds.height_m, "height_mm", source);
}

}  // namespace hmadem::analysis
