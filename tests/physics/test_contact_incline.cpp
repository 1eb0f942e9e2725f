// A non-rotating sphere (a sliding block) on a plane tilted by θ with Coulomb friction μ: it
// sticks when tan θ < μ and slides with a = g (sin θ − μ cos θ) when tan θ > μ. A free sphere
// rolls without slipping at a = 5/7 g sin θ when tan θ < 7/2 μ.

#include <gtest/gtest.h>

#include <cmath>

#include "../support/scene_builders.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

constexpr double kG = 9.81, kRadius = 0.005, kFriction = 0.5;

// Acceleration along the slope (m/s²), measured between 0.1 s and 0.3 s once the contact has
// settled onto the plane.
double slopeAcceleration(double thetaDeg, bool rotates) {
  const double theta = thetaDeg * kPi / 180.0;
  const Vec3 normal(-std::sin(theta), 0.0, std::cos(theta));
  const Vec3 downhill(-std::cos(theta), 0.0, -std::sin(theta));
  const double kn = 1e6;
  const double m = 2650.0 * 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const double dt = 0.02 * std::sqrt(m / kn);
  Scene scene = testing::emptyScene(dt, Vec3(0, 0, -kG));
  scene.particleLaw = testing::linearLaw(kn, 0.3, kFriction);
  scene.wallLaw = scene.particleLaw;
  scene.walls.push_back(makePlane(Vec3::Zero(), normal));
  // Start resting on the plane at the static overlap m g cos θ / k.
  const double overlap = m * kG * std::cos(theta) / kn;
  scene.particles.addSphere((kRadius - overlap) * normal, kRadius, 2650.0);
  if (!rotates) scene.particles.flags[0] |= kNoRotation;
  Simulation sim(std::move(scene));
  auto speedAfter = [&](double t) {
    sim.run(static_cast<std::uint64_t>(std::llround((t - sim.scene().time) / dt)));
    return sim.scene().particles.velocity[0].dot(downhill);
  };
  const double v1 = speedAfter(0.1);
  const double t1 = sim.scene().time;
  const double v2 = speedAfter(0.3);
  return (v2 - v1) / (sim.scene().time - t1);
}

}  // namespace

TEST(Incline, BlockSticksBelowTheFrictionAngle) {
  // tan 20° = 0.364 < 0.5: the tangential spring holds it; creep speed below 1e-4 of g·t.
  EXPECT_NEAR(slopeAcceleration(20.0, false), 0.0, 1e-3 * kG);
}

TEST(Incline, BlockSlidesAboveTheFrictionAngleWithTheClosedFormAcceleration) {
  for (double deg : {30.0, 45.0}) {  // tan θ = 0.577, 1.0 > 0.5
    const double theta = deg * kPi / 180.0;
    const double expected = kG * (std::sin(theta) - kFriction * std::cos(theta));
    EXPECT_NEAR(slopeAcceleration(deg, false), expected, 2e-3 * expected) << deg;  // 0.2 %
  }
}

TEST(Incline, SphereRollsWithFiveSeventhsOfGSinTheta) {
  const double theta = 20.0 * kPi / 180.0;
  const double expected = 5.0 / 7.0 * kG * std::sin(theta);
  EXPECT_NEAR(slopeAcceleration(20.0, true), expected, 5e-3 * expected);  // 0.5 %
}

}  // namespace hmadem
