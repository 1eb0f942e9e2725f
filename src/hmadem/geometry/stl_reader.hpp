#pragma once
// STL import for mesh walls (imported molds, funnels). Both encodings, told apart by content: a
// file whose size is exactly 84 + 50 n bytes for the n its header states is binary (some binary
// exporters also begin with "solid"), otherwise a file that begins with "solid" is ASCII. STL
// carries no unit, so the caller states metres per file unit (1e-3 for the usual mm).

#include <cstdint>
#include <filesystem>

#include "hmadem/geometry/triangle_mesh.hpp"

namespace hmadem {

// The largest STL file read: 1 GiB, about 21 million binary triangles, far beyond any mold or
// funnel (a faceted 150 mm mold has a few thousand); larger files are refused before reading.
inline constexpr std::uintmax_t kMaxStlBytes = std::uintmax_t{1} << 30;

// Throws InputError {file, line where known, expected form} for a missing, unreadable,
// truncated, oversized or malformed file, non-finite coordinates, or a file without a usable
// triangle.
TriangleMesh readStl(const std::filesystem::path& file, double metresPerUnit);

}  // namespace hmadem
