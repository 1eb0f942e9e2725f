#include "hmadem/geometry/mesh_wall.hpp"

#include <algorithm>
#include <cmath>

#include "hmadem/geometry/triangle_closest_point.hpp"

namespace hmadem {
namespace {

TriangleClosestPoint closestOn(const TriangleMesh& mesh, std::uint32_t t, const Vec3& p) {
  const TriangleIndices& tri = mesh.triangles()[t];
  const auto& v = mesh.vertices();
  return closestPointOnTriangle(p, v[tri[0]], v[tri[1]], v[tri[2]]);
}

bool hasVertex(const TriangleIndices& tri, std::uint32_t v) {
  return tri[0] == v || tri[1] == v || tri[2] == v;
}

// Whether triangle t, whose closest point to `centre` lies on an edge or vertex at squared
// distance d2, owns that contact: no triangle sharing the feature is closer, and among the
// equally close ones (the same point seen from both sides of an edge) t is the face or, when
// none is a face, the lowest index. `tie` absorbs rounding of the same point computed twice.
bool ownsFeatureContact(const TriangleMesh& mesh, std::uint32_t t, TriangleFeature feature,
                        const Vec3& centre, double d2, double tie) {
  const TriangleIndices& tri = mesh.triangles()[t];
  std::uint32_t first = 0, second = 0;
  bool edge = true;
  switch (feature) {
    case TriangleFeature::EdgeAB:
      first = tri[0], second = tri[1];
      break;
    case TriangleFeature::EdgeBC:
      first = tri[1], second = tri[2];
      break;
    case TriangleFeature::EdgeCA:
      first = tri[2], second = tri[0];
      break;
    case TriangleFeature::VertexA:
      first = tri[0], edge = false;
      break;
    case TriangleFeature::VertexB:
      first = tri[1], edge = false;
      break;
    case TriangleFeature::VertexC:
      first = tri[2], edge = false;
      break;
    case TriangleFeature::Face:
      return true;
  }
  for (std::uint32_t u : mesh.trianglesAtVertex(first)) {
    if (u == t || (edge && !hasVertex(mesh.triangles()[u], second))) continue;
    const TriangleClosestPoint other = closestOn(mesh, u, centre);
    const double otherD2 = (centre - other.point).squaredNorm();
    if (otherD2 < d2 - tie) return false;  // not a local minimum of the distance
    if (otherD2 <= d2 + tie && (other.feature == TriangleFeature::Face || u < t)) return false;
  }
  return true;
}

}  // namespace

int MeshWall::collectContacts(const Vec3& c, double radius, ContactBuffer& out) const {
  const TriangleMesh& m = *mesh;
  const double r2 = radius * radius;
  const double tie = 1e-10 * r2;  // squared-distance rounding of one point computed twice
  int count = 0;
  m.grid().forEachTriangleNear(c, radius, [&](std::uint32_t t) {
    // Most candidates from the grid are out of reach of the triangle's plane: a dot product
    // rejects them before the closest-point search.
    const double height = m.normals()[t].dot(c - m.vertices()[m.triangles()[t][0]]);
    if (height >= radius || height <= -radius) return;
    const TriangleClosestPoint cp = closestOn(m, t, c);
    const Vec3 d = c - cp.point;
    const double d2 = d.squaredNorm();
    if (d2 >= r2) return;
    if (!ownsFeatureContact(m, t, cp.feature, c, d2, tie)) return;
    const double distance = std::sqrt(d2);
    // Centre on the surface: the triangle's own normal is the only direction left.
    const Vec3 normal = distance > 0.0 ? Vec3(d / distance) : m.normals()[t];
    const WallContactPoint contact{normal, cp.point, radius - distance, t};
    if (count < kMaxContacts) {
      out[static_cast<std::size_t>(count++)] = contact;
      return;
    }
    auto shallowest = std::min_element(
        out.begin(), out.end(), [](const auto& a, const auto& b) { return a.overlap < b.overlap; });
    if (shallowest->overlap < contact.overlap) *shallowest = contact;
  });
  if (count <= 1) return count;

  // Merge regions: deepest first (ties by triangle index, so the order is reproducible), each
  // contact absorbed by a deeper kept one whose normal is within the merge angle.
  const auto end = out.begin() + count;
  std::sort(out.begin(), end, [](const WallContactPoint& a, const WallContactPoint& b) {
    return a.overlap != b.overlap ? a.overlap > b.overlap : a.feature < b.feature;
  });
  const double cosMerge = std::cos(mergeAngle_rad);
  int kept = 0;
  for (int i = 0; i < count; ++i) {
    const auto& candidate = out[static_cast<std::size_t>(i)];
    bool merged = false;
    for (int j = 0; j < kept && !merged; ++j) {
      merged = out[static_cast<std::size_t>(j)].normal.dot(candidate.normal) >= cosMerge;
    }
    if (!merged) out[static_cast<std::size_t>(kept++)] = candidate;
  }
  return kept;
}

}  // namespace hmadem
