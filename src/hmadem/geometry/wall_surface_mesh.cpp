#include "hmadem/geometry/wall_surface_mesh.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace hmadem {
namespace {

using Facets = std::vector<std::array<Vec3, 3>>;

// Rectangle p, p + u, p + u + w, p + w as two triangles with normal u × w.
void addQuad(Facets& f, const Vec3& p, const Vec3& u, const Vec3& w) {
  f.push_back({p, p + u, p + u + w});
  f.push_back({p, p + u + w, p + w});
}

Facets localFacets(const PlaneWall&, const WallSurfaceOptions& o) {
  const double h = o.planeHalfSize_m;
  Facets f;
  addQuad(f, Vec3(-h, -h, 0), Vec3(2 * h, 0, 0), Vec3(0, 2 * h, 0));
  return f;
}

Facets localFacets(const PlateWall& s, const WallSurfaceOptions&) {
  Facets f;
  addQuad(f, Vec3(-s.halfLengthX, -s.halfWidthY, 0), Vec3(2 * s.halfLengthX, 0, 0),
          Vec3(0, 2 * s.halfWidthY, 0));
  return f;
}

Facets localFacets(const CylinderWall& s, const WallSurfaceOptions& o) {
  Facets f;
  const int n = std::max(3, o.cylinderSegments);
  for (int k = 0; k < n; ++k) {
    const double a0 = 2 * kPi * k / n, a1 = 2 * kPi * (k + 1) / n;
    const Vec3 p0(s.radius * std::cos(a0), s.radius * std::sin(a0), 0.0);
    const Vec3 p1(s.radius * std::cos(a1), s.radius * std::sin(a1), 0.0);
    addQuad(f, p0, Vec3(0, 0, s.height), p1 - p0);  // normal toward the axis
  }
  return f;
}

Facets localFacets(const BoxWall& s, const WallSurfaceOptions&) {
  const double hx = 0.5 * s.lengthX, hy = 0.5 * s.widthY, H = s.height;
  const Vec3 X(s.lengthX, 0, 0), Y(0, s.widthY, 0), Z(0, 0, H);
  Facets f;  // every face wound with its normal into the box
  addQuad(f, Vec3(-hx, -hy, 0), X, Y);
  addQuad(f, Vec3(-hx, -hy, 0), Y, Z);
  addQuad(f, Vec3(hx, -hy, 0), Z, Y);
  addQuad(f, Vec3(-hx, -hy, 0), Z, X);
  addQuad(f, Vec3(-hx, hy, 0), X, Z);
  return f;
}

Facets localFacets(const MeshWall& s, const WallSurfaceOptions&) {
  Facets f;
  const auto& v = s.mesh->vertices();
  for (const TriangleIndices& t : s.mesh->triangles()) f.push_back({v[t[0]], v[t[1]], v[t[2]]});
  return f;
}

}  // namespace

TriangleMesh wallSurfaceMesh(const Wall& wall, const WallSurfaceOptions& options) {
  Facets facets = std::visit([&](const auto& s) { return localFacets(s, options); }, wall.shape);
  for (auto& facet : facets) {
    for (Vec3& p : facet) p = wall.pose.toWorld(p);
  }
  return TriangleMesh::fromFacets(facets);
}

}  // namespace hmadem
