// Triangle-mesh walls: one contact per true contact region. A tessellated flat or convex surface
// must push like the analytic surface it approximates (one contact, the same overlap), and a
// concave corner must keep one contact per face. References are analytic (plane, box, plate); a
// hand value is reproduced to 1e-12 m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hmadem/geometry/box_wall.hpp"
#include "hmadem/geometry/mesh_wall.hpp"
#include "hmadem/geometry/triangle_closest_point.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

constexpr double kTol = 1e-12;  // m
// Unit normals are (centre − point) / distance: the 1e-17 m rounding of the point is amplified
// by 1/distance for a centre that has almost reached the surface (distance ~ 1e-6 m at worst in
// the random samples), hence 1e-9 rather than 1e-12.
constexpr double kNormalTol = 1e-9;

std::vector<WallContactPoint> contactsOf(const MeshWall& wall, const Vec3& c, double r) {
  std::vector<WallContactPoint> out;
  wall.contacts(c, r, [&](const WallContactPoint& p) { out.push_back(p); });
  return out;
}

MeshWall meshWall(TriangleMesh mesh) {
  return MeshWall{std::make_shared<const TriangleMesh>(std::move(mesh))};
}

// nx × ny squares over [0, lx] × [0, ly] in z = 0, two triangles each; the diagonal alternates
// so that vertices have 4 or 8 triangles around them, as in a real tessellation.
TriangleMesh tessellatedRectangle(int nx, int ny, double lx, double ly) {
  std::vector<Vec3> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) v.emplace_back(lx * i / nx, ly * j / ny, 0.0);
  std::vector<TriangleIndices> t;
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const auto a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        t.push_back({a, b, c});
        t.push_back({a, c, d});
      } else {
        t.push_back({a, b, d});
        t.push_back({b, c, d});
      }
    }
  }
  return TriangleMesh(std::move(v), std::move(t));
}

// Rectangle with corners p, p + u, p + u + w, p + w as n × n squares, appended to a facet list.
void addRectangle(std::vector<std::array<Vec3, 3>>& facets, const Vec3& p, const Vec3& u,
                  const Vec3& w, int n) {
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec3 a = p + u * i / n + w * j / n, b = a + u / n, c = b + w / n, d = a + w / n;
      facets.push_back({a, b, c});
      facets.push_back({a, c, d});
    }
  }
}

TEST(MeshDedupe, SphereOverTheSharedEdgeOfTwoCoplanarTrianglesGivesOnePlaneContact) {
  // One square, two triangles, shared diagonal from (0,0) to (0.1,0.1).
  const MeshWall wall = meshWall(tessellatedRectangle(1, 1, 0.1, 0.1));
  const double r = 0.01, z = 0.006;
  for (double across : {-2e-3, -1e-6, 0.0, 1e-9, 1e-6, 2e-3}) {
    const Vec3 c(0.05 + across, 0.05 - across, z);
    auto p = contactsOf(wall, c, r);
    ASSERT_EQ(p.size(), 1u) << "offset across the edge " << across;
    EXPECT_NEAR(p[0].overlap, r - z, kTol);
    EXPECT_NEAR((p[0].normal - Vec3::UnitZ()).norm(), 0.0, kTol);
    EXPECT_NEAR((p[0].point - Vec3(c.x(), c.y(), 0.0)).norm(), 0.0, kTol);
    // Two-sided: the same from below, with the normal reversed.
    auto below = contactsOf(wall, Vec3(c.x(), c.y(), -z), r);
    ASSERT_EQ(below.size(), 1u);
    EXPECT_NEAR(below[0].overlap, r - z, kTol);
    EXPECT_NEAR((below[0].normal + Vec3::UnitZ()).norm(), 0.0, kTol);
  }
}

TEST(MeshDedupe, TessellatedPlateAnswersLikeAPlaneOverFacesEdgesAndVertices) {
  const double lx = 0.25, ly = 0.2;
  const MeshWall wall = meshWall(tessellatedRectangle(25, 20, lx, ly));  // 1,000 triangles
  ASSERT_EQ(wall.mesh->size(), 1000u);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const double r = 0.002 + 0.0105 * unit(rng);
    double x = r + (lx - 2 * r) * unit(rng), y = r + (ly - 2 * r) * unit(rng);
    if (k % 4 == 1) x = std::round(x / 0.01) * 0.01;  // on a grid line: an edge of two triangles
    if (k % 4 == 2) x = std::round(x / 0.01) * 0.01, y = std::round(y / 0.01) * 0.01;  // vertex
    if (x < r || x > lx - r || y < r || y > ly - r) continue;
    const double z = (unit(rng) - 0.5) * 1.98 * r;
    auto p = contactsOf(wall, Vec3(x, y, z), r);
    ASSERT_EQ(p.size(), 1u) << "x " << x << " y " << y << " z " << z << " r " << r;
    EXPECT_NEAR(p[0].overlap, r - std::abs(z), kTol);
    EXPECT_NEAR(std::abs(p[0].normal.z()), 1.0, kTol);
    ++checked;
  }
  EXPECT_GT(checked, 15000);
}

