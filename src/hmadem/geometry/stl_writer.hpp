#pragma once
// STL export of a mesh (walls for ParaView, test fixtures). ASCII is written with 17 significant
// digits, so it reads back to the same doubles; binary stores 32-bit floats (about 7 digits).

#include <filesystem>
#include <string>

#include "hmadem/geometry/triangle_mesh.hpp"

namespace hmadem {

enum class StlFormat { Ascii, Binary };

// Coordinates are divided by metresPerUnit (1e-3 writes mm). Throws std::runtime_error when the
// file cannot be written.
void writeStl(const TriangleMesh& mesh, const std::filesystem::path& file, StlFormat format,
              double metresPerUnit = 1.0, const std::string& solidName = "hmadem");

}  // namespace hmadem
