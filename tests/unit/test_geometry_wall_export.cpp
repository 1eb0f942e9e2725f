// Walls exported as world-frame triangles: areas against the closed forms and vertices on the
// posed surface, so that what ParaView shows is where the engine's walls are.
#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/geometry/wall_surface_mesh.hpp"

namespace hmadem {
namespace {

double area(const TriangleMesh& m) {
  double sum = 0.0;
  for (const auto& t : m.triangles()) {
    const auto& v = m.vertices();
    sum += 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
  }
  return sum;
}

TEST(WallExport, AreasMatchTheClosedForms) {
  // Plate 4 hx hy; open box L W + 2 (L + W) H; the n chords of a cylinder mold n · 2R sin(π/n) · H,
  // which tends to 2πRH.
  const Wall plate = makePlate(Vec3(1, 2, 3), Vec3(0.0, 0.6, 0.8), 0.1, 0.05);
  EXPECT_NEAR(area(wallSurfaceMesh(plate)), 4 * 0.1 * 0.05, 1e-15);  // m²
  const Wall box = makeBox(0.305, 0.075, 0.1);
  EXPECT_NEAR(area(wallSurfaceMesh(box)), 0.305 * 0.075 + 2 * (0.305 + 0.075) * 0.1, 1e-15);
  const Wall mold = makeCylinderMold(0.075, 0.15, Vec3(0, 0, 0.01));
  const int n = 64;
  EXPECT_NEAR(area(wallSurfaceMesh(mold, {n, 0.5})), n * 2 * 0.075 * std::sin(kPi / n) * 0.15,
              1e-14);  // m²
}

TEST(WallExport, VerticesLieOnThePosedSurfaceWithNormalsInward) {
  const Vec3 base(0.3, -0.1, 0.2), axis = Vec3(0.1, 0.0, 1.0).normalized();
  const Wall mold = makeCylinderMold(0.075, 0.15, base, axis);
  const TriangleMesh m = wallSurfaceMesh(mold);
  for (const Vec3& v : m.vertices()) {
    const Vec3 d = v - base;
    const double along = d.dot(axis);
    EXPECT_NEAR((d - along * axis).norm(), 0.075, 1e-12);  // m: on the inner surface
    EXPECT_TRUE(std::abs(along) < 1e-12 || std::abs(along - 0.15) < 1e-12) << along;
  }
  for (std::size_t t = 0; t < m.size(); ++t) {
    const Vec3 mid = (m.vertices()[m.triangles()[t][0]] + m.vertices()[m.triangles()[t][2]]) / 2;
    const Vec3 radial = (mid - base) - (mid - base).dot(axis) * axis;
    EXPECT_LT(m.normals()[t].dot(radial), 0.0);  // facing the specimen, as the contacts do
  }
}

}  // namespace
}  // namespace hmadem
