// An elongated clump (figure 4.10 of the founding document) dropped nearly upright on a plane
// topples and comes to rest on its stable face: lying with its long axis horizontal, the centre
// of mass at one member radius above the plane (the lowest it can be), at rest. A sphere chain
// standing on its end is in unstable equilibrium, so this checks contact torques reaching the body
// through its members and the rigid rotation that follows.

#include <gtest/gtest.h>

#include <cmath>

#include "../support/scene_builders.hpp"
#include "hmadem/engine/clump_builder.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/motion/time_step.hpp"

namespace hmadem {
namespace {

struct Rest {
  double axisVertical;    // |long axis · z|
  double height;          // centre of mass above the plane (m)
  double memberRadius;    // m
  double kineticEnergy;   // J
  double potentialScale;  // m g D_e (J)
};

Rest dropOnPlane(double aspect, double tilt_deg) {
  const double de = 0.01, density = 2650.0, g = 9.81;
  Scene scene = testing::emptyScene(0.0, Vec3(0, 0, -g), 0.3);
  scene.particleLaw = testing::linearLaw(1e4, 0.3, 0.5);
  scene.wallLaw = scene.particleLaw;
  scene.walls.push_back(makePlane(Vec3::Zero(), Vec3::UnitZ()));
  const ClumpShape shape = elongatedClumpShape(aspect);
  // Body x (the long axis) turned to tilt_deg from the vertical, in the x–z plane.
  const double tilt = tilt_deg * kPi / 180.0;
  const Quat q(Eigen::AngleAxisd(tilt - 0.5 * kPi, Vec3::UnitY()));
  const double halfLength = aspect * shape.radius[0] * de;
  addClump(scene, shape, Vec3(0, 0, halfLength + 0.002), de, density, q);
  scene.dt = criticalTimeStep(scene.particles, {scene.particleLaw, &scene.wallLaw},
                              scene.inertialMassScale, 0.2);
  Simulation sim(std::move(scene));
  sim.run(static_cast<std::uint64_t>(2.0 / sim.scene().dt));  // 2 s: falls, topples, settles
  const RigidBodies& b = sim.scene().bodies;
  const Vec3 axis = b.orientation[0] * Vec3::UnitX();
  return {std::abs(axis.z()), b.position[0].z(), shape.radius[0] * de, sim.kineticEnergy(),
          b.mass[0] * g * de};
}

TEST(ClumpRestingFace, ElongatedClumpsToppleAndLieOnTheirSide) {
  for (double aspect : {2.0, 3.0}) {
    const Rest rest = dropOnPlane(aspect, 5.0);
    // Lying flat: the long axis within 0.6° of horizontal.
    EXPECT_LT(rest.axisVertical, 0.01) << aspect;
    // Lowest centre of mass: one member radius, less the static overlap m g / k_n ≈ 1e-6 m
    // (tolerance 1 % of the radius).
    EXPECT_NEAR(rest.height, rest.memberRadius, 0.01 * rest.memberRadius) << aspect;
    // At rest: kinetic energy below 1e-6 of m g D_e (speed ~1e-4 m/s after a 0.2 m/s impact;
    // measured 1.3e-7 for 3:1). A lying sphere chain is round about its axis and the law has no
    // rolling resistance, so the last rolling decays slowly through local damping only.
    EXPECT_LT(rest.kineticEnergy, 1e-6 * rest.potentialScale) << aspect;
  }
}

}  // namespace
}  // namespace hmadem
