// A poured bed of 3:1 clumps (figure 4.10 of the founding document) is looser than a bed of
// spheres of the same gradation (each clump has the equivalent diameter of the sphere it
// replaces, so both beds hold the same solid volume): elongated grains bridge and interlock
// (section 4.5.4, figure 4.11: the 3:1 mixture keeps the most air voids). Small and fast: 234
// grains of 8 and 10 mm poured into a 66 mm square box; soft contacts (k_n = 1 kN/m: static
// overlaps below 0.5 % of a diameter) for a large time step.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "../support/scene_builders.hpp"
#include "hmadem/engine/clump_builder.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/motion/time_step.hpp"

namespace hmadem {
namespace {

constexpr double kSpacing = 0.022, kBox = 3 * kSpacing;
constexpr int kLayers = 26;

Scene pouredLattice(bool clumps) {
  Scene scene = testing::emptyScene(0.0, Vec3(0, 0, -9.81), 0.3);
  scene.particleLaw = testing::linearLaw(1e3, 0.3, 0.5);
  scene.wallLaw = scene.particleLaw;
  scene.walls.push_back(makeBox(kBox, kBox, 1.0));
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> coarse(0, 1);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);  // no stacked columns
  for (int k = 0; k < kLayers; ++k) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const double d = coarse(rng) != 0 ? 0.010 : 0.008;
        const Vec3 x((i - 1) * kSpacing + jitter(rng), (j - 1) * kSpacing + jitter(rng),
                     (k + 0.5) * kSpacing + 0.002);
        const std::size_t p = scene.particles.addSphere(x, 0.5 * d, 2650.0);
        scene.particles.velocity[p] = Vec3(0, 0, -1.5);  // poured, to shorten the fall
      }
    }
  }
  if (clumps) replaceSpheresByClumps(scene, elongatedClumpShape(3.0), 1.0, 11);
  return scene;
}

// Solid fraction of the core of the bed, sampled on a 1 mm grid away from the walls (one coarse
// diameter) and below the ragged top: the same window for both beds.
double solidFraction(const Particles& p, double zLow, double zHigh) {
  const double step = 0.001, margin = 0.010;
  std::size_t inside = 0, total = 0;
  for (double x = -0.5 * kBox + margin; x < 0.5 * kBox - margin; x += step) {
    for (double y = -0.5 * kBox + margin; y < 0.5 * kBox - margin; y += step) {
      for (double z = zLow; z < zHigh; z += step) {
        const Vec3 point(x, y, z);
        ++total;
        for (std::size_t i = 0; i < p.size(); ++i) {
          if ((p.position[i] - point).squaredNorm() < p.radius[i] * p.radius[i]) {
            ++inside;
            break;
          }
        }
      }
    }
  }
  return static_cast<double>(inside) / static_cast<double>(total);
}

struct Bed {
  double fraction, top, kineticEnergy;
};

Bed settle(Scene scene, double dt) {
  scene.dt = dt;
  Simulation sim(std::move(scene));
  sim.run(static_cast<std::uint64_t>(0.6 / dt));
  const Particles& p = sim.scene().particles;
  std::vector<double> tops;
  for (std::size_t i = 0; i < p.size(); ++i) tops.push_back(p.position[i].z() + p.radius[i]);
  std::sort(tops.begin(), tops.end());
  return {solidFraction(p, 0.008, 0.030), tops[tops.size() * 95 / 100], sim.kineticEnergy()};
}

TEST(ClumpPacking, PouredClumpsPackLooserThanSpheresOfTheSameGradation) {
  Scene spheres = pouredLattice(false);
  Scene clumps = pouredLattice(true);
  // One time step for both: the clumps' (members carry a share of the mass, so it is smaller).
  auto step = [](const Scene& s) {
    return criticalTimeStep(s.particles, {s.particleLaw, &s.wallLaw}, s.inertialMassScale, 0.2);
  };
  const double dt = std::min(step(spheres), step(clumps));
  const Bed sphereBed = settle(std::move(spheres), dt);
  const Bed clumpBed = settle(std::move(clumps), dt);
  std::cout << "solid fraction: spheres " << sphereBed.fraction << " (top " << sphereBed.top
            << " m, KE " << sphereBed.kineticEnergy << " J), 3:1 clumps " << clumpBed.fraction
            << " (top " << clumpBed.top << " m, KE " << clumpBed.kineticEnergy << " J)\n";
  // The window must lie inside both beds.
  ASSERT_GT(sphereBed.top, 0.035);
  // Settled: kinetic energy below 1e-4 of the bed's m g D (234 grains of ~0.5 g, D ~ 9 mm).
  const double scale = 234 * 5e-4 * 9.81 * 0.009;
  EXPECT_LT(sphereBed.kineticEnergy, 1e-4 * scale);
  EXPECT_LT(clumpBed.kineticEnergy, 1e-4 * scale);
  // Random poured spheres with friction: 0.55–0.64.
  EXPECT_GT(sphereBed.fraction, 0.50);
  EXPECT_LT(sphereBed.fraction, 0.66);
  // Looser: measured 0.538 against 0.568 (Δ = 0.030); the test asks for Δ > 0.015, about half,
  // as the scatter of one 234-grain bed between seeds has not been measured.
  EXPECT_LT(clumpBed.fraction, sphereBed.fraction - 0.015);
  EXPECT_GT(clumpBed.top, sphereBed.top);  // the same solid volume stands taller
}

}  // namespace
}  // namespace hmadem