TEST(MeshDedupe, SphereInAConcaveCornerGetsOneContactPerFace) {
  // Floor z = 0 and side x = 0 meeting along the y axis, each 4 × 4 squares of 25 mm.
  std::vector<std::array<Vec3, 3>> facets;
  addRectangle(facets, Vec3::Zero(), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0), 4);
  addRectangle(facets, Vec3::Zero(), Vec3(0, 0.1, 0), Vec3(0, 0, 0.1), 4);
  const MeshWall wall = meshWall(TriangleMesh::fromFacets(facets));
  const double r = 0.01;
  for (double y : {0.05, 0.025, 0.0375}) {  // over a vertex, an edge, a face of the tessellation
    auto p = contactsOf(wall, Vec3(0.006, y, 0.007), r);
    ASSERT_EQ(p.size(), 2u) << "y " << y;
    std::sort(p.begin(), p.end(), [](auto& a, auto& b) { return a.overlap < b.overlap; });
    EXPECT_NEAR(p[0].overlap, 0.003, kTol);  // floor: 10 − 7 mm
    EXPECT_NEAR((p[0].normal - Vec3::UnitZ()).norm(), 0.0, kTol);
    EXPECT_NEAR(p[1].overlap, 0.004, kTol);  // side: 10 − 6 mm
    EXPECT_NEAR((p[1].normal - Vec3::UnitX()).norm(), 0.0, kTol);
  }
}

TEST(MeshDedupe, TriangulatedOpenBoxAgreesWithTheAnalyticBoxInEdgesAndCorners) {
  const double L = 0.3, W = 0.2, H = 0.1;
  std::vector<std::array<Vec3, 3>> facets;
  const Vec3 o(-L / 2, -W / 2, 0.0);
  addRectangle(facets, o, Vec3(L, 0, 0), Vec3(0, W, 0), 3);                  // bottom
  addRectangle(facets, o, Vec3(0, W, 0), Vec3(0, 0, H), 3);                  // x = −L/2
  addRectangle(facets, o + Vec3(L, 0, 0), Vec3(0, W, 0), Vec3(0, 0, H), 3);  // x = +L/2
  addRectangle(facets, o, Vec3(L, 0, 0), Vec3(0, 0, H), 3);                  // y = −W/2
  addRectangle(facets, o + Vec3(0, W, 0), Vec3(L, 0, 0), Vec3(0, 0, H), 3);  // y = +W/2
  const MeshWall mesh = meshWall(TriangleMesh::fromFacets(facets));
  const BoxWall box{L, W, H};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = 0.01;
  int corners = 0;
  for (int k = 0; k < 5000; ++k) {
    // Inside, biased toward the walls: each coordinate within 1.5 R of a face half the time.
    auto near = [&](double half) {
      const double s = unit(rng) < 0.5 ? -1.0 : 1.0;
      return unit(rng) < 0.5 ? s * (half - 1.5 * r * unit(rng)) : (2 * unit(rng) - 1) * half;
    };
    const Vec3 c(near(L / 2), near(W / 2), unit(rng) < 0.5 ? 1.5 * r * unit(rng) : H / 2);
    std::vector<WallContactPoint> expected;
    box.contacts(c, r, [&](const WallContactPoint& p) { expected.push_back(p); });
    auto got = contactsOf(mesh, c, r);
    ASSERT_EQ(got.size(), expected.size()) << c.transpose();
    auto byOverlap = [](auto& a, auto& b) { return a.overlap < b.overlap; };
    std::sort(got.begin(), got.end(), byOverlap);
    std::sort(expected.begin(), expected.end(), byOverlap);
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_NEAR(got[i].overlap, expected[i].overlap, kTol);
      EXPECT_NEAR((got[i].normal - expected[i].normal).norm(), 0.0, kNormalTol);
    }
    corners += expected.size() == 3;
  }
  EXPECT_GT(corners, 50);  // the sample does reach the three-face corners
}

