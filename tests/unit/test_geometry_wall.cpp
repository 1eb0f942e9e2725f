// A wall placed in the world: the pose maps contacts out of the shape's frame, the rigid
// velocity field, and the exact rotation of advance(). World geometry is built by hand from the
// plate's axes, not through Pose, so the test catches a wrong rotation convention.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hmadem/geometry/wall.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

constexpr double kTol = 1e-12;  // m; coordinates are O(1 m), so this is ~1e4 ulp

std::vector<WallContactPoint> contactsOf(const Wall& wall, const Vec3& c, double r) {
  std::vector<WallContactPoint> out;
  wall.forEachContact(c, r, [&](const WallContactPoint& p) { out.push_back(p); });
  return out;
}

TEST(WallPose, RotatedTranslatedPlateMatchesHandWorldGeometry) {
  const Vec3 centre(1.0, 2.0, 3.0);
  const Vec3 n = Vec3(1.0, 1.0, 1.0).normalized();
  const Vec3 ex = Vec3(1.0, -1.0, 0.0).normalized();  // already in the plate
  const Vec3 ey = n.cross(ex);
  const Wall plate = makePlate(centre, n, ex, 0.1, 0.05);
  const double r = 0.01;

  auto face = contactsOf(plate, centre + 0.03 * ex + 0.02 * ey + 0.004 * n, r);
  ASSERT_EQ(face.size(), 1u);
  EXPECT_NEAR((face[0].point - (centre + 0.03 * ex + 0.02 * ey)).norm(), 0.0, kTol);
  EXPECT_NEAR((face[0].normal - n).norm(), 0.0, kTol);
  EXPECT_NEAR(face[0].overlap, 0.006, kTol);

  // Corner of the rectangle at +halfX, +halfY: distance √29 mm as in the local test.
  const Vec3 offset = 0.004 * ex + 0.003 * ey + 0.002 * n;
  const Vec3 corner = centre + 0.1 * ex + 0.05 * ey;
  auto rim = contactsOf(plate, corner + offset, r);
  ASSERT_EQ(rim.size(), 1u);
  EXPECT_NEAR((rim[0].point - corner).norm(), 0.0, kTol);
  EXPECT_NEAR((rim[0].normal - offset.normalized()).norm(), 0.0, kTol);
  EXPECT_NEAR(rim[0].overlap, r - std::sqrt(29e-6), kTol);

  // The long side is along ex: 0.095 m along ex is on the face, along ey it is off the plate.
  EXPECT_EQ(contactsOf(plate, centre + 0.095 * ex + 0.005 * n, r).size(), 1u);
  EXPECT_TRUE(contactsOf(plate, centre + 0.07 * ey + 0.005 * n, r).empty());
}

TEST(WallPose, PlaneAndTiltedCylinderMoldInTheWorld) {
  const Vec3 n = Vec3(0.0, 0.6, 0.8);
  const Wall plane = makePlane(Vec3(0.0, 0.0, 1.0), n);
  const Vec3 c(0.3, 0.1, 1.0);  // height above the plane = (c − point)·n = 0.06 m
  auto p = contactsOf(plane, c, 0.1);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].overlap, 0.1 - 0.06, kTol);
  EXPECT_NEAR((p[0].point - (c - 0.06 * n)).norm(), 0.0, kTol);

  // A mold tilted by 1.25° (the SGC internal angle) about x: its own radial geometry holds.
  const double tilt = 1.25 * kPi / 180.0;
  const Vec3 axis(0.0, -std::sin(tilt), std::cos(tilt));
  const Vec3 base(0.5, 0.0, 0.0);
  const Wall mold = makeCylinderMold(0.075, 0.15, base, axis);
  const Vec3 radial = axis.cross(Vec3::UnitX()).normalized();
  auto m = contactsOf(mold, base + 0.08 * axis + 0.071 * radial, 0.006);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NEAR(m[0].overlap, 0.006 + 0.071 - 0.075, kTol);
  EXPECT_NEAR((m[0].normal + radial).norm(), 0.0, kTol);
  EXPECT_NEAR((m[0].point - (base + 0.08 * axis + 0.075 * radial)).norm(), 0.0, kTol);
}

TEST(WallMotion, SurfaceVelocityIsTheRigidVelocityField) {
  Wall wall = makePlane(Vec3(0.0, 0.0, 0.0), Vec3::UnitZ());
  wall.pose.position = Vec3(1.0, 0.0, 0.0);
  wall.velocity = Vec3(1.0, 0.0, 0.0);
  wall.angularVelocity = Vec3(0.0, 0.0, 2.0);
  // ω × (p − x0) by hand: (0,0,2) × (0,0.5,0) = (−1,0,0); (0,0,2) × (−0.7,0,1) = (0,−1.4,0).
  EXPECT_NEAR((wall.surfaceVelocity(Vec3(1.0, 0.5, 0.0)) - Vec3(0.0, 0.0, 0.0)).norm(), 0.0, kTol);
  EXPECT_NEAR((wall.surfaceVelocity(Vec3(0.3, 0.0, 1.0)) - Vec3(1.0, -1.4, 0.0)).norm(), 0.0, kTol);
}

TEST(WallMotion, ManySmallStepsOfConstantSpinMatchTheExactRotation) {
  Wall wall = makePlate(Vec3(0.1, 0.2, 0.3), Vec3(0.0, 0.0, 1.0), 0.05, 0.05);
  const Quat start = wall.pose.orientation;
  const Vec3 axis = Vec3(1.0, 2.0, 2.0) / 3.0;
  const double omega = 2.0;  // rad/s
  wall.angularVelocity = omega * axis;
  wall.velocity = Vec3(0.01, -0.02, 0.005);
  const double dt = 1e-5;
  const int steps = 100000;  // 1 s: 2 rad about the axis
  for (int i = 0; i < steps; ++i) wall.advance(dt);
  const double time = dt * steps;

  // Rodrigues' formula for a local point, independent of the quaternion product.
  const Vec3 local(0.05, -0.03, 0.0);
  const Vec3 v = start * local;
  const double a = omega * time;
  const Vec3 rotated =
      v * std::cos(a) + axis.cross(v) * std::sin(a) + axis * axis.dot(v) * (1.0 - std::cos(a));
  const Vec3 expected = Vec3(0.1, 0.2, 0.3) + wall.velocity * time + rotated;
  // 1e5 steps each exact to rounding (~1e-16): 1e-11 m bounds the accumulated rounding.
  EXPECT_NEAR((wall.pose.toWorld(local) - expected).norm(), 0.0, 1e-11);
  EXPECT_NEAR(wall.pose.orientation.norm(), 1.0, 1e-14);
  EXPECT_NEAR(wall.pose.orientation.angularDistance(Quat(Eigen::AngleAxisd(a, axis)) * start), 0.0,
              1e-10);  // rad
}

TEST(WallFactory, RejectsSizesThatCannotBeAWall) {
  EXPECT_THROW(makeCylinderMold(-0.075, 0.1, Vec3::Zero()), InputError);
  EXPECT_THROW(makeBox(0.3, 0.0, 0.1), InputError);
  EXPECT_THROW(makePlate(Vec3::Zero(), Vec3::Zero(), 0.1, 0.1), InputError);
  EXPECT_THROW(makeFacetedCylinder(0.075, 0.1, 2), InputError);
}

}  // namespace
}  // namespace hmadem
