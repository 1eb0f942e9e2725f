// Torque-free rotation of a rigid asymmetric clump (Euler's equations, eq. 2.4 without moments):
// angular momentum is conserved in the world, kinetic energy stays bounded without drift, an
// exact spin about a principal axis is reproduced to round-off even at large angles per step,
// and rotation about the intermediate axis is unstable (Dzhanibekov / tennis-racket effect)
// while rotation about the largest and smallest axes is stable.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "../support/scene_builders.hpp"
#include "hmadem/engine/clump_builder.hpp"
#include "hmadem/motion/clump_integrator.hpp"

namespace hmadem {
namespace {

ClumpShape asymmetricShape() {
  return makeClumpShape("asymmetric", {Vec3(0, 0, 0), Vec3(1.2, 0, 0), Vec3(0, 0.9, 0.2)},
                        {1.0, 0.8, 0.6});
}

Simulation spinningClump(const Vec3& bodyOmega, double dt) {
  Scene scene = testing::emptyScene(dt);
  scene.particleLaw = testing::linearLaw(1e5, 0.5, 0.5);
  addClump(scene, asymmetricShape(), Vec3::Zero(), 0.01, 2650.0, Quat::Identity());
  scene.bodies.setAngularVelocity(0, bodyOmega);  // body frame = world at the start
  placeClumpMembers(scene.bodies, scene.particles);
  return Simulation(std::move(scene));
}

Vec3 bodyFrameOmega(const RigidBodies& b) {
  return b.orientation[0].conjugate() * b.angularVelocity[0];
}

TEST(ClumpFreeRotation, ShapeIsAsymmetric) {
  const Vec3 i = asymmetricShape().principalInertia;
  EXPECT_GT(i[1] / i[0], 1.2);  // distinct moments, so the intermediate axis is unstable
  EXPECT_GT(i[2] / i[1], 1.05);
}

TEST(ClumpFreeRotation, IntermediateAxisFlipsWhileMomentumAndEnergyAreKept) {
  const double w0 = 10.0, dt = 1e-3;  // 0.01 rad per step
  Simulation sim = spinningClump(w0 * Vec3(1e-3, 1.0, 1e-3), dt);
  const RigidBodies& b = sim.scene().bodies;
  const Vec3 l0 = b.angularMomentum[0];
  const double e0 = sim.kineticEnergy();
  double minOmega1 = w0, maxEnergyError = 0.0, maxMomentumError = 0.0, fdError = 0.0;
  for (int s = 0; s < 40000; ++s) {  // 400 rad: about 60 turns
    const Quat before = b.orientation[0];
    sim.step();
    minOmega1 = std::min(minOmega1, bodyFrameOmega(b)[1]);
    maxEnergyError = std::max(maxEnergyError, std::abs(sim.kineticEnergy() / e0 - 1.0));
    maxMomentumError = std::max(maxMomentumError, (b.angularMomentum[0] - l0).norm() / l0.norm());
    // The orientation's own change over the step: ω from q_{n+1} q_n⁻¹ must give back L.
    const Eigen::AngleAxisd turn(b.orientation[0] * before.conjugate());
    const Vec3 omegaFd = turn.angle() / dt * turn.axis();
    const Quat mid = before.slerp(0.5, b.orientation[0]);
    const Mat3 r = mid.toRotationMatrix();
    const Vec3 lFd = r * b.principalInertia[0].asDiagonal() * r.transpose() * omegaFd;
    fdError = std::max(fdError, (lFd - l0).norm() / l0.norm());
  }
  std::cout << "energy error " << maxEnergyError << ", L error " << maxMomentumError
            << ", finite-difference L error " << fdError << "\n";
  EXPECT_LT(minOmega1, -0.9 * w0);     // the spin flipped over
  EXPECT_LT(maxMomentumError, 1e-12);  // no torque: L kept to round-off
  EXPECT_LT(fdError, 5e-5);            // O((ω dt)²) consistency of q with L, measured 5.0e-6
  EXPECT_LT(maxEnergyError, 1e-5);     // bounded O((ω dt)²) error, measured 1.8e-6
  // No drift: the energy at the end is within the bound after 400 rad.
  EXPECT_LT(std::abs(sim.kineticEnergy() / e0 - 1.0), 1e-5);
}

TEST(ClumpFreeRotation, LargestAndSmallestAxesAreStable) {
  const double w0 = 10.0, dt = 1e-3;
  for (int axis : {0, 2}) {
    Vec3 omega = Vec3::Constant(1e-3 * w0);
    omega[axis] = w0;
    Simulation sim = spinningClump(omega, dt);
    double minOmega = w0;
    for (int s = 0; s < 20000; ++s) {
      sim.step();
      minOmega = std::min(minOmega, bodyFrameOmega(sim.scene().bodies)[axis]);
    }
    EXPECT_GT(minOmega, 0.99 * w0) << "axis " << axis;  // stays within the 1e-3 wobble
  }
}

TEST(ClumpFreeRotation, PrincipalSpinIsExactAtLargeStepAngles) {
  // 0.5 rad per step, 2000 steps: the orientation must be the exact rotation ω t (no
  // small-angle update); round-off tolerance 1e-9 rad.
  const double w0 = 500.0, dt = 1e-3;
  Simulation sim = spinningClump(Vec3(0, 0, w0), dt);
  sim.run(2000);
  const Quat exact(Eigen::AngleAxisd(std::fmod(w0 * 2000 * dt, 2.0 * kPi), Vec3::UnitZ()));
  EXPECT_LT(sim.scene().bodies.orientation[0].angularDistance(exact), 1e-9);
  // Members ride on the body: their velocity is ω × r.
  const Particles& p = sim.scene().particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 arm = p.position[i] - sim.scene().bodies.position[0];
    EXPECT_LT((p.velocity[i] - Vec3(0, 0, w0).cross(arm)).norm(), 1e-9 * w0 * 0.01);
  }
}

}  // namespace
}  // namespace hmadem
