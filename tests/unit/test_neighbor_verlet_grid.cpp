// The Verlet grid against brute force: on random polydisperse spheres (10:1 in diameter, as in a
// 2.36–25 mm mixture) the list holds exactly the pairs whose centres are closer than
// r_i + r_j + contactReach + skin, each once, sorted by (i, j). Tolerance: none, the sets are
// compared for equality (the brute force uses the grid's own squared-distance test, and random
// positions fall on the boundary with probability zero). The skin trigger: needsRebuild turns
// true once a particle has moved more than half the skin, not before.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "hmadem/neighbor/verlet_grid.hpp"

namespace hmadem {
namespace {

struct Spheres {
  std::vector<Vec3> position;
  std::vector<double> radius;
};

// n spheres with log-uniform diameters from d to 10 d (both ends present), centres uniform in a
// cube sized so that each sphere has a few neighbours; overlaps are allowed (the grid must not
// care).
Spheres polydisperse(std::size_t n, double rMin, double side, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Spheres s;
  for (std::size_t i = 0; i < n; ++i) {
    double r = rMin * std::pow(10.0, unit(rng));
    if (i == 0) r = rMin;
    if (i == 1) r = 10.0 * rMin;
    s.radius.push_back(r);
    s.position.push_back(side * Vec3(unit(rng), unit(rng), unit(rng)));
  }
  return s;
}

std::vector<ParticlePair> bruteForce(const Spheres& s, double skin, double contactReach) {
  std::vector<ParticlePair> pairs;
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    for (std::size_t j = i + 1; j < s.position.size(); ++j) {
      const double reach = s.radius[i] + s.radius[j] + contactReach + skin;
      if ((s.position[i] - s.position[j]).squaredNorm() < reach * reach) {
        pairs.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
      }
    }
  }
  return pairs;  // already sorted by (i, j)
}

void expectSamePairs(const std::vector<ParticlePair>& grid,
                     const std::vector<ParticlePair>& brute) {
  ASSERT_FALSE(brute.empty());
  EXPECT_EQ(grid.size(), brute.size());
  // Report the first few differences by name rather than one unreadable vector comparison.
  std::size_t shown = 0;
  std::size_t a = 0;
  std::size_t b = 0;
  while ((a < grid.size() || b < brute.size()) && shown < 5) {
    if (b == brute.size() || (a < grid.size() && grid[a] < brute[b])) {
      ADD_FAILURE() << "extra pair (" << grid[a].i << ", " << grid[a].j << ")";
      ++a;
      ++shown;
    } else if (a == grid.size() || brute[b] < grid[a]) {
      ADD_FAILURE() << "missing pair (" << brute[b].i << ", " << brute[b].j << ")";
      ++b;
      ++shown;
    } else {
      ++a;
      ++b;
    }
  }
  EXPECT_TRUE(grid == brute);  // same pairs, each once, in the same (sorted) order
}

struct Case {
  const char* name;
  std::size_t count;
  VerletGridSettings settings;
  double contactReach;
};

TEST(VerletGrid, FindsExactlyThePairsWithinReachOfPolydisperseSpheres) {
  const double rMin = 1.18e-3;  // half of 2.36 mm; the largest is 11.8 mm (half of 23.6 mm)
  const Case cases[] = {
      {"automatic skin and cells", 1500, {}, 0.0},
      {"mastic films reach 0.2 mm", 1500, {}, 2.0e-4},
      // A cell of the smallest diameter: a large sphere covers ~10³ cells, so its pairs are seen
      // from many cells and must still be kept once.
      {"small cells", 1500, {0.2 * rMin, 2.0 * rMin}, 0.0},
      // Above the parallel threshold (core/parallel.hpp): the threads' lists are joined in order.
      {"many spheres", 4000, {}, 1.0e-4},
  };
  std::uint64_t seed = 3;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const double side = 12.0 * rMin * std::cbrt(static_cast<double>(c.count));
    const Spheres s = polydisperse(c.count, rMin, side, seed++);
    VerletGrid grid(c.settings);
    std::vector<ParticlePair> pairs;
    grid.build(s.position, s.radius, pairs, c.contactReach);
    if (c.settings.skin_m > 0.0) {
      EXPECT_EQ(grid.skin(), c.settings.skin_m);
    } else {
      EXPECT_DOUBLE_EQ(grid.skin(), 0.3 * rMin);  // the automatic skin: 0.3 × smallest radius
    }
    expectSamePairs(pairs, bruteForce(s, grid.skin(), c.contactReach));
  }
}

TEST(VerletGrid, RebuildIsDueOnlyOnceAParticleMovedMoreThanHalfTheSkin) {
  const Spheres s = polydisperse(300, 1.18e-3, 0.05, 17);
  VerletGrid grid;
  std::vector<Vec3> position = s.position;
  EXPECT_TRUE(grid.needsRebuild(position));  // no list yet
  std::vector<ParticlePair> pairs;
  grid.build(position, s.radius, pairs);
  EXPECT_EQ(grid.builds(), 1u);
  EXPECT_FALSE(grid.needsRebuild(position));
  EXPECT_EQ(grid.maxDisplacement(position), 0.0);

  const double skin = grid.skin();
  const Vec3 direction = Vec3(1.0, -2.0, 0.5).normalized();
  const std::size_t moving = 123;
  // Every particle drifts a little, one moves the most: the largest displacement decides.
  for (std::size_t i = 0; i < position.size(); ++i) position[i] += 0.1 * skin * direction;
  position[moving] = s.position[moving] + 0.49 * skin * direction;
  EXPECT_NEAR(grid.maxDisplacement(position), 0.49 * skin, 1e-12 * skin);
  EXPECT_FALSE(grid.needsRebuild(position));

  position[moving] = s.position[moving] + 0.51 * skin * direction;
  EXPECT_NEAR(grid.maxDisplacement(position), 0.51 * skin, 1e-12 * skin);
  EXPECT_TRUE(grid.needsRebuild(position));

  // After the rebuild the displacement counts from the new positions.
  grid.build(position, s.radius, pairs);
  EXPECT_EQ(grid.builds(), 2u);
  EXPECT_FALSE(grid.needsRebuild(position));

  // A particle more or less always asks for a new list.
  position.push_back(Vec3::Zero());
  EXPECT_TRUE(grid.needsRebuild(position));
}

}  // namespace
}  // namespace hmadem
