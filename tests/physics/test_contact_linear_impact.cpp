// Head-on impact of two spheres with the linear spring–dashpot law against the closed forms of
// the damped linear oscillator: restitution e = exp(−ζπ/√(1−ζ²)) and contact duration
// t_c = π / (ω0 √(1−ζ²)), ω0 = √(k/m_eff).

#include <gtest/gtest.h>

#include <cmath>

#include "../support/scene_builders.hpp"

namespace hmadem {
namespace {

struct ImpactResult {
  double restitution;
  double duration;
};

ImpactResult collide(double restitution, bool noTension, double dt) {
  const double radius = 0.005, kn = 1e5, speed = 0.1;
  Scene scene = testing::emptyScene(dt);
  scene.particleLaw = testing::linearLaw(kn, restitution, 0.0, noTension);
  scene.wallLaw = scene.particleLaw;
  scene.particles.addSphere(Vec3(-radius - 1e-4, 0, 0), radius, 2650.0);
  scene.particles.addSphere(Vec3(radius + 1e-4, 0, 0), radius, 2650.0);
  scene.particles.velocity[0] = Vec3(speed, 0, 0);
  scene.particles.velocity[1] = Vec3(-speed, 0, 0);
  Simulation sim(std::move(scene));
  double start = -1.0, end = -1.0;
  for (int s = 0; s < 2'000'000 && end < 0.0; ++s) {
    sim.step();
    const bool touching = sim.pairContacts().size() > 0 && sim.pairContacts().history()[0].active;
    if (touching && start < 0.0) start = sim.scene().time - dt;  // forces act from this step
    if (!touching && start >= 0.0) end = sim.scene().time - dt;
  }
  const auto& v = sim.scene().particles.velocity;
  return {(v[1].x() - v[0].x()) / (2.0 * speed), end - start};
}

double closedFormDuration(double restitution) {
  const double radius = 0.005, kn = 1e5;
  const double m = 2650.0 * 4.0 / 3.0 * kPi * std::pow(radius, 3);
  const double zeta = LinearLaw::dampingRatioOf(restitution);
  return kPi / (std::sqrt(kn / (0.5 * m)) * std::sqrt(1.0 - zeta * zeta));
}

}  // namespace

TEST(LinearImpact, RestitutionAndDurationMatchTheOscillator) {
  for (double e : {0.9, 0.5, 0.2}) {
    const double tc = closedFormDuration(e);
    const double dt = tc / 2000.0;
    const ImpactResult r = collide(e, /*noTension=*/false, dt);
    EXPECT_NEAR(r.restitution, e, 2e-3 * e) << "e = " << e;  // 0.2 % of e
    EXPECT_NEAR(r.duration, tc, 2.0 * dt) << "e = " << e;    // two time steps
  }
}

TEST(LinearImpact, NoTensionEndsTheContactEarlierAndBouncesMore) {
  // Without attraction the force reaches zero before the overlap does: shorter and more elastic.
  const double e = 0.5, tc = closedFormDuration(e);
  const ImpactResult r = collide(e, /*noTension=*/true, tc / 2000.0);
  EXPECT_GT(r.restitution, e * 1.01);
  EXPECT_LT(r.duration, tc);
  EXPECT_LT(r.restitution, 1.0);
}

TEST(LinearImpact, ElasticImpactConservesMomentumAndEnergy) {
  const double tc = closedFormDuration(1.0);
  const ImpactResult r = collide(1.0, false, tc / 2000.0);
  EXPECT_NEAR(r.restitution, 1.0, 1e-6);  // ζ = 0: no loss up to the step's round-off
}

}  // namespace hmadem
