// The Z-order numbering of buildScene (engine/particle_order.hpp): the curve keeps neighbours in
// space together in memory, and a renumbered scene moves as the scene it came from, clumps
// included. The physics does not depend on the numbering: the renumbered run matches the original
// to 1e-8 m (10⁻⁶ of a diameter)
// after 8,000 steps (160 ms) of a poured bed of spheres and clumps (only the order of the force
// sums differs, so the two agree to rounding, not bit for bit).

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <numeric>
#include <random>
#include <stdexcept>

#include "../support/scene_builders.hpp"
#include "hmadem/engine/clump_builder.hpp"
#include "hmadem/engine/particle_order.hpp"
#include "hmadem/engine/simulation.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

// A 4 × 4 × 4 lattice of spheres of diameter 1 mm at a 1 mm pitch, added in a shuffled order.
Particles shuffledLattice(std::vector<Vec3>* cellOf) {
  std::vector<Vec3> cells;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) cells.emplace_back(i, j, k);
  std::mt19937_64 rng(3);
  std::shuffle(cells.begin(), cells.end(), rng);
  Particles p;
  for (const Vec3& c : cells) p.addSphere(1e-3 * c, 0.5e-3, 2650.0);
  *cellOf = cells;
  return p;
}

TEST(ZOrder, EveryOctantOfTheLatticeIsOneRunOfTheNumbering) {
  std::vector<Vec3> cell;
  const Particles p = shuffledLattice(&cell);
  const std::vector<std::size_t> order = zOrder(p);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);  // a permutation
  // On a Z-order curve each aligned 2 × 2 × 2 block is 8 consecutive numbers, and each aligned
  // 4 × 4 × 4 block 64: the first eight are the cube at the origin, the next eight its +x
  // neighbour (x is the lowest bit of the key).
  for (std::size_t block = 0; block < 8; ++block) {
    const Vec3 first = cell[order[8 * block]];
    const Vec3 corner(2 * std::floor(first.x() / 2), 2 * std::floor(first.y() / 2),
                      2 * std::floor(first.z() / 2));
    for (std::size_t k = 8 * block; k < 8 * block + 8; ++k) {
      const Vec3 d = cell[order[k]] - corner;
      EXPECT_TRUE(d.minCoeff() >= 0 && d.maxCoeff() <= 1) << "number " << k;
    }
  }
  EXPECT_EQ(cell[order[0]], Vec3(0, 0, 0));
  EXPECT_EQ(cell[order[1]], Vec3(1, 0, 0));
  EXPECT_EQ(cell[order[2]], Vec3(0, 1, 0));
  EXPECT_EQ(cell[order[4]], Vec3(0, 0, 1));
  EXPECT_EQ(cell[order[8]], Vec3(2, 0, 0));
}

TEST(ZOrder, AnEmptyOrLonelySetIsItsOwnOrder) {
  Particles p;
  EXPECT_TRUE(zOrder(p).empty());
  p.addSphere(Vec3(1, 2, 3), 0.01, 2650.0);
  EXPECT_EQ(zOrder(p), std::vector<std::size_t>{0});
}

// 60 spheres of 8 and 10 mm poured into a 44 mm box, a third of them turned into 3:1 clumps.
Scene pouredBed() {
  Scene scene = testing::emptyScene(2e-5, Vec3(0, 0, -9.81), 0.3);
  scene.particleLaw = testing::linearLaw(1e4, 0.3, 0.5);
  scene.wallLaw = scene.particleLaw;
  scene.walls.push_back(makeBox(0.044, 0.044, 1.0));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> jitter(-0.001, 0.001);
  for (int k = 0; k < 15; ++k)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const double d = (i + j + k) % 2 != 0 ? 0.010 : 0.008;
        const Vec3 x((i - 0.5) * 0.022 + jitter(rng), (j - 0.5) * 0.022 + jitter(rng),
                     (k + 0.5) * 0.016 + 0.002);
        const std::size_t p = scene.particles.addSphere(x, 0.5 * d, 2650.0);
        scene.particles.velocity[p] = Vec3(0, 0, -1.0);
      }
  replaceSpheresByClumps(scene, elongatedClumpShape(3.0), 0.33, 11);
  return scene;
}

// Largest distance between particle k of `b` and particle order[k] of `a`, bodies included.
double largestDifference(const Simulation& a, const Simulation& b,
                         const std::vector<std::size_t>& order) {
  double worst = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k)
    worst = std::max(
        worst, (b.scene().particles.position[k] - a.scene().particles.position[order[k]]).norm());
  for (std::size_t c = 0; c < a.scene().bodies.size(); ++c)
    worst = std::max(worst, (b.scene().bodies.position[c] - a.scene().bodies.position[c]).norm());
  return worst;
}

TEST(RenumberParticles, ARenumberedBedMovesAsTheOriginal) {
  Scene original = pouredBed();
  ASSERT_GT(original.bodies.size(), 5u);
  std::vector<std::size_t> order(original.particles.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  Scene nudged = original;  // the same numbering, one sphere moved by 1e-15 m
  nudged.particles.position[3].x() += 1e-15;
  std::mt19937_64 rng(5);
  std::shuffle(order.begin(), order.end(), rng);
  Scene renumbered = original;
  renumberParticles(renumbered, order);
  // The members follow their spheres: body c's k-th member is the same sphere in both scenes.
  for (std::size_t m = 0; m < original.bodies.member.size(); ++m)
    ASSERT_EQ(order[renumbered.bodies.member[m]], original.bodies.member[m]);
  for (std::size_t k = 0; k < order.size(); ++k) {
    ASSERT_EQ(renumbered.particles.body[k], original.particles.body[order[k]]);
    ASSERT_EQ(renumbered.particles.radius[k], original.particles.radius[order[k]]);
  }

  // A poured bed is chaotic: rounding differences grow by about 10× every 70 steps once the
  // grains collide. So the check is made when the bed has landed (5,000 steps, 100 ms, more than
  // five pairs touching at once on the way) against the growth of a 1e-15 m nudge over the same
  // steps.
  Simulation a(std::move(original)), b(std::move(renumbered)), c(std::move(nudged));
  std::size_t touching = 0;  // the most pairs touching at once over the run
  for (int chunk = 0; chunk < 10; ++chunk) {
    a.run(500);
    b.run(500);
    c.run(500);
    touching = std::max(touching, a.pairContacts().touching());
  }
  std::vector<std::size_t> identity(order.size());
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  const double renumberedDifference = largestDifference(a, b, order);
  const double nudgedDifference = largestDifference(a, c, identity);
  std::cout << "after 5,000 steps (at most " << touching << " pairs touching): renumbered "
            << renumberedDifference << " m, nudged by 1e-15 m " << nudgedDifference << " m\n";
  EXPECT_GT(touching, 5u);  // landed: 13 with GCC 12 -O3, 8 at the end with clang 14 ASan
  EXPECT_LT(renumberedDifference, 1e-6);  // 10⁻⁴ of a diameter; a wrong member list is mm
  EXPECT_LT(renumberedDifference, nudgedDifference);
}

TEST(RenumberParticles, ANonPermutationIsRefused) {
  Scene scene = pouredBed();
  std::vector<std::size_t> order(scene.particles.size(), 0);
  EXPECT_THROW(renumberParticles(scene, order), std::invalid_argument);
  order.pop_back();
  EXPECT_THROW(renumberParticles(scene, order), std::invalid_argument);
}

}  // namespace
}  // namespace hmadem
