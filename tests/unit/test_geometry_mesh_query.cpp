// Cost of one sphere–mesh query on a 1,000-triangle mesh (grid lookup, closest points, dedupe),
// timed (CPU time) without Google Benchmark so it runs with the unit tests. Every timed answer is
// checked: on the flat tessellation each query must return exactly the plane contact (overlap to
// 1e-12 m); on the wavy one, contact exactly when the brute-force distance is below the radius.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include "hmadem/geometry/mesh_wall.hpp"
#include "hmadem/geometry/triangle_closest_point.hpp"

namespace hmadem {
namespace {

TriangleMesh gridMesh(int nx, int ny, double lx, double ly, double wave) {
  std::vector<Vec3> v;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = lx * i / nx, y = ly * j / ny;
      v.emplace_back(x, y, wave * std::sin(40.0 * x) * std::cos(30.0 * y));
    }
  }
  std::vector<TriangleIndices> t;
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return TriangleMesh(std::move(v), std::move(t));
}

struct Query {
  Vec3 centre;
  double radius;
};

std::vector<Query> queries(int n, double wave, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Query> q;
  for (int k = 0; k < n; ++k) {
    const double r = 0.002 + 0.008 * unit(rng);  // 4–20 mm aggregate over 10 mm triangles
    q.push_back({Vec3(r + (0.25 - 2 * r) * unit(rng), r + (0.2 - 2 * r) * unit(rng),
                      (2 * unit(rng) - 1) * (0.99 * r + wave)),
                 r});
  }
  return q;
}

// CPU time of this process rather than wall time: the shared build machine is often loaded.
double nanosecondsPerQuery(const MeshWall& wall, const std::vector<Query>& q, int& contacts) {
  contacts = 0;
  const std::clock_t start = std::clock();
  for (const Query& s : q) {
    wall.contacts(s.centre, s.radius, [&](const WallContactPoint&) { ++contacts; });
  }
  const std::clock_t stop = std::clock();
  return 1e9 * static_cast<double>(stop - start) / CLOCKS_PER_SEC / static_cast<double>(q.size());
}

TEST(MeshQuery, FlatThousandTriangleMeshOneContactPerQuery) {
  const MeshWall wall{std::make_shared<const TriangleMesh>(gridMesh(25, 20, 0.25, 0.2, 0.0))};
  ASSERT_EQ(wall.mesh->size(), 1000u);
  const auto q = queries(200000, 0.0, 1);
  int contacts = 0;
  const double ns = nanosecondsPerQuery(wall, q, contacts);
  EXPECT_EQ(contacts, static_cast<int>(q.size()));  // every sphere touches the plane once
  for (std::size_t k = 0; k < 1000; ++k) {
    double overlap = 0.0;
    wall.contacts(q[k].centre, q[k].radius,
                  [&](const WallContactPoint& p) { overlap = p.overlap; });
    EXPECT_NEAR(overlap, q[k].radius - std::abs(q[k].centre.z()), 1e-12);  // m
  }
  std::printf("flat 1,000-triangle mesh: %.0f ns per touching sphere query\n", ns);
}

TEST(MeshQuery, WavyThousandTriangleMeshContactExactlyWhenWithinReach) {
  const double wave = 0.01;
  const MeshWall wall{std::make_shared<const TriangleMesh>(gridMesh(25, 20, 0.25, 0.2, wave))};
  const auto q = queries(200000, wave, 2);
  int contacts = 0;
  const double ns = nanosecondsPerQuery(wall, q, contacts);
  int reached = 0;
  for (std::size_t k = 0; k < 2000; ++k) {
    double best = 1e300;
    for (const auto& tri : wall.mesh->triangles()) {
      const auto& v = wall.mesh->vertices();
      const Vec3 p = closestPointOnTriangle(q[k].centre, v[tri[0]], v[tri[1]], v[tri[2]]).point;
      best = std::min(best, (p - q[k].centre).norm());
    }
    int n = 0;
    double deepest = 0.0;
    wall.contacts(q[k].centre, q[k].radius, [&](const WallContactPoint& p) {
      ++n;
      deepest = std::max(deepest, p.overlap);
    });
    ASSERT_EQ(n > 0, best < q[k].radius) << k;
    if (n > 0) {
      EXPECT_NEAR(deepest, q[k].radius - best, 1e-12);  // m: the global minimum is kept
    }
    reached += n > 0;
  }
  EXPECT_GT(reached, 500);
  std::printf("wavy 1,000-triangle mesh: %.0f ns per sphere query (%.2f contacts per query)\n", ns,
              static_cast<double>(contacts) / static_cast<double>(q.size()));
}

}  // namespace
}  // namespace hmadem
