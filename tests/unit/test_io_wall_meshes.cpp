// Display meshes of analytic walls against closed forms: the vertices of a cylinder lie on it
// (relative 1e-14, a few roundings of cos/sin), its facets have the area of a regular prism,
// 2 n R H sin(pi / n) (relative 1e-12), and every normal points to the axis (the mold inside).

#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/io/wall_meshes.hpp"

namespace hmadem::io {
namespace {

double area(const WallMesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  const Vec3& a = m.vertices[tri[0]];
  return 0.5 * (m.vertices[tri[1]] - a).cross(m.vertices[tri[2]] - a).norm();
}

TEST(WallMeshes, CylinderIsARegularPrismFacingItsAxis) {
  const Vec3 base(0.01, -0.02, 0.0);
  const Vec3 axis = Vec3(0.0, 0.02, 1.0).normalized();  // a tilted gyratory mold
  const double radius = 0.075, height = 0.17;
  const int n = 48;
  const WallMesh mesh = cylinderMesh(base, axis, radius, height, n);
  ASSERT_EQ(mesh.vertices.size(), 2u * n);
  ASSERT_EQ(mesh.triangles.size(), 2u * n);
  for (const Vec3& p : mesh.vertices) {
    const Vec3 d = p - base;
    const double along = d.dot(axis);
    EXPECT_NEAR((d - along * axis).norm(), radius, 1e-14 * radius);
    EXPECT_TRUE(std::abs(along) < 1e-15 || std::abs(along - height) < 1e-14 * height);
  }
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    total += area(mesh, t);
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3 normal = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
    const Vec3 centroid = (a + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    const Vec3 toAxis = base + (centroid - base).dot(axis) * axis - centroid;
    EXPECT_GT(normal.dot(toAxis), 0.0) << "triangle " << t;
  }
  EXPECT_NEAR(total, 2.0 * n * radius * height * std::sin(kPi / n), 1e-12 * total);
}

TEST(WallMeshes, RectangleAndAppend) {
  WallMesh plate = rectangleMesh(Vec3(0, 0, 0.1), Vec3(0.05, 0, 0), Vec3(0, 0.03, 0));
  EXPECT_NEAR(area(plate, 0) + area(plate, 1), 4 * 0.05 * 0.03, 1e-17);
  const WallMesh other = rectangleMesh(Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0, 0.01, 0));
  plate.append(other);
  ASSERT_EQ(plate.vertices.size(), 8u);
  EXPECT_EQ(plate.triangles[3], (std::array<std::uint32_t, 3>{4, 6, 7}));
  EXPECT_EQ(plate.view().triangles.size(), 4u);
}

}  // namespace
}  // namespace hmadem::io
