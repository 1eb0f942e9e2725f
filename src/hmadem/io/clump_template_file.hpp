#pragma once
// A clump template from a file: a CSV with columns x, y, z, r (sphere centres and radii in any
// one length unit, e.g. from a scanned aggregate). The template is centred, turned to its
// principal axes and scaled to D_e = 1 (geometry/clump_shape.hpp), so the unit does not matter.

#include <string>

#include "hmadem/geometry/clump_shape.hpp"

namespace hmadem::io {

// Throws InputError naming the file, line and column for a missing column, a radius ≤ 0 or an
// empty file.
ClumpShape readClumpShape(const std::string& path);

}  // namespace hmadem::io
