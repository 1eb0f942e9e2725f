// GyratoryMotion kinematics, stepped as the engine steps walls (driver, then Wall::advance):
// - real: platens untouched (parallel, normal ±z exactly), mold axis tilted by the set angle
//   within 0.01°, the velocities the driver sets carry the pose to the exact next pose (1e-12),
//   zero twist about the vertical at every step (1e-12), orientation back to the start after one
//   gyration (1e-9);
// - seed variant: the plate tilted by the angle, and it spins: twist 2π per gyration.

#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/control/gyratory_motion.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

using control::GyratoryMotionParameters;

constexpr int kStepsPerGyration = 4000;

Scene sgcWalls() {
  Scene scene;
  scene.walls.push_back(makePlane(Vec3::Zero(), Vec3::UnitZ(), "bottom"));
  scene.walls.push_back(makeCylinderMold(0.075, 0.3, Vec3(0, 0, -0.01), "mold"));
  scene.walls.push_back(makePlane(Vec3(0, 0, 0.115), -Vec3::UnitZ(), "top"));
  return scene;
}

double angleBetween(const Quat& a, const Quat& b) {
  return a.angularDistance(b);
}

TEST(GyratoryMotion, RealKinematicsTiltWithoutSpin) {
  GyratoryMotionParameters g;
  g.angle_deg = 1.25;
  g.rampGyrations = 0.25;
  Scene scene = sgcWalls();
  scene.dt = g.period_s() / kStepsPerGyration;
  const Pose start = scene.walls[1].pose;
  const control::MoldGyration drive(1, start, Vec3(0, 0, 0.0575), g, 0.0);
  double maxPoseError = 0.0, maxTwist = 0.0, maxTiltError = 0.0;
  for (int s = 0; s < 3 * kStepsPerGyration; ++s) {
    drive(scene);
    for (Wall& w : scene.walls) w.advance(scene.dt);
    scene.time += scene.dt;
    const Pose exact = drive.poseAt(scene.time);
    const Wall& mold = scene.walls[1];
    maxPoseError = std::max({maxPoseError, (mold.pose.position - exact.position).norm(),
                             angleBetween(mold.pose.orientation, exact.orientation)});
    maxTwist = std::max(maxTwist,
                        std::abs(control::twistAngle(
                            mold.pose.orientation * start.orientation.conjugate(), Vec3::UnitZ())));
    if (scene.time > 0.25 * g.period_s()) {
      const Vec3 axis = mold.pose.directionToWorld(Vec3::UnitZ());
      maxTiltError = std::max(maxTiltError, std::abs(std::acos(axis.z()) / units::deg - 1.25));
    }
    // The platens stay horizontal and parallel.
    ASSERT_EQ(scene.walls[0].pose.directionToWorld(Vec3::UnitZ()), Vec3::UnitZ());
    ASSERT_NEAR(scene.walls[2].pose.directionToWorld(Vec3::UnitZ()).z(), -1.0, 1e-15);
  }
  EXPECT_LT(maxPoseError, 1e-12);  // the velocities reproduce the exact motion (rounding)
  EXPECT_LT(maxTwist, 1e-12);      // no spin about the vertical
  EXPECT_LT(maxTiltError, 0.01);   // degrees
  // After whole gyrations the mold is where it was after the ramp, one gyration earlier.
  const double t1 = 1.0 * g.period_s(), t2 = 2.0 * g.period_s();
  EXPECT_LT(angleBetween(drive.poseAt(t1).orientation, drive.poseAt(t2).orientation), 1e-9);
  EXPECT_LT(angleBetween(drive.poseAt(t2).orientation, scene.walls[1].pose.orientation), 1e-9);
  EXPECT_LT((drive.poseAt(t2).position - scene.walls[1].pose.position).norm(), 1e-9);
}

TEST(GyratoryMotion, TiltIsARotationAboutAHorizontalAxis) {
  for (double psi : {0.0, 0.3, 1.7, 3.1, 4.4, 6.0}) {
    const Quat q = control::gyratoryTilt(1.16 * units::deg, psi);
    const Vec3 axis = q * Vec3::UnitZ();
    EXPECT_NEAR(std::acos(axis.z()) / units::deg, 1.16, 1e-9);  // degrees
    // Rotating ẑ about R_z(ψ)·x̂ leans the axis toward (sin ψ, −cos ψ), azimuth ψ − 90°.
    const Vec3 lean = Vec3(axis.x(), axis.y(), 0.0).normalized();
    EXPECT_LT((lean - Vec3(std::sin(psi), -std::cos(psi), 0.0)).norm(), 1e-9);
    EXPECT_NEAR(control::twistAngle(q, Vec3::UnitZ()), 0.0, 1e-15);
  }
}

TEST(GyratoryMotion, SeedVariantSpinsThePlate) {
  GyratoryMotionParameters g;
  g.kinematics = control::GyrationKinematics::Seed;
  g.rampGyrations = 0.0;
  Scene scene = sgcWalls();
  scene.dt = g.period_s() / kStepsPerGyration;
  const Quat start = scene.walls[2].pose.orientation;
  const control::SeedPlateGyration drive(2, start, g, 0.0);
  double twist = 0.0, previous = 0.0, maxTiltError = 0.0;
  for (int s = 0; s < kStepsPerGyration; ++s) {
    drive(scene);
    for (Wall& w : scene.walls) w.advance(scene.dt);
    scene.time += scene.dt;
    const Quat q = scene.walls[2].pose.orientation;
    const double now = control::twistAngle(q * start.conjugate(), Vec3::UnitZ());
    double d = now - previous;
    if (d > kPi) d -= 2 * kPi;
    if (d < -kPi) d += 2 * kPi;
    twist += d;
    previous = now;
    const Vec3 normal = q * Vec3::UnitZ();
    maxTiltError = std::max(maxTiltError, std::abs(std::acos(-normal.z()) / units::deg - 1.25));
  }
  EXPECT_NEAR(twist, 2 * kPi, 1e-3);  // one turn per gyration (twist of a tilted plate: O(θ²))
  EXPECT_LT(maxTiltError, 0.01);      // degrees
  EXPECT_NEAR(scene.walls[2].angularVelocity.norm(), 2 * kPi * g.frequency_Hz(),
              1e-6);  // rad/s, spins about the vertical
}

}  // namespace
}  // namespace hmadem
