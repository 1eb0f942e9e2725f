#include "hmadem/io/wall_meshes.hpp"

#include <cmath>

namespace hmadem::io {

void WallMesh::append(const WallMesh& other) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

WallMesh cylinderMesh(const Vec3& baseCentre, const Vec3& axis, double radius, double height,
                      int segments) {
  const Vec3 a = axis.normalized();
  // Two unit vectors across the axis.
  const Vec3 u = a.unitOrthogonal();
  const Vec3 v = a.cross(u);
  WallMesh mesh;
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::uint32_t k = 0; k < n; ++k) {
    const double phi = 2.0 * kPi * k / n;
    const Vec3 rim = baseCentre + radius * (std::cos(phi) * u + std::sin(phi) * v);
    mesh.vertices.push_back(rim);               // 2k: bottom
    mesh.vertices.push_back(rim + height * a);  // 2k + 1: top
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % n), t1 = b1 + 1;
    // Normals point to the axis: the inside of a mold is the side the particles see.
    mesh.triangles.push_back({b0, t0, b1});
    mesh.triangles.push_back({b1, t0, t1});
  }
  return mesh;
}

WallMesh rectangleMesh(const Vec3& centre, const Vec3& halfU, const Vec3& halfV) {
  WallMesh mesh;
  mesh.vertices = {centre - halfU - halfV, centre + halfU - halfV, centre + halfU + halfV,
                   centre - halfU + halfV};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

}  // namespace hmadem::io
