#pragma once
// Small scenes for physics tests.

#include <random>

#include "hmadem/engine/scene.hpp"
#include "hmadem/engine/simulation.hpp"

namespace hmadem::testing {

inline Scene emptyScene(double dt, Vec3 gravity = Vec3::Zero(), double localDamping = 0.0) {
  Scene scene;
  scene.dt = dt;
  scene.gravity = gravity;
  scene.localDamping = localDamping;
  return scene;
}

inline LinearLaw linearLaw(double kn, double restitution, double friction, bool noTension = true,
                           double tangentialRatio = 2.0 / 7.0) {
  LinearLawParameters p;
  p.normalStiffness_N_per_m = kn;
  p.restitution = restitution;
  p.friction = friction;
  p.noTension = noTension;
  p.tangentialStiffnessRatio = tangentialRatio;
  return LinearLaw(p);
}

// Spheres on a jittered cubic lattice inside [0, n·spacing]³ with random velocities.
inline void addGasOfSpheres(Scene& scene, int perSide, double radius, double spacing, double speed,
                            std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int a = 0; a < perSide; ++a) {
    for (int b = 0; b < perSide; ++b) {
      for (int c = 0; c < perSide; ++c) {
        const Vec3 x = spacing * Vec3(a + 0.5, b + 0.5, c + 0.5) +
                       0.1 * (spacing - 2 * radius) * Vec3(unit(rng), unit(rng), unit(rng));
        const double r = radius * (0.8 + 0.2 * (unit(rng) + 1.0) / 2.0);
        const std::size_t p = scene.particles.addSphere(x, r, 2650.0);
        scene.particles.velocity[p] = speed * Vec3(unit(rng), unit(rng), unit(rng));
        scene.particles.angularVelocity[p] =
            (speed / radius) * Vec3(unit(rng), unit(rng), unit(rng));
      }
    }
  }
}

}  // namespace hmadem::testing
