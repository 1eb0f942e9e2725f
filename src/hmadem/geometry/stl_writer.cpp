#include "hmadem/geometry/stl_writer.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace hmadem {
namespace {

void putFloat(std::ofstream& out, double value) {
  const auto f = static_cast<float>(value);
  std::array<char, 4> bytes{};
  std::memcpy(bytes.data(), &f, 4);  // STL is little-endian, as every machine we build for
  out.write(bytes.data(), 4);
}

}  // namespace

void writeStl(const TriangleMesh& mesh, const std::filesystem::path& file, StlFormat format,
              double metresPerUnit, const std::string& solidName) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write STL file " + file.string());
  const double toUnit = 1.0 / metresPerUnit;
  const auto& v = mesh.vertices();
  if (format == StlFormat::Ascii) {
    out << "solid " << solidName << '\n';
    for (std::size_t t = 0; t < mesh.size(); ++t) {
      const Vec3& n = mesh.normals()[t];
      out << fmt::format("  facet normal {:.17g} {:.17g} {:.17g}\n    outer loop\n", n.x(), n.y(),
                         n.z());
      for (std::uint32_t i : mesh.triangles()[t]) {
        const Vec3 p = v[i] * toUnit;
        out << fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", p.x(), p.y(), p.z());
      }
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << solidName << '\n';
  } else {
    std::array<char, 80> header{};
    const std::string text = "binary STL from hmadem: " + solidName;
    std::memcpy(header.data(), text.data(), std::min<std::size_t>(text.size(), header.size()));
    out.write(header.data(), header.size());
    const auto count = static_cast<std::uint32_t>(mesh.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (std::size_t t = 0; t < mesh.size(); ++t) {
      for (int a = 0; a < 3; ++a) putFloat(out, mesh.normals()[t][a]);
      for (std::uint32_t i : mesh.triangles()[t]) {
        for (int a = 0; a < 3; ++a) putFloat(out, v[i][a] * toUnit);
      }
      const std::array<char, 2> attribute{};
      out.write(attribute.data(), 2);
    }
  }
  if (!out) throw std::runtime_error("error while writing STL file " + file.string());
}

}  // namespace hmadem
