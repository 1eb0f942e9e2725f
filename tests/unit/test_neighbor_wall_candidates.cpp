// The wall broad phase against brute force: findWallCandidates returns exactly the (sphere, wall)
// pairs whose sphere, inflated by the reach, touches the wall, in (sphere, wall) order. The brute
// force measures the distance to each surface by hand (a tilted plane; the inner face of a
// tilted cylinder mold with its rim circles), independently of the walls' own contact code.
// Tolerance: none, the candidate lists are compared for equality (random centres fall on a
// boundary with probability zero). Polydisperse spheres, 10:1 in diameter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hmadem/core/particles.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/neighbor/wall_candidates.hpp"

namespace hmadem {
namespace {

constexpr double kMoldRadius = 0.05;  // m
constexpr double kMoldHeight = 0.08;  // m
const Vec3 kBase(0.01, -0.02, 0.005);
const Vec3 kAxis = Vec3(0.1, 0.2, 1.0).normalized();
const Vec3 kPlanePoint(0.0, 0.0, 0.02);
const Vec3 kPlaneNormal = Vec3(0.3, -0.2, 1.0).normalized();

// Spheres of 2.36 to 23.6 mm in diameter (log-uniform) around the mold, some outside it, some
// beyond its ends, some below the plane.
Particles spheres(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 1.18e-3 * std::pow(10.0, unit(rng));
    const double rho = 1.2 * kMoldRadius * std::sqrt(unit(rng));
    const double angle = 2.0 * M_PI * unit(rng);
    const double z = -0.2 * kMoldHeight + 1.4 * kMoldHeight * unit(rng);
    p.addSphere(Vec3(rho * std::cos(angle), rho * std::sin(angle), z) + kBase, r, 2650.0);
  }
  return p;
}

// Distance from c to the plane, positive on the open side (a centre below is still in contact).
double planeDistance(const Vec3& c) {
  return (c - kPlanePoint).dot(kPlaneNormal);
}

// Distance from c to the mold's inner face: between the ends R − ρ (negative outside the mold,
// which is solid there); beyond an end, the distance to the rim circle.
double moldDistance(const Vec3& c) {
  const Vec3 x = c - kBase;
  const double along = x.dot(kAxis);
  const double rho = (x - along * kAxis).norm();
  if (along >= 0.0 && along <= kMoldHeight) return kMoldRadius - rho;
  const double beyond = along < 0.0 ? -along : along - kMoldHeight;
  return std::hypot(rho - kMoldRadius, beyond);
}

std::vector<WallCandidate> bruteForce(const Particles& p, double reach) {
  std::vector<WallCandidate> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i] + reach;
    const auto particle = static_cast<std::uint32_t>(i);
    if (planeDistance(p.position[i]) < r) out.push_back({particle, 0});
    if (moldDistance(p.position[i]) < r) out.push_back({particle, 1});
  }
  return out;
}

std::vector<Wall> walls() {
  return {makePlane(kPlanePoint, kPlaneNormal, "floor"),
          makeCylinderMold(kMoldRadius, kMoldHeight, kBase, kAxis, "mold")};
}

TEST(WallCandidates, FindExactlyTheSpheresWithinReachOfAPlaneAndACylinder) {
  // 3000 spheres: above the parallel threshold (core/parallel.hpp), so the threads' lists are
  // joined; 500: one thread.
  for (const std::size_t n : {std::size_t{500}, std::size_t{3000}}) {
    for (const double reach : {0.0, 3.5e-4, 2.0e-3}) {
      SCOPED_TRACE(testing::Message() << n << " spheres, reach " << reach << " m");
      const Particles p = spheres(n, 7 + n);
      const std::vector<WallCandidate> expected = bruteForce(p, reach);
      const std::vector<WallCandidate> found = findWallCandidates(p, walls(), reach);
      // Both walls near enough of the spheres, and far enough of the rest, to test something.
      const auto onWall = [&](std::uint32_t w) {
        return std::count_if(expected.begin(), expected.end(),
                             [&](const WallCandidate& c) { return c.wall == w; });
      };
      ASSERT_GT(onWall(0), 10);
      ASSERT_GT(onWall(1), 10);
      std::vector<bool> near(n, false);
      for (const WallCandidate& c : expected) near[c.particle] = true;
      ASSERT_GT(std::count(near.begin(), near.end(), false), 10);
      EXPECT_EQ(found.size(), expected.size());
      EXPECT_TRUE(found == expected);
      EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
    }
  }
}

TEST(WallCandidates, NoWallsNoCandidates) {
  EXPECT_TRUE(findWallCandidates(spheres(100, 1), {}, 1e-3).empty());
}

}  // namespace
}  // namespace hmadem
