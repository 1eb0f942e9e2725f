// A sphere dropped (without gravity, at constant speed) on each wall type: the linear law with the
// wall as a mirror particle (effective mass m) gives e = exp(−ζπ/√(1−ζ²)) and
// t_c = π / (√(k/m) √(1−ζ²)), whatever the wall's shape.

#include <gtest/gtest.h>

#include <cmath>

#include "../support/scene_builders.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

constexpr double kRadius = 0.005, kStiffness = 1e5, kSpeed = 0.1, kRestitution = 0.5;

struct Impact {
  double restitution;
  double duration;
};

// The sphere starts just off the wall at `start` and moves along `direction` into it.
Impact impactOn(Wall wall, const Vec3& start, const Vec3& direction, double dt) {
  Scene scene = testing::emptyScene(dt);
  scene.particleLaw = testing::linearLaw(kStiffness, kRestitution, 0.0, false);
  scene.wallLaw = scene.particleLaw;
  scene.walls.push_back(std::move(wall));
  scene.particles.addSphere(start, kRadius, 2650.0);
  scene.particles.velocity[0] = kSpeed * direction;
  Simulation sim(std::move(scene));
  double begin = -1.0, end = -1.0;
  for (int s = 0; s < 1'000'000 && end < 0.0; ++s) {
    sim.step();
    const bool touching = sim.wallContacts().touching() > 0;
    if (touching && begin < 0.0) begin = sim.scene().time - dt;
    if (!touching && begin >= 0.0) end = sim.scene().time - dt;
  }
  return {-sim.scene().particles.velocity[0].dot(direction) / kSpeed, end - begin};
}

double closedFormDuration() {
  const double m = 2650.0 * 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const double zeta = LinearLaw::dampingRatioOf(kRestitution);
  return kPi / (std::sqrt(kStiffness / m) * std::sqrt(1.0 - zeta * zeta));
}

void expectOscillator(const Impact& r, double dt, const char* wall) {
  EXPECT_NEAR(r.restitution, kRestitution, 2e-3 * kRestitution) << wall;  // 0.2 %
  EXPECT_NEAR(r.duration, closedFormDuration(), 2.0 * dt) << wall;        // two steps
}

}  // namespace

TEST(WallImpact, EveryWallTypeActsAsAMirrorParticle) {
  const double dt = closedFormDuration() / 2000.0;
  const double gap = kRadius + 1e-4;
  const Vec3 down(0, 0, -1);
  expectOscillator(impactOn(makePlane(Vec3::Zero(), Vec3::UnitZ()), Vec3(0, 0, gap), down, dt), dt,
                   "plane");
  expectOscillator(
      impactOn(makePlate(Vec3::Zero(), Vec3::UnitZ(), 0.05, 0.05), Vec3(0.01, 0, gap), down, dt),
      dt, "plate");
  expectOscillator(impactOn(makeCylinderMold(0.05, 0.1, Vec3::Zero()), Vec3(0.05 - gap, 0, 0.05),
                            Vec3(1, 0, 0), dt),
                   dt, "cylinder");
  expectOscillator(impactOn(makeBox(0.1, 0.1, 0.1), Vec3(0, 0, gap), down, dt), dt, "box bottom");
  expectOscillator(impactOn(makeBox(0.1, 0.1, 0.1), Vec3(0.05 - gap, 0, 0.05), Vec3(1, 0, 0), dt),
                   dt, "box side");
  // A square of two triangles, hit on their shared diagonal: one contact, as a plane.
  const TriangleMesh square = TriangleMesh::fromFacets(
      {{Vec3(-0.05, -0.05, 0), Vec3(0.05, -0.05, 0), Vec3(0.05, 0.05, 0)},
       {Vec3(-0.05, -0.05, 0), Vec3(0.05, 0.05, 0), Vec3(-0.05, 0.05, 0)}});
  expectOscillator(impactOn(makeMesh(square), Vec3(0.01, 0.01, gap), down, dt), dt,
                   "mesh (on the shared edge)");
}

TEST(WallImpact, MovingPlateTransfersItsVelocity) {
  // A plate approaching a sphere at rest at speed V: in the plate's frame the same impact, so the
  // sphere leaves at (1 + e)·V.
  const double dt = closedFormDuration() / 2000.0;
  Wall plate = makePlate(Vec3(0, 0, 0), Vec3::UnitZ(), 0.05, 0.05);
  plate.velocity = Vec3(0, 0, kSpeed);
  Scene scene = testing::emptyScene(dt);
  scene.particleLaw = testing::linearLaw(kStiffness, kRestitution, 0.0, false);
  scene.wallLaw = scene.particleLaw;
  scene.walls.push_back(plate);
  scene.particles.addSphere(Vec3(0, 0, kRadius + 1e-4), kRadius, 2650.0);
  Simulation sim(std::move(scene));
  sim.run(static_cast<std::uint64_t>((1e-4 / kSpeed + 3.0 * closedFormDuration()) / dt));
  EXPECT_NEAR(sim.scene().particles.velocity[0].z(), (1.0 + kRestitution) * kSpeed, 2e-3 * kSpeed);
}

}  // namespace hmadem
