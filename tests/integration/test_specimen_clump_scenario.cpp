// Scenarios with clumps: [particles] shape = "elongated-3" turns the generated spheres into 3:1
// clumps of the same equivalent diameter (same total mass, section 4.5.4 of the founding
// document), placed without overlap between grains; "sphere" leaves the scene untouched; a bad
// shape or share is an input error.

#include <gtest/gtest.h>

#include <numeric>

#include "../support/scenario_scene.hpp"
#include "hmadem/core/error.hpp"

namespace hmadem {
namespace {

Scene sceneOf(const std::string& extra) {
  const std::string text = R"(
[mold]
shape = "box"
length_mm = 80.0
width_mm = 80.0
height_mm = 300.0
[particles]
count = 60
diameter_min_mm = 8.0
diameter_max_mm = 12.0
)" + extra;
  return testing::sceneFromScenario(text, "clumps.toml");
}

double totalMass(const Scene& s) {
  return std::accumulate(s.particles.mass.begin(), s.particles.mass.end(), 0.0);
}

TEST(ClumpScenario, ElongatedShapeKeepsTheMassAndPlacesGrainsApart) {
  const Scene spheres = sceneOf("");
  const Scene clumps = sceneOf("shape = \"elongated-3\"\n");
  EXPECT_TRUE(spheres.bodies.empty());
  ASSERT_EQ(clumps.bodies.size(), 60u);          // share 1: every grain
  EXPECT_EQ(clumps.particles.size(), 60u * 5u);  // five members each
  // Same mass: each clump has D_e of its sphere (members share the body mass; round-off).
  EXPECT_NEAR(totalMass(clumps) / totalMass(spheres), 1.0, 1e-12);
  const double bodyMass =
      std::accumulate(clumps.bodies.mass.begin(), clumps.bodies.mass.end(), 0.0);
  EXPECT_NEAR(bodyMass / totalMass(spheres), 1.0, 1e-12);
  // No two grains overlap at the start (bounding spheres placed apart).
  const Particles& p = clumps.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.body[i] == p.body[j]) continue;
      EXPECT_GE((p.position[i] - p.position[j]).norm(), p.radius[i] + p.radius[j] - 1e-12);
    }
  }
  EXPECT_LT(clumps.dt, spheres.dt);  // members carry a share of the mass: a smaller step
}

TEST(ClumpScenario, BadShapeOrShareIsAnInputError) {
  EXPECT_THROW(sceneOf("shape = \"cube\"\n"), InputError);
  EXPECT_THROW(sceneOf("shape = \"elongated-2\"\nshape_share = 1.5\n"), InputError);
  EXPECT_THROW(sceneOf("shape = \"file\"\nshape_file = \"missing.csv\"\n"), InputError);
}

}  // namespace
}  // namespace hmadem
