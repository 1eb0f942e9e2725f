// Conservation laws in a closed system (no walls, no gravity, no local damping): linear and
// angular momentum are invariants of the leapfrog scheme with pairwise contact forces — the
// discrete update changes Σ x×m v + I ω by dt·Σ(x×F + T), which vanishes pair by pair — so they
// hold to round-off even with friction and viscous contact damping.

#include <gtest/gtest.h>

#include "../support/scene_builders.hpp"

namespace hmadem {
namespace {

Vec3 linearMomentum(const Particles& p) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.mass[i] * p.velocity[i];
  return sum;
}

Vec3 angularMomentum(const Particles& p) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    sum += p.position[i].cross(p.mass[i] * p.velocity[i]) + p.inertia[i] * p.angularVelocity[i];
  }
  return sum;
}

}  // namespace

TEST(Conservation, LinearAndAngularMomentumOfACollidingGas) {
  const double radius = 0.005, kn = 1e5;
  Scene scene = testing::emptyScene(2e-6);
  scene.particleLaw = testing::linearLaw(kn, 0.5, 0.5);
  scene.wallLaw = scene.particleLaw;
  testing::addGasOfSpheres(scene, 6, radius, 2.05 * radius, 0.5, 7);
  Simulation sim(std::move(scene));
  const Vec3 p0 = linearMomentum(sim.scene().particles);
  const Vec3 l0 = angularMomentum(sim.scene().particles);
  const double pScale = [&] {
    double s = 0.0;
    for (std::size_t i = 0; i < sim.scene().particles.size(); ++i) {
      s += sim.scene().particles.mass[i] * sim.scene().particles.velocity[i].norm();
    }
    return s;
  }();
  std::size_t contacts = 0;
  for (int s = 0; s < 20000; ++s) {
    sim.step();
    contacts = std::max(contacts, sim.pairContacts().touching());
  }
  ASSERT_GT(contacts, 10u);  // the gas really collided
  // Round-off over 2·10⁴ steps: 1e-10 of Σ m|v| (and of Σ m|v|·extent for L).
  EXPECT_LT((linearMomentum(sim.scene().particles) - p0).norm(), 1e-10 * pScale);
  EXPECT_LT((angularMomentum(sim.scene().particles) - l0).norm(), 1e-10 * pScale * 0.1);
}

}  // namespace hmadem
