// The solid volume behind the protocols' air voids: a clump counts with its body's volume (the
// union of its members), not the sum of its member spheres, whose overlaps would count twice
// (docs/validation/shape.md). Checked against the closed form of two overlapping spheres.

#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/engine/clump_builder.hpp"
#include "hmadem/protocol/specimen_state.hpp"

namespace hmadem::protocol {
namespace {

double sphereVolume(double r) {
  return 4.0 / 3.0 * kPi * r * r * r;
}

// Union of two spheres of radius r whose centres are d apart (d < 2r): both spheres less the
// lens they share, π (4r + d)(2r − d)² / 12.
double twoSphereUnion(double r, double d) {
  return 2.0 * sphereVolume(r) - kPi * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
}

TEST(SpecimenState, ClumpSolidVolumeIsTheUnionOfItsMembers) {
  // Two unit spheres one radius apart: the lens is 16 % of their sum.
  const ClumpShape shape =
      makeClumpShape("pair", {Vec3(-0.5, 0.0, 0.0), Vec3(0.5, 0.0, 0.0)}, {1.0, 1.0});
  Scene scene;
  const double de = 0.012;  // m
  addClump(scene, shape, Vec3(0.0, 0.0, 0.05), de, 2650.0, Quat::Identity());
  ASSERT_EQ(scene.particles.size(), 2u);
  const double r = scene.particles.radius[0];
  const double d = (scene.particles.position[1] - scene.particles.position[0]).norm();
  const double exact = twoSphereUnion(r, d);
  // The template is scaled to D_e = 1 by a quadrature of the union (relative error < 1e-4,
  // geometry/sphere_union_mass.hpp), so the body volume π D_e³/6 meets the closed form to that.
  EXPECT_NEAR(solidVolume_m3(scene), exact, 2e-4 * exact);
  EXPECT_DOUBLE_EQ(solidVolume_m3(scene), kPi / 6.0 * de * de * de);
  const double memberSum = scene.particles.volume(0) + scene.particles.volume(1);
  EXPECT_GT(memberSum - solidVolume_m3(scene), 0.15 * exact);  // the lens, no longer twice
  // Each member's share weights its slab parts (the SGC's particle air voids) to the union.
  EXPECT_DOUBLE_EQ(solidShare(scene, 0), solidShare(scene, 1));
  EXPECT_DOUBLE_EQ(solidShare(scene, 0) * memberSum, solidVolume_m3(scene));

  // A free sphere beside it adds its own volume; air voids by eq. 4-1 follow the union.
  scene.particles.addSphere(Vec3(0.03, 0.0, 0.05), 0.004, 2650.0);
  const double solid = exact + sphereVolume(0.004);
  EXPECT_NEAR(solidVolume_m3(scene), solid, 2e-4 * solid);
  EXPECT_EQ(solidShare(scene, 2), 1.0);
  const double area = 0.05 * 0.05, height = 0.02;
  const mix::VolumeRatios ratios{0.25, 0.2};
  EXPECT_NEAR(airVoidsPct(solidVolume_m3(scene), area, height, ratios),
              100.0 * (1.0 - solid / (area * height) * 1.45), 1e-3);
}

TEST(SpecimenState, SpheresSumTheirVolumes) {
  Scene scene;
  scene.particles.addSphere(Vec3::Zero(), 0.002, 2650.0);
  scene.particles.addSphere(Vec3(0.003, 0.0, 0.0), 0.002, 2650.0);  // overlapping: a contact
  EXPECT_DOUBLE_EQ(solidVolume_m3(scene), 2.0 * sphereVolume(0.002));
  EXPECT_EQ(airVoidsPct(1.0, 0.0, 1.0, {}), 100.0);  // no specimen volume
}

}  // namespace
}  // namespace hmadem::protocol
