#pragma once
// Where a virtual specimen is: the interior of its mold between the bottom plate and the top of
// the specimen. A cylinder has its axis on z through x = y = 0; a box (beam) is centred on
// x = y = 0 with its length along x (run-folder contract of summary.json, issue 7). SI units.

#include <string>

namespace hmadem::analysis {

enum class SpecimenShape { cylinder, box };

struct SpecimenBounds {
  SpecimenShape shape = SpecimenShape::cylinder;
  double diameter_m = 0.150;  // cylinder only; Superpave mold by default
  double length_m = 0.0;      // box only, along x
  double width_m = 0.0;       // box only, along y
  double bottom_m = 0.0;      // height of the bottom plate
  double height_m = 0.0;      // top of the specimen minus bottom

  double top_m() const { return bottom_m + height_m; }
  // Horizontal cross-section area of the interior.
  double sectionArea_m2() const;
  double volume_m3() const { return sectionArea_m2() * height_m; }
};

// Throws InputError naming the key (e.g. "diameter_mm") when a size is not positive.
void checkSpecimenBounds(const SpecimenBounds& bounds, const std::string& source);

}  // namespace hmadem::analysis
