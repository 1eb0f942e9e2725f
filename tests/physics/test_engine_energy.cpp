// Energy conservation without damping or friction: a box of spheres bouncing under gravity off
// each other and the walls. E = ½Σm v² + ½Σ I ω² + Σ m g z + ½Σ k δ² (pairs and walls), with the
// velocity taken at whole steps as the mean of the two half steps. Relative drift over 1e5 steps
// below 1e-4 (issue 2).

#include <gtest/gtest.h>

#include "../support/scene_builders.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

double potentialAndElastic(const Simulation& sim, double kn) {
  const Scene& scene = sim.scene();
  const Particles& p = scene.particles;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) e -= p.mass[i] * scene.gravity.dot(p.position[i]);
  for (std::size_t k = 0; k < sim.pairContacts().size(); ++k) {
    const ParticlePair pair = sim.pairContacts().pairs()[k];
    const double overlap =
        p.radius[pair.i] + p.radius[pair.j] - (p.position[pair.i] - p.position[pair.j]).norm();
    if (overlap > 0.0) e += 0.5 * kn * overlap * overlap;
  }
  for (const Wall& wall : scene.walls) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      wall.forEachContact(p.position[i], p.radius[i], [&](const WallContactPoint& c) {
        e += 0.5 * kn * c.overlap * c.overlap;
      });
    }
  }
  return e;
}

}  // namespace

TEST(Energy, BouncingSpheresInABoxConserveEnergy) {
  const double kn = 1e5, radius = 0.005;
  const double m = 2650.0 * 4.0 / 3.0 * kPi * radius * radius * radius;
  const double dt = 0.01 * std::sqrt(m / kn);
  Scene scene = testing::emptyScene(dt, Vec3(0, 0, -9.81));
  scene.particleLaw = testing::linearLaw(kn, 1.0, 0.0, false);
  scene.wallLaw = scene.particleLaw;
  scene.walls.push_back(makeBox(0.06, 0.06, 0.2));
  testing::addGasOfSpheres(scene, 4, radius, 0.015, 0.3, 3);
  for (Vec3& x : scene.particles.position) x += Vec3(-0.03, -0.03, 0.005);
  Simulation sim(std::move(scene));

  std::vector<Vec3> before = sim.scene().particles.velocity;
  auto totalEnergy = [&](const std::vector<Vec3>& previous) {
    const Particles& p = sim.scene().particles;
    double kinetic = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      kinetic += 0.5 * p.mass[i] * (0.5 * (previous[i] + p.velocity[i])).squaredNorm() +
                 0.5 * p.inertia[i] * p.angularVelocity[i].squaredNorm();
    }
    return kinetic + potentialAndElastic(sim, kn);
  };
  // Energy at a whole step: positions after a step, velocities averaged over it.
  auto stepAndMeasure = [&] {
    before = sim.scene().particles.velocity;
    sim.step();
    return totalEnergy(before);
  };
  const double e0 = stepAndMeasure();
  std::size_t wallHits = 0, pairHits = 0;
  for (int s = 0; s < 100000; ++s) {
    sim.step();
    wallHits += sim.wallContacts().touching();
    pairHits += sim.pairContacts().touching();
  }
  const double e1 = stepAndMeasure();
  ASSERT_GT(wallHits, 1000u);
  ASSERT_GT(pairHits, 100u);
  EXPECT_LT(std::abs(e1 - e0) / std::abs(e0), 1e-4) << "E0 = " << e0 << " J, E1 = " << e1 << " J";
}

}  // namespace hmadem
