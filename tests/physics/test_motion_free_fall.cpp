// Free fall under gravity against the closed form. Leapfrog with v(−dt/2) = 0 reproduces
// z_n = z0 − g t²/2 − g·dt·t/2 exactly (its half-step start), so the discrete solution is checked
// to round-off and the continuum one to first order in dt.

#include <gtest/gtest.h>

#include "../support/scene_builders.hpp"

namespace hmadem {

TEST(FreeFall, MatchesClosedFormOfLeapfrogAndContinuum) {
  const double g = 9.81, dt = 1e-4;
  Scene scene = testing::emptyScene(dt, Vec3(0, 0, -g));
  scene.particleLaw = testing::linearLaw(1e5, 0.5, 0.5);
  scene.wallLaw = scene.particleLaw;
  scene.particles.addSphere(Vec3(0, 0, 10.0), 0.005, 2650.0);
  Simulation sim(std::move(scene));
  const int steps = 5000;
  sim.run(steps);
  const double t = steps * dt;
  const double z = sim.scene().particles.position[0].z();
  // Discrete closed form: round-off only (tolerance 1e-10 m over 0.5 s).
  EXPECT_NEAR(z, 10.0 - 0.5 * g * t * t - 0.5 * g * dt * t, 1e-10);
  // Continuum closed form: the start offset g·dt·t/2 = 2.5e-4 m bounds the error.
  EXPECT_NEAR(z, 10.0 - 0.5 * g * t * t, 0.5 * g * dt * t * 1.0001);
  EXPECT_NEAR(sim.scene().particles.velocity[0].z(), -g * t, 1e-9);
  EXPECT_DOUBLE_EQ(sim.scene().particles.position[0].x(), 0.0);
}

TEST(FreeFall, LocalDampingSlowsTheFallByAlpha) {
  // Under gravity alone Cundall damping with α reduces the acceleration to (1 − α) g.
  const double g = 9.81, dt = 1e-4, alpha = 0.3;
  Scene scene = testing::emptyScene(dt, Vec3(0, 0, -g), alpha);
  scene.particleLaw = testing::linearLaw(1e5, 0.5, 0.5);
  scene.wallLaw = scene.particleLaw;
  scene.particles.addSphere(Vec3(0, 0, 10.0), 0.005, 2650.0);
  Simulation sim(std::move(scene));
  sim.step();  // the first step starts from v = 0, where sign(v) = 0: undamped
  const double v1 = sim.scene().particles.velocity[0].z();
  sim.run(999);
  const double v = sim.scene().particles.velocity[0].z();
  EXPECT_NEAR(v - v1, -(1.0 - alpha) * g * 999 * dt, 1e-9);  // round-off
}

}  // namespace hmadem
