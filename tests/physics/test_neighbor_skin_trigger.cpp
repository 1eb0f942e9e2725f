// The skin trigger inside the DEM cycle (engine/simulation.cpp, updateNeighbours): the pair list
// is rebuilt at the first step at which some particle has moved more than half the skin since the
// last build, and at no other step; a wall's travel renews the wall candidates once a particle's
// and the wall's motion together exceed the skin. Free flight (no gravity, no damping, no
// contact), so a particle moves exactly v·dt a step; the speeds put each trigger half a step
// away from the boundary, so the expected build steps are exact.
#include <gtest/gtest.h>

#include <vector>

#include "../support/scene_builders.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

constexpr double kSkin = 1.0e-4;  // m
constexpr double kDt = 1.0e-5;    // s

// Steps (0-based) at which the neighbour grid was built, over `steps` steps.
std::vector<int> buildSteps(Simulation& sim, int steps) {
  std::vector<int> at;
  std::uint64_t builds = sim.neighborGrid().builds();
  for (int s = 0; s < steps; ++s) {
    sim.step();
    if (sim.neighborGrid().builds() != builds) at.push_back(s);
    builds = sim.neighborGrid().builds();
  }
  return at;
}

Scene twoSpheres(double fastSpeed) {
  Scene scene = testing::emptyScene(kDt);
  scene.particleLaw = testing::linearLaw(1e5, 0.5, 0.0);
  scene.wallLaw = scene.particleLaw;
  // Far apart: no pair, so nothing but the trigger depends on the list.
  scene.particles.addSphere(Vec3(0.0, 0.0, 0.0), 1e-3, 2650.0);
  scene.particles.addSphere(Vec3(0.1, 0.0, 0.0), 1e-3, 2650.0);
  scene.particles.velocity[0] = Vec3(0.0, 0.3 * fastSpeed, 0.0);
  scene.particles.velocity[1] = Vec3(fastSpeed, 0.0, 0.0);
  return scene;
}

TEST(SkinTrigger, PairListIsRebuiltWhenAParticleMovedMoreThanHalfTheSkin) {
  // 11 steps per skin: the fastest particle has moved 6/11 of the skin (> 1/2) after 6 steps
  // and 5/11 (< 1/2) after 5, so the list is rebuilt every 6 steps.
  Simulation sim(twoSpheres(kSkin / (11.0 * kDt)), VerletGridSettings{kSkin, 0.0});
  EXPECT_EQ(buildSteps(sim, 30), (std::vector<int>{0, 6, 12, 18, 24}));
  EXPECT_EQ(sim.neighborGrid().skin(), kSkin);
}

TEST(SkinTrigger, ParticlesAtRestKeepTheirList) {
  Simulation sim(twoSpheres(0.0), VerletGridSettings{kSkin, 0.0});
  EXPECT_EQ(buildSteps(sim, 50), (std::vector<int>{0}));
}

TEST(SkinTrigger, WallTravelRenewsTheWallCandidates) {
  // Particles at rest, a plane rising at 1/10.5 of the skin a step: the wall's travel passes the
  // skin after 11 steps (11/10.5 > 1 > 10/10.5).
  Scene scene = twoSpheres(0.0);
  scene.walls.push_back(makePlane(Vec3(0.0, 0.0, -0.01), Vec3::UnitZ(), "floor"));
  scene.walls[0].velocity = Vec3(0.0, 0.0, kSkin / (10.5 * kDt));
  Simulation sim(std::move(scene), VerletGridSettings{kSkin, 0.0});
  EXPECT_EQ(buildSteps(sim, 40), (std::vector<int>{0, 11, 22, 33}));
}

}  // namespace
}  // namespace hmadem