TEST(MeshDedupe, ClosedCubeSeenFromOutsideGivesOneContactAtTheTrueDistance) {
  const double h = 0.05;  // half side
  std::vector<std::array<Vec3, 3>> facets;
  const Vec3 o = Vec3::Constant(-h), X(2 * h, 0, 0), Y(0, 2 * h, 0), Z(0, 0, 2 * h);
  addRectangle(facets, o, X, Y, 2);
  addRectangle(facets, o + Z, X, Y, 2);
  addRectangle(facets, o, Y, Z, 2);
  addRectangle(facets, o + X, Y, Z, 2);
  addRectangle(facets, o, X, Z, 2);
  addRectangle(facets, o + Y, X, Z, 2);
  const MeshWall wall = meshWall(TriangleMesh::fromFacets(facets));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double r = 0.01;
  int edgesAndCorners = 0, checked = 0;
  for (int k = 0; k < 20000 && checked < 5000; ++k) {
    const Vec3 c = (h + r) * Vec3(unit(rng), unit(rng), unit(rng));
    const Vec3 closest = c.cwiseMax(-h).cwiseMin(h);  // nearest point of the solid cube
    const double distance = (c - closest).norm();
    if (distance == 0.0 || distance >= r) continue;
    auto p = contactsOf(wall, c, r);
    ASSERT_EQ(p.size(), 1u) << c.transpose();
    EXPECT_NEAR(p[0].overlap, r - distance, kTol);
    EXPECT_NEAR((p[0].point - closest).norm(), 0.0, kTol);
    edgesAndCorners += ((c.cwiseAbs().array() > h).count() >= 2);
    ++checked;
  }
  EXPECT_EQ(checked, 5000);
  EXPECT_GT(edgesAndCorners, 500);  // rounded edges and corners are sampled, not only faces
}

TEST(MeshDedupe, PosedTwoTriangleMeshAnswersLikeATwoSidedPlateIncludingRims) {
  std::vector<std::array<Vec3, 3>> facets;
  addRectangle(facets, Vec3(-0.1, -0.05, 0.0), Vec3(0.2, 0, 0), Vec3(0, 0.1, 0), 1);
  Wall mesh = makeMesh(TriangleMesh::fromFacets(facets));
  const Vec3 centre(0.3, -0.2, 1.0), n = Vec3(0.0, -0.6, 0.8), ex(1.0, 0.0, 0.0);
  Wall plate = makePlate(centre, n, ex, 0.1, 0.05, true);
  mesh.pose = plate.pose;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double r = 0.01;
  int touching = 0;
  for (int k = 0; k < 5000; ++k) {
    const Vec3 local(0.115 * unit(rng), 0.065 * unit(rng), 0.012 * unit(rng));
    const Vec3 c = plate.pose.toWorld(local);
    std::vector<WallContactPoint> a, b;
    plate.forEachContact(c, r, [&](const WallContactPoint& p) { a.push_back(p); });
    mesh.forEachContact(c, r, [&](const WallContactPoint& p) { b.push_back(p); });
    ASSERT_EQ(a.size(), b.size()) << local.transpose();
    if (a.empty()) continue;
    ++touching;
    EXPECT_NEAR(a[0].overlap, b[0].overlap, kTol);
    EXPECT_NEAR((a[0].normal - b[0].normal).norm(), 0.0, kNormalTol);
    EXPECT_NEAR((a[0].point - b[0].point).norm(), 0.0, kTol);
  }
  EXPECT_GT(touching, 2000);
}

TEST(TriangleGrid, VisitsEveryTriangleWithinReachExactlyOnce) {
  // A wavy 1,000-triangle height field, so triangles are tilted and span several cells.
  TriangleMesh flat = tessellatedRectangle(25, 20, 0.25, 0.2);
  std::vector<Vec3> v = flat.vertices();
  for (Vec3& p : v) p.z() = 0.01 * std::sin(40.0 * p.x()) * std::cos(30.0 * p.y());
  const TriangleMesh mesh(v, flat.triangles());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> visits(mesh.size());
  for (int k = 0; k < 2000; ++k) {
    const Vec3 c(0.27 * unit(rng) - 0.01, 0.22 * unit(rng) - 0.01, 0.04 * unit(rng) - 0.02);
    const double r = 0.002 + 0.02 * unit(rng);
    std::fill(visits.begin(), visits.end(), 0);
    mesh.grid().forEachTriangleNear(c, r, [&](std::uint32_t t) { ++visits[t]; });
    for (std::uint32_t t = 0; t < mesh.size(); ++t) {
      ASSERT_LE(visits[t], 1);
      const auto& tri = mesh.triangles()[t];
      const Vec3 q = closestPointOnTriangle(c, mesh.vertices()[tri[0]], mesh.vertices()[tri[1]],
                                            mesh.vertices()[tri[2]])
                         .point;
      if ((q - c).norm() < r) {
        ASSERT_EQ(visits[t], 1) << "triangle " << t << " missed";
      }
    }
  }
}

}  // namespace
}  // namespace hmadem
